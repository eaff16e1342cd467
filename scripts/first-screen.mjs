// What a page of the built site loads before its first figures: the page, what its HTML links
// (scripts, style sheets, icon, module preloads), and from every script reached, its static
// imports and the files it names with `new URL('…', import.meta.url)` (the WebAssembly core and
// the Web Worker); dynamic `import()`s are left out (they are fetched on first use). Read from
// the files of www/dist, so the service worker (build-sw.mjs) and the size check
// (scripts/stages/size.sh) agree on the app shell. Node built-ins only.
import { readFile } from 'node:fs/promises';
import { posix } from 'node:path';
import { join } from 'node:path';

/** Paths (relative to `dist`, sorted) that `page` (e.g. 'index.html') loads for its first screen. */
export async function firstScreen(dist, page) {
  const found = new Set();
  const visit = async (path) => {
    if (found.has(path)) return;
    found.add(path);
    const text = /\.(html|js)$/.test(path) ? await readFile(join(dist, path), 'utf8') : null;
    if (text === null) return;
    const here = posix.dirname(path);
    const refs = [];
    if (path.endsWith('.html')) {
      for (const m of text.matchAll(/<script[^>]*\bsrc="([^"]+)"/g)) refs.push(m[1]);
      for (const m of text.matchAll(/<link[^>]*\bhref="([^"]+)"[^>]*>/g)) {
        if (/\brel="(stylesheet|icon|modulepreload)"/.test(m[0])) refs.push(m[1]);
      }
    } else {
      for (const m of text.matchAll(/(?:\bfrom\s*|\bimport\s*)["'`]([^"'`]+\.js)["'`]/g)) refs.push(m[1]);
      for (const m of text.matchAll(/new URL\(\s*["'`]([^"'`]+)["'`]\s*,\s*import\.meta\.url\s*\)/g)) refs.push(m[1]);
    }
    for (const ref of refs) {
      if (/^(data:|blob:|https?:|\/\/)/.test(ref) || ref === '') continue;
      await visit(posix.normalize(posix.join(here, ref)));
    }
  };
  await visit(page);
  return [...found].sort();
}
