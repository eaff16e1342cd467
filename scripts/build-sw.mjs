// Write www/dist/sw.js: the service-worker template www/sw.js with the precache list (every file
// of www/dist, relative paths, sorted) and a version (SHA-256 over the files' paths and bytes, so
// any change to the deployment changes sw.js and triggers the update notice). Node built-ins only.
//
//   node scripts/build-sw.mjs [DIST]
import { createHash } from 'node:crypto';
import { readdir, readFile, writeFile } from 'node:fs/promises';
import { join, relative, sep } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(fileURLToPath(import.meta.url), '..', '..');
const dist = process.argv[2] ?? join(root, 'www', 'dist');
const MARKER = '/* servodyn:precache */';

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

const template = await readFile(join(root, 'www', 'sw.js'), 'utf8');
if (!template.includes(MARKER)) throw new Error(`www/sw.js lost its marker line ${MARKER}`);
const constants = `const VERSION = ${JSON.stringify(version)};\nconst FILES = ${JSON.stringify(files, null, 2)};`;
await writeFile(join(dist, 'sw.js'), template.replace(MARKER, constants));
console.log(`sw.js: ${files.length} files precached, version ${version}`);
