// End-to-end test of the front panel's layout (issue 11) on the built site in headless Chromium:
// - at 1366×768 and 1920×1080 the document does not scroll, and the parameter sliders, the plot
//   areas of the time response (z, ż, z̈), the Bode plot, the Nyquist plot, the root plane and
//   the key figures lie inside the first viewport at a non-trivial size, also while a slider is
//   dragged and while a drawer is open;
// - at 768×1024 and 390×844 (touch) nothing overflows horizontally, sliders and buttons are at
//   least 44 px tall, the key figures stay on screen while a slider is moved, plots keep a
//   readable size, drawers cover the width;
// - the arrangement (order, collapsed and maximised views, the open drawer, the time marks)
//   survives a reload and a link; a view dragged onto another swaps with it; the committed v1
//   link opens with the default arrangement;
// - the stacked time plots share one cursor; the time marks carry the core's figures;
// - the whole panel exports as one PNG and as SVG.
// Screenshots of every size in light and dark go to a fresh temporary directory, printed at the
// end: look at them. Every other language the page's switch offers (Romanian) is opened by link
// and checked the same way (one screen on desktops, no overflow on tablet and phone). Prints `layout: N passed, M failed`.
import { mkdtemp, readFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

import { launch } from '../../scripts/browser.mjs';
import { serve } from '../../scripts/serve.mjs';
import { assert, check, finish, root, watch } from './harness.mjs';

const DESKTOPS = [{ width: 1366, height: 768 }, { width: 1920, height: 1080 }];
const TOUCH = [{ width: 768, height: 1024 }, { width: 390, height: 844 }];
const THEMES = ['light', 'dark'];
/** Smallest plot area counted as readable on the one-screen layout (CSS px). */
const MIN_PLOT = { width: 300, height: 60 };
/** … beside a wide drawer (measured data, exercise authoring: half the width). */
const MIN_PLOT_WIDE_DRAWER = { width: 200, height: 60 };
/** Smallest touch target (CSS px), WCAG 2.5.5. */
const TOUCH_TARGET = 44;
/** The plot areas of the four views: uPlot's `.u-over`, the x–y plots' canvas. */
const PLOT_AREAS = {
  time: '#view-time .u-over',
  bode: '#view-bode .u-over',
  nyquist: '#view-nyquist canvas.xy-canvas',
  roots: '#view-roots canvas.xy-canvas',
};

const shots = await mkdtemp(join(tmpdir(), 'servodyn-layout-'));
const server = await serve(join(root, 'www'));
const browser = await launch();
const problems = [];
const app = `${server.url}dist/index.html`;

/** A fresh context (no autosave) and page at `viewport`, loaded at `url`, figures on screen. */
async function open(viewport, { theme = 'light', url = app, touch = false, label = '' } = {}) {
  const context = await browser.newContext({ viewport, colorScheme: theme, acceptDownloads: true, ...(touch ? { hasTouch: true, isMobile: true } : {}) });
  const page = watch(await context.newPage(), problems, { label: label || `${viewport.width}×${viewport.height} ${theme}` });
  await page.goto(url);
  await ready(page);
  return { context, page };
}

/** Wait until the figures are numbers and the layout has settled. */
async function ready(page) {
  await page.waitForFunction(() => /\d/.test(document.querySelector('#key-figures [data-key="critical_frequency"] .value')?.textContent ?? ''), null, { timeout: 20000 });
  await settle(page);
}

/** Two animation frames and a little time: the plots have followed a change of layout. */
async function settle(page) {
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  await page.waitForTimeout(300);
}

/** Rectangles of every element matching `selector` that is drawn. */
const rects = (page, selector) => page.$$eval(selector, (els) => els.filter((e) => e.getClientRects().length > 0).map((e) => {
  const r = e.getBoundingClientRect();
  return { left: r.left, top: r.top, right: r.right, bottom: r.bottom, width: r.width, height: r.height };
}));

const inside = (r, v) => r.left >= -0.5 && r.top >= -0.5 && r.right <= v.width + 0.5 && r.bottom <= v.height + 0.5;
const fmt = (r) => `${Math.round(r.width)}×${Math.round(r.height)} at (${Math.round(r.left)}, ${Math.round(r.top)})`;

/** Every named view's plot areas lie inside the viewport `v` with at least MIN_PLOT. */
async function plotsOnScreen(page, v, views = Object.keys(PLOT_AREAS), min = MIN_PLOT) {
  for (const view of views) {
    const areas = await rects(page, PLOT_AREAS[view]);
    assert(areas.length > 0, `${view}: no plot area drawn`);
    for (const r of areas) {
      assert(inside(r, v), `${view}: plot area ${fmt(r)} is not inside the ${v.width}×${v.height} viewport`);
      assert(r.width >= min.width && r.height >= min.height, `${view}: plot area ${fmt(r)} is smaller than ${min.width}×${min.height}`);
    }
  }
}

/** The key figures (t_r, overshoot, a_max, ν_r, ν_c, margins) are inside `v` and are numbers. */
async function figuresOnScreen(page, v) {
  for (const key of ['response_time', 'overshoot', 'max_acceleration', 'resonance_frequency', 'critical_frequency', 'gain_margin', 'phase_margin']) {
    const [r] = await rects(page, `#key-figures [data-key="${key}"]`);
    assert(r && inside(r, v), `key figure ${key} is not inside the viewport (${r ? fmt(r) : 'not drawn'})`);
    const text = await page.locator(`#key-figures [data-key="${key}"] .value`).innerText();
    assert(/\d|∞/.test(text), `key figure ${key} reads "${text}"`);
  }
}

/** At least `n` parameter sliders lie wholly inside `v`, the first one among them. */
async function slidersOnScreen(page, v, n) {
  const sliders = await rects(page, '.slider input[type="range"]');
  const shown = sliders.filter((r) => inside(r, v));
  assert(sliders.length > 0 && inside(sliders[0], v), 'the first parameter slider is not on screen');
  assert(shown.length >= Math.min(n, sliders.length), `${shown.length} of ${sliders.length} sliders on screen (want ≥ ${n})`);
}

/** The page's languages other than English (the options of its `#lang` switch; none without one). */
const otherLanguages = (page) => page.$$eval('#lang option', (os) => os.map((o) => o.value).filter((l) => l !== 'en'));

/** The instrument's address opening in `lang` (the language is part of the state). */
const inLanguage = (lang) => `${app}#v1=${Buffer.from(JSON.stringify({ lang })).toString('base64url')}`;

/** The one-screen checks of a desktop page: no scrolling, every named view, figure and slider on screen. */
async function oneScreen(page, v, name) {
  await check(`${name}: the document does not scroll`, async () => {
    const s = await page.evaluate(() => ({ h: document.documentElement.scrollHeight, w: document.documentElement.scrollWidth }));
    assert(s.h <= v.height && s.w <= v.width, `document ${s.w}×${s.h} in a ${v.width}×${v.height} viewport`);
  });
  await check(`${name}: time, Bode, Nyquist and root plane plot areas, the key figures and the sliders are in the first viewport`, async () => {
    await plotsOnScreen(page, v);
    await figuresOnScreen(page, v);
    await slidersOnScreen(page, v, 6);
  });
}

/** Nothing of a tablet or phone page reaches past the right edge. */
async function noOverflow(page, name) {
  await check(`${name}: nothing overflows horizontally`, async () => {
    const out = await page.evaluate(() => {
      const width = document.documentElement.clientWidth;
      const wide = [...document.querySelectorAll('body *')].filter((e) => {
        if (e.getClientRects().length === 0) return false;
        const r = e.getBoundingClientRect();
        return r.width > 0 && r.right > width + 1;
      }).map((e) => `${e.tagName.toLowerCase()}${e.id ? `#${e.id}` : ''}.${[...e.classList].join('.')} right ${Math.round(e.getBoundingClientRect().right)}`);
      return { scroll: document.documentElement.scrollWidth, width, wide: wide.slice(0, 8) };
    });
    assert(out.scroll <= out.width && out.wide.length === 0, `document ${out.scroll} px wide in ${out.width} px; past the edge: ${out.wide.join(', ')}`);
  });
}

/** The same screen in each other language the page offers: `checks`, then a screenshot. */
async function inOtherLanguages(page, v, theme, name, checks, touch = false) {
  for (const lang of await otherLanguages(page)) {
    const other = await open(v, { theme, url: inLanguage(lang), touch, label: `${name} ${lang}` });
    await checks(other.page, `${name} ${lang}`);
    await other.page.screenshot({ path: join(shots, `${name}-${lang}.png`), fullPage: true });
    await other.context.close();
  }
}

try {
  for (const v of DESKTOPS) {
    for (const theme of THEMES) {
      const name = `${v.width}x${v.height}-${theme}`;
      const { context, page } = await open(v, { theme });
      await oneScreen(page, v, name);
      if (theme === 'light') {
        await check(`${name}: everything stays on screen while a slider is dragged, and the figures follow`, async () => {
          const before = await page.locator('#key-figures [data-key="critical_frequency"] .value').innerText();
          const [r] = await rects(page, '#p-A');
          await page.mouse.move(r.left + r.width * 0.3, r.top + r.height / 2);
          await page.mouse.down();
          for (let k = 1; k <= 12; k++) {
            await page.mouse.move(r.left + r.width * (0.3 + 0.04 * k), r.top + r.height / 2);
            await page.evaluate(() => new Promise((res) => requestAnimationFrame(res)));
          }
          // Still holding the slider: every view, figure and the slider itself on screen.
          await plotsOnScreen(page, v);
          await figuresOnScreen(page, v);
          await slidersOnScreen(page, v, 6);
          await page.mouse.up();
          await page.waitForFunction((old) => document.querySelector('#key-figures [data-key="critical_frequency"] .value')?.textContent !== old, before, { timeout: 10000 });
        });
        await check(`${name}: with a drawer open the plots stay in sight`, async () => {
          // The wide drawers (their own plots and tables) leave narrower plots, still readable.
          for (const [key, min] of [['sweep', MIN_PLOT], ['figures', MIN_PLOT], ['optimise', MIN_PLOT], ['measured', MIN_PLOT_WIDE_DRAWER], ['exercise', MIN_PLOT_WIDE_DRAWER]]) {
            await page.click(`#drawer-tab-${key}`);
            await settle(page);
            const [d] = await rects(page, '#drawer');
            assert(d && inside(d, v), `drawer ${key} is not on screen`);
            await plotsOnScreen(page, v, Object.keys(PLOT_AREAS), min);
            await figuresOnScreen(page, v);
            const s = await page.evaluate(() => document.documentElement.scrollHeight);
            assert(s <= v.height, `the page scrolls with the ${key} drawer open (${s} px)`);
          }
          await page.screenshot({ path: join(shots, `${name}-drawer-exercise.png`) });
          await page.click('#drawer-close');
          assert((await rects(page, '#drawer')).length === 0, 'the drawer did not close');
        });
      }
      await page.screenshot({ path: join(shots, `${name}-en.png`) });
      await inOtherLanguages(page, v, theme, name, (p, n) => oneScreen(p, v, n));
      await context.close();
    }
  }

  for (const v of TOUCH) {
    for (const theme of THEMES) {
      const name = `${v.width}x${v.height}-${theme}`;
      const { context, page } = await open(v, { theme, touch: true });
      await noOverflow(page, name);
      await check(`${name}: sliders, number fields and buttons are touch targets of ≥ ${TOUCH_TARGET} px`, async () => {
        const small = await page.$$eval('.instrument input[type="range"], .instrument input[type="number"], .instrument button, .drawer-tab', (els, min) => els
          .filter((e) => e.getClientRects().length > 0 && !e.closest('[hidden]'))
          .filter((e) => e.getBoundingClientRect().height < min - 0.5)
          .map((e) => `${e.tagName.toLowerCase()}#${e.id} ${Math.round(e.getBoundingClientRect().height)} px`), TOUCH_TARGET);
        assert(small.length === 0, `too small: ${small.slice(0, 8).join(', ')}`);
      });
      await check(`${name}: the views stack and their plots are readable`, async () => {
        for (const view of Object.keys(PLOT_AREAS)) {
          for (const r of await rects(page, PLOT_AREAS[view])) {
            assert(r.left >= 0 && r.right <= v.width + 0.5, `${view}: plot area ${fmt(r)} is cut off`);
            assert(r.width >= v.width * 0.6 && r.height >= 100, `${view}: plot area ${fmt(r)} is too small to read`);
          }
        }
      });
      if (theme === 'light') {
        await check(`${name}: the key figures stay on screen while a slider is moved`, async () => {
          await page.locator('#p-m').scrollIntoViewIfNeeded();
          const before = await page.locator('#key-figures [data-key="critical_frequency"] .value').innerText();
          const [r] = await rects(page, '#p-m');
          assert(r && inside(r, v), `the slider is not on screen (${r ? fmt(r) : 'not drawn'})`);
          await page.mouse.move(r.left + 8, r.top + r.height / 2);
          await page.mouse.down();
          await page.mouse.move(r.left + r.width * 0.6, r.top + r.height / 2, { steps: 6 });
          await figuresOnScreen(page, v);
          await page.mouse.up();
          await page.waitForFunction((old) => document.querySelector('#key-figures [data-key="critical_frequency"] .value')?.textContent !== old, before, { timeout: 10000 });
          const [after] = await rects(page, '#p-m');
          const strip = (await rects(page, '#key-figures'))[0];
          assert(strip && after.bottom <= strip.top + 0.5, `the key figures ${fmt(strip)} cover the slider ${fmt(after)}`);
        });
        await check(`${name}: a drawer covers the width and closes again`, async () => {
          await page.click('#drawer-tab-sweep');
          await settle(page);
          const [d] = await rects(page, '#drawer');
          assert(d && Math.abs(d.width - v.width) <= 1 && d.left <= 0.5, `drawer ${d ? fmt(d) : 'not drawn'} in a ${v.width} px viewport`);
          await page.screenshot({ path: join(shots, `${name}-drawer-sweep.png`) });
          await page.click('#drawer-close');
          assert((await rects(page, '#drawer')).length === 0, 'the drawer did not close');
        });
      }
      await page.screenshot({ path: join(shots, `${name}-en.png`), fullPage: true });
      await inOtherLanguages(page, v, theme, name, (p, n) => noOverflow(p, n), true);
      await context.close();
    }
  }

  const desk = DESKTOPS[0];
  await check('the arrangement survives a reload and a link', async () => {
    const { context, page } = await open(desk, { label: 'arrangement' });
    await page.click('#view-roots-earlier');
    await page.click('#view-nyquist-collapse');
    await page.click('#drawer-tab-sweep');
    await page.uncheck('#time-marks');
    await settle(page);
    const arrangement = (p = page) => p.evaluate(() => ({
      grid: [...document.querySelectorAll('#plot-grid > .view')].map((e) => e.id),
      shelf: [...document.querySelectorAll('#view-shelf > .view')].map((e) => e.id),
      drawer: document.querySelector('#drawer')?.hidden ? null : document.querySelector('#drawer-title')?.textContent,
      marks: document.querySelector('#time-marks')?.checked,
    }));
    const want = { grid: ['view-time', 'view-bode', 'view-roots'], shelf: ['view-nyquist'], drawer: 'Sweeps & influence', marks: false };
    const same = (got, where) => assert(JSON.stringify(got) === JSON.stringify(want), `${where}: ${JSON.stringify(got)}, want ${JSON.stringify(want)}`);
    same(await arrangement(), 'after the clicks');
    await plotsOnScreen(page, desk, ['time', 'bode', 'roots']);
    await page.waitForFunction(() => location.hash.length > 10);
    await page.waitForTimeout(700); // the autosave's debounce
    await page.reload();
    await ready(page);
    same(await arrangement(), 'after a reload');
    const link = page.url();
    await context.close();
    const other = await open(desk, { url: link, label: 'arrangement link' });
    same(await arrangement(other.page), 'from the link');
    await other.context.close();
  });

  await check('the figures drawer builds its definitions when first opened, and from a link', async () => {
    const { context, page } = await open(desk, { label: 'figures drawer' });
    const content = (p = page) => p.evaluate(() => ({
      forms: document.querySelectorAll('#view-figures .definitions').length,
      menu: document.querySelector('#def-tr')?.checkVisibility() ?? false,
      rows: [...document.querySelectorAll('#view-figures table.fig-table td.value')].filter((td) => /\d/.test(td.textContent ?? '')).length,
    }));
    const closed = await content();
    assert(closed.forms === 0, `the closed drawer already holds ${closed.forms} definitions form(s)`);
    await page.click('#drawer-tab-figures');
    const opened = await content();
    assert(opened.forms === 1 && opened.menu && opened.rows > 5, `opened: ${JSON.stringify(opened)}`);
    // The views menu re-adds the drawer (open again, as the state asks) around the same
    // content: still one form.
    await page.click('#views-menu summary');
    await page.uncheck('#view-figures-on');
    await page.check('#view-figures-on');
    await page.click('#views-menu summary');
    const again = await content();
    assert(again.forms === 1 && again.menu, `after the views menu: ${JSON.stringify(again)}`);
    await page.waitForFunction(() => location.hash.length > 10);
    await page.waitForTimeout(700); // the link's and the autosave's debounce
    const link = page.url();
    await context.close();
    const other = await open(desk, { url: link, label: 'figures drawer link' });
    const linked = await content(other.page);
    assert(linked.forms === 1 && linked.menu && linked.rows > 5, `from the link: ${JSON.stringify(linked)}`);
    await other.context.close();
  });

  await check('dragging a view by its title bar onto another swaps their places', async () => {
    const { context, page } = await open(desk, { label: 'drag' });
    await page.dragAndDrop('#view-roots .view-head h2', '#view-time');
    await settle(page);
    const order = await page.$$eval('#plot-grid > .view', (els) => els.map((e) => e.id));
    assert(JSON.stringify(order) === JSON.stringify(['view-roots', 'view-bode', 'view-nyquist', 'view-time']), `grid order ${order.join(', ')}`);
    await plotsOnScreen(page, desk);
    await context.close();
  });

  await check('a view maximises to the whole plot area and restores', async () => {
    const { context, page } = await open(desk, { label: 'maximise' });
    const [grid] = await rects(page, '#plot-grid');
    await page.click('#view-bode-maximise');
    await settle(page);
    const areas = await rects(page, PLOT_AREAS.bode);
    assert((await rects(page, '#plot-grid > .view')).length === 1, 'other views still in the grid');
    assert(areas.every((r) => r.width >= 0.85 * grid.width && inside(r, desk)), `maximised Bode plot areas ${areas.map(fmt).join(', ')} in a grid ${fmt(grid)}`);
    assert(areas.reduce((h, r) => h + r.height, 0) >= 0.6 * grid.height, 'the maximised plots do not fill the height');
    await page.screenshot({ path: join(shots, 'maximised-bode.png') });
    await page.click('#view-bode-maximise');
    await settle(page);
    assert((await rects(page, '#plot-grid > .view')).length === 4, 'the four views did not come back');
    await context.close();
  });

  await check('the committed v1 link opens with the default arrangement', async () => {
    const hash = (await readFile(join(root, 'tests/e2e/fixtures/v1-link.txt'), 'utf8')).trim();
    const { context, page } = await open(desk, { url: `${app}${hash}`, label: 'v1 link' });
    const got = await page.evaluate(() => ({
      grid: [...document.querySelectorAll('#plot-grid > .view')].map((e) => e.id),
      shelf: document.querySelectorAll('#view-shelf > .view').length,
      drawer: !document.querySelector('#drawer')?.hidden,
      marks: document.querySelector('#time-marks')?.checked,
    }));
    // The link's views are time, Bode and the figures; nothing collapsed, no drawer, marks on.
    assert(JSON.stringify(got) === JSON.stringify({ grid: ['view-time', 'view-bode'], shelf: 0, drawer: false, marks: true }), JSON.stringify(got));
    await context.close();
  });

  const { context, page } = await open(desk, { label: 'plots' });
  await check('the stacked z, ż, z̈ plots share one cursor', async () => {
    const [r] = await rects(page, '[data-chart="displacement"] .u-over');
    await page.mouse.move(r.left + r.width * 0.4, r.top + r.height / 2);
    await page.waitForTimeout(100);
    const cursors = await page.$$eval('#view-time .u-cursor-x', (els) => els.map((e) => e.getBoundingClientRect().left));
    assert(cursors.length === 3, `${cursors.length} cursors`);
    assert(cursors.every((x) => Math.abs(x - (r.left + r.width * 0.4)) < 2), `cursor lines at ${cursors.map(Math.round).join(', ')}, pointer at ${Math.round(r.left + r.width * 0.4)}`);
    const legends = await page.$$eval('#view-time .u-legend', (els) => els.map((e) => e.textContent));
    assert(legends.every((t) => /\d/.test(t)), `legends without values: ${legends.join(' | ')}`);
  });
  await check('the time marks carry the core\'s figures and can be switched off', async () => {
    // Open-loop pneumatic motor: the velocity is the characteristic the figures are read from.
    const marks = JSON.parse((await page.getAttribute('[data-chart="velocity"]', 'data-marks')) ?? 'null');
    const tr = Number((await page.locator('#key-figures [data-key="response_time"] .value').innerText()).replace('−', '-').split(' ')[0]);
    assert(marks && Math.abs(marks.response_time - tr) <= 1e-3 * tr, `marked t_r ${marks?.response_time}, figure t_r ${tr}`);
    assert(marks.settling_time > 0 && marks.peak_time > 0 && marks.overshoot > 0, JSON.stringify(marks));
    // The marks are painted in the next animation frame, on their layer (canvas.u-marks).
    const pixels = () => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(() => r(document.querySelector('[data-chart="velocity"] canvas.u-marks').toDataURL())))));
    const on = await pixels();
    await page.uncheck('#time-marks');
    assert((await page.getAttribute('[data-chart="velocity"]', 'data-marks')) === null, 'marks still listed');
    assert((await pixels()) !== on, 'the plot did not change without its marks');
    await page.check('#time-marks');
    assert((await pixels()) === on, 'the marks did not come back as they were');
  });
  await check('the whole panel exports as one PNG and as SVG', async () => {
    const [grid] = await rects(page, '#plot-grid');
    await page.click('#export-panel > summary');
    const [png] = await Promise.all([page.waitForEvent('download'), page.click('#export-panel-png')]);
    const bytes = await readFile(await png.path());
    assert(bytes.subarray(1, 4).toString() === 'PNG', 'not a PNG');
    const [w, h] = [bytes.readUInt32BE(16), bytes.readUInt32BE(20)];
    assert(w >= grid.width && h >= grid.height, `PNG ${w}×${h} smaller than the grid ${fmt(grid)}`);
    await page.click('#export-panel > summary');
    const [svg] = await Promise.all([page.waitForEvent('download'), page.click('#export-panel-svg')]);
    const text = await readFile(await svg.path(), 'utf8');
    const images = (text.match(/<image /g) ?? []).length;
    assert(text.startsWith('<svg') && images === 7, `SVG with ${images} plot images (want 7: z, ż, z̈, |G|, ∠G, Nyquist, root plane)`);
    for (const label of ['Time', 'Bode', 'Nyquist', 'Root plane', 't_r', 'ν_c']) assert(text.includes(`>${label}`), `SVG without "${label}"`);
  });
  await context.close();

  await check('no console error, page error or failed request', async () => {
    assert(problems.length === 0, problems.join('\n'));
  });
} finally {
  await browser.close();
  await server.close();
}
console.log(`layout screenshots in ${shots}`);
finish('layout');
