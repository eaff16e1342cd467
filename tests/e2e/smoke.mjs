// Smoke test of the built site (www/dist) in headless Chromium: loads the page under a sub-path
// (proves relative URLs), fails on any console error, page error or failed request, checks that
// the plots are drawn and the figures shown, types new transfer functions and checks the numbers,
// checks that bad input shows the core's message and keeps the last good result. Saves
// screenshots under tests/e2e/artifacts/. Prints `smoke: N passed, M failed`.
import { join } from 'node:path';

import { artifacts, assert, check, finish, noProblems, openSite, paintedPixels } from './harness.mjs';

/** Text of the value cell in the figures row named `name`. */
function figure(page, name) {
  return page.locator('table.figures tr', { has: page.locator('th', { hasText: name }) }).locator('td.value').innerText();
}

async function setFields(page, fields) {
  for (const [name, value] of Object.entries(fields)) await page.fill(`#tf-${name}`, value);
}

// Serve www/ and open www/dist/ as /dist/: an absolute URL in the build would 404 here.
const { server, page, problems, close } = await openSite({ viewport: { width: 1280, height: 1000 }, warnings: true });
try {

  await check('page loads under a sub-path and the core computes', async () => {
    await page.goto(`${server.url}dist/`, { waitUntil: 'load' });
    // The instrument opens on the pneumatic motor; the typed transfer function is one model choice.
    await page.selectOption('#model', 'tf');
    await page.waitForFunction(() => document.querySelector('table.figures td.value')?.textContent !== '—', null, {
      timeout: 15000,
    });
  });

  await check('step response and both Bode panels are drawn', async () => {
    for (const selector of ['#step-plot', '#bode-magnitude', '#bode-phase']) {
      const painted = await paintedPixels(page, selector);
      assert(painted > 500, `${selector}: only ${painted} painted pixels`);
    }
  });

  await check('figures of the default system are numbers', async () => {
    for (const name of ['Rise time', 'Settling time', 'Overshoot', 'Phase margin']) {
      const text = await figure(page, name);
      assert(/\d/.test(text), `${name} shows "${text}"`);
    }
  });
  await page.screenshot({ path: join(artifacts, 'index.png'), fullPage: true });

  // python-control's step_info reports sample times: on the automatic grid of 1/(s+1)
  // (500 samples over 7 s, dt = 0.014 s) the rise time is ln 9 = 2.197 s within one sample.
  await check('a first-order lag 1/(s+1) gives rise time ln 9 = 2.197 s (± dt) and steady state 1', async () => {
    const before = await figure(page, 'Rise time');
    await setFields(page, { num: '1', den: '1 1', delay: '0' });
    await page.waitForFunction((old) => {
      const row = [...document.querySelectorAll('table.figures tr')].find((r) => r.textContent?.startsWith('Rise time'));
      return row?.querySelector('td.value')?.textContent !== old;
    }, before);
    const rise = await figure(page, 'Rise time');
    assert(Math.abs(Number.parseFloat(rise) - Math.log(9)) <= 7 / 499, `rise time shows "${rise}"`);
    const steady = await figure(page, 'Steady state');
    assert(steady === '1', `steady state shows "${steady}"`);
  });

  await check('a bad denominator shows the core message next to the field and keeps the result', async () => {
    const rise = await figure(page, 'Rise time');
    const pixels = await paintedPixels(page, '#step-plot');
    await setFields(page, { den: '0 0' });
    const error = page.locator('#tf-den-error');
    await error.waitFor({ state: 'visible' });
    const message = await error.innerText();
    assert(/^den\b/.test(message) && /zero/.test(message), `den error reads "${message}"`);
    assert((await page.getAttribute('#tf-den', 'aria-invalid')) === 'true', 'den is not marked invalid');
    assert((await figure(page, 'Rise time')) === rise, 'figures changed on bad input');
    assert((await paintedPixels(page, '#step-plot')) === pixels, 'step plot changed on bad input');
    await page.screenshot({ path: join(artifacts, 'bad-input.png'), fullPage: true });
    await setFields(page, { den: '1 1' });
    await page.locator('#tf-den-error').waitFor({ state: 'hidden' });
  });

  await check('a non-number coefficient is reported by the core with its index', async () => {
    await setFields(page, { num: '1 x' });
    const error = page.locator('#tf-num-error');
    await error.waitFor({ state: 'visible' });
    const message = await error.innerText();
    assert(/num\[1\]/.test(message), `num error reads "${message}"`);
    await setFields(page, { num: '1' });
  });

  await check('an integrating system shows no step metrics, with the reason', async () => {
    await setFields(page, { num: '1', den: '1 1 0', delay: '0' });
    await page.locator('.figures-panel p.note').waitFor({ state: 'visible' });
    assert((await figure(page, 'Rise time')) === '—', 'rise time of 1/(s(s+1)) is not a dash');
    const pm = Number.parseFloat(await figure(page, 'Phase margin'));
    // 1/(s(s+1)): ωc² = (√5 − 1)/2, PM = 180° − 90° − atan(ωc).
    const want = 90 - (Math.atan(Math.sqrt((Math.sqrt(5) - 1) / 2)) * 180) / Math.PI;
    assert(Math.abs(pm - want) < 0.01, `phase margin shows ${pm}°, want ${want.toFixed(2)}°`);
    await page.screenshot({ path: join(artifacts, 'integrator.png'), fullPage: true });
  });

  await check('the benchmark page runs and prints JSON', async () => {
    await page.goto(`${server.url}dist/bench.html?repeat=3`, { waitUntil: 'load' });
    await page.waitForSelector('#result[data-done]', { timeout: 60000 });
    const result = JSON.parse(await page.innerText('#result'));
    const names = (result.benchmarks ?? []).map((b) => b.name);
    const expected = ['step_3_states_10000_samples', 'bode_6_states_1000_frequencies', 'poles_10_states',
      'influence_table_lpm_3x3', 'parametric_locus_500_steps'];
    assert(JSON.stringify(names) === JSON.stringify(expected), `unexpected benchmarks ${names}`);
    for (const b of result.benchmarks) {
      assert(Number.isFinite(b.median_ms) && b.median_ms > 0, `${b.name}: median ${b.median_ms}`);
      console.log(`       ${b.name}: median ${b.median_ms.toFixed(3)} ms`);
    }
    const frame = result.frame;
    assert(frame && Number.isFinite(frame.median_ms) && frame.median_ms > 0, `panel frame: ${JSON.stringify(frame)}`);
    assert(frame.max_wasm_calls_per_frame === 1, `calls into WebAssembly per frame: ${frame.max_wasm_calls_per_frame} (want 1)`);
    // The frame is measured on the front panel with its four plot views on screen (issue 11).
    assert(frame.views_visible === 4, `plot views visible in the bench panel's 1366 × 768 box: ${frame.views_visible} (want 4)`);
    console.log(`       ${frame.name}: median ${frame.median_ms.toFixed(3)} ms, ${frame.wasm_calls_per_frame} call into WebAssembly per frame, ${frame.fps.toFixed(1)} fps with ${frame.views_visible} views visible`);
  });

  await noProblems(problems);
} finally {
  await close();
}

finish('smoke');
