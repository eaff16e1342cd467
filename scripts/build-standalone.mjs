// Write www/dist/servodyn-standalone.html: www/index.html with its module script replaced by the
// inlined bundle of www/vite.standalone.config.ts (JS with the WebAssembly as base64, and CSS),
// so the one file works opened straight from disk (file://). Inline script is unavoidable here,
// so the file carries its own Content-Security-Policy that allows exactly this script by its
// SHA-256 hash (CSP Level 2 hash source), plus 'wasm-unsafe-eval' to compile the core and
// worker-src blob: for the inlined Web Worker; nothing is fetched (default-src 'none').
// Node built-ins only.
//
//   node scripts/build-standalone.mjs      (after `vite build --config www/vite.standalone.config.ts`)
import { createHash } from 'node:crypto';
import { readdir, readFile, rm, writeFile } from 'node:fs/promises';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(fileURLToPath(import.meta.url), '..', '..');
const www = join(root, 'www');
const bundle = join(www, 'dist-standalone');

const js = await readFile(join(bundle, 'standalone.js'), 'utf8');
const cssFiles = (await readdir(bundle)).filter((name) => name.endsWith('.css'));
const css = (await Promise.all(cssFiles.map((name) => readFile(join(bundle, name), 'utf8')))).join('\n');
const icon = await readFile(join(www, 'public', 'favicon.svg'));

// Inside <script>, only "</script" and "<!--" can end or confuse the element; the bundle has no
// reason to contain them outside strings, where "<\/" and "<\!--" mean the same characters.
const script = js.replace(/<\/(script)/gi, '<\\/$1').replace(/<!--/g, '<\\!--');
const style = css.replace(/<\/(style)/gi, '<\\/$1');
const hash = createHash('sha256').update(script, 'utf8').digest('base64');
const csp =
  `default-src 'none'; script-src 'sha256-${hash}' 'wasm-unsafe-eval'; worker-src blob:; ` +
  `style-src 'unsafe-inline'; img-src data: blob:; base-uri 'none'; form-action 'none'`;

let html = await readFile(join(www, 'index.html'), 'utf8');
const replace = (pattern, replacement, what) => {
  if (!pattern.test(html)) throw new Error(`www/index.html: ${what} not found (pattern ${pattern})`);
  html = html.replace(pattern, () => replacement);
};
replace(/<meta\s+http-equiv="Content-Security-Policy"[^>]*>/, `<meta http-equiv="Content-Security-Policy" content="${csp}" />`, 'the CSP meta tag');
replace(/<link rel="icon"[^>]*>/, `<link rel="icon" href="data:image/svg+xml;base64,${icon.toString('base64')}" type="image/svg+xml" />`, 'the icon link');
replace(/<script type="module" src="[^"]*"><\/script>/, `<style>${style}</style>\n    <script type="module">${script}</script>`, 'the module script');

await writeFile(join(www, 'dist', 'servodyn-standalone.html'), html);
await rm(bundle, { recursive: true, force: true });
console.log(`servodyn-standalone.html: ${(html.length / 1024).toFixed(0)} kB, script sha256-${hash}`);
