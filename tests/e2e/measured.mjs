// End-to-end test of the measured record as part of the instrument (www/src/measured/) on the
// built site in headless Chromium: loads a SYNTHETIC example (the instrument takes its drive and
// command), checks the record on the instrument's own time plots, the error figures with
// PASS/FAIL and the dynamic figures against the design; imports a malformed file and checks the
// error names its line and the previous record stays; identifies m and b_m of the instrument's
// design and applies them (the sliders take them, the comparison passes); cancels a fit (the
// restarted worker gets the record again); trims and shifts the window; lists a block chain's
// parameters as the fit's keys; imports a 1,000,000-row file in the worker while frames keep
// coming and is compared there (scripts/bench-memory.mjs measures what the page holds). Fails on any console
// error, page error or failed request. Screenshots go to tests/e2e/artifacts/. Prints
// `measured: N passed, M failed`.
import { join } from 'node:path';

import { artifacts, assert, check, finish, noProblems, openSite, paintedPixels } from './harness.mjs';

/** The cells of the error-figures row of `characteristic`. */
async function errorRow(page, characteristic) {
  return page.$$eval(`#error-figures tr[data-characteristic="${characteristic}"] td`, (tds) => tds.map((td) => td.textContent));
}

/** The legend labels of the instrument's chart `name` (uPlot's legend). */
async function legend(page, name) {
  return page.$$eval(`[data-chart="${name}"] .u-legend .u-label`, (labels) => labels.map((l) => l.textContent));
}

/** Wait until the comparison shows a new table (after an edit of the design or the window). */
async function nextComparison(page, edit) {
  await page.evaluate(() => { document.querySelector('#error-figures tbody').dataset.seen = '1'; });
  await edit();
  await page.waitForFunction(() => document.querySelector('#error-figures tbody')?.dataset.seen !== '1', null, { timeout: 30000 });
}

