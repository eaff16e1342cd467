// End-to-end test of the panel's Optimise section (www/dist) in headless Chromium: PID on the
// pneumatic motor, K_P and K_D chosen, ITAE with overshoot ≤ 10 %, run: the progress bar moves,
// the convergence plot is drawn, the result table lists the constraint as held; Apply writes the
// gains into the sliders and the figures change; Cancel on a second run reports "cancelled";
// Tune fills the PID gains; a Shift-drag pans a plot and Reset zoom restores it; no console
// error. Screenshot: tests/e2e/artifacts/optimise.png.
// Prints `optimise: N passed, M failed`.
import { join } from 'node:path';

import { artifacts, assert, check, finish, noProblems, openSite } from './harness.mjs';

const figure = (page, key) => page.locator(`table.fig-table tr[data-figure="${key}"] td.value`).first().innerText();

const { server, page, problems, close } = await openSite({ viewport: { width: 1366, height: 1000 } });
try {

  await page.goto(`${server.url}dist/`, { waitUntil: 'load' });
  await page.waitForFunction(() => /\d/.test(document.querySelector('tr[data-figure="ν_c"] td.value')?.textContent ?? ''), null, { timeout: 15000 });

  await check('PID on the pneumatic motor lists its gains and the constructive parameters', async () => {
    await page.selectOption('#control-law', 'pid');
    // Optimisation opens as a drawer beside the plots (issue 11).
    await page.click('#drawer-tab-optimise');
    await page.waitForSelector('#opt-p-controller-K_P');
    for (const id of ['#opt-p-controller-K_D', '#opt-p-plant-A', '#opt-p-plant-m']) assert(await page.locator(id).count() === 1, `${id} missing`);
    assert(await page.inputValue('#opt-p-controller-K_P-upper') === '1000000', 'K_P upper bound not from the metadata');
  });

  let ncBefore = '';
  await check('ITAE with overshoot ≤ 10 %: progress, convergence plot, constraint held', async () => {
    await page.check('#opt-p-controller-K_P');
    await page.check('#opt-p-controller-K_D');
    await page.selectOption('#opt-objective', 'itae');
    await page.check('#opt-c-overshoot_max');
    await page.fill('#opt-c-overshoot_max-value', '10');
    await page.waitForFunction(() => /\d/.test(document.querySelector('tr[data-figure="ν_c"] td.value')?.textContent ?? ''));
    ncBefore = await figure(page, 't_r');
    await page.click('#opt-run');
    await page.waitForSelector('#opt-result tr[data-row="objective"]', { timeout: 30000 });
    const progress = await page.$eval('#opt-progress', (p) => ({ value: p.value, max: p.max }));
    assert(progress.value === progress.max && progress.max === 100, `progress ${progress.value}/${progress.max}`);
    const painted = await page.$eval('#opt-convergence canvas', (canvas) => {
      const d = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height).data;
      let n = 0;
      for (let i = 3; i < d.length; i += 4) if (d[i] > 0) n += 1;
      return n;
    });
    assert(painted > 500, `convergence plot: ${painted} painted pixels`);
    const holds = await page.getAttribute('#opt-result tr[data-row="constraint"]', 'data-holds');
    assert(holds === 'true', `overshoot constraint holds = ${holds}`);
    const status = await page.textContent('#opt-status');
    assert(/iterations/.test(status ?? ''), `status: ${status}`);
  });
  await page.locator('#optimise').screenshot({ path: join(artifacts, 'optimise.png') });

  await check('Apply writes the optimised K_P into its slider and the figures change', async () => {
    const kp = Number.parseFloat(await page.innerText('#opt-result tr[data-key="controller.K_P"] td.value'));
    await page.click('#opt-apply');
    await page.waitForFunction((old) => document.querySelector('tr[data-figure="t_r"] td.value')?.textContent !== old, ncBefore, { timeout: 10000 });
    const field = Number(await page.inputValue('#c-K_P-value'));
    assert(Math.abs(field - kp) <= 1e-3 * Math.abs(kp), `K_P field ${field}, result ${kp}`);
    assert(field !== 1, 'K_P still at its default');
  });

  await check('Cancel on a second run reports cancelled and the panel keeps working', async () => {
    await page.check('#opt-p-controller-K_P');
    await page.check('#opt-p-controller-K_D');
    await page.evaluate(() => {
      document.querySelector('#opt-run').click();
      document.querySelector('#opt-cancel').click();
    });
    await page.waitForFunction(() => document.querySelector('#opt-status')?.textContent === 'cancelled');
    assert(await page.isDisabled('#opt-apply'), 'Apply enabled after a cancel');
    await page.click('#opt-run');
    await page.waitForSelector('#opt-result tr[data-row="objective"]', { timeout: 30000 });
  });

  await check('Tune fills the PID gains from the crossover and phase margin', async () => {
    await page.click('#opt-tune');
    await page.waitForFunction(() => /Tuned/.test(document.querySelector('#tune-status')?.textContent ?? ''));
    const ki = Number(await page.inputValue('#c-K_I-value'));
    assert(ki > 0, `K_I after tuning: ${ki}`);
  });

  // The uPlot line chart pans along x; the canvas xy plot (Nyquist) pans both ways.
  for (const [name, area] of [['displacement', '.u-over'], ['nyquist', 'canvas']]) {
    await check(`Shift-drag pans the ${name} plot; Reset zoom restores it`, async () => {
      const chart = `[data-chart="${name}"]`;
      const hash = (sel) => {
        const canvas = document.querySelector(`${sel} canvas`);
        const d = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height).data;
        let h = 0;
        for (let i = 0; i < d.length; i += 4) h = (h * 31 + d[i] + 7 * d[i + 1] + d[i + 3]) >>> 0;
        return h;
      };
      await page.locator(chart).scrollIntoViewIfNeeded();
      await page.waitForTimeout(300);
      const before = await page.evaluate(hash, chart);
      const b = await page.locator(`${chart} ${area}`).first().boundingBox();
      assert(b, 'no plot area');
      await page.keyboard.down('Shift');
      await page.mouse.move(b.x + b.width / 2, b.y + b.height / 2);
      await page.mouse.down();
      await page.mouse.move(b.x + b.width / 2 + 150, b.y + b.height / 2 + 20, { steps: 5 });
      await page.mouse.up();
      await page.keyboard.up('Shift');
      await page.mouse.move(0, 0);
      assert((await page.evaluate(hash, chart)) !== before, 'the plot did not move');
      await page.click(`${chart} .chart-menu > summary`);
      await page.click(`${chart} .chart-tools button:has-text("Reset zoom")`);
      let restored = false;
      for (let i = 0; i < 30 && !restored; i++) {
        restored = (await page.evaluate(hash, chart)) === before;
        if (!restored) await page.waitForTimeout(100);
      }
      assert(restored, 'Reset zoom did not restore the view');
    });
  }

  await noProblems(problems);
} finally {
  await close();
}
finish('optimise');
