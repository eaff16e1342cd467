// The floor of a load on this machine (part of `npm run bench`, next to bench-load.mjs): how
// long headless Chromium takes here, from the local server (scripts/serve.mjs, gzip), to paint
// pages that do a part of what the instrument's first screen does and nothing else, timed as
// the instrument is (navigation start → performance.mark('servodyn:first-figures') set after the
// frame that painted them, scripts/first-figures.mjs). Four pages, written into a temporary
// folder:
// - `empty`: an HTML page and one module script that marks its first painted frame;
// - `charts`: the charting library (uPlot, minified, and its style from node_modules) and five line
//   charts of 1001 samples at the panel's sizes (its three time charts and two Bode charts);
// - `charts+core`: the same after the first screen's WebAssembly module (from SITE) is
//   compiled by streaming (not instantiated, nothing computed);
// - `first-frame`: the first screen's module instantiated through its glue (www/pkg), the two
//   requests the instrument's first frame sends for the default design answered (the frame
//   and its figures: instrument/warmUp.ts), and the frame's z, ż, z̈, |G| and ∠G drawn on the
//   five charts: the first plots and figures with nothing of the panel around them.
// Each cold (a fresh browser context per load, the pages in turn) and warm (reloads answered
// by a service worker that cached the page's files). The instrument's first figures need all
// of `first-frame` and more (the panel, its figures and text); it is loaded in the same rounds
// (`instrument`, SITE's index.html, the pages in turn) so that its medians stand against these.
// Prints JSON.
//
//   node scripts/load-floor.mjs [LOADS=10] [SITE=www/dist]
import { copyFileSync, cpSync, mkdtempSync, readdirSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { availableParallelism, loadavg, tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

import { runnerImport } from 'vite';

import { launch } from './browser.mjs';
import { announceMark, firstFigures, MARK } from './first-figures.mjs';
import { serve } from './serve.mjs';
import { median } from './stats.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const loads = Number(process.argv[2] ?? 10);
if (!Number.isInteger(loads) || loads < 1 || loads > 100) {
  console.error(`load-floor: LOADS must be a whole number from 1 to 100, got ${JSON.stringify(process.argv[2])}`);
  process.exit(2);
}
const site = process.argv[3] ?? join(root, 'www', 'dist');

const round = (x) => Number(x.toFixed(1));

/** The first screen's module: the smaller of the site's two (the full one is the lab's). */
function firstScreenModule() {
  const assets = join(site, 'assets');
  const modules = readdirSync(assets)
    .filter((f) => f.endsWith('.wasm'))
    .map((f) => ({ path: join(assets, f), size: statSync(join(assets, f)).size }))
    .sort((a, b) => a.size - b.size);
  if (modules.length === 0) throw new Error(`no .wasm under ${assets}: build the site first (npm run build)`);
  return modules[0].path;
}

/** `mark()`: marks the next frame painted, as the instrument marks its figures
 *  (platform/firstFigures.ts: a task queued from the animation frame runs after its paint). */
const MARK_SCRIPT = `const mark = () => requestAnimationFrame(() => { const c = new MessageChannel(); c.port1.onmessage = () => performance.mark('${MARK}'); c.port2.postMessage(null); });`;

/** Five line charts of 1001 samples at the instrument's sizes (instrument/plotsView.ts). */
const CHARTS_SCRIPT = `
const t = Float64Array.from({ length: 1001 }, (_, i) => i * 1e-3);
const y = t.map((x) => 1 - Math.exp(-30 * x) * Math.cos(60 * x));
for (const height of [180, 180, 200, 240, 240]) {
  const el = document.createElement('div');
  document.body.append(el);
  new uPlot({ width: 640, height, scales: { x: { time: false } }, series: [{}, { stroke: '#1f77b4', width: 1.5 }] }, [t, y], el);
}`;

/** The service worker of the warm loads: every file from its cache once fetched. */
const SW = `self.addEventListener('install', () => self.skipWaiting());
self.addEventListener('activate', (e) => e.waitUntil(self.clients.claim()));
self.addEventListener('fetch', (e) => e.respondWith(caches.open('floor').then(async (cache) => {
  const hit = await cache.match(e.request);
  if (hit) return hit;
  const answer = await fetch(e.request);
  if (answer.ok) await cache.put(e.request, answer.clone());
  return answer;
})));`;

const REGISTER = `if ('serviceWorker' in navigator) navigator.serviceWorker.register('sw.js');`;

/** The requests of the instrument's first frame for the default design (as the site's build
 *  evaluates them for its first script, www/vite.config.ts). */
async function firstFrameRequests() {
  const { module } = await runnerImport(join(root, 'www', 'src', 'instrument', 'warmUp.ts'), { configFile: false, root: join(root, 'www'), logLevel: 'silent' });
  return module.warmUpRequests();
}

/** The first frame's plots on the five charts (the time view's three, the Bode view's two). */
const FIRST_FRAME_SCRIPT = (requests) => `
import init, { frame } from './glue/servodyn.js';
const [request, figures] = ${JSON.stringify(requests)};
await init({ module_or_path: 'core.wasm' });
const f = frame(request);
frame(figures);
const plots = [[f.time.t, f.time.displacement, 180], [f.time.t, f.time.velocity, 180], [f.time.t, f.time.acceleration, 200], [f.bode.w, f.bode.mag_db, 240, 3], [f.bode.w, f.bode.phase_deg, 240, 3]];
for (const [x, y, height, distr] of plots) {
  const el = document.createElement('div');
  document.body.append(el);
  new uPlot({ width: 640, height, scales: { x: { time: false, distr: distr ?? 1 } }, series: [{}, { stroke: '#1f77b4', width: 1.5 }] }, [x, y], el);
}`;

/** Write the floor pages into a new temporary folder; returns it. */
async function writePages() {
  const dir = mkdtempSync(join(tmpdir(), 'servodyn-load-floor-'));
  copyFileSync(join(root, 'node_modules', 'uplot', 'dist', 'uPlot.iife.min.js'), join(dir, 'uPlot.min.js'));
  copyFileSync(join(root, 'node_modules', 'uplot', 'dist', 'uPlot.min.css'), join(dir, 'uPlot.min.css'));
  copyFileSync(firstScreenModule(), join(dir, 'core.wasm'));
  // The first screen's glue as wasm-bindgen wrote it (the site bundles the same code; SITE must
  // be built from this tree for the two to match).
  cpSync(join(root, 'www', 'pkg'), join(dir, 'glue'), { recursive: true, filter: (f) => !f.endsWith('.wasm') && !f.endsWith('.d.ts') });
  writeFileSync(join(dir, 'sw.js'), SW);
  const page = (name, head, script) => {
    writeFileSync(join(dir, `${name}.js`), `${REGISTER}\n${MARK_SCRIPT}\n${script}`);
    writeFileSync(join(dir, `${name}.html`), `<!doctype html><html lang="en"><meta charset="utf-8"><title>${name}</title>${head}<body><script type="module" src="${name}.js"></script></body></html>`);
  };
  page('empty', '', 'document.body.append("servodyn");\nmark();');
  // The library's minified build as a deferred classic script (it runs before the module).
  const head = '<link rel="stylesheet" href="uPlot.min.css"><script defer src="uPlot.min.js"></script>';
  page('charts', head, `${CHARTS_SCRIPT}\nmark();`);
  page('core', head, `await WebAssembly.compileStreaming(fetch('core.wasm'));\n${CHARTS_SCRIPT}\nmark();`);
  // Building the charts while the module compiles, then giving them the frame's data, was no
  // faster here (cold 302 against 300 ms, warm 126 against 127 ms, 12 loads each).
  page('first-frame', head, `${FIRST_FRAME_SCRIPT(await firstFrameRequests())}\nmark();`);
  return dir;
}

const dir = await writePages();
const server = await serve(dir);
const siteServer = await serve(site);
/** The floor pages, and the instrument itself (SITE's index.html) in the same rounds. */
const PAGES = {
  empty: `${server.url}empty.html`,
  charts: `${server.url}charts.html`,
  'charts+core': `${server.url}core.html`,
  'first-frame': `${server.url}first-frame.html`,
  instrument: `${siteServer.url}index.html`,
};
const browser = await launch();
const loadBefore = loadavg()[0];
try {
  const cold = Object.fromEntries(Object.keys(PAGES).map((k) => [k, []]));
  for (let k = 0; k < loads; k++) {
    for (const [name, url] of Object.entries(PAGES)) {
      const context = await browser.newContext({ viewport: { width: 1280, height: 900 } });
      await context.addInitScript(announceMark, MARK);
      const page = await context.newPage();
      cold[name].push((await firstFigures(page, () => page.goto(url))).ms);
      await context.close();
    }
  }
  const warm = {};
  for (const [name, url] of Object.entries(PAGES)) {
    const context = await browser.newContext({ viewport: { width: 1280, height: 900 } });
    await context.addInitScript(announceMark, MARK);
    const page = await context.newPage();
    await firstFigures(page, () => page.goto(url));
    await page.waitForFunction(() => navigator.serviceWorker.controller !== null, null, { timeout: 30000 });
    // One reload fills the cache; the timed ones are answered from it.
    await firstFigures(page, () => page.reload());
    warm[name] = [];
    for (let k = 0; k < loads; k++) warm[name].push((await firstFigures(page, () => page.reload())).ms);
    await context.close();
  }
  const stats = (xs) => ({ median: round(median(xs)), min: round(Math.min(...xs)) });
  console.log(
    JSON.stringify(
      {
        method: `headless Chromium, ${server.url} (scripts/serve.mjs, gzip), navigation start → performance.mark('${MARK}') after the frame that painted the page, ${loads} loads each; cold = fresh context, warm = reloads from a service worker's cache`,
        load_average: { before: round(loadBefore), after: round(loadavg()[0]), cores: availableParallelism() },
        cold_ms: Object.fromEntries(Object.entries(cold).map(([k, xs]) => [k, stats(xs)])),
        warm_ms: Object.fromEntries(Object.entries(warm).map(([k, xs]) => [k, stats(xs)])),
      },
      null,
      2,
    ),
  );
} finally {
  await browser.close();
  await server.close();
  await siteServer.close();
  rmSync(dir, { recursive: true, force: true });
}
