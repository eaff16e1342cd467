// What a page of the built site loads before its first figures: the page, what its HTML links
// (scripts, style sheets, icon, module preloads), and from every script reached, its static
// imports and the files it names with `new URL('…', import.meta.url)` (the WebAssembly core and
// the Web Worker); dynamic `import()`s are left out (they are fetched on first use or when the
// page is idle). With `{ lazy: true }`, everything the page can load: also every file a script
// names by a relative path (dynamic imports, their CSS, the second WebAssembly module). Read
// from the files of www/dist: the size check (scripts/size-check.mjs) weighs the first screen,
// the service worker (build-sw.mjs) caches what the page can load. Node built-ins only.
import { access, readFile } from 'node:fs/promises';
import { posix } from 'node:path';
import { join } from 'node:path';

/** Paths (relative to `dist`, sorted) that `page` (e.g. 'index.html') loads for its first
 *  screen, or with `lazy` everything it can load. */
export async function firstScreen(dist, page, { lazy = false } = {}) {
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
      // Only names of built files count (the glue's import object, say, is keyed "./servodyn_bg.js").
      if (lazy) {
        for (const m of text.matchAll(/["'`](\.\.?\/[^"'`\s]+\.(?:js|css|wasm))["'`]/g)) {
          const target = posix.normalize(posix.join(here, m[1]));
          if (await access(join(dist, target)).then(() => true, () => false)) refs.push(m[1]);
        }
      }
    }
    for (const ref of refs) {
      if (/^(data:|blob:|https?:|\/\/)/.test(ref) || ref === '') continue;
      await visit(posix.normalize(posix.join(here, ref)));
    }
  };
  await visit(page);
  return [...found].sort();
}