const { server, page, problems, close } = await openSite({ viewport: { width: 1280, height: 1000 } });
try {
  await page.goto(`${server.url}dist/`, { waitUntil: 'load' });
  // The measured record opens as a drawer beside the instrument's plots (issue 11).
  await page.click('#drawer-tab-measured');
  await page.waitForSelector('#measured #example-select', { timeout: 30000 });

  await check('an example loads into the instrument: its drive and command, the record on the time plots, figures against the design', async () => {
    assert(await page.isVisible('.synthetic'), 'the SYNTHETIC label is not visible');
    assert((await page.$$('#measured')).length === 1 && (await page.$$('body > #measured')).length === 0, 'a second measured view is mounted below the panel');
    await page.selectOption('#example-select', { label: 'LPM flow step 50 cm³/s, CSV with units (lpm_flow_step.csv)' });
    await page.click('#example-load');
    await page.waitForSelector('#error-figures tr[data-characteristic="velocity"] td.verdict', { timeout: 30000 });
    const status = await page.innerText('#import-status');
    assert(/751 rows × 4 columns/.test(status), `import status reads "${status}"`);
    assert((await page.inputValue('#model')) === 'lpm_nonlinear', `the instrument shows ${await page.inputValue('#model')}`);
    for (const c of ['displacement', 'velocity']) {
      const cells = await errorRow(page, c);
      assert(cells.length === 5, `${c}: ${cells.length} cells`);
      assert(cells.slice(0, 4).every((t) => /\d/.test(t)), `${c}: figures ${cells.join(' | ')}`);
      assert(cells[4] === 'PASS' || cells[4] === 'FAIL', `${c}: verdict "${cells[4]}"`);
    }
    // The record is a series of the instrument's own z and ż plots, beside the design's curve.
    await page.waitForFunction(() => [...document.querySelectorAll('[data-chart="displacement"] .u-legend .u-label')].some((l) => /measured/.test(l.textContent)), null, { timeout: 30000 });
    assert((await legend(page, 'velocity')).some((l) => /ż measured/.test(l)), `velocity legend: ${(await legend(page, 'velocity')).join(', ')}`);
    assert(!(await legend(page, 'acceleration')).some((l) => /measured/.test(l)), 'the record has no acceleration, yet one is drawn');
    assert((await paintedPixels(page, '[data-chart="displacement"]')) > 500, 'the displacement plot is not painted');
    const rise = await page.$$eval('#dynamic-figures tbody tr', (rows) => rows[0].textContent);
    assert(/rise time.*\d.*s.*\d.*s/.test(rise), `rise time row reads "${rise}"`);
    await page.screenshot({ path: join(artifacts, 'measured-example.png'), fullPage: true });
  });

  await check('a malformed file shows its line number and keeps the previous record', async () => {
    const before = await errorRow(page, 'velocity');
    await page.setInputFiles('#measured-file', {
      name: 'broken.csv',
      mimeType: 'text/csv',
      buffer: Buffer.from('t [s],z [cm]\n0,0\n0.1,0.5\n0.2,oops\n0.3,1\n'),
    });
    await page.waitForFunction(() => document.querySelector('#import-error')?.textContent !== '');
    const message = await page.innerText('#import-error');
    assert(/broken\.csv/.test(message) && /line 4/.test(message), `error reads "${message}"`);
    assert((await errorRow(page, 'velocity')).join() === before.join(), 'the figures changed');
    assert((await page.getAttribute('#import-status', 'data-rows')) === '751', 'the record changed');
  });

  await check('identify the design’s m and b_m: fitted values ± s.e.; the instrument takes them', async () => {
    // The example was generated with m = 0.35, b_m = 1.2 and a 3 ms velocity-sensor lag; the
    // core's test (crate/tests/frame_measured.rs) finds m ≈ 0.353, b_m ≈ 1.210 from (0.2, 1.6),
    // the design's values here.
    // The drawer takes the controls' place: close it to move the design's sliders.
    await page.click('#drawer-close');
    await nextComparison(page, async () => {
      await page.fill('#p-m-value', '0.2');
      await page.fill('#p-b_m-value', '1.6');
    });
    await page.click('#drawer-tab-measured');
    assert((await page.innerText('#fit-start-plant-m')).startsWith('0.2'), `start of m: ${await page.innerText('#fit-start-plant-m')}`);
    await page.check('#fit-use-plant-m');
    await page.check('#fit-use-plant-b_m');
    assert(await page.isChecked('#fit-target-velocity'), 'velocity not chosen');
    await page.click('#fit-run');
    await page.waitForSelector('#fit-values', { timeout: 60000 });
    const fitted = async (key) => Number.parseFloat(await page.innerText(`#fit-values tr[data-key="${key}"] td.fitted`));
    const m = await fitted('plant.m');
    const bm = await fitted('plant.b_m');
    assert(Math.abs(m - 0.353) < 0.005, `m = ${m}`);
    assert(Math.abs(bm - 1.21) < 0.01, `b_m = ${bm}`);
    assert((await paintedPixels(page, '#fit-convergence')) > 300, 'convergence plot not painted');
    await page.screenshot({ path: join(artifacts, 'measured-fit.png'), fullPage: true });
    await nextComparison(page, () => page.click('#fit-apply'));
    assert(Math.abs(Number(await page.inputValue('#p-m-value')) - m) < 1e-4, `m not applied: ${await page.inputValue('#p-m-value')}`);
    assert(await page.isVisible('#fit-status'), 'the drawer closed on apply');
    const after = await errorRow(page, 'velocity');
    assert(after[4] === 'PASS', `velocity after applying: ${after.join(' | ')}`);
  });

  await check('a running fit can be cancelled; the restarted worker gets the record again', async () => {
    // Run and cancel in one task: the fit of this small example may otherwise finish first.
    await page.evaluate(() => {
      document.querySelector('#fit-run').click();
      document.querySelector('#fit-cancel').click();
    });
    await page.waitForFunction(() => /cancelled/.test(document.querySelector('#fit-status')?.textContent ?? ''));
    assert(!(await page.isDisabled('#fit-run')), 'identify stays disabled');
    // The cancel ended the worker that kept the table: the next comparison imports it again.
    await page.click('#measured details > summary');
    await nextComparison(page, async () => {
      await page.fill('#win-end', '1');
      await page.dispatchEvent('#win-end', 'change');
    });
    const notes = await page.innerText('#compare-notes');
    assert(/trimmed to 501 of 751 samples/.test(notes), `notes read "${notes}"`);
    assert((await page.innerText('#compute-error')) === '', await page.innerText('#compute-error'));
  });

  await check('a record shifted before the command is refused naming the window; the last comparison stays', async () => {
    const before = await errorRow(page, 'velocity');
    await page.fill('#win-offset', '2');
    await page.dispatchEvent('#win-offset', 'change');
    await page.waitForFunction(() => document.querySelector('#compute-error')?.textContent !== '');
    const error = await page.innerText('#compute-error');
    assert(/samples at t ≥ 0/.test(error), `a record before t = 0 reads "${error}"`);
    assert((await errorRow(page, 'velocity')).join() === before.join(), 'the last good comparison is not kept');
    await page.fill('#win-offset', '0');
    await page.fill('#win-end', '');
    await page.dispatchEvent('#win-end', 'change');
    await page.waitForFunction(() => document.querySelector('#compute-error')?.textContent === '');
  });

  await check('a dropped TSV file imports; the sample-rate and hydraulic examples compare', async () => {
    await page.evaluate(() => {
      const transfer = new DataTransfer();
      transfer.items.add(new File(['time/s\tz/cm\n0\t0\n0.1\t0.5\n0.2\t0.8\n0.3\t0.9\n0.4\t0.95\n'], 'dropped.tsv'));
      document.querySelector('#measured-drop').dispatchEvent(new DragEvent('drop', { dataTransfer: transfer, bubbles: true, cancelable: true }));
    });
    await page.waitForFunction(() => /^dropped\.tsv: 5 rows × 2 columns, separator tab/.test(document.querySelector('#import-status')?.textContent ?? ''));
    await page.selectOption('#example-select', { label: 'LPM velocity only, sample rate 1 kHz (lpm_velocity_1kHz.txt)' });
    await page.click('#example-load');
    await page.waitForFunction(() => /^lpm_velocity_1kHz\.txt: 801 rows × 1 columns/.test(document.querySelector('#import-status')?.textContent ?? ''));
    assert((await page.inputValue('#map-time')) === 'rate' && (await page.inputValue('#map-rate')) === '1000', 'sample rate not set');
    await page.waitForSelector('#error-figures tr[data-characteristic="velocity"] td.verdict', { timeout: 30000 });
    await page.selectOption('#example-select', { label: 'LHMPD current step 0.06 A, tab-separated (lhmpd_current_step.tsv)' });
    await page.click('#example-load');
    await page.waitForFunction(() => /^lhmpd_current_step\.tsv/.test(document.querySelector('#import-status')?.textContent ?? ''));
    await page.waitForSelector('#error-figures tr[data-characteristic="displacement"] td.verdict', { timeout: 30000 });
    assert((await page.inputValue('#model')) === 'lhmpd_nonlinear', `the instrument shows ${await page.inputValue('#model')}`);
    const z = await errorRow(page, 'displacement');
    assert(z[4] === 'PASS', `LHMPD displacement against the nonlinear simulation: ${z.join(' | ')}`);
    const keys = await page.$$eval('.fit-params input[type=checkbox]', (boxes) => boxes.map((b) => b.id));
    assert(keys.length > 3 && keys.every((k) => /^fit-use-plant-[A-Za-z]/.test(k)), `the hydraulic motor’s parameters: ${keys.join(', ')}`);
    await page.screenshot({ path: join(artifacts, 'measured-hydraulic.png'), fullPage: true });
  });

  await check('a block chain’s parameters are the fit’s keys (plant.b<k>.<param>)', async () => {
    await page.click('#drawer-close');
    await page.selectOption('#model', 'blocks');
    await page.click('#drawer-tab-measured');
    await page.waitForSelector('#fit-use-plant-b0-K', { timeout: 30000 });
    const keys = await page.$$eval('.fit-params input[type=checkbox]', (boxes) => boxes.map((b) => b.id));
    assert(keys.every((k) => /^fit-use-plant-b\d+-/.test(k)), `keys: ${keys.join(', ')}`);
    await page.waitForSelector('#error-figures tr[data-characteristic="displacement"]');
  });

  await check('a 1,000,000-row file imports in the worker while the page keeps drawing frames, and is compared there', async () => {
    const stats = await page.evaluate(async () => {
      const rows = 1_000_000;
      const parts = ['t [s],z [cm],v [cm/s]\n'];
      for (let start = 0; start < rows; start += 10000) {
        let chunk = '';
        for (let k = start; k < start + 10000; k++) {
          const t = k * 1e-4;
          chunk += `${t.toFixed(4)},${(1 - Math.exp(-t)).toFixed(6)},${Math.exp(-t).toFixed(6)}\n`;
        }
        parts.push(chunk);
      }
      const file = new File(parts, 'million.csv', { type: 'text/csv' });
      const progress = document.querySelector('#import-progress');
      const status = document.querySelector('#import-status');
      const input = document.querySelector('#measured-file');
      let frames = 0;
      let maxGap = 0;
      let last = performance.now();
      const values = new Set();
      const started = performance.now();
      await new Promise((resolve) => {
        const frame = (now) => {
          if (progress.value < 1) {
            frames += 1;
            maxGap = Math.max(maxGap, now - last);
            values.add(progress.value);
          }
          last = now;
          if (/imported in/.test(status.textContent) || document.querySelector('#import-error').textContent) resolve();
          else requestAnimationFrame(frame);
        };
        requestAnimationFrame(frame);
        const transfer = new DataTransfer();
        transfer.items.add(file);
        input.files = transfer.files;
        input.dispatchEvent(new Event('change'));
      });
      return {
        frames, maxGap, progressValues: values.size, wall: performance.now() - started,
        workerMs: Number(status.dataset.ms), rows: Number(status.dataset.rows), bytes: file.size,
        error: document.querySelector('#import-error').textContent,
      };
    });
    console.log(`       1e6 rows (${(stats.bytes / 1e6).toFixed(1)} MB): worker ${stats.workerMs.toFixed(0)} ms, until shown ${stats.wall.toFixed(0)} ms, ${stats.frames} frames during import, longest frame gap ${stats.maxGap.toFixed(0)} ms, ${stats.progressValues} progress values`);
    assert(stats.error === '', `import error: ${stats.error}`);
    assert(stats.rows === 1_000_000, `${stats.rows} rows`);
    assert(stats.progressValues >= 5, `only ${stats.progressValues} progress values`);
    assert(stats.frames >= 10, `only ${stats.frames} frames during the import`);
    assert(stats.maxGap < 300, `a frame gap of ${stats.maxGap} ms during the import`);
    await page.waitForFunction(() => /1000000 samples/.test(document.querySelector('#error-figures caption')?.textContent ?? ''), null, { timeout: 60000 });
    await page.screenshot({ path: join(artifacts, 'measured-million.png'), fullPage: true });
  });

  await noProblems(problems);
} finally {
  await close();
}

finish('measured');
