// Vite builds the script of the single-file site (scripts/build-standalone.mjs then inlines it
// into www/dist/servodyn-standalone.html): one ES module with every import inlined, plus one CSS
// file. From file:// nothing can be fetched, so two things that the ordinary build loads by URL
// are put inside the code here:
// - the WebAssembly core: the wasm-bindgen glue's default `new URL('servodyn_bg.wasm',
//   import.meta.url)` becomes the module's bytes, decoded from base64 (virtual:servodyn-wasm);
// - Web Workers: Vite's documented `new Worker(new URL('./x.ts', import.meta.url), {...})`
//   becomes Vite's inline worker (`./x.ts?worker&inline`, started from a blob: URL), whose
//   bundle gets the same wasm treatment.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vite';
import type { Plugin } from 'vite';

const here = (path: string): string => fileURLToPath(new URL(path, import.meta.url));

const WASM_ID = 'virtual:servodyn-wasm';
/** The glue's default location of the module (wasm-bindgen 0.2.130, pinned in crate/Cargo.toml). */
const GLUE_DEFAULT = "new URL('servodyn_bg.wasm', import.meta.url)";

/** The core inside the bundle: `virtual:servodyn-wasm` exports its bytes; the glue uses them. */
function inlineWasm(): Plugin {
  return {
    name: 'servodyn-inline-wasm',
    enforce: 'pre',
    resolveId: (source) => (source === WASM_ID ? `\0${WASM_ID}` : null),
    load(id) {
      if (id !== `\0${WASM_ID}`) return null;
      const base64 = readFileSync(here('pkg/servodyn_bg.wasm')).toString('base64');
      return `export const wasmBytes = () => Uint8Array.from(atob(${JSON.stringify(base64)}), (c) => c.charCodeAt(0));`;
    },
    transform(code, id) {
      if (!id.endsWith('/pkg/servodyn.js')) return null;
      if (!code.includes(GLUE_DEFAULT)) throw new Error(`${id}: the wasm-bindgen glue no longer contains ${GLUE_DEFAULT}`);
      return `import { wasmBytes } from '${WASM_ID}';\n${code.replace(GLUE_DEFAULT, 'wasmBytes()')}`;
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
  plugins: [inlineWasm(), inlineWorkers()],
  worker: { format: 'es', plugins: () => [inlineWasm()] },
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
