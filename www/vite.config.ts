// Vite builds the static site into www/dist/: the pages (the instrument, the benchmark, the
// embed page for iframes) and the custom element's module servodyn-panel.js.
// `base: './'` makes every URL relative, so the folder works under any sub-path of any host.
import { fileURLToPath } from 'node:url';
import { defineConfig, runnerImport } from 'vite';
import type { Plugin, Rollup } from 'vite';

import { glueWithoutDefaultUrl } from './vite.glue';

type OutputAsset = Rollup.OutputAsset;
type OutputChunk = Rollup.OutputChunk;

const here = (path: string): string => fileURLToPath(new URL(path, import.meta.url));

/** In every page whose scripts use the first screen's WebAssembly module: a `<link
 *  rel="preload">` of the module, so that its download starts with the scripts' instead of
 *  after they have run, and the tiny script src/boot.ts ahead of the page's own (`async`: it
 *  runs as soon as it is in), which starts compiling the module as it streams in; the page's
 *  scripts (src/coreModule.ts) take that compilation. And in every page, the head in the order
 *  the first screen needs its files (`firstScreenOrder`). */
function startCore(): Plugin {
  return {
    name: 'servodyn-start-core',
    transformIndexHtml: {
      order: 'post',
      handler(html, ctx) {
        const files = Object.values(ctx.bundle ?? {});
        const wasm = files.find((file) => file.type === 'asset' && file.originalFileNames.some((name) => name.endsWith('pkg/servodyn_bg.wasm')));
        const boot = files.find((file) => file.type === 'chunk' && file.isEntry && file.name === 'boot');
        if (!wasm || !boot || !ctx.chunk || !usesModule(ctx.chunk.fileName, ctx.bundle ?? {})) return firstScreenOrder(html);
        return {
          html: firstScreenOrder(html),
          tags: [
            { tag: 'link', attrs: { rel: 'preload', href: `./${wasm.fileName}`, as: 'fetch', type: 'application/wasm', crossorigin: '' }, injectTo: 'head-prepend' },
            { tag: 'script', attrs: { type: 'module', async: true, crossorigin: '', src: `./${boot.fileName}` }, injectTo: 'head-prepend' },
          ],
        };
      },
    },
  };
}

/** The module `virtual:servodyn-warm-up` (src/warmUp.d.ts): the requests the page's first frame
 *  sends for the default design, evaluated at build time from src/instrument/warmUp.ts — the
 *  panel's own request code on the default state and the catalogue — so that the first script
 *  (src/boot.ts) warms the core up with them without the panel's code. */
function warmUpRequests(): Plugin {
  const id = 'virtual:servodyn-warm-up';
  return {
    name: 'servodyn-warm-up',
    resolveId: (source) => (source === id ? `\0${id}` : null),
    async load(resolved) {
      if (resolved !== `\0${id}`) return null;
      const { module } = await runnerImport<typeof import('./src/instrument/warmUp')>(here('src/instrument/warmUp.ts'), { configFile: false, root: here('.'), logLevel: 'silent' });
      return `export default ${JSON.stringify(module.warmUpRequests())};`;
    },
  };
}

/** `html` with its style sheets ahead of its scripts and the bundler's runtime chunk preloaded
 *  last. The browser requests the files in that order over at most 6 connections per host, and
 *  the page's scripts run only once every style sheet is in: a style sheet after the scripts
 *  waited for a second round of requests. The runtime (a few hundred bytes) is the 7th request of
 *  the instrument's first screen: it takes the first connection that frees. */
