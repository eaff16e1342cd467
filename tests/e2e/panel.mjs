// End-to-end test of the instrument (www/dist) in headless Chromium: loads with no console
// error; moving a slider changes the plotted curve and the figures; switching the model; a
// sweep draws its family and the influence table, its progress shown, and with a PID loop closed
// the family is the loop's; a nonlinear design's deferred views come in one job; the live frame rate while a slider is
// dragged for ~2 s (printed as `fps: …`, target ≥ 30). Screenshots of each view go to
// tests/e2e/artifacts/panel-*.png. Prints `panel: N passed, M failed`.
import { readFile } from 'node:fs/promises';
import { join } from 'node:path';

import { artifacts, assert, check, finish, noProblems, openSite } from './harness.mjs';

/** Lowest acceptable frame rate while dragging a slider of a linear model (issue 6). */
const MIN_FPS = 30;

/** Hash of the pixels of every canvas inside `selector` (uPlot's axes and the curves layer
 *  above them: changes when the curve does, also where the axes hold still). */
function canvasHash(page, selector) {
  return page.$$eval(`${selector} canvas`, (canvases) => {
    let h = 0;
    let painted = 0;
    for (const canvas of canvases) {
      const data = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height).data;
      for (let i = 0; i < data.length; i += 4) {
        if (data[i + 3] > 0) painted += 1;
        h = (h * 31 + data[i] + 7 * data[i + 1] + 13 * data[i + 2] + data[i + 3]) >>> 0;
      }
    }
    return { h, painted };
  });
}

/** Text of the value cell of the figure row `key` (t_r, ν_c, …). */
function figure(page, key) {
  return page.locator(`table.fig-table tr[data-figure="${key}"] td.value`).innerText();
}

/** The columns of a chart's CSV export: label → [x, y] of its samples (empty cells dropped). */
async function chartColumns(page, name) {
  await page.click(`[data-chart="${name}"] .chart-menu > summary`);
  const [download] = await Promise.all([
    page.waitForEvent('download'),
    page.locator(`[data-chart="${name}"] .chart-menu .chart-tools button`).filter({ hasText: 'CSV' }).click(),
  ]);
  await page.$eval(`[data-chart="${name}"] .chart-menu`, (menu) => { menu.open = false; });
  const [header, ...rows] = (await readFile(await download.path(), 'utf8')).trim().split('\n').map((l) => l.split(','));
  return new Map(header.slice(1).map((label, j) => [label.replace(/^"|"$/g, ''),
    rows.filter((r) => r[j + 1] !== '').map((r) => [Number(r[0]), Number(r[j + 1])])]));
}

