// End-to-end test of the plots that must tell the truth (issue 11), in headless Chromium on the
// built site: the Nyquist view of the pneumatic motor under a P loop shows −1 and the curve's
// nearest approach to it inside the plot area at a readable scale, and its verdict Z = N + P
// matches the closed-loop poles of the root plane (read from the root plane's CSV export) for a
// stable and an unstable gain; the root plane has equal scales; the Bode view states margins,
// bandwidth and resonance; the plot menus hold reset/PNG/CSV; the curves' path with fewer
// vertices paints what uPlot's own path paints, and the layered chart (curves on a canvas above
// uPlot's axes) what uPlot paints on one canvas (tests/e2e/linePath/). Screenshots go to
// tests/e2e/artifacts/plots-*.png. Prints `plots: N passed, M failed`.
import { mkdir, mkdtemp, readFile, rm } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

import { build } from 'vite';

import { serve } from '../../scripts/serve.mjs';
import { launch } from '../../scripts/browser.mjs';
import { artifacts, assert, check, finish, root } from './harness.mjs';

/** Smallest scale at which the −1 neighbourhood counts as readable (pixels per unit of L). */
const MIN_PX_PER_UNIT = 40;

/** The drawn view box and plot-area size of the x–y plot `name`. */
async function view(page, name) {
  return JSON.parse(await page.locator(`[data-chart="${name}"]`).getAttribute('data-view'));
}

/** Closed-loop poles from the root plane's CSV export (rows `poles,re,im`). */
async function exportedPoles(page) {
  await page.click('[data-chart="root-plane"] .chart-menu > summary');
  const [download] = await Promise.all([
    page.waitForEvent('download'),
    page.click('[data-chart="root-plane"] .chart-tools button:has-text("CSV")'),
  ]);
  const text = await readFile(await download.path(), 'utf8');
  return text.trim().split('\n').slice(1).map((l) => l.split(',')).filter((c) => c[0] === 'poles').map((c) => [Number(c[1]), Number(c[2])]);
}

