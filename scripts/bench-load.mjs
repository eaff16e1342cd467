// Load benchmark of the built site (part of `npm run bench`): navigation → first plots and
// figures (the page's `performance.mark('servodyn:first-figures')`, whose startTime is measured
// from the navigation's start) in headless Chromium from the local server (scripts/serve.mjs,
// gzip like a static host), the median of N loads:
// - cold: each load in a fresh browser context (empty HTTP cache, no service worker);
// - warm: reloads of a page whose service worker has installed (answers from its cache).
// For the cold loads it also reports the bytes transferred (encoded bodies + headers, from the
// browser's own accounting, page, workers and service worker together) until the first figures
// and until the page went idle (service-worker install included), the requests made, and how
// many times the WebAssembly module was fetched and compiled (the page's WebAssembly.compile*,
// instantiate* calls, counted by an init script; workers receive the compiled module), and the
// recompute + redraw time per frame while a slider moves (median of 60 frames). Where a cold
// load's time goes: the median moment (ms from navigation start) of each phase — HTML received,
// scripts and module downloaded (resource timing), module compiled and instantiated (the page's
// marks `servodyn:core-compiled`, `servodyn:core-ready`; `servodyn:core-warmed` where the page's
// first script warmed the core up before the page's scripts ran, `warmed_loads` of them, and
// `warm_frames_taken_loads` whose first frame took that warm-up's two answers), the first frame's
// start and its
// recompute + redraw (the `panel-frame` measure), the first figures, and the median time from the
// core being ready to the first figures (`after_core_ready`); the same for the warm loads
// (`warm_phases_ms`, files from the service worker's cache). The machine's load average
// (1 min) before and after is in the output: on a loaded machine the times are upper bounds.
// Prints JSON.
//
//   node scripts/bench-load.mjs [LOADS=10] [SITE=www/dist]
// (SITE: another built site, e.g. a copy of main's build, to compare two builds back to back.)
import { availableParallelism, loadavg } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

import { launch } from './browser.mjs';
import { announceMark, firstFigures, MARK } from './first-figures.mjs';
import { serve } from './serve.mjs';
import { median } from './stats.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const loads = Number(process.argv[2] ?? 10);
const site = process.argv[3] ?? join(root, 'www', 'dist');
/** Slider steps timed for the per-frame figure. */
const FRAMES = 60;
/** Quiet time after which a page counts as idle (no request in flight), ms. */
const IDLE_MS = 1500;

const round = (x, digits = 1) => Number(x.toFixed(digits));

/** Counts the page's compilations and instantiations of WebAssembly (runs before any script). */
function countCompiles() {
  const counts = { compile: 0, instantiate: 0 };
  Object.defineProperty(window, '__servodynWasmCounts', { value: counts });
  for (const name of ['compile', 'compileStreaming', 'instantiate', 'instantiateStreaming']) {
    const original = WebAssembly[name];
    WebAssembly[name] = function (...args) {
      if (name.startsWith('compile') || !(args[0] instanceof WebAssembly.Module)) counts.compile += 1;
      else counts.instantiate += 1;
      return original.apply(this, args);
    };
  }
}

/** Where the time of a load went: ms from navigation start to the end of each phase. */
function phases(page) {
  return page.evaluate(() => {
    const at = (name) => performance.getEntriesByName(name)[0]?.startTime ?? null;
    const resources = performance.getEntriesByType('resource');
    const lastEnd = (test) => Math.max(0, ...resources.filter((r) => test(r.name)).map((r) => r.responseEnd));
    const nav = performance.getEntriesByType('navigation')[0];
    const frame = performance.getEntriesByName('panel-frame')[0];
    return {
      html: nav.responseEnd,
      scripts: lastEnd((n) => n.endsWith('.js') || n.endsWith('.css')),
      wasm_downloaded: lastEnd((n) => n.endsWith('.wasm')),
      dom_content_loaded: nav.domContentLoadedEventEnd,
      core_compiled: at('servodyn:core-compiled'),
      core_ready: at('servodyn:core-ready'),
      core_warmed: at('servodyn:core-warmed'),
      first_frame_start: frame?.startTime ?? null,
      first_frame_ms: frame?.duration ?? null,
      first_figures: at('servodyn:first-figures'),
      warm_frames_taken: performance.getEntriesByName('servodyn:warm-frame-taken').length,
    };
  });
}

/** The median of each field over `runs`, and of each load's time from the core being ready to
 *  the first figures (`after_core_ready`: the page's own work, less disturbed by how long the
 *  downloads took on a loaded machine than the phases' moments). */
function medianPhases(runs) {
  const out = {};
  for (const key of Object.keys(runs[0] ?? {}).filter((k) => k !== 'warm_frames_taken')) {
    const xs = runs.map((r) => r[key]).filter((x) => typeof x === 'number');
    out[key] = xs.length ? round(median(xs)) : null;
  }
  const after = runs.filter((r) => typeof r.first_figures === 'number' && typeof r.core_ready === 'number').map((r) => r.first_figures - r.core_ready);
  out.after_core_ready = after.length ? round(median(after)) : null;
  out.warmed_loads = runs.filter((r) => typeof r.core_warmed === 'number').length;
  // Loads whose first frame took the warm-up's answers (core.ts, `warmFrame`) instead of
  // computing them again: both, the frame and its figures.
  out.warm_frames_taken_loads = runs.filter((r) => r.warm_frames_taken === 2).length;
  return out;
}

