// Where a cold load's main-thread time goes: loads the built site's index.html in a fresh
// headless Chromium context N times with a performance trace running (devtools.timeline,
// v8.execute, v8.compile, blink, loading), and prints the renderer main thread's time by
// category (self time of the trace's events: JS compilation, JS execution, WebAssembly
// compilation, style, layout, paint, HTML parsing, GC, idle), the median over the loads, in two
// phases: from the navigation's start to the core being ready (`servodyn:core-ready`) and from
// there to the page's `performance.mark('servodyn:first-figures')`; with --tasks also the first
// load's main-thread tasks longer than 1 ms (start, duration, what they did).
//
//   node scripts/trace-load.mjs [LOADS=5] [SITE=www/dist] [--tasks]
import { dirname, join } from 'node:path';
import { loadavg } from 'node:os';
import { fileURLToPath } from 'node:url';

import { launch } from './browser.mjs';
import { announceMark, firstFigures, MARK } from './first-figures.mjs';
import { serve } from './serve.mjs';
import { median } from './stats.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const args = process.argv.slice(2).filter((a) => !a.startsWith('--'));
const showTasks = process.argv.includes('--tasks');
const loads = Number(args[0] ?? 5);
const site = args[1] ?? join(root, 'www', 'dist');
const CATEGORIES = ['devtools.timeline', 'v8.execute', 'v8', 'blink', 'loading', 'blink.user_timing', 'disabled-by-default-devtools.timeline', 'disabled-by-default-v8.compile'];

/** The category a trace event's self time counts under (null: not a main-thread activity). */
function categoryOf(name) {
  if (/^(v8\.compile|V8\.Compile|v8\.parseOnBackground|V8\.Parse|v8\.produceCache|v8\.compileModule)/.test(name)) return 'js_compile';
  if (/wasm/i.test(name)) return 'wasm_compile';
  if (/GC|V8\.GC/.test(name)) return 'gc';
  if (/^(EvaluateScript|v8\.evaluateModule|FunctionCall|v8\.run|V8\.Execute|v8\.callFunction|TimerFire|FireAnimationFrame|EventDispatch|RunMicrotasks|v8\.callModuleMethod|FireIdleCallback|ResourceReceivedData)/.test(name)) return 'js';
  if (/^(UpdateLayoutTree|RecalculateStyles|ParseAuthorStyleSheet|ScheduleStyleRecalculation)/.test(name)) return 'style';
  if (/^(Layout|UpdateLayout|LocalFrameView::layout)/.test(name)) return 'layout';
  if (/^(Paint|PrePaint|Layerize|UpdateLayer|CompositeLayers|Commit|PaintImage|ImageDecodeTask|Decode|RasterTask|UpdateLayerTree|LocalFrameView::RunPrePaintLifecyclePhase|LocalFrameView::RunPaintLifecyclePhase)/.test(name)) return 'paint';
  if (/^ParseHTML/.test(name)) return 'html';
  if (/^(RunTask|ThreadControllerImpl::RunTask|ThreadPool_RunTask)$/.test(name)) return 'other';
  return null;
}

/** Self time (ms) by category of the complete events of one thread within [from, to] (µs). */
function selfTimes(events, from, to) {
  const xs = events.filter((e) => e.ph === 'X' && e.dur !== undefined && e.ts + e.dur > from && e.ts < to && categoryOf(e.name)).sort((a, b) => a.ts - b.ts || b.dur - a.dur);
  const out = {};
  const stack = [];
  const add = (e, ms) => { const c = categoryOf(e.name); out[c] = (out[c] ?? 0) + ms; };
  // Each event's time inside the window minus its children's.
  const clip = (e) => Math.max(0, Math.min(e.ts + e.dur, to) - Math.max(e.ts, from));
  const self = new Map();
  for (const e of xs) {
    while (stack.length && stack[stack.length - 1].ts + stack[stack.length - 1].dur <= e.ts) stack.pop();
    const parent = stack[stack.length - 1];
    self.set(e, clip(e));
    if (parent) self.set(parent, self.get(parent) - clip(e));
    stack.push(e);
  }
  for (const [e, us] of self) add(e, us / 1000);
  return out;
}

