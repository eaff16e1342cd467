// End-to-end test of the platform layer in headless Chromium: the state in the URL (round trip
// through a reload, Back/Forward), the autosave, project files (a corrupt one is rejected with a
// message and the work kept), tampered links, offline use through the service worker and its
// update notice, the single-file build from file://, and the custom element and the embed page
// inside a page of another origin with a strict CSP. The panel's own controls are not touched:
// states go in through project files and links and come out through "Export project", so the
// test holds whatever the panel looks like. Prints `platform: N passed, M failed`.
import { cp, mkdtemp, readFile, rm, writeFile, appendFile } from 'node:fs/promises';
import { mkdir } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { isDeepStrictEqual } from 'node:util';
import { pathToFileURL } from 'node:url';

import { launch } from '../../scripts/browser.mjs';
import { artifacts, assert, check, finish, noProblems, root, watch } from './harness.mjs';
import { serve } from '../../scripts/serve.mjs';


function assertEqual(actual, expected, what) {
  if (!isDeepStrictEqual(actual, expected)) {
    throw new Error(`${what}:\n  got      ${JSON.stringify(actual)}\n  expected ${JSON.stringify(expected)}`);
  }
}

/** Wait until a plot canvas under `scope` (CSS, pierces shadow roots) has painted pixels. */
async function drawn(target, scope = '#app') {
  await target.waitForFunction(
    (sel) => {
      const find = (node) => {
        for (const c of node.querySelectorAll('canvas')) {
          const data = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
          for (let i = 3; i < data.length; i += 4) if (data[i] > 0) return true;
        }
        for (const n of node.querySelectorAll('*')) if (n.shadowRoot && find(n.shadowRoot)) return true;
        return false;
      };
      const host = document.querySelector(sel);
      return host ? find(host.shadowRoot ?? host) : false;
    },
    scope,
    { timeout: 20000 },
  );
}

/** The panel's state, read back through the "Export project" button (a download). */
async function exportState(page) {
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#export-project')]);
  const file = JSON.parse(await readFile(await download.path(), 'utf8'));
  assert(file.servodyn === 'project' && file.schema === 1, `export is not a schema-1 project: ${JSON.stringify(file).slice(0, 80)}`);
  return file.state;
}

/** Open a project file with the given text through "Import project". */
async function importText(page, name, text) {
  await page.setInputFiles('#import-file', { name, mimeType: 'application/json', buffer: Buffer.from(text) });
}
const project = (state) => JSON.stringify({ servodyn: 'project', schema: 1, saved: new Date().toISOString(), state });

/** The fields carried by the page's URL fragment `#v1=<base64url JSON>`. */
async function fragmentFields(page) {
  const hash = await page.evaluate(() => location.hash);
  const match = /^#v1=([A-Za-z0-9_-]*)$/.exec(hash);
  assert(match, `the URL fragment is not #v1=…: ${hash}`);
  return JSON.parse(Buffer.from(match[1], 'base64url').toString('utf8'));
}
const fragmentOf = (fields) => `v1=${Buffer.from(JSON.stringify(fields)).toString('base64url')}`;

/** Wait until the URL fragment carries exactly `fields` (in any key order). */
async function waitForFragment(page, fields) {
  const deadline = Date.now() + 5000;
  for (;;) {
    const got = await fragmentFields(page).catch(() => null);
    if (isDeepStrictEqual(got, fields)) return;
    if (Date.now() > deadline) {
      throw new Error(`URL fragment carries ${JSON.stringify(got)}, expected ${JSON.stringify(fields)}`);
    }
    await page.waitForTimeout(50);
  }
}

/** Text of the error notices, and whether anything but text nodes sits inside the messages. */
async function errorNotice(page) {
  const box = page.locator('.notice-error').last();
  await box.waitFor({ state: 'visible', timeout: 5000 });
  const text = await box.locator('.notice-text').innerText();
  const elements = await box.locator('.notice-text *').count();
  return { text, elements };
}

