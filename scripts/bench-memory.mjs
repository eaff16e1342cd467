// Memory benchmark (part of `npm run bench`): the instrument with every view open, after an
// assisted optimisation (PID on the pneumatic motor, K_P and K_D, ITAE) and a 1,000,000-row CSV
// import (26 MB, three columns) into the instrument's measured record (kept and compared in its
// worker), in headless Chromium. The JS heaps
// of the page and its workers come from performance.measureUserAgentSpecificMemory() (which
// needs a cross-origin isolated page: the site is served with COOP/COEP here), and the
// WebAssembly memories, which that count leaves out, from the instances themselves: an init
// script records every instance's memory, in the page and, through a wrapped `Worker`, in each
// worker. Budget (issue 13): JS + WebAssembly < 150 MB. Prints JSON.
//
//   node scripts/bench-memory.mjs
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

import { launch } from './browser.mjs';
import { serve } from './serve.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const BUDGET_MB = 150;
const VIEWS = ['time', 'bode', 'nyquist', 'roots', 'figures', 'sweep'];

const server = await serve(join(root, 'www', 'dist'), 0, {
  'Cross-Origin-Opener-Policy': 'same-origin',
  'Cross-Origin-Embedder-Policy': 'require-corp',
});
// Without this flag Chromium waits for a garbage collection it schedules within 20 s.
const browser = await launch(['--enable-blink-features=ForceEagerMeasureMemory']);
/** Runs in the page before its scripts: record the memory of every WebAssembly instance in
 *  `__servodynMemories`, here and (by starting each worker through a module that imports the
 *  worker's script and does the same) in every worker. */
function recordMemories() {
  const record = (scope) => {
    const memories = [];
    Object.defineProperty(scope, '__servodynMemories', { value: memories });
    const instantiate = WebAssembly.instantiate;
    WebAssembly.instantiate = async function (...args) {
      const result = await instantiate.apply(this, args);
      const instance = result instanceof WebAssembly.Instance ? result : result.instance;
      for (const value of Object.values(instance.exports)) if (value instanceof WebAssembly.Memory) memories.push(value);
      return result;
    };
  };
  record(globalThis);
  const Native = globalThis.Worker;
  globalThis.Worker = class extends Native {
    constructor(url, options) {
      // The import is static, so the worker's own listener is in place before any message
      // arrives; the recording is installed right after, before the first job.
      const script = `import ${JSON.stringify(new URL(url, location.href).href)};\n(${record})(globalThis);`;
      super(URL.createObjectURL(new Blob([script], { type: 'text/javascript' })), options);
    }
  };
}
const wasmBytes = (target) => target.evaluate(() => globalThis.__servodynMemories.reduce((sum, m) => sum + m.buffer.byteLength, 0));

try {
  // The page's CSP allows same-origin workers only; the recording shim starts them from blob:.
  const context = await browser.newContext({ viewport: { width: 1366, height: 1000 }, bypassCSP: true });
  await context.addInitScript(recordMemories);
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (err) => errors.push(err.message));
  page.on('console', (m) => process.env.DEBUG && console.error('console', m.text()));
  page.on('worker', (w) => process.env.DEBUG && console.error('worker', w.url()));
  const fragment = `v1=${Buffer.from(JSON.stringify({ views: VIEWS })).toString('base64url')}`;
  await page.goto(`${server.url}index.html#${fragment}`);
  await page.waitForFunction(() => /\d/.test(document.querySelector('tr[data-figure="ν_c"] td.value')?.textContent ?? ''), null, { timeout: 30000 });
  if (!(await page.evaluate(() => crossOriginIsolated))) throw new Error('the page is not cross-origin isolated');

  // An optimisation in its worker (its drawer beside the plots, issue 11).
  await page.selectOption('#control-law', 'pid');
  await page.click('#drawer-tab-optimise');
  await page.check('#opt-p-controller-K_P');
  await page.check('#opt-p-controller-K_D');
  await page.selectOption('#opt-objective', 'itae');
  await page.click('#opt-run');
  await page.waitForSelector('#opt-result tr[data-row="objective"]', { timeout: 60000 });

  // A 1e6-row import into the measured record's worker (its drawer open).
  await page.click('#drawer-tab-measured');
  await page.waitForSelector('#measured-file', { state: 'attached', timeout: 30000 });
  const rows = await page.evaluate(async () => {
    const parts = ['t [s],z [cm],v [cm/s]\n'];
    for (let start = 0; start < 1_000_000; start += 10000) {
      let chunk = '';
      for (let k = start; k < start + 10000; k++) {
        const t = k * 1e-4;
        chunk += `${t.toFixed(4)},${(1 - Math.exp(-t)).toFixed(6)},${Math.exp(-t).toFixed(6)}\n`;
      }
      parts.push(chunk);
    }
    const input = document.querySelector('#measured-file');
    const transfer = new DataTransfer();
    transfer.items.add(new File(parts, 'million.csv', { type: 'text/csv' }));
    input.files = transfer.files;
    input.dispatchEvent(new Event('change'));
    const status = document.querySelector('#import-status');
    while (!/imported in/.test(status.textContent) && !document.querySelector('#import-error').textContent) {
      await new Promise((ok) => setTimeout(ok, 100));
    }
    return Number(status.dataset.rows);
  });
  if (rows !== 1_000_000) throw new Error(`the import read ${rows} rows`);
  // The record is compared with the design in its worker; the page receives the overlay.
  await page.waitForFunction(() => /1000000 samples/.test(document.querySelector('#error-figures caption')?.textContent ?? ''), null, { timeout: 60000 });
  await page.waitForTimeout(500);

  const memory = await page.evaluate(async () => {
    const result = await performance.measureUserAgentSpecificMemory();
    const byScope = {};
    for (const entry of result.breakdown) {
      const scope = entry.attribution[0]?.scope ?? 'shared';
      byScope[scope] = (byScope[scope] ?? 0) + entry.bytes;
    }
    return { bytes: result.bytes, byScope };
  });
  const wasm = { Window: await wasmBytes(page) };
  const workers = page.workers();
  for (const worker of workers) wasm.DedicatedWorkerGlobalScope = (wasm.DedicatedWorkerGlobalScope ?? 0) + (await wasmBytes(worker));
  const wasmTotal = Object.values(wasm).reduce((a, b) => a + b, 0);
  const mb = (b) => Number((b / 1e6).toFixed(1));
  if (errors.length) throw new Error(`page errors:\n${errors.join('\n')}`);
  console.log(
    JSON.stringify(
      {
        method: `headless Chromium, JS heaps by performance.measureUserAgentSpecificMemory() plus every WebAssembly instance's memory (page + workers), every view open (${VIEWS.join(', ')}), after an optimisation and a ${rows}-row import`,
        total_mb: mb(memory.bytes + wasmTotal),
        js_heap_mb: { total: mb(memory.bytes), ...Object.fromEntries(Object.entries(memory.byScope).map(([k, v]) => [k, mb(v)])) },
        wasm_memory_mb: { total: mb(wasmTotal), ...Object.fromEntries(Object.entries(wasm).map(([k, v]) => [k, mb(v)])) },
        workers: workers.length,
        budget_mb: BUDGET_MB,
        within_budget: memory.bytes + wasmTotal < BUDGET_MB * 1e6,
      },
      null,
      2,
    ),
  );
} finally {
  await browser.close();
  await server.close();
}