/** The main thread's top-level tasks longer than 2 ms, with their longest children's names. */
function tasks(events, from, to) {
  const top = events.filter((e) => e.ph === 'X' && /^(RunTask|ThreadControllerImpl::RunTask)$/.test(e.name) && e.ts < to && e.ts + e.dur > from && e.dur > 1000);
  return top.map((task) => {
    const inner = selfTimes(events.filter((e) => e.ts >= task.ts && e.ts + (e.dur ?? 0) <= task.ts + task.dur), task.ts, task.ts + task.dur);
    const named = events.filter((e) => e.ph === 'X' && e !== task && e.ts >= task.ts && e.ts + (e.dur ?? 0) <= task.ts + task.dur && e.dur > 1000 && e.name !== 'RunTask').sort((a, b) => b.dur - a.dur);
    const url = (e) => e.args?.data?.url?.split('/').pop() ?? e.args?.data?.functionName ?? e.args?.fileName?.split('/').pop() ?? '';
    return {
      at: ((task.ts - from) / 1000).toFixed(1),
      ms: (task.dur / 1000).toFixed(1),
      by: Object.entries(inner).filter(([, v]) => v > 0.5).map(([k, v]) => `${k} ${v.toFixed(1)}`).join(', '),
      what: [...new Set(named.slice(0, 6).map((e) => `${e.name}${url(e) ? `(${url(e)})` : ''} ${(e.dur / 1000).toFixed(0)}`))].join(' · '),
    };
  });
}


const server = await serve(site);
const browser = await launch();
const load = loadavg()[0];
try {
  const runs = [];
  for (let k = 0; k < loads; k++) {
    const context = await browser.newContext({ viewport: { width: 1280, height: 900 } });
    await context.addInitScript(announceMark, MARK);
    const page = await context.newPage();
    await browser.startTracing(page, { categories: CATEGORIES });
    const { ms: markMs } = await firstFigures(page, () => page.goto(`${server.url}index.html`));
    await page.waitForTimeout(100);
    const trace = JSON.parse((await browser.stopTracing()).toString());
    await context.close();
    const events = trace.traceEvents ?? trace;
    const navStart = events.find((e) => e.name === 'navigationStart' && e.args?.data?.isLoadingMainFrame && e.args?.data?.documentLoaderURL?.includes('index.html'))
      ?? events.find((e) => e.name === 'navigationStart');
    const main = events.find((e) => e.name === 'thread_name' && e.args?.name === 'CrRendererMain' && e.pid === navStart.pid);
    const thread = events.filter((e) => e.pid === main.pid && e.tid === main.tid);
    const from = navStart.ts;
    const to = from + markMs * 1000;
    const ready = events.find((e) => e.name === 'servodyn:core-ready' && e.pid === navStart.pid)?.ts ?? to;
    /** Self time by category in [a, b] (µs), idle what is left. */
    const phase = (a, b) => {
      const by = selfTimes(thread, a, b);
      by.idle = (b - a) / 1000 - Object.values(by).reduce((x, y) => x + y, 0);
      return by;
    };
    runs.push({ markMs, readyMs: (ready - from) / 1000, before: phase(from, ready), after: phase(ready, to) });
    if (showTasks && k === 0) {
      console.log(`load 1: core ready at ${((ready - from) / 1000).toFixed(1)} ms, mark at ${markMs.toFixed(1)} ms; main-thread tasks > 1 ms (ms from navigation start):`);
      for (const t of tasks(thread, from, to)) console.log(`  ${t.at.padStart(6)} +${t.ms.padStart(5)}  ${t.by}  | ${t.what}`);
    }
  }
  const out = {
    load_average: [load, loadavg()[0]].map((x) => Number(x.toFixed(2))),
    loads,
    first_figures_ms: runs.map((r) => Number(r.markMs.toFixed(1))),
    core_ready_ms: runs.map((r) => Number(r.readyMs.toFixed(1))),
  };
  for (const part of ['before', 'after']) {
    const medians = {};
    for (const key of [...new Set(runs.flatMap((r) => Object.keys(r[part])))].sort()) medians[key] = Number(median(runs.map((r) => r[part][key] ?? 0)).toFixed(1));
    out[`main_thread_ms_median_${part}_core_ready`] = medians;
  }
  console.log(JSON.stringify(out, null, 2));
} finally {
  await browser.close();
  await server.close();
}
