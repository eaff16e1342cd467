// Smoke test of the built site (www/dist) in headless Chromium: loads the page under a sub-path
// (proves relative URLs), fails on any console error, page error or failed request, checks that
// the plots are drawn and the figures shown, types new transfer functions into the instrument's
// "Transfer function" model and checks the numbers, checks that bad input shows the core's
// message next to the field and keeps the last good result, closes a loop around the typed
// system. Saves
// screenshots under tests/e2e/artifacts/. Prints `smoke: N passed, M failed`.
import { join } from 'node:path';

import { artifacts, assert, check, finish, noProblems, openSite, paintedPixels } from './harness.mjs';

/** Text of the value cell of the instrument's figure `symbol` (the figures drawer's table). */
function figure(page, symbol) {
  return page.locator(`table.fig-table tr[data-figure="${symbol}"] td.value`).innerText();
}

async function setFields(page, fields) {
  for (const [name, value] of Object.entries(fields)) await page.fill(`#tf-${name}`, value);
}

/** Type `fields` and wait until the figure `symbol` changes from what it showed. */
async function retype(page, fields, symbol) {
  const before = await figure(page, symbol);
  await setFields(page, fields);
  await page.waitForFunction(([sym, old]) => document.querySelector(`table.fig-table tr[data-figure="${sym}"] td.value`)?.textContent !== old, [symbol, before], { timeout: 15000 });
}

