// Write www/dist/sw.js: the service-worker template www/sw.js with the app shell (everything
// index.html and embed.html can load: their first screen and what they fetch on first use or
// when idle, scripts/first-screen.mjs, relative paths, sorted) and a version (SHA-256 over every
// file's path and bytes, so any change to the deployment changes sw.js and triggers the update
// notice). Everything else (the benchmark page, the examples, the custom element's module) is
// cached when first fetched; the standalone file never. Node built-ins only.
//
//   node scripts/build-sw.mjs [DIST]
import { createHash } from 'node:crypto';
import { readdir, readFile, writeFile } from 'node:fs/promises';
import { join, relative, sep } from 'node:path';
import { fileURLToPath } from 'node:url';

import { firstScreen } from './first-screen.mjs';

const root = join(fileURLToPath(import.meta.url), '..', '..');
const dist = process.argv[2] ?? join(root, 'www', 'dist');
const MARKER = '/* servodyn:precache */';
/** The pages whose first screen is the app shell. */
const PAGES = ['index.html', 'embed.html'];
/** Offered as a download, never cached by the worker. */
const STANDALONE = 'servodyn-standalone.html';

async function filesUnder(dir) {
  const out = [];
  for (const entry of await readdir(dir, { withFileTypes: true })) {
    const path = join(dir, entry.name);
    if (entry.isDirectory()) out.push(...(await filesUnder(path)));
    else out.push(path);
  }
  return out;
}

const files = (await filesUnder(dist))
  .map((path) => relative(dist, path).split(sep).join('/'))
  .filter((path) => path !== 'sw.js')
  .sort();
const hash = createHash('sha256');
for (const file of files) hash.update(file).update('\0').update(await readFile(join(dist, file)));
const version = hash.digest('hex').slice(0, 16);

const shell = [...new Set((await Promise.all(PAGES.map((page) => firstScreen(dist, page, { lazy: true })))).flat())].sort();
const missing = shell.filter((file) => !files.includes(file));
if (missing.length) throw new Error(`the app shell names files that were not built: ${missing.join(', ')}`);

const template = await readFile(join(root, 'www', 'sw.js'), 'utf8');
if (!template.includes(MARKER)) throw new Error(`www/sw.js lost its marker line ${MARKER}`);
const constants =
  `const VERSION = ${JSON.stringify(version)};\n` +
  `const SHELL = ${JSON.stringify(shell, null, 2)};\n` +
  `const NEVER_CACHED = ${JSON.stringify([STANDALONE])};`;
await writeFile(join(dist, 'sw.js'), template.replace(MARKER, constants));
console.log(`sw.js: app shell of ${shell.length} files (of ${files.length}), version ${version}`);
