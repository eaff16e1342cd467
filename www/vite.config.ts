// Vite builds the static site into www/dist/: the pages (the instrument, the benchmark, the
// embed page for iframes) and the custom element's module servodyn-panel.js.
// `base: './'` makes every URL relative, so the folder works under any sub-path of any host.
import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vite';

const here = (path: string): string => fileURLToPath(new URL(path, import.meta.url));

export default defineConfig({
  root: here('.'),
  base: './',
  build: {
    outDir: here('dist'),
    emptyOutDir: true,
    target: 'es2022',
    rollupOptions: {
      input: {
        index: here('index.html'),
        bench: here('bench.html'),
        embed: here('embed.html'),
        exercise: here('exercise.html'),
        course: here('course.html'),
        // The custom element: a fixed name at the top of dist/, for host pages to load.
        'servodyn-panel': here('src/platform/element.ts'),
      },
      output: {
        entryFileNames: (chunk) => (chunk.name === 'servodyn-panel' ? '[name].js' : 'assets/[name]-[hash].js'),
      },
    },
  },
  // The panel's Web Worker is an ES module (it imports the WebAssembly glue).
  worker: { format: 'es' },
  server: { host: '127.0.0.1' },
  preview: { host: '127.0.0.1' },
});