// Serve www/ and open www/dist/ as /dist/: an absolute URL in the build would 404 here.
const { server, page, problems, close } = await openSite({ viewport: { width: 1280, height: 1000 }, warnings: true });
try {

  await check('page loads under a sub-path and the core computes', async () => {
    await page.goto(`${server.url}dist/`, { waitUntil: 'load' });
    // The instrument opens on the pneumatic motor; the typed transfer function is one of its
    // models, drawn by the same frame as every other.
    await page.selectOption('#model', 'tf');
    await page.waitForSelector('#tf-num');
    await page.waitForFunction(() => /\d/.test(document.querySelector('table.fig-table tr[data-figure="t_s"] td.value')?.textContent ?? ''), null, {
      timeout: 15000,
    });
  });

  await check('the typed system’s time response and both Bode panels are drawn', async () => {
    for (const selector of ['[data-chart="displacement"]', '[data-chart="bode-magnitude"]', '[data-chart="bode-phase"]']) {
      const painted = await paintedPixels(page, selector);
      assert(painted > 500, `${selector}: only ${painted} painted pixels`);
    }
    assert((await page.$$('.classic, #step-plot')).length === 0, 'a second, classic page is mounted');
  });

  await check('figures of the default system are numbers', async () => {
    for (const symbol of ['t_r', 't_s', 'overshoot', 'ω_n']) {
      const text = await figure(page, symbol);
      assert(/\d/.test(text), `${symbol} shows "${text}"`);
    }
  });
  await page.screenshot({ path: join(artifacts, 'index.png'), fullPage: true });

  // The core's exact step figures of 1/(s+1): rise 10 → 90 % = ln 9 = 2.1972 s, settling into
  // ±2 % = ln 50 = 3.9120 s (closed forms; refined on the response, not sample times).
  await check('a first-order lag 1/(s+1) gives rise time ln 9 and settling time ln 50', async () => {
    // The figures drawer takes the controls' place: choose the definition, close it, type.
    await page.click('#drawer-tab-figures');
    await page.selectOption('#def-tr', 'rise');
    await page.click('#drawer-close');
    await retype(page, { num: '1', den: '1 1', delay: '' }, 't_s');
    const rise = Number.parseFloat(await figure(page, 't_r'));
    assert(Math.abs(rise - Math.log(9)) < 1e-3, `rise time shows ${rise}`);
    const settling = Number.parseFloat(await figure(page, 't_s'));
    assert(Math.abs(settling - Math.log(50)) < 1e-3, `settling time shows ${settling}`);
  });

  await check('a bad denominator shows the core message next to the field and keeps the result', async () => {
    const rise = await figure(page, 't_r');
    const pixels = await paintedPixels(page, '[data-chart="displacement"]');
    await setFields(page, { den: '0 0' });
    const error = page.locator('#tf-den-error');
    await error.waitFor({ state: 'visible' });
    const message = await error.innerText();
    assert(/\bden\b/.test(message) && /zero/.test(message), `den error reads "${message}"`);
    assert((await page.getAttribute('#tf-den', 'aria-invalid')) === 'true', 'den is not marked invalid');
    assert((await figure(page, 't_r')) === rise, 'figures changed on bad input');
    // The last good curves stay drawn (the status line above may reflow the plot, so the pixel
    // count is not compared exactly).
    assert((await paintedPixels(page, '[data-chart="displacement"]')) > pixels / 2, 'the time plot was cleared on bad input');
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
    await page.locator('#tf-num-error').waitFor({ state: 'hidden' });
  });

  await check('an integrating system is marginally stable, with its phase margin', async () => {
    await retype(page, { num: '1', den: '1 1 0', delay: '' }, 'PM');
    const warning = await page.innerText('.figures-view .warning');
    assert(/Marginally stable/.test(warning), `warning reads "${warning}"`);
    const pm = Number.parseFloat(await figure(page, 'PM'));
    // 1/(s(s+1)): ωc² = (√5 − 1)/2, PM = 180° − 90° − atan(ωc).
    const want = 90 - (Math.atan(Math.sqrt((Math.sqrt(5) - 1) / 2)) * 180) / Math.PI;
    assert(Math.abs(pm - want) < 0.01, `phase margin shows ${pm}°, want ${want.toFixed(2)}°`);
    await page.screenshot({ path: join(artifacts, 'integrator.png'), fullPage: true });
  });

  await check('the typed system under a P law closes the loop: the Bode caption states the margins of L', async () => {
    await page.selectOption('#control-law', 'p');
    await page.waitForFunction(() => /margins of L/.test(document.querySelector('[data-caption="bode"]')?.textContent ?? ''), null, { timeout: 15000 });
    const caption = await page.innerText('[data-caption="bode"]');
    const pm = Number.parseFloat(/phase ([\d.]+)/.exec(caption)?.[1] ?? 'NaN');
    const want = 90 - (Math.atan(Math.sqrt((Math.sqrt(5) - 1) / 2)) * 180) / Math.PI;
    // The caption prints three significant digits.
    assert(Math.abs(pm - want) < 0.05, `caption reads "${caption}"`);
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
    // The bench page has the full module (as the instrument does after its first figures): the
    // frames come from it, number for number what the first screen's module answers.
    assert(frame.frame_module === 'lab', `frames answered by the ${frame.frame_module} module (want the full one, lab)`);
    assert(frame.frame_modules_agree === true, 'the full and the first-screen modules answer the same request differently');
    // The frame is measured on the front panel with its four plot views on screen (issue 11).
    assert(frame.views_visible === 4, `plot views visible in the bench panel's 1366 × 768 box: ${frame.views_visible} (want 4)`);
    console.log(`       ${frame.name}: median ${frame.median_ms.toFixed(3)} ms, ${frame.wasm_calls_per_frame} call into WebAssembly per frame, ${frame.fps.toFixed(1)} fps with ${frame.views_visible} views visible`);
    // The frame's floor on this machine (www/src/bench/floor.ts): the drag's own frames drawn by
    // bare uPlot charts and bare canvases, at the panel's plot sizes, and the memory probe.
    const floor = frame.floor;
    assert(floor && floor.plots === 6, `floor: ${JSON.stringify(floor)} (want six plots: z, ż, z̈, |G|, ∠G, Nyquist)`);
    // 3 × the time grid's 1001 samples, 2 × the Bode grid's 500, and the Nyquist contour.
    assert(floor.samples > 3 * 1001 + 2 * 500, `floor draws ${floor.samples} samples a frame`);
    for (const [key, ms] of [['uplot_redraw_ms', floor.uplot_redraw_ms], ['canvas_stroke_ms', floor.canvas_stroke_ms],
      ['memory_probe.back_to_back_ms', floor.memory_probe?.back_to_back_ms]]) {
      assert(Number.isFinite(ms) && ms > 0, `floor ${key}: ${ms}`);
    }
    // One pass once per frame may read 0 at this page's timer resolution (0.1 ms, not isolated).
    assert(Number.isFinite(floor.memory_probe.per_frame_ms) && floor.memory_probe.per_frame_ms >= 0, `floor memory_probe.per_frame_ms: ${floor.memory_probe.per_frame_ms}`);
    console.log(`       floor: bare uPlot ${floor.uplot_redraw_ms.toFixed(3)} ms, bare canvas ${floor.canvas_stroke_ms.toFixed(3)} ms, memory probe ${floor.memory_probe.back_to_back_ms.toFixed(3)} → ${floor.memory_probe.per_frame_ms.toFixed(3)} ms once per frame`);
  });

  await noProblems(problems);
} finally {
  await close();
}

finish('smoke');