function firstScreenOrder(html: string): string {
  const sheets = [...html.matchAll(/[ \t]*<link rel="stylesheet"[^>]*>\n?/g)].map((m) => m[0]);
  const runtime = [...html.matchAll(/[ \t]*<link rel="modulepreload"[^>]*rolldown-runtime[^>]*>\n?/g)].map((m) => m[0]);
  const entry = /[ \t]*<script type="module"(?![^>]*\basync\b)/;
  if (html.search(entry) < 0) return html;
  let body = [...sheets, ...runtime].reduce((text, tag) => text.replace(tag, ''), html);
  const at = body.search(entry);
  body = `${body.slice(0, at)}${sheets.join('')}${body.slice(at)}`;
  const head = body.search(/[ \t]*<\/head>/);
  return runtime.length ? `${body.slice(0, head)}${runtime.join('')}${body.slice(head)}` : body;
}

/** Whether the chunk `fileName` or one it imports statically holds src/coreModule.ts. */
function usesModule(fileName: string, bundle: Record<string, OutputAsset | OutputChunk>): boolean {
  const seen = new Set<string>();
  const visit = (name: string): boolean => {
    const chunk = bundle[name];
    if (seen.has(name) || chunk?.type !== 'chunk') return false;
    seen.add(name);
    return chunk.moduleIds.includes(here('src/coreModule.ts')) || chunk.imports.some(visit);
  };
  return visit(fileName);
}

export default defineConfig({
  root: here('.'),
  base: './',
  plugins: [glueWithoutDefaultUrl(), startCore(), warmUpRequests()],
  build: {
    outDir: here('dist'),
    emptyOutDir: true,
    target: 'es2022',
    // Every browser that runs this build (ES2022, module workers) supports <link rel=modulepreload>.
    modulePreload: { polyfill: false },
    rollupOptions: {
      input: {
        index: here('index.html'),
        bench: here('bench.html'),
        embed: here('embed.html'),
        exercise: here('exercise.html'),
        course: here('course.html'),
        // The pages' first script (see startCore).
        boot: here('src/boot.ts'),
        // The custom element: a fixed name at the top of dist/, for host pages to load.
        'servodyn-panel': here('src/platform/element.ts'),
      },
      output: {
        // The instrument's code and the English catalogue in one chunk: the catalogue's keys then
        // compress against the same keys in the code (≈ 1.4 kB gzip off the first screen). The
        // worker and the drawers whose code loads on first use (optimiser, sweeps) stay out of it.
        // The platform's modules that the instrument's pages share (the state's codecs, sharing,
        // notices, the service worker's registration, the keyboard help button) go into the same
        // chunk, and the pages' style sheets into one file: the instrument's first screen is then
        // 7 requests, not 13, which a browser's 6 connections per host fetch in about one round
        // instead of three (README, "Weight and load time"; `firstScreenOrder` below).
        codeSplitting: {
          groups: [
            {
              name: (id: string) =>
                (/\/www\/src\/(i18n\/(index|en)\.ts|instrument\/|panel\.ts)/.test(id) && !/worker|optimise|sweepView/.test(id)) ||
                /\/www\/src\/(access\/keys|platform\/(mountPanel|notice|serviceWorker|share)|state\/(check|panelSchema|catalogue|urlCodec|presetQuery|history|project))\.ts$/.test(id)
                  ? 'panel'
                  : null,
            },
            { name: 'styles', test: /(\/www\/src\/(styles|platform\/platform)|uPlot\.min)\.css$/ },
            // What src/boot.ts imports, apart: the pages' first script must not wait for the panel's
            // code. The first module's glue with it: boot.ts starts the core and warms it up.
            { name: 'compileWasm', test: /[\\/]www[\\/](src[\\/]compileWasm\.ts|pkg[\\/]servodyn\.js)$/, priority: 1 },
          ],
        },
        entryFileNames: (chunk) => (chunk.name === 'servodyn-panel' ? '[name].js' : 'assets/[name]-[hash].js'),
      },
    },
  },
  // The panel's Web Worker is an ES module (it imports the WebAssembly glue).
  worker: { format: 'es', plugins: () => [glueWithoutDefaultUrl()] },
  server: { host: '127.0.0.1' },
  preview: { host: '127.0.0.1' },
});