/** Record every finished request of `context` with its transferred bytes and the time it ended. */
function recordRequests(context) {
  const done = [];
  let inFlight = 0;
  let lastChange = Date.now();
  context.on('request', () => {
    inFlight += 1;
    lastChange = Date.now();
  });
  const finished = async (request, failed) => {
    const at = Date.now();
    const sizes = failed ? { responseBodySize: 0, responseHeadersSize: 0 } : await request.sizes().catch(() => ({ responseBodySize: 0, responseHeadersSize: 0 }));
    done.push({ url: request.url(), at, bytes: Math.max(0, sizes.responseBodySize) + Math.max(0, sizes.responseHeadersSize), sw: Boolean(request.serviceWorker()) });
    inFlight -= 1;
    lastChange = Date.now();
  };
  context.on('requestfinished', (r) => void finished(r, false));
  context.on('requestfailed', (r) => void finished(r, true));
  const idle = async () => {
    while (inFlight > 0 || Date.now() - lastChange < IDLE_MS) await new Promise((ok) => setTimeout(ok, 100));
  };
  return { done, idle };
}

const server = await serve(site);
const browser = await launch();
const app = `${server.url}index.html`;
const loadBefore = loadavg()[0];
try {
  const cold = [];
  const coldPhases = [];
  let visit = null;
  for (let k = 0; k < loads; k++) {
    const context = await browser.newContext({ viewport: { width: 1280, height: 900 } });
    await context.addInitScript(countCompiles);
    await context.addInitScript(announceMark, MARK);
    const requests = recordRequests(context);
    const page = await context.newPage();
    const started = Date.now();
    const { ms } = await firstFigures(page, () => page.goto(app));
    const markedAt = started + ms;
    coldPhases.push(await phases(page));
    await requests.idle();
    cold.push(ms);
    if (k === 0) {
      // The first cold visit's bytes (every visit transfers the same files).
      const sum = (list) => list.reduce((a, r) => a + r.bytes, 0);
      const before = requests.done.filter((r) => r.at <= markedAt + 50);
      visit = {
        bytes_until_first_figures: sum(before),
        bytes_until_idle: sum(requests.done),
        bytes_service_worker_install: sum(requests.done.filter((r) => r.sw)),
        requests_until_first_figures: before.length,
        requests_until_idle: requests.done.length,
        wasm_downloads: requests.done.filter((r) => r.url.endsWith('.wasm') && !r.sw).length,
        page_wasm_compiles: (await page.evaluate(() => window.__servodynWasmCounts)).compile,
        files: requests.done.map((r) => `${r.sw ? 'sw ' : ''}${r.url.slice(server.url.length)} ${r.bytes}`),
      };
    }
    await context.close();
  }

  // Warm: install the service worker once, then reload from its cache.
  const context = await browser.newContext({ viewport: { width: 1280, height: 900 } });
  await context.addInitScript(announceMark, MARK);
  const page = await context.newPage();
  await firstFigures(page, () => page.goto(app));
  await page.waitForFunction(() => navigator.serviceWorker.controller !== null, null, { timeout: 30000 });
  const warm = [];
  const warmPhases = [];
  let fromWorker = 0;
  for (let k = 0; k < loads; k++) {
    const { ms, response } = await firstFigures(page, () => page.reload());
    if (response?.fromServiceWorker()) fromWorker += 1;
    warm.push(ms);
    warmPhases.push(await phases(page));
  }
  // Recompute + redraw per frame while a slider moves (the panel's `panel-frame` measure).
  await page.evaluate(() => performance.clearMeasures('panel-frame'));
  const slider = page.locator('#app input[type=range]').first();
  await slider.focus();
  for (let k = 0; k < FRAMES; k++) {
    await page.keyboard.press(k % 2 ? 'ArrowLeft' : 'ArrowRight');
    await page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));
  }
  const frames = await page.evaluate(() => performance.getEntriesByName('panel-frame').map((m) => m.duration));
  await context.close();

  console.log(
    JSON.stringify(
      {
        method:
          `headless Chromium, ${server.url} (scripts/serve.mjs, gzip), navigation start → performance.mark('${MARK}'), ` +
          `median of ${loads} loads; cold = fresh context each load, warm = reloads served by the service worker; ` +
          'bytes = encoded body + headers of every request (page, workers, service worker)',
        load_average: { before: round(loadBefore, 2), after: round(loadavg()[0], 2), cores: availableParallelism() },
        cold_ms: { median: round(median(cold)), min: round(Math.min(...cold)), max: round(Math.max(...cold)) },
        cold_phases_ms: medianPhases(coldPhases),
        warm_ms: { median: round(median(warm)), min: round(Math.min(...warm)), max: round(Math.max(...warm)), from_service_worker: `${fromWorker}/${loads}` },
        warm_phases_ms: medianPhases(warmPhases),
        frame_ms: { median: round(median(frames), 2), frames: frames.length, what: 'recompute + redraw of the pneumatic motor while a slider moves (performance measure panel-frame)' },
        first_visit: visit,
      },
      null,
      2,
    ),
  );
} finally {
  await browser.close();
  await server.close();
}