await mkdir(artifacts, { recursive: true });
// A copy of the build, so the update test can change its sw.js without touching www/dist.
const site = await mkdtemp(join(tmpdir(), 'servodyn-site-'));
await cp(join(root, 'www', 'dist'), join(site, 'dist'), { recursive: true });
const server = await serve(site);
const app = `${server.url}dist/`;
const browser = await launch();
const problems = [];
try {
  // ── the state in the URL, the autosave and project files ─────────────────────────────────
  const context = await browser.newContext({ viewport: { width: 1280, height: 1000 } });
  const page = watch(await context.newPage(), problems, { label: 'index' });
  let defaults, stateA, stateB;
  const fieldsA = {};

  let opening;
  await check('the page opens and its URL carries its state (#v1=…)', async () => {
    await page.goto(app, { waitUntil: 'load' });
    await drawn(page);
    defaults = await exportState(page);
    opening = await fragmentFields(page);
  });

  await check('the first figures do not wait for the worker: with its messages held back they are numbers at the mark', async () => {
    const held = await browser.newContext({ viewport: { width: 1280, height: 900 } });
    // Messages to any Web Worker are dropped, so nothing the worker would compute can arrive.
    await held.addInitScript(() => { Worker.prototype.postMessage = function () {}; });
    const p = await held.newPage();
    await p.goto(app, { waitUntil: 'load' });
    await p.waitForFunction(() => performance.getEntriesByName('servodyn:first-figures').length > 0, null, { timeout: 20000 });
    const values = await p.$$eval('#key-figures .key-figure:not(.alarm):not([hidden]) .value', (els) => els.map((e) => e.textContent ?? ''));
    assert(values.length >= 3 && values.every((v) => /\d/.test(v)), `key figures at the mark: ${JSON.stringify(values)}`);
    await held.close();
  });

  await check('the first script warms the core up on the default design while the page\'s scripts are late, and the page takes that core', async () => {
    const late = await browser.newContext({ viewport: { width: 1280, height: 900 } });
    // The panel's code arrives 600 ms late: the module is compiled long before it is taken.
    await late.route(/\/assets\/panel-[^/]*\.js$/, async (route) => {
      await new Promise((resolve) => setTimeout(resolve, 600));
      await route.continue();
    });
    const p = watch(await late.newPage(), problems, { label: 'late scripts' });
    await p.goto(app, { waitUntil: 'load' });
    await p.waitForFunction(() => performance.getEntriesByName('servodyn:first-figures').length > 0, null, { timeout: 20000 });
    const at = await p.evaluate(() => ({
      warmed: performance.getEntriesByName('servodyn:core-warmed')[0]?.startTime ?? null,
      ready: performance.getEntriesByName('servodyn:core-ready')[0]?.startTime ?? null,
      figures: performance.getEntriesByName('servodyn:first-figures')[0]?.startTime ?? null,
    }));
    assert(at.warmed !== null && at.ready !== null && at.warmed <= at.ready && at.ready < at.figures, `marks (ms): ${JSON.stringify(at)}`);
    const keyFigures = (q) => q.$$eval('#key-figures .key-figure:not(.alarm):not([hidden]) .value', (els) => els.map((e) => e.textContent ?? ''));
    const values = await keyFigures(p);
    assert(values.length >= 3 && values.every((v) => /\d/.test(v)), `key figures: ${JSON.stringify(values)}`);
    // The first frame asked the warm-up's two requests (the frame, its figures) and took their
    // answers; they are what a page without the warm-up computes for itself.
    const taken = await p.evaluate(() => performance.getEntriesByName('servodyn:warm-frame-taken').length);
    assert(taken === 2, `the first frame took ${taken} of the warm-up's 2 answers`);
    const own = await late.newPage();
    // No early start: boot.ts leaves the module to the page's scripts.
    await own.addInitScript(() => { globalThis.servodynEarlyCore = null; });
    await own.goto(app, { waitUntil: 'load' });
    await own.waitForFunction(() => performance.getEntriesByName('servodyn:first-figures').length > 0, null, { timeout: 20000 });
    const computed = await keyFigures(own);
    const none = await own.evaluate(() => performance.getEntriesByName('servodyn:warm-frame-taken').length + performance.getEntriesByName('servodyn:core-warmed').length);
    assert(none === 0, 'a page without the early start took a warm-up answer');
    assert(JSON.stringify(computed) === JSON.stringify(values), `key figures computed ${JSON.stringify(computed)}, taken from the warm-up ${JSON.stringify(values)}`);
    // Another design (a link) asks other requests: nothing is taken, its figures are its own.
    const linked = await late.newPage();
    await linked.goto(`${app}#${fragmentOf({ controller: { law: 'p', gains: { K_P: 400 }, damper: 0, lossFlow: 0 }, loop: 'closed' })}`, { waitUntil: 'load' });
    await linked.waitForFunction(() => performance.getEntriesByName('servodyn:first-figures').length > 0, null, { timeout: 20000 });
    const linkedTaken = await linked.evaluate(() => performance.getEntriesByName('servodyn:warm-frame-taken').length);
    const linkedValues = await keyFigures(linked);
    assert(linkedTaken === 0 && JSON.stringify(linkedValues) !== JSON.stringify(values), `a linked design took ${linkedTaken} warm-up answers; its key figures ${JSON.stringify(linkedValues)}`);
    await late.close();
  });

  await check('the first-figures mark means they are on screen: at the mark every plot is drawn, the key figures are numbers and the frame that drew them is over', async () => {
    const fresh = await browser.newContext({ viewport: { width: 1280, height: 900 } });
    // What the page holds at the very moment it sets the mark (performance.mark, wrapped before
    // any script of the page runs).
    await fresh.addInitScript(() => {
      const mark = performance.mark.bind(performance);
      performance.mark = (name, options) => {
        if (name === 'servodyn:first-figures') {
          const painted = (c) => {
            const data = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
            for (let i = 3; i < data.length; i += 4) if (data[i] > 0) return true;
            return false;
          };
          const frame = performance.getEntriesByName('panel-frame')[0];
          window.__atMark = {
            at: performance.now(),
            frameEnd: frame ? frame.startTime + frame.duration : null,
            plots: [...document.querySelectorAll('#app [data-chart]')].map((chart) => ({ name: chart.dataset.chart, canvas: [...chart.querySelectorAll('canvas')].some(painted) })),
            figures: [...document.querySelectorAll('#key-figures .key-figure:not(.alarm):not([hidden]) .value')].map((e) => e.textContent ?? ''),
          };
        }
        return mark(name, options);
      };
    });
    const p = await fresh.newPage();
    await p.goto(app, { waitUntil: 'load' });
    await p.waitForFunction(() => window.__atMark !== undefined, null, { timeout: 20000 });
    const seen = await p.evaluate(() => window.__atMark);
    const names = seen.plots.map((x) => x.name);
    for (const name of ['displacement', 'velocity', 'acceleration', 'bode-magnitude', 'bode-phase', 'nyquist', 'root-plane']) {
      assert(names.includes(name), `no ${name} plot at the mark: ${JSON.stringify(names)}`);
    }
    assert(seen.plots.every((x) => x.canvas), `plots not drawn at the mark: ${JSON.stringify(seen.plots.filter((x) => !x.canvas))}`);
    assert(seen.figures.length >= 3 && seen.figures.every((v) => /\d/.test(v)), `key figures at the mark: ${JSON.stringify(seen.figures)}`);
    assert(seen.frameEnd !== null && seen.frameEnd <= seen.at, `the mark (${seen.at} ms) is before the end of the frame that drew (${seen.frameEnd} ms)`);
    await fresh.close();
  });

  await check('URL round trip: an opened project is in the link, and a reload shows it again', async () => {
    stateA = {
      ...defaults,
      params: { A: 70 },
      views: ['time', 'bode'],
      tf: { num: '2', den: '1 3 2' },
      command: { ...defaults.command, amplitude: 30 },
      // A pinned reference: the opening design (without `current`, which a default state leaves
      // to the model profile).
      reference: Object.fromEntries(
        ['model', 'params', 'current', 'blocks', 'tf', 'controller', 'loop', 'command']
          .filter((k) => defaults[k] !== undefined)
          .map((k) => [k, defaults[k]]),
      ),
    };
    Object.assign(fieldsA, opening, {
      params: stateA.params,
      tf: stateA.tf,
      command: stateA.command,
      views: stateA.views,
      reference: stateA.reference,
    });
    await importText(page, 'a.json', project(stateA));
    await waitForFragment(page, fieldsA);
    await page.reload({ waitUntil: 'load' });
    await drawn(page);
    assertEqual(await exportState(page), stateA, 'state after reload');
    await page.screenshot({ path: join(artifacts, 'platform-index.png'), fullPage: true });
  });

  await check('a change made in the panel reaches the URL and survives a reload', async () => {
    // The first slider of the panel, or (first page) the numerator field.
    const slider = page.locator('#app input[type=range]').first();
    if ((await slider.count()) > 0) {
      await slider.focus();
      await page.keyboard.press('ArrowRight');
    } else {
      await page.fill('#tf-num', '3');
    }
    const changed = async () => !isDeepStrictEqual(await fragmentFields(page), fieldsA);
    for (let i = 0; i < 100 && !(await changed()); i++) await page.waitForTimeout(50);
    assert(await changed(), 'the URL did not follow the change');
    const edited = await exportState(page);
    await page.reload({ waitUntil: 'load' });
    await drawn(page);
    assertEqual(await exportState(page), edited, 'state after reload');
    await importText(page, 'a.json', project(stateA));
    await waitForFragment(page, fieldsA);
  });

  await check('Back and Forward step between designs', async () => {
    stateB = { ...stateA, tf: { num: '5', den: '1 1' }, loop: 'closed' };
    await importText(page, 'b.json', project(stateB));
    await waitForFragment(page, { ...fieldsA, tf: stateB.tf, loop: 'closed' });
    await page.evaluate(() => history.back());
    await waitForFragment(page, fieldsA);
    assertEqual(await exportState(page), stateA, 'state after Back');
    await page.evaluate(() => history.forward());
    await waitForFragment(page, { ...fieldsA, tf: stateB.tf, loop: 'closed' });
    assertEqual(await exportState(page), stateB, 'state after Forward');
  });

  await check('autosave: reopening the page without a link restores the last work', async () => {
    // The autosave is throttled (≤ 400 ms behind): wait until it holds the last state.
    const saved = () => page.evaluate(() => JSON.parse(localStorage.getItem('servodyn.autosave') ?? 'null')?.state);
    for (let i = 0; i < 100 && !isDeepStrictEqual(await saved(), stateB); i++) await page.waitForTimeout(50);
    assertEqual(await saved(), stateB, 'the autosaved state');
    const again = watch(await context.newPage(), problems, { label: 'reopened' });
    await again.goto(app, { waitUntil: 'load' });
    await drawn(again);
    assertEqual(await exportState(again), stateB, 'state restored from local storage');
    await again.close();
  });

  await check('a corrupt project file is rejected with the field named, and the work is kept', async () => {
    const before = await page.evaluate(() => location.hash);
    const bad = { ...stateB, command: { ...stateB.command, width: -1 } };
    await importText(page, 'bad.json', project(bad));
    const { text } = await errorNotice(page);
    assert(/command\.width/.test(text) && /expected a finite number ≥ 1e-9 and ≤ 10000/.test(text) && /unchanged/.test(text), `message: ${text}`);
    await page.screenshot({ path: join(artifacts, 'platform-corrupt-import.png'), fullPage: true });
    assertEqual(await exportState(page), stateB, 'state after the corrupt import');
    assert((await page.evaluate(() => location.hash)) === before, 'the URL changed after a rejected import');
  });

  await check('files that are not JSON, from a newer schema or with unknown fields are rejected', async () => {
    const cases = [
      ['<b>not json</b>.json', 'garbage{', /JSON/],
      ['newer.json', JSON.stringify({ servodyn: 'project', schema: 2, state: stateB }), /newer servodyn/],
      ['extra.json', project({ ...stateB, script: 'x' }), /script: expected no such field/],
      ['model.json', project({ ...stateB, model: '<img src=x onerror=alert(1)>' }), /model: expected one of "lpm"/],
      // Ranges and keys come from the core's parameter catalogue.
      ['range.json', project({ ...stateB, params: { A: 1e9 } }), /params\.A: expected a finite number ≥ \S+ and ≤ \S+, found 1000000000/],
      ['key.json', project({ ...stateB, params: { Zeta: 1 } }), /params\.Zeta: expected a parameter of lpm \(known: .*\bA\b/],
      ['block.json', project({ ...stateB, blocks: [{ kind: 'warp', params: {}, path: 'forward' }] }), /blocks\[0\]\.kind: expected one of "p", .*"dead_time", found the text "warp"/],
    ];
    for (const [name, text, pattern] of cases) {
      await importText(page, name, text);
      await page.waitForFunction((n) => document.querySelector('.notice-error .notice-text')?.textContent.includes(n), name);
      const { text: message, elements } = await errorNotice(page);
      assert(pattern.test(message), `${name}: message "${message}"`);
      assert(elements === 0, `${name}: the message contains HTML elements`);
    }
    assertEqual(await exportState(page), stateB, 'state after the rejected files');
  });

  await check('a tampered link is reported and the work is kept (open page, and on opening)', async () => {
    const tampered = fragmentOf({ controller: { ...stateB.controller, damper: 'lots' } });
    await page.evaluate((f) => (location.hash = f), tampered);
    const { text } = await errorNotice(page);
    assert(/controller\.damper: expected a finite number ≥ 0/.test(text), `message: ${text}`);
    assertEqual(await exportState(page), stateB, 'state after a tampered fragment');
    const fresh = watch(await context.newPage(), problems, { label: 'broken-link' });
    await fresh.goto(`${app}#v1=not-base64!`, { waitUntil: 'load' });
    await drawn(fresh);
    const opened = await errorNotice(fresh);
    assert(/link/.test(opened.text) && /base64url/.test(opened.text), `message: ${opened.text}`);
    assertEqual(await exportState(fresh), stateB, 'a broken link on opening falls back to the autosaved work');
    await fresh.close();
  });
  await check('"Copy link" opens the same state; "Copy embed code" is an iframe of embed.html', async () => {
    await context.grantPermissions(['clipboard-read', 'clipboard-write'], { origin: server.url });
    await page.click('#copy-link');
    await page.locator('.notice-info', { hasText: 'Link copied' }).waitFor();
    const link = await page.evaluate(() => navigator.clipboard.readText());
    const other = watch(await context.newPage(), problems, { label: 'copied-link' });
    await other.goto(link, { waitUntil: 'load' });
    await drawn(other);
    assertEqual(await exportState(other), stateB, 'state opened from the copied link');
    await other.close();
    await page.click('#copy-embed');
    await page.locator('.notice-info', { hasText: 'Embed code copied' }).waitFor();
    const code = await page.evaluate(() => navigator.clipboard.readText());
    assert(/^<iframe src="http:\/\/127\.0\.0\.1:\d+\/dist\/embed\.html[?#]/.test(code), `embed code: ${code}`);
    assert(code.includes('sandbox="allow-scripts allow-same-origin"'), `embed code: ${code}`);
  });
  await context.close();

  // ── offline through the service worker, and its update notice ────────────────────────────
  await check('offline: after one visit the site reloads with the network off', async () => {
    const offline = await browser.newContext({ viewport: { width: 1280, height: 900 } });
    const p = watch(await offline.newPage(), problems, { label: 'offline' });
    await p.goto(app, { waitUntil: 'load' });
    await drawn(p);
    await p.waitForFunction(() => navigator.serviceWorker.controller !== null, null, { timeout: 15000 });
    await offline.setOffline(true);
    const response = await p.reload({ waitUntil: 'load' });
    assert(response?.fromServiceWorker(), 'the reloaded page did not come from the service worker');
    await drawn(p);
    await p.screenshot({ path: join(artifacts, 'platform-offline.png'), fullPage: true });
    await p.goto(`${app}embed.html?model=lpm&views=time`, { waitUntil: 'load' });
    await drawn(p);
    await offline.setOffline(false);

    // A new deployment (a changed sw.js) installs a waiting worker: the notice offers a reload.
    await appendFile(join(site, 'dist', 'sw.js'), '\n// a new deployment\n');
    await p.goto(app, { waitUntil: 'load' });
    await drawn(p);
    const notice = p.locator('.notice-info', { hasText: 'A new version is available — reload' });
    await notice.waitFor({ state: 'visible', timeout: 15000 });
    await p.screenshot({ path: join(artifacts, 'platform-update-notice.png') });
    await Promise.all([p.waitForEvent('load'), notice.locator('button.notice-action').click()]);
    await drawn(p);
    const waiting = await p.evaluate(async () => (await navigator.serviceWorker.getRegistration())?.waiting ?? null);
    assert(waiting === null, 'the new worker is still waiting after Reload');
    await offline.close();
  });

  // ── the single file from disk ─────────────────────────────────────────────────────────────
  await check('the standalone file works from file:// with no console error', async () => {
    const local = await browser.newContext({ viewport: { width: 1280, height: 900 } });
    const p = watch(await local.newPage(), problems, { label: 'standalone' });
    const file = pathToFileURL(join(root, 'www', 'dist', 'servodyn-standalone.html')).href;
    const requests = [];
    p.on('request', (r) => requests.push(r.url()));
    await p.goto(file, { waitUntil: 'load' });
    await drawn(p);
    // The figures come from the Web Worker (started from a blob: URL inside the file).
    await p.waitForFunction(() => /\d/.test(document.querySelector('tr[data-figure="ν_c"] td.value')?.textContent ?? ''), null, { timeout: 20000 });
    await importText(p, 'a.json', project(stateA));
    await waitForFragment(p, fieldsA);
    assertEqual(await exportState(p), stateA, 'state in the standalone file');
    // Nothing but the file itself (and the icon and the export download, both inline URLs).
    const others = requests.filter((u) => u !== file && !u.startsWith('blob:') && !u.startsWith('data:'));
    assert(others.length === 0, `fetched: ${others.join(', ')}`);
    await p.screenshot({ path: join(artifacts, 'platform-standalone.png'), fullPage: true });
    await local.close();
  });

  // ── a course page on another origin ───────────────────────────────────────────────────────
  await check('the custom element and the embed iframe render in a foreign page with a strict CSP', async () => {
    const foreignDir = await mkdtemp(join(tmpdir(), 'servodyn-host-'));
    const origin = server.url.replace(/\/$/, '');
    await writeFile(
      join(foreignDir, 'index.html'),
      `<!doctype html><html lang="en"><head><meta charset="utf-8">
<meta http-equiv="Content-Security-Policy" content="default-src 'none'; script-src ${origin} 'wasm-unsafe-eval'; worker-src blob: ${origin}; connect-src ${origin}; frame-src ${origin}; style-src 'unsafe-inline'; img-src data:">
<title>A course page</title>
<script type="module" src="${app}servodyn-panel.js"></script>
</head><body><h1>Lesson 3: the pneumatic motor</h1>
<servodyn-panel id="good" model="lpm" params="A=70" views="time,bode"></servodyn-panel>
<servodyn-panel id="bad" model="lpm" params="A=seventy"></servodyn-panel>
<iframe id="frame" src="${app}embed.html?model=lpm&params=A=70&views=time,bode" width="100%" height="700" sandbox="allow-scripts allow-same-origin" title="servodyn"></iframe>
</body></html>`,
    );
    const foreign = await serve(foreignDir);
    try {
      assert(foreign.url !== server.url, 'the host page must be on another port');
      const host = await browser.newContext({ viewport: { width: 1280, height: 2200 } });
      const p = watch(await host.newPage(), problems, { label: 'foreign' });
      await p.goto(foreign.url, { waitUntil: 'load' });
      await drawn(p, '#good');
      await p.screenshot({ path: join(artifacts, 'platform-foreign-page.png'), fullPage: true });
      const state = await p.evaluate(() => document.querySelector('#good').panel.getState());
      assertEqual([state.model, state.params, state.views], ['lpm', { A: 70 }, ['time', 'bode']], 'element state');
      const message = await p.locator('#bad .notice-error .notice-text').innerText();
      assert(/params: expected KEY=NUMBER/.test(message), `bad attribute message: ${message}`);
      // Chromium pauses animation frames of off-screen cross-origin frames: bring it into view.
      await p.locator('#frame').scrollIntoViewIfNeeded();
      await drawn(await (await p.$('#frame')).contentFrame());
      await p.locator('#frame').screenshot({ path: join(artifacts, 'platform-embed-iframe.png') });
      await host.close();
    } finally {
      await foreign.close();
      await rm(foreignDir, { recursive: true, force: true });
    }
  });

  // Going offline aborts requests on purpose only after setOffline; none is expected to fail.
  await noProblems(problems);
} finally {
  await browser.close();
  await server.close();
  await rm(site, { recursive: true, force: true });
}

finish('platform');
