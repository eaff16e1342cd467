// Vite builds the script of the single-file site (scripts/build-standalone.mjs then inlines it
// into www/dist/servodyn-standalone.html): one ES module with every import inlined, plus one CSS
// file. From file:// nothing can be fetched, so two things that the ordinary build loads by URL
// are put inside the code here:
// - the WebAssembly core, once: src/coreModule.ts (which downloads and compiles it) becomes a
//   module that holds the core gzip-compressed as base64 and compiles it after decompressing it
//   with the browser's DecompressionStream; the workers are sent the compiled module (core.ts),
//   so their bundles carry no copy; the wasm-bindgen glue's own default URL is cut out;
// - Web Workers: Vite's documented `new Worker(new URL('./x.ts', import.meta.url), {...})`
//   becomes Vite's inline worker (`./x.ts?worker&inline`, started from a blob: URL).
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { gzipSync } from 'node:zlib';
import { defineConfig } from 'vite';
import type { Plugin } from 'vite';

const here = (path: string): string => fileURLToPath(new URL(path, import.meta.url));

/** The glue's default location of the module (wasm-bindgen 0.2.130, pinned in crate/Cargo.toml). */
const GLUE_DEFAULT = "new URL('servodyn_bg.wasm', import.meta.url)";

/** src/coreModule.ts with the core inside (gzip, base64), and the glue without its default URL. */
function inlineCore(): Plugin {
  const source = here('src/coreModule.ts');
  return {
    name: 'servodyn-inline-core',
    enforce: 'pre',
    load(id) {
      if (id !== source) return null;
      const base64 = gzipSync(readFileSync(here('pkg/servodyn_bg.wasm')), { level: 9 }).toString('base64');
      return `/** The core, gzip-compressed, as base64 (inlined by www/vite.standalone.config.ts). */
const CORE_GZIP_BASE64 = ${JSON.stringify(base64)};
/** Decompress and compile the core; nothing is fetched. */
export async function compileCoreModule() {
  const gzip = Uint8Array.from(atob(CORE_GZIP_BASE64), (c) => c.charCodeAt(0));
  const bytes = await new Response(new Blob([gzip]).stream().pipeThrough(new DecompressionStream('gzip'))).arrayBuffer();
  return WebAssembly.compile(bytes);
}
`;
    },
    transform(code, id) {
      if (!id.endsWith('/pkg/servodyn.js')) return null;
      if (!code.includes(GLUE_DEFAULT)) throw new Error(`${id}: the wasm-bindgen glue no longer contains ${GLUE_DEFAULT}`);
      return code.replace(GLUE_DEFAULT, "(() => { throw new Error('servodyn: the core starts from its compiled module'); })()");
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
  plugins: [inlineCore(), inlineWorkers()],
  worker: { format: 'es', plugins: () => [inlineCore()] },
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