await mkdir(artifacts, { recursive: true });
const server = await serve(join(root, 'www'));
const browser = await launch();
const problems = [];
try {
  const context = await browser.newContext({ viewport: { width: 1366, height: 1000 }, acceptDownloads: true });
  const page = await context.newPage();
  page.on('console', (msg) => {
    if (msg.type() === 'error') problems.push(`console error: ${msg.text()}`);
  });
  page.on('pageerror', (err) => problems.push(`page error: ${err.message}`));
  await page.goto(`${server.url}dist/`, { waitUntil: 'load' });
  await page.waitForSelector('[data-chart="nyquist"][data-view]', { timeout: 20000 });
  await page.selectOption('#control-law', 'p');
  await page.waitForSelector('#c-K_P-value');

  const verdictFor = async (gain) => {
    const old = await page.locator('[data-chart="nyquist"]').getAttribute('data-nyquist');
    await page.fill('#c-K_P-value', String(gain));
    await page.waitForFunction((o) => document.querySelector('[data-chart="nyquist"]')?.getAttribute('data-nyquist') !== o, old, { timeout: 10000 }).catch(() => {});
    return JSON.parse(await page.locator('[data-chart="nyquist"]').getAttribute('data-nyquist'));
  };
  // The gain that leaves a 6 dB gain margin (the curve crosses the negative real axis at −0.5)
  // and four times it (crossing at −2, unstable), from the core's margins of L under the Bode plot.
  const base = Number(await page.inputValue('#c-K_P-value'));
  await page.waitForFunction(() => /margins of L: gain \S+ dB/.test(document.querySelector('[data-caption="bode"]')?.textContent ?? ''));
  const bodeText = await page.locator('[data-caption="bode"]').innerText();
  const gmDb = Number(/margins of L: gain (\S+) dB/.exec(bodeText)[1].replace('−', '-'));
  const k0 = Number((base * 10 ** ((gmDb - 6) / 20)).toPrecision(6));

  await check('Nyquist (pneumatic motor, P loop): −1 and the nearest approach are inside the plot at a readable scale', async () => {
    const ny = await verdictFor(k0);
    const v = await view(page, 'nyquist');
    const inside = (x, y, margin) => x > v.x0 + margin && x < v.x1 - margin && y > v.y0 + margin && y < v.y1 - margin;
    const pxPerUnit = v.width / (v.x1 - v.x0);
    const yPerUnit = v.height / (v.y1 - v.y0);
    console.log(`       K_P = ${k0}: view [${v.x0.toFixed(2)}, ${v.x1.toFixed(2)}] × [${v.y0.toFixed(2)}, ${v.y1.toFixed(2)}], ${pxPerUnit.toFixed(1)} px per unit, nearest approach (${ny.closest.re.toFixed(3)}, ${ny.closest.im.toFixed(3)}) |1 + L| = ${ny.closest.distance.toFixed(3)}, N = ${ny.criterion.encirclements}, P = ${ny.criterion.open_loop_rhp_poles}, Z = ${ny.criterion.closed_loop_rhp_poles}`);
    assert(Math.abs(pxPerUnit - yPerUnit) < 1e-6 * pxPerUnit, `unequal scales: ${pxPerUnit} vs ${yPerUnit} px per unit`);
    assert(pxPerUnit >= MIN_PX_PER_UNIT, `${pxPerUnit.toFixed(1)} px per unit < ${MIN_PX_PER_UNIT}`);
    const margin = 10 / pxPerUnit;
    assert(inside(-1, 0, margin), '−1 is not inside the plot area');
    assert(inside(ny.closest.re, ny.closest.im, margin), 'the nearest approach is not inside the plot area');
    const caption = await page.locator('[data-chart="nyquist"] .chart-caption').innerText();
    assert(/N = -?\d+/.test(caption) && /P = \d+/.test(caption) && /Z = N \+ P = \d+/.test(caption), `caption reads "${caption}"`);
  });
  await page.locator('[data-chart="nyquist"]').screenshot({ path: join(artifacts, 'plots-nyquist-stable.png') });

  await check('the Nyquist verdict matches the closed-loop poles, for a stable and an unstable gain', async () => {
    const seen = new Set();
    for (const factor of [1, 4]) {
      const ny = await verdictFor(k0 * factor);
      const poles = await exportedPoles(page);
      const rhp = poles.filter(([re]) => re > 0).length;
      console.log(`       K_P = ${k0 * factor}: Z = ${ny.criterion.closed_loop_rhp_poles}, closed-loop poles in the RHP: ${rhp} of ${poles.length}`);
      assert(poles.length > 0, 'no poles in the CSV export');
      assert(ny.criterion.closed_loop_rhp_poles === rhp, `Z = ${ny.criterion.closed_loop_rhp_poles} but ${rhp} closed-loop poles have Re > 0`);
      // The root plane's text alternative states the core's verdict and count, not a rule of its own.
      const verdict = rhp === 0 ? 'every pole in the left half plane (stable)' : `${rhp} in the right half plane (unstable)`;
      await page.waitForFunction((want) => (document.querySelector('[data-chart="root-plane"] canvas.xy-canvas')?.getAttribute('aria-label') ?? '').includes(want), verdict, { timeout: 10000 })
        .catch(async () => { throw new Error(`root plane reads "${await page.locator('[data-chart="root-plane"] canvas.xy-canvas').getAttribute('aria-label')}", want "${verdict}"`); });
      seen.add(rhp === 0 ? 'stable' : 'unstable');
      if (seen.size === 2) break;
    }
    assert(seen.size === 2, `only ${[...seen].join(', ')} loops were tried`);
  });
  await page.locator('[data-chart="nyquist"]').screenshot({ path: join(artifacts, 'plots-nyquist-unstable.png') });
  await verdictFor(k0);

  await check('the root plane has equal scales and its ζ, ω_n grid toggles from the menu', async () => {
    const v = await view(page, 'root-plane');
    const sx = v.width / (v.x1 - v.x0);
    const sy = v.height / (v.y1 - v.y0);
    assert(Math.abs(sx - sy) < 1e-6 * sx, `unequal scales: ${sx} vs ${sy} px per unit`);
    // The s-grid is painted on the grid layer by the toggle itself (in the same task: no frame
    // in between), and taken off again.
    const toggled = await page.evaluate(() => {
      const grid = () => document.querySelector('[data-chart="root-plane"] canvas.xy-grid').toDataURL();
      const before = grid();
      document.querySelector('[data-chart="root-plane"] .sgrid-toggle').click();
      const on = grid();
      document.querySelector('[data-chart="root-plane"] .sgrid-toggle').click();
      return { shown: on !== before, removed: grid() === before };
    });
    assert(toggled.shown && toggled.removed, `the ζ, ω_n grid ${toggled.shown ? 'stayed after it was switched off' : 'did not appear'}`);
    await page.click('[data-chart="root-plane"] .chart-menu > summary');
    await page.check('[data-chart="root-plane"] .sgrid-toggle');
    await page.click('[data-chart="root-plane"] .chart-menu > summary');
  });
  await page.locator('[data-chart="root-plane"]').screenshot({ path: join(artifacts, 'plots-roots.png') });

  await check('hovering a pole reads out its ζ, ω_n and τ', async () => {
    const [[re, im]] = (await exportedPoles(page)).sort((a, b) => b[1] - a[1]);
    const v = await view(page, 'root-plane');
    const box = await page.locator('[data-chart="root-plane"] canvas.xy-canvas').boundingBox();
    // The plot area starts 58 px from the canvas' left edge and 10 px from its top (xyPlot PAD).
    const x = box.x + 58 + ((re - v.x0) / (v.x1 - v.x0)) * v.width;
    const y = box.y + 10 + (1 - (im - v.y0) / (v.y1 - v.y0)) * v.height;
    await page.mouse.move(x, y);
    const text = await page.locator('[data-chart="root-plane"] .readout').innerText();
    const zeta = -re / Math.hypot(re, im);
    const shown = Number(/ζ = (\S+),/.exec(text)?.[1]?.replace('−', '-'));
    assert(/ω_n = \S+ rad\/s/.test(text) && /τ = \S+ s/.test(text), `read-out "${text}"`);
    assert(Math.abs(shown - zeta) < 2e-3, `ζ reads ${shown}, the pole ${re} + ${im}j has ζ = ${zeta.toFixed(4)}`);
  });

  await check('the Bode view states the bandwidth and resonance, and the loop margins', async () => {
    const caption = await page.locator('[data-caption="bode"]').innerText();
    assert(/bandwidth ω_b = \d/.test(caption), `caption reads "${caption}"`);
    assert(/margins of L: gain/.test(caption), `caption reads "${caption}"`);
  });
  await page.locator('#view-bode').screenshot({ path: join(artifacts, 'plots-bode-loop.png') });

  await check('without a controller the Bode plot marks the margins of the drive itself', async () => {
    await page.selectOption('#control-law', 'none');
    await page.waitForFunction(() => /gain margin/.test(document.querySelector('[data-caption="bode"]')?.textContent ?? ''), null, { timeout: 10000 });
  });
  await page.locator('#view-bode').screenshot({ path: join(artifacts, 'plots-bode.png') });

  await check('each plot keeps reset, PNG and CSV in its menu', async () => {
    for (const name of ['displacement', 'bode-magnitude', 'nyquist', 'root-plane']) {
      const labels = await page.locator(`[data-chart="${name}"] .chart-menu .chart-tools button`).allTextContents();
      assert(['Reset zoom', 'PNG', 'CSV'].every((l) => labels.includes(l)), `${name}: menu holds ${labels.join(', ')}`);
      assert(!(await page.locator(`[data-chart="${name}"] .chart-menu .chart-tools`).isVisible()), `${name}: the menu is open before a click`);
    }
  });

  // A frame whose data keeps the scales paints the curves layers alone (uPlot's axes and the x–y
  // plots' grid stay as drawn): after a slider moves, the panel must look exactly as a full
  // redraw of the same data paints it (forced by a resize there and back), in both themes, on
  // the front panel and the phone's stacked plots.
  for (const [width, height] of [[1366, 768], [390, 844]]) {
    for (const colorScheme of ['light', 'dark']) {
      await check(`a frame painted on the curves layers alone looks as a full redraw (${width}×${height}, ${colorScheme})`, async () => {
        const context = await browser.newContext({ viewport: { width, height }, colorScheme });
        const p = await context.newPage();
        p.on('pageerror', (err) => problems.push(`page error: ${err.message}`));
        // Clears per layer: uPlot clears its canvas on every redraw, the layers on every paint.
        await p.addInitScript(() => {
          const clears = (window.clears = {});
          const clear = CanvasRenderingContext2D.prototype.clearRect;
          CanvasRenderingContext2D.prototype.clearRect = function (...args) {
            const chart = this.canvas.closest('[data-chart]')?.getAttribute('data-chart');
            const key = `${chart}:${this.canvas.matches('.u-curves, .xy-canvas') ? 'curves' : this.canvas.matches('.u-marks') ? 'marks' : 'axes'}`;
            clears[key] = (clears[key] ?? 0) + 1;
            return clear.apply(this, args);
          };
        });
        await p.goto(`${server.url}dist/`, { waitUntil: 'load' });
        await p.waitForSelector('[data-chart="nyquist"][data-view]', { timeout: 20000 });
        await p.waitForTimeout(1500);
        const frame = () => p.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
        await p.evaluate(() => { for (const k of Object.keys(window.clears)) delete window.clears[k]; });
        await p.focus('input[type="range"][data-key="A"]');
        for (let k = 0; k < 8; k++) {
          await p.keyboard.press('ArrowRight');
          await frame();
        }
        const clears = await p.evaluate(() => ({ ...window.clears }));
        console.log(`       clears over 8 frames: ${Object.entries(clears).map(([k, n]) => `${k} ${n}`).join(', ')}`);
        for (const chart of ['bode-phase', 'nyquist']) {
          const [curves, axes] = [clears[`${chart}:curves`] ?? 0, clears[`${chart}:axes`] ?? 0];
          assert(curves >= 8 && axes < curves, `${chart}: curves painted ${curves} times, axes ${axes}: the frames were not layered`);
        }
        // The worker's figures (the time marks) are in; then each plot's layers, flattened.
        await p.waitForTimeout(1500);
        const picture = () => p.evaluate(() => {
          const plots = {};
          for (const canvas of document.querySelectorAll('[data-chart] canvas')) {
            const name = canvas.closest('[data-chart]').getAttribute('data-chart');
            (plots[name] ??= []).push(canvas);
          }
          return Object.fromEntries(Object.entries(plots).map(([name, layers]) => {
            const out = document.createElement('canvas');
            [out.width, out.height] = [layers[0].width, layers[0].height];
            const ctx = out.getContext('2d');
            layers.forEach((l) => ctx.drawImage(l, 0, 0));
            return [name, { size: `${out.width}×${out.height}`, rgba: Array.from(ctx.getImageData(0, 0, out.width, out.height).data) }];
          }));
        });
        const layered = await picture();
        await p.screenshot({ path: join(artifacts, `plots-layered-${width}-${colorScheme}.png`) });
        await p.setViewportSize({ width: width + 24, height });
        await frame();
        await p.waitForTimeout(300);
        await p.setViewportSize({ width, height });
        await frame();
        await p.waitForTimeout(500);
        const full = await picture();
        await p.screenshot({ path: join(artifacts, `plots-full-${width}-${colorScheme}.png`) });
        for (const [name, a] of Object.entries(layered)) {
          const b = full[name];
          assert(b && b.size === a.size, `${name}: ${a.size} layered, ${b?.size} after the full redraw`);
          let [differing, largest, painted] = [0, 0, 0];
          for (let i = 0; i < a.rgba.length; i += 4) {
            if (a.rgba[i + 3] > 0) painted += 1;
            let d = 0;
            for (let k = 0; k < 4; k++) d = Math.max(d, Math.abs(a.rgba[i + k] - b.rgba[i + k]));
            if (d > 8) differing += 1;
            largest = Math.max(largest, d);
          }
          assert(painted > 1000, `${name}: ${painted} painted pixels`);
          assert(differing === 0, `${name}: ${differing} of ${painted} painted pixels differ from the full redraw (largest ${largest})`);
        }
        await context.close();
      });
    }
  }

  await check('no console or page error', async () => {
    assert(problems.length === 0, problems.join('\n'));
  });

  // www/src/plots/linePath.ts leaves out the vertices within 0.25 px of the line drawn past
  // them: against uPlot's own path (a vertex per sample) the curves must paint the same pixels
  // (an edge pixel's coverage may move by a quarter of a pixel's worth) with far fewer vertices.
  await check('the curves drawn with fewer vertices paint what uPlot\'s own path paints; the marks layer paints only new marks', async () => {
    const out = await mkdtemp(join(tmpdir(), 'servodyn-linepath-'));
    try {
      await build({ configFile: false, root: join(root, 'tests', 'e2e', 'linePath'), base: './', logLevel: 'warn', build: { outDir: out, emptyOutDir: true, target: 'es2022' } });
      const pageServer = await serve(out);
      try {
        const page = await (await browser.newContext({ viewport: { width: 800, height: 600 } })).newPage();
        await page.goto(`${pageServer.url}index.html`);
        await page.waitForFunction(() => typeof window.compareLinePath === 'function');
        // Coverage differences above 96 of 255 (more than a third of a pixel's ink).
        for (const r of await page.evaluate(() => window.compareLinePath(96))) {
          console.log(`       ${r.name}: ${r.vertices} vertices (uPlot ${r.ownVertices}), ${r.differing} of ${r.painted} painted pixels differ by more than 96/255, largest ${r.largest}`);
          assert(r.painted > 300, `${r.name}: uPlot's own path painted ${r.painted} pixels`);
          assert(r.differing <= 0.01 * r.painted, `${r.name}: ${r.differing} of ${r.painted} pixels differ`);
          assert(r.vertices <= 0.6 * r.ownVertices, `${r.name}: ${r.vertices} vertices against uPlot's ${r.ownVertices}`);
        }
        await page.context().close();
        // The layered chart (axes on uPlot's canvas, curves on the layer above) against uPlot
        // drawing the same curves on its own canvas, at pixel ratios 1 and 2 (an odd line width
        // in device pixels is shifted by half a pixel): the same picture, but for the rounding of
        // compositing in two steps where a curve's edge crosses a translucent grid line (a few
        // levels of 255).
        for (const deviceScaleFactor of [1, 2]) {
          const layered = await (await browser.newContext({ viewport: { width: 800, height: 600 }, deviceScaleFactor })).newPage();
          await layered.goto(`${pageServer.url}index.html`);
          await layered.waitForFunction(() => typeof window.compareLayers === 'function');
          for (const r of await layered.evaluate(() => window.compareLayers(8))) {
            console.log(`       layered ${r.name} at ×${deviceScaleFactor}: ${r.differing} of ${r.painted} painted pixels differ by more than 8/255, largest ${r.largest}`);
            assert(r.painted > 2000, `${r.name}: ${r.painted} painted pixels`);
            assert(r.differing === 0, `${r.name} at ×${deviceScaleFactor}: ${r.differing} pixels differ (largest ${r.largest})`);
          }
          await layered.context().close();
        }
        // The marks layer paints its marks once for each new set of marks, new scales or a new
        // reading of the data they depend on, and not again for a frame that changes none of these.
        const marks = await (await browser.newContext({ viewport: { width: 800, height: 600 } })).newPage();
        await marks.goto(`${pageServer.url}index.html`);
        await marks.waitForFunction(() => typeof window.marksPaints === 'function');
        const steps = await marks.evaluate(() => window.marksPaints());
        console.log(`       marks layer: ${steps.map((s) => `${s.step} → ${s.paints}${s.shown ? '' : ' (empty)'}`).join('; ')}`);
        const expected = [1, 1, 2, 3, 3, 4, 4];
        assert(steps.map((s) => s.paints).join() === expected.join(), `marks painted ${steps.map((s) => s.paints).join()} times after each step, expected ${expected.join()}`);
        assert(steps.slice(0, -1).every((s) => s.shown) && !steps[steps.length - 1].shown, `marks shown: ${steps.map((s) => s.shown).join()}`);
        await marks.context().close();
      } finally {
        await pageServer.close();
      }
    } finally {
      await rm(out, { recursive: true, force: true });
    }
  });
} finally {
  await browser.close();
  await server.close();
}
finish('plots');
