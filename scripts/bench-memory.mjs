// Memory benchmark (part of `npm run bench`): the instrument with every view open, after an
// assisted optimisation (PID on the pneumatic motor, K_P and K_D, ITAE) and a 1,000,000-row CSV
// import (28 MB, three columns) into the measured-data view, in headless Chromium. Measured
// with performance.measureUserAgentSpecificMemory() (the page and its workers: JS heaps, with
// the WebAssembly memories and other array buffers they hold), which needs a cross-origin
// isolated page: the site is served with COOP/COEP here. Budget (issue 13): < 150 MB. Prints JSON.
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
try {
  const page = await browser.newPage({ viewport: { width: 1366, height: 1000 } });
  const errors = [];
  page.on('pageerror', (err) => errors.push(err.message));
  const fragment = `v1=${Buffer.from(JSON.stringify({ views: VIEWS })).toString('base64url')}`;
  await page.goto(`${server.url}index.html#${fragment}`);
  await page.waitForFunction(() => /\d/.test(document.querySelector('tr[data-figure="ν_c"] td.value')?.textContent ?? ''), null, { timeout: 30000 });
  if (!(await page.evaluate(() => crossOriginIsolated))) throw new Error('the page is not cross-origin isolated');

  // An optimisation in its worker.
  await page.selectOption('#control-law', 'pid');
  await page.check('#opt-p-controller-K_P');
  await page.check('#opt-p-controller-K_D');
  await page.selectOption('#opt-objective', 'itae');
  await page.click('#opt-run');
  await page.waitForSelector('#opt-result tr[data-row="objective"]', { timeout: 60000 });

  // A 1e6-row import in the measured-data view's worker.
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
  const mb = (b) => Number((b / 1e6).toFixed(1));
  if (errors.length) throw new Error(`page errors:\n${errors.join('\n')}`);
  console.log(
    JSON.stringify(
      {
        method: `headless Chromium, performance.measureUserAgentSpecificMemory() (page + workers, JS and WebAssembly heaps), every view open (${VIEWS.join(', ')}), after an optimisation and a ${rows}-row import`,
        total_mb: mb(memory.bytes),
        by_scope_mb: Object.fromEntries(Object.entries(memory.byScope).map(([k, v]) => [k, mb(v)])),
        workers: page.workers().length,
        budget_mb: BUDGET_MB,
        within_budget: memory.bytes < BUDGET_MB * 1e6,
      },
      null,
      2,
    ),
  );
} finally {
  await browser.close();
  await server.close();
}
