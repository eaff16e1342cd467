// Two built sites' cold loads, interleaved (A B, B A, A B, …, each in a fresh browser context),
// so that a machine whose load drifts during the run slows both alike: per phase (ms from
// navigation start, the page's marks as in scripts/bench-load.mjs) the median of A, of B and of
// the paired differences B − A, and the main thread's work until the mark by Chromium's own
// counters (`Performance.getMetrics`, read as the mark arrives: layouts and their time, style
// recalculations, script and task time). On a shared, busy machine a run of bench-load's medians moves by
// ±100 ms from round to round; the paired difference is the figure to compare two builds by.
// With --warm, reloads of a page each whose service worker has installed (A's and B's in turn),
// and also the service worker's time per first-screen file (resource timing: the answer's first
// byte less the fetch's start).
//
//   node scripts/compare-load.mjs A_DIR B_DIR [PAIRS=20] [--warm]
import { loadavg } from 'node:os';

import { launch } from './browser.mjs';
import { announceMark, firstFigures, MARK } from './first-figures.mjs';
import { serve } from './serve.mjs';
import { median } from './stats.mjs';

const [a, b, pairsArg] = process.argv.slice(2).filter((arg) => !arg.startsWith('--'));
const warm = process.argv.includes('--warm');
if (!a || !b) throw new Error('usage: node scripts/compare-load.mjs A_DIR B_DIR [PAIRS=20] [--warm]');
const pairs = Number(pairsArg ?? 20);


const servers = [await serve(a), await serve(b)];
const browser = await launch();
const loadBefore = loadavg()[0];
/** A page of `server`'s site in a fresh context, with Chromium's counters on. */
async function open(server) {
  const context = await browser.newContext({ viewport: { width: 1280, height: 900 } });
  await context.addInitScript(announceMark, MARK);
  const page = await context.newPage();
  const cdp = await context.newCDPSession(page);
  await cdp.send('Performance.enable');
  return { context, page, cdp, url: `${server.url}index.html` };
}
/** Chromium's counters of the page's document so far. */
const counters = async (cdp) => Object.fromEntries((await cdp.send('Performance.getMetrics')).metrics.map((m) => [m.name, m.value]));
/** For --warm: each site's page, its service worker installed and in control. */
const warmPages = [];
if (warm) {
  for (const server of servers) {
    const opened = await open(server);
    await firstFigures(opened.page, () => opened.page.goto(opened.url));
    await opened.page.waitForFunction(() => navigator.serviceWorker.controller !== null, null, { timeout: 30000 });
    warmPages.push(opened);
  }
}
/** Each site's loads: the phases of one load each. */
const runs = [[], []];
try {
  for (let k = 0; k < pairs; k++) {
    for (const site of k % 2 ? [1, 0] : [0, 1]) {
      const { context, page, cdp, url } = warm ? warmPages[site] : await open(servers[site]);
      const { ms } = await firstFigures(page, () => (warm ? page.reload() : page.goto(url)));
      // Chromium counts from the document's start: a reload starts again at zero.
      const counted = await counters(cdp);
      const metric = (name) => counted[name] ?? NaN;
      const phases = await page.evaluate((mark) => {
        const at = (name) => performance.getEntriesByName(name)[0]?.startTime ?? NaN;
        const frame = performance.getEntriesByName('panel-frame')[0];
        return {
          dom_content_loaded: performance.getEntriesByType('navigation')[0].domContentLoadedEventStart,
          core_ready: at('servodyn:core-ready'),
          first_frame_start: frame?.startTime ?? NaN,
          first_frame_ms: frame?.duration ?? NaN,
          sw_ms_per_file: ((files) => (files.length ? files.sort((x, y) => x - y)[files.length >> 1] : NaN))(
            performance.getEntriesByType('resource')
              .filter((r) => r.workerStart > 0 && r.startTime < performance.getEntriesByName(mark)[0].startTime)
              .map((r) => r.responseStart - r.fetchStart),
          ),
        };
      }, MARK);
      runs[site].push({
        ...phases,
        first_figures: ms,
        after_core_ready: ms - phases.core_ready,
        layouts: metric('LayoutCount'),
        layout_ms: metric('LayoutDuration') * 1000,
        style_recalcs: metric('RecalcStyleCount'),
        style_ms: metric('RecalcStyleDuration') * 1000,
        script_ms: metric('ScriptDuration') * 1000,
        task_ms: metric('TaskDuration') * 1000,
      });
      if (!warm) await context.close();
    }
  }
  const out = { a, b, pairs, warm, load_average: { before: Number(loadBefore.toFixed(2)), after: Number(loadavg()[0].toFixed(2)) }, ms: {} };
  for (const key of Object.keys(runs[0][0])) {
    const [xs, ys] = runs.map((r) => r.map((x) => x[key]));
    out.ms[key] = { a: Number(median(xs).toFixed(1)), b: Number(median(ys).toFixed(1)), b_minus_a: Number(median(ys.map((y, k) => y - xs[k])).toFixed(1)) };
  }
  console.log(JSON.stringify(out, null, 2));
} finally {
  await browser.close();
  for (const server of servers) await server.close();
}
