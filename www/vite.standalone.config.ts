// Vite builds the script of the single-file site (scripts/build-standalone.mjs then inlines it
// into www/dist/servodyn-standalone.html): one ES module with every import inlined and the
// WebAssembly core as base64 text (the virtual module `virtual:servodyn-wasm`), plus one CSS file.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vite';
import type { Plugin } from 'vite';

const here = (path: string): string => fileURLToPath(new URL(path, import.meta.url));

/** `import { WASM_BASE64 } from 'virtual:servodyn-wasm'`: the built core as base64. */
function inlineWasm(): Plugin {
  const id = 'virtual:servodyn-wasm';
  return {
    name: 'servodyn-inline-wasm',
    resolveId: (source) => (source === id ? `\0${id}` : null),
    load(resolved) {
      if (resolved !== `\0${id}`) return null;
      const wasm = readFileSync(here('pkg/servodyn_bg.wasm'));
      return `export const WASM_BASE64 = ${JSON.stringify(wasm.toString('base64'))};`;
    },
  };
}

export default defineConfig({
  root: here('.'),
  base: './',
  publicDir: false,
  plugins: [inlineWasm()],
  build: {
    outDir: here('dist-standalone'),
    emptyOutDir: true,
    target: 'es2022',
    modulePreload: false,
    cssCodeSplit: false,
    rollupOptions: {
      input: here('src/platform/standalone.ts'),
      output: {
        codeSplitting: false,
        entryFileNames: 'standalone.js',
        assetFileNames: '[name][extname]',
      },
    },
  },
});