const { server, page, problems, close } = await openSite({ viewport: { width: 1366, height: 1000 } });
// Every job the page sends its workers, by kind and views (worker.ts's messages with an id).
await page.addInitScript(() => {
  const post = Worker.prototype.postMessage;
  window.servodynJobs = [];
  Worker.prototype.postMessage = function (message, ...rest) {
    if (typeof message?.id === 'number') window.servodynJobs.push({ kind: message.kind, views: message.request?.views ?? null });
    return post.call(this, message, ...rest);
  };
});
try {

  await check('the instrument loads with the pneumatic motor and its figures', async () => {
    await page.goto(`${server.url}dist/`, { waitUntil: 'load' });
    await page.waitForFunction(() => /\d/.test(document.querySelector('tr[data-figure="ν_c"] td.value')?.textContent ?? ''), null, { timeout: 15000 });
    // ν_c of the LPM at the study's values is its natural frequency √((A² + a_m·b_m)/(c·m)).
    const c = 500 / (1.4 * 6);
    const wn = Math.sqrt((60 * 60 + 0.45 * 1.3) / (c * 0.1));
    const nu = Number.parseFloat(await figure(page, 'ν_c'));
    assert(Math.abs(nu - wn) < 1e-3 * wn, `ν_c shows ${nu}, want ${wn.toFixed(3)}`);
    for (const name of ['displacement', 'velocity', 'acceleration', 'bode-magnitude', 'bode-phase']) {
      const { painted } = await canvasHash(page, `[data-chart="${name}"]`);
      assert(painted > 500, `${name}: only ${painted} painted pixels`);
    }
  });
  await page.screenshot({ path: join(artifacts, 'panel-lpm.png'), fullPage: true });

  await check('moving the area slider changes the curve and the figures', async () => {
    const before = await canvasHash(page, '[data-chart="velocity"]');
    const nuBefore = await figure(page, 'ν_c');
    const slider = page.locator('#p-A');
    await slider.focus();
    for (let i = 0; i < 40; i++) await page.keyboard.press('ArrowRight');
    await page.waitForFunction((old) => document.querySelector('tr[data-figure="ν_c"] td.value')?.textContent !== old, nuBefore);
    const after = await canvasHash(page, '[data-chart="velocity"]');
    assert(after.h !== before.h, 'the velocity plot did not change');
    const area = Number(await page.inputValue('#p-A-value'));
    assert(area > 60, `A field shows ${area}`);
  });

  await check('the frame rate while dragging a slider is at least 30 fps', async () => {
    const box = await page.locator('#p-m').boundingBox();
    assert(box, 'no m slider');
    const y = box.y + box.height / 2;
    await page.evaluate(() => {
      window.__frames = [];
      const tick = (t) => {
        window.__frames.push(t);
        if (window.__frames.length < 100000 && !window.__stop) requestAnimationFrame(tick);
      };
      window.__stop = false;
      requestAnimationFrame(tick);
    });
    await page.mouse.move(box.x + 4, y);
    await page.mouse.down();
    const start = Date.now();
    let k = 0;
    while (Date.now() - start < 2000) {
      const f = (Math.sin(k / 15) + 1) / 2;
      await page.mouse.move(box.x + 4 + f * (box.width - 8), y);
      k += 1;
    }
    await page.mouse.up();
    const frames = await page.evaluate(() => {
      window.__stop = true;
      return window.__frames;
    });
    const span = (frames[frames.length - 1] - frames[0]) / 1000;
    const fps = (frames.length - 1) / span;
    const gaps = frames.slice(1).map((t, i) => t - frames[i]).sort((a, b) => a - b);
    const p95 = gaps[Math.floor(gaps.length * 0.95)] ?? 0;
    console.log(`       fps (mouse drag): ${fps.toFixed(1)} over ${span.toFixed(2)} s (${frames.length} frames, ${k} mouse moves, 95th percentile frame ${p95.toFixed(1)} ms)`);
    assert(fps >= MIN_FPS, `${fps.toFixed(1)} fps < ${MIN_FPS}`);
  });

  // The mouse above moves ~25 times a second (one Playwright round trip each); here the page
  // itself moves the slider in every animation frame for 2 s, so every frame recomputes and
  // redraws (motion, Bode, Nyquist, poles; the figures come from the worker), and the frame
  // rate is the panel's own. The machine is shared (2 cores), so a run disturbed by another
  // process is repeated: the best of up to 3 runs must reach 30 fps.
  await check('the frame rate with a slider input event in every frame is at least 30 fps', async () => {
    let best = 0;
    for (let run = 1; run <= 3 && best < MIN_FPS; run++) {
      const { frames, figureChanges, work } = await page.evaluate(
        () =>
          new Promise((resolve) => {
            performance.clearMeasures('panel-frame');
            const slider = document.querySelector('#p-m');
            const frames = [];
            let figureChanges = 0;
            // ν_c in the strip of key figures (the table is in a closed drawer, rewritten at
            // most every 500 ms while it is not on screen).
            const shown = () => document.querySelector('#key-figures [data-key="critical_frequency"] .value')?.textContent;
            let last = shown();
            const tick = (t) => {
              frames.push(t);
              const now = shown();
              if (now !== last) figureChanges += 1;
              last = now;
              if (t - frames[0] > 2000) {
                const work = performance.getEntriesByName('panel-frame').map((m) => m.duration).sort((a, b) => a - b);
                return resolve({ frames, figureChanges, work });
              }
              slider.value = String(500 + 450 * Math.sin(frames.length / 20));
              slider.dispatchEvent(new Event('input', { bubbles: true }));
              requestAnimationFrame(tick);
            };
            requestAnimationFrame(tick);
          }),
      );
      const span = (frames[frames.length - 1] - frames[0]) / 1000;
      const fps = (frames.length - 1) / span;
      const gaps = frames.slice(1).map((t, i) => t - frames[i]).sort((a, b) => a - b);
      const p95 = gaps[Math.floor(gaps.length * 0.95)] ?? 0;
      const median = work[Math.floor(work.length / 2)] ?? 0;
      console.log(`       run ${run} fps (input every frame): ${fps.toFixed(1)} over ${span.toFixed(2)} s (${frames.length} frames, ν_c changed in ${figureChanges}, 95th percentile frame ${p95.toFixed(1)} ms; recompute + redraw median ${median.toFixed(1)} ms, max ${(work[work.length - 1] ?? 0).toFixed(1)} ms)`);
      // The worker's figures follow the slider at half its duty and at most ≈ 15 times a second
      // (frameLoop.ts `postFigures`: it rests as long as each answer took, a request goes at
      // most every 66 ms): on two quiet cores ≈ 15 new figures a second, on busy ones 7–15; a
      // reader sees them follow the slider at 5 a second.
      assert(figureChanges >= 5 * span, `the figures changed only ${figureChanges} times in ${span.toFixed(2)} s`);
      best = Math.max(best, fps);
    }
    console.log(`       fps: ${best.toFixed(1)} (best run; target ≥ ${MIN_FPS}, ideally 60)`);
    assert(best >= MIN_FPS, `${best.toFixed(1)} fps < ${MIN_FPS}`);
  });

  // Setting a canvas' font brings the page's styles up to date first, so a text written between
  // two plots' drawing costs a style recalculation inside the frame (3.6–3.9 per frame before
  // www/src/plots/domWrites.ts held the views' text until every plot is painted). Counted by
  // Chromium's own metrics over 120 frames with a slider input in each.
  await check('a frame recalculates the styles once while a slider moves (text written after the plots)', async () => {
    const cdp = await page.context().newCDPSession(page);
    await cdp.send('Performance.enable');
    const recalcs = async () => (await cdp.send('Performance.getMetrics')).metrics.find((m) => m.name === 'RecalcStyleCount')?.value ?? NaN;
    const before = await recalcs();
    const frames = await page.evaluate(() => new Promise((resolve) => {
      const slider = document.querySelector('#p-m');
      let n = 0;
      const tick = () => {
        if (++n > 120) return resolve(n - 1);
        slider.value = String(500 + 450 * Math.sin(n / 20));
        slider.dispatchEvent(new Event('input', { bubbles: true }));
        requestAnimationFrame(tick);
      };
      requestAnimationFrame(tick);
    }));
    const perFrame = ((await recalcs()) - before) / frames;
    await cdp.detach();
    console.log(`       style recalculations per frame: ${perFrame.toFixed(2)} over ${frames} frames`);
    assert(perFrame <= 1.5, `${perFrame.toFixed(2)} style recalculations per frame (at most 1.5: the views' text is written after every plot is painted)`);
  });

  await check('a sweep draws its family in the plots and the influence table', async () => {
    // Sweeps & influence open as a drawer beside the plots (issue 11).
    await page.click('#drawer-tab-sweep');
    // Every progress message the drawer shows from here on (the worker's sweep, influence and
    // locus jobs report after each swept value).
    await page.evaluate(() => {
      const bar = document.getElementById('sweep-progress');
      const status = bar.parentElement.querySelector('[role=status]');
      window.sweepProgress = [];
      new MutationObserver(() => window.sweepProgress.push({ value: bar.value, max: bar.max, text: status.textContent }))
        .observe(bar, { attributes: true, attributeFilter: ['value'] });
    });
    await page.check('#sweep-on');
    await page.waitForSelector('table.influence-table td.row-max', { timeout: 30000 });
    const seen = await page.waitForFunction(() => {
      const sweep = window.sweepProgress.filter((p) => p.text.startsWith('Sweep: '));
      return sweep.length > 0 && sweep;
    }, null, { timeout: 30000 }).then((h) => h.jsonValue());
    assert(seen.every((p) => p.max === 3 && p.value >= 1 && p.value <= 3 && p.text === `Sweep: ${p.value} / 3 values…`),
      `sweep progress ${JSON.stringify(seen)}, want done of 3 values`);
    const rows = await page.locator('table.influence-table tbody tr').count();
    assert(rows === 3, `${rows} influence rows, want 3 (A, V, m)`);
    await page.waitForFunction(() => document.querySelectorAll('[data-chart="displacement"] .u-legend .u-series').length >= 5, null, { timeout: 30000 });
    const legend = await page.locator('[data-chart="displacement"] .u-legend').innerText();
    assert(/A = 60/.test(legend) && /A = 80/.test(legend), `legend reads "${legend}"`);
    const reading = await page.locator('ul.reading li').count();
    assert(reading > 0, 'no plain-language reading');
  });
  await page.locator('#view-time').screenshot({ path: join(artifacts, 'panel-time-family.png') });
  await page.locator('#view-bode').screenshot({ path: join(artifacts, 'panel-bode.png') });
  await page.locator('#view-nyquist').screenshot({ path: join(artifacts, 'panel-nyquist.png') });
  await page.locator('#view-roots').screenshot({ path: join(artifacts, 'panel-roots.png') });
  await page.locator('#view-sweep').screenshot({ path: join(artifacts, 'panel-sweep.png') });
  await page.click('#drawer-tab-figures');
  await page.locator('#view-figures').screenshot({ path: join(artifacts, 'panel-figures.png') });

  await check('changing the t_r definition updates the figure and its definition', async () => {
    const before = await figure(page, 't_r');
    await page.selectOption('#def-tr', 'rise');
    await page.waitForFunction((old) => document.querySelector('tr[data-figure="t_r"] td.value')?.textContent !== old, before);
    const definition = await page.locator('tr[data-figure="t_r"] td.definition').innerText();
    assert(/10 % to 90 %/.test(definition), `definition reads "${definition}"`);
    await page.click('#drawer-close');
  });

  await check('the SI switch converts the displayed values only', async () => {
    const area = Number(await page.inputValue('#p-A-value'));
    await page.selectOption('#units', 'si');
    const si = Number(await page.inputValue('#p-A-value'));
    assert(Math.abs(si - area * 1e-4) < 1e-9, `A shows ${si} m², want ${area * 1e-4}`);
    const label = await page.locator('#p-A').evaluate((e) => e.closest('.slider').querySelector('.unit').textContent);
    assert(label === 'm²', `unit reads ${label}`);
    await page.waitForFunction(() => /m\/s²/.test(document.querySelector('tr[data-figure="a_max"] td.value')?.textContent ?? ''));
    await page.selectOption('#units', 'dancms');
    assert(Number(await page.inputValue('#p-A-value')) === area, 'A changed through the unit round trip');
  });

  await check('pinning a reference overlays it dashed', async () => {
    await page.click('#pin');
    await page.locator('#p-V').focus();
    for (let i = 0; i < 30; i++) await page.keyboard.press('ArrowRight');
    await page.waitForFunction(() => /reference/.test(document.querySelector('[data-chart="displacement"] .u-legend')?.textContent ?? ''));
  });

  await check('the loss-flow correction proposes b_m into the precision field and applies it', async () => {
    // Start from a known design, whatever the drags above left: the defaults A = 60, V = 500,
    // m = 0.1 (p = 6) with b_m at its minimum 0.8 give ζ ≈ 0.16; ζ ≥ 0.2 needs a larger b_m
    // (ζ ≈ 0.37 at its maximum 1.8), so the core must propose a value inside the range (≈ 0.98).
    for (const [key, value] of [['A', '60'], ['V', '500'], ['m', '0.1'], ['b_m', '0.8']]) {
      await page.fill(`#p-${key}-value`, value);
    }
    const before = Number(await page.inputValue('#p-b_m-value'));
    await page.fill('#lossflow-zeta', '0.2');
    await page.click('#lossflow-propose');
    // The correction runs on the full module, asynchronously: wait for its answer.
    await page.waitForFunction(() => (document.querySelector('#lossflow-result')?.textContent ?? '') !== '');
    const text = await page.locator('#lossflow-result').innerText();
    assert(/^b_m: .* → /.test(text), `proposal reads "${text}"`);
    await page.click('#lossflow-apply');
    const after = Number(await page.inputValue('#p-b_m-value'));
    assert(after !== before, `b_m stayed ${before}`);
  });

  await check('a PID law closes the loop: its sliders appear and the figures change', async () => {
    await page.click('#unpin');
    // The open drive's t_r is read from its velocity (z integrates); the loop's from z itself.
    const before = await figure(page, 't_r');
    await page.selectOption('#control-law', 'pid');
    await page.waitForSelector('#c-K_P');
    await page.waitForFunction((old) => document.querySelector('tr[data-figure="t_r"] td.value')?.textContent !== old, before, { timeout: 10000 })
      .catch(() => { throw new Error(`t_r stayed ${before}`); });
    const tr = await figure(page, 't_r');
    await page.fill('#c-K_P-value', '20');
    await page.waitForFunction((old) => document.querySelector('tr[data-figure="t_r"] td.value')?.textContent !== old, tr, { timeout: 10000 })
      .catch(async () => { throw new Error(`t_r stayed ${tr}; status "${await page.locator('#status').innerText()}"`); });
    assert((await page.locator('#status').innerText()) === '', `status reads "${await page.locator('#status').innerText()}"`);
  });
  await page.screenshot({ path: join(artifacts, 'panel-pid.png'), fullPage: true });

  await check('with the PID loop closed the family is the loop\'s: each member\'s z settles on the reference', async () => {
    // The family (A = 60, 70, 80, overlaid since the sweep check) is computed by the core for the
    // design on screen, loop included: its step curves end on the 50 cm reference, where the open
    // drive's z ramps (docs/frame.md, "Families of the design").
    const reference = 50;
    let ends = [];
    for (let i = 0; i < 40; i++) {
      const columns = await chartColumns(page, 'displacement');
      ends = ['A = 60', 'A = 70', 'A = 80'].map((label) => columns.get(label)?.at(-1)?.[1] ?? NaN);
      if (ends.every((z) => Math.abs(z - reference) < 0.02 * reference)) break;
      await page.waitForTimeout(500);
    }
    assert(ends.every((z) => Math.abs(z - reference) < 0.02 * reference), `the family's z ends at ${ends.join(', ')} cm, want ${reference} ± 2 %`);
  });
  await page.locator('#view-time').screenshot({ path: join(artifacts, 'panel-pid-family.png') });

  await check('switching to the linearised hydraulic motor rebuilds sliders and figures', async () => {
    await page.selectOption('#control-law', 'none');
    const nuBefore = await figure(page, 'ν_c');
    await page.selectOption('#model', 'lhmpd');
    await page.waitForSelector('#p-D_m');
    await page.waitForFunction((old) => document.querySelector('tr[data-figure="ν_c"] td.value')?.textContent !== old, nuBefore);
    assert((await page.locator('.slider .assumed').count()) > 0, 'no "assumed" marker on the hydraulic parameters');
  });
  await page.screenshot({ path: join(artifacts, 'panel-lhmpd.png'), fullPage: true });

  let jobsBefore = 0;
  await check('the nonlinear hydraulic simulation runs in the worker and draws', async () => {
    jobsBefore = await page.evaluate(() => window.servodynJobs.length);
    await page.selectOption('#model', 'lhmpd_nonlinear');
    // The time plots stay empty until the worker's simulation arrives.
    let painted = 0;
    for (let i = 0; i < 60 && painted <= 500; i++) {
      await page.waitForTimeout(500);
      painted = (await canvasHash(page, '[data-chart="displacement"]')).painted;
    }
    assert(painted > 500, `displacement: ${painted} painted pixels; status "${await page.locator('#status').innerText()}"`);
  });

  await check('the nonlinear hydraulic figures (a_max too) are the simulation\'s, each "± accuracy" in small text', async () => {
    // The step figures are read on the simulation in the worker (source "nonlinear"); the
    // linearisation's frequency figures carry no accuracy.
    const accuracy = (sym) => page.locator(`table.fig-table tr[data-figure="${sym}"] td.value small.accuracy`).textContent();
    await page.waitForFunction(() => /^± \d/.test(document.querySelector('table.fig-table tr[data-figure="t_s"] td.value small.accuracy')?.textContent ?? ''), null, { timeout: 30000 });
    const read = [];
    for (const sym of ['t_r', 't_s', 'overshoot', 'v_ss', 'a_max', 'GM']) read.push(await accuracy(sym));
    assert(read.slice(0, 5).every((a) => /^± \d/.test(a)) && read[5] === '', `accuracies ${JSON.stringify(read)}`);
  });

  await check('a nonlinear design\'s simulation and its figures come from one worker job', async () => {
    // The core shares one horizon search within a request (frame::time::NonlinearRuns): the
    // time view and the figures are asked together, never as two jobs.
    const jobs = (await page.evaluate(() => window.servodynJobs)).slice(jobsBefore).filter((j) => j.kind === 'figures' || j.kind === 'simulate');
    assert(jobs.length > 0 && jobs.every((j) => j.kind === 'simulate' && j.views.includes('time') && j.views.includes('figures')),
      `deferred jobs of the nonlinear design: ${JSON.stringify(jobs)}`);
  });

  await page.locator('#view-time').screenshot({ path: join(artifacts, 'panel-lhmpd-nonlinear-time.png') });

  await check('a block chain typesets its transfer function', async () => {
    await page.selectOption('#model', 'blocks');
    await page.selectOption('#chain-kind', 'i');
    await page.click('#chain-add');
    const text = await page.locator('.chain-formula').innerText();
    assert(/G = PT2·I/.test(text) && /G\(s\) =/.test(text), `formula reads "${text}"`);
  });
  await page.screenshot({ path: join(artifacts, 'panel-blocks.png'), fullPage: true });

  await check('dark theme and tablet width', async () => {
    await page.selectOption('#model', 'lpm');
    await page.click('#theme');
    await page.setViewportSize({ width: 820, height: 1100 });
    await page.waitForTimeout(300);
    assert((await page.evaluate(() => document.documentElement.dataset.theme)) === 'dark', 'theme not dark');
  });
  await page.screenshot({ path: join(artifacts, 'panel-dark-tablet.png'), fullPage: false });
  await page.locator('#view-time').screenshot({ path: join(artifacts, 'panel-dark-time.png') });
  await page.locator('#view-roots').screenshot({ path: join(artifacts, 'panel-dark-roots.png') });

  await noProblems(problems);
} finally {
  await close();
}

finish('panel');
