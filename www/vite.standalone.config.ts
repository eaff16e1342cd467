// Vite builds the script of the single-file site (scripts/build-standalone.mjs then inlines it
// into www/dist/servodyn-standalone.html): one ES module with every import inlined, plus one CSS
// file. From file:// nothing can be fetched, so two things that the ordinary build loads by URL
// are put inside the code here:
// - the WebAssembly core, once: the full module (www/pkg-lab) serves as both of the site's
//   modules (its glue stands in for www/pkg's); src/coreModule.ts becomes a module that holds it
//   gzip-compressed as base64 and compiles it once, after decompressing it with the browser's
//   DecompressionStream; the workers are sent the compiled module (src/core.ts), so their
//   bundles carry no copy;
// - Web Workers: Vite's documented `new Worker(new URL('./x.ts', import.meta.url), {...})`
//   becomes Vite's inline worker (`./x.ts?worker&inline`, started from a blob: URL).
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { gzipSync } from 'node:zlib';
import { defineConfig } from 'vite';
import type { Plugin } from 'vite';

import { glueWithoutDefaultUrl } from './vite.glue';

const here = (path: string): string => fileURLToPath(new URL(path, import.meta.url));

/** src/coreModule.ts with the full module inside (gzip, base64), compiled once for both kinds. */
function inlineCore(): Plugin {
  const source = here('src/coreModule.ts');
  return {
    name: 'servodyn-inline-core',
    enforce: 'pre',
    load(id) {
      if (id !== source) return null;
      const base64 = gzipSync(readFileSync(here('pkg-lab/servodyn_bg.wasm')), { level: 9 }).toString('base64');
      return `/** The full core, gzip-compressed, as base64 (inlined by www/vite.standalone.config.ts). */
const CORE_GZIP_BASE64 = ${JSON.stringify(base64)};
let compiled;
/** Decompress and compile the core (once: it serves as both modules); nothing is fetched. */
export function compileCoreModule() {
  compiled ??= (async () => {
    const gzip = Uint8Array.from(atob(CORE_GZIP_BASE64), (c) => c.charCodeAt(0));
    const bytes = await new Response(new Blob([gzip]).stream().pipeThrough(new DecompressionStream('gzip'))).arrayBuffer();
    return WebAssembly.compile(bytes);
  })();
  return compiled;
}
`;
    },
  };
}

/** The first screen's glue (www/pkg/servodyn.js) → the full module's (www/pkg-lab/servodyn.js). */
function fullGlueEverywhere(): Plugin {
  return {
    name: 'servodyn-full-glue-everywhere',
    enforce: 'pre',
    async resolveId(source, importer) {
      if (!/\/pkg\/servodyn\.js$/.test(source)) return null;
      return this.resolve(source.replace(/\/pkg\/servodyn\.js$/, '/pkg-lab/servodyn.js'), importer, { skipSelf: true });
    },
  };
}

/** `new Worker(new URL('./x.ts', import.meta.url), opts)` → Vite's inline worker from `./x.ts?worker&inline`. */
function inlineWorkers(): Plugin {
  const pattern = /new Worker\(\s*new URL\(\s*(['"])([^'"]+)\1\s*,\s*import\.meta\.url\s*\)\s*(?:,\s*\{[^}]*\})?\s*\)/g;
  return {
    name: 'servodyn-inline-workers',
    enforce: 'pre',
    transform(code, id) {
      if (!/\.[cm]?[jt]s$/.test(id) || id.includes('node_modules') || !code.includes('new Worker(')) return null;
      const imports: string[] = [];
      const out = code.replace(pattern, (_match, _quote: string, path: string) => {
        const name = `__servodynInlineWorker${imports.length}`;
        imports.push(`import ${name} from ${JSON.stringify(`${path}?worker&inline`)};`);
        return `new ${name}()`;
      });
      return `${imports.join('\n')}\n${out}`;
    },
  };
}

export default defineConfig({
  root: here('.'),
  base: './',
  publicDir: false,
  plugins: [fullGlueEverywhere(), glueWithoutDefaultUrl(), inlineCore(), inlineWorkers()],
  worker: {
    // Classic, not module, workers: Chromium refuses a module worker from a blob: URL of a
    // file:// page (an opaque origin), and a blob: worker could not fetch chunks anyway, so
    // everything it imports, the full module's glue included, goes inside it.
    format: 'iife',
    plugins: () => [fullGlueEverywhere(), glueWithoutDefaultUrl(), inlineCore()],
    rollupOptions: { output: { codeSplitting: false } },
  },
  build: {
    outDir: here('dist-standalone'),
    emptyOutDir: true,
    target: 'es2022',
    modulePreload: false,
    cssCodeSplit: false,
    rollupOptions: {
      // The ordinary page entry: with the core and the workers inside, it runs from file://.
      input: here('src/main.ts'),
      output: {
        codeSplitting: false,
        entryFileNames: 'standalone.js',
        assetFileNames: '[name][extname]',
      },
    },
  },
});
