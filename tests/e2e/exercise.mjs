// End-to-end test of exercises on course pages in headless Chromium: a teacher makes an
// exercise from the instrument (free A, goal ν_r ≥ 28 rad/s), checks it is attainable, previews
// it, copies the element line and downloads the file; a page with that line loads and the
// student meets the goal (servodyn-solved with A). The example course page
// (course.html) loads its three exercises; on the root-locus one a student enters gains until
// every goal is met, the checklist turns green, Check fires `servodyn-solved` with the right
// values; locked sliders are disabled; the iframe variant (exercise.html on another origin)
// delivers the same record through postMessage to the declared parent origin; a tampered
// exercise shows its one-line message. Prints `exercise: N passed, M failed`.
import { cp, mkdir, mkdtemp, readFile, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

import { launch } from '../../scripts/browser.mjs';
import { serve } from '../../scripts/serve.mjs';
import { artifacts, assert, check, finish, root, watch } from './harness.mjs';

/** The checklist of the exercise under `scope` (a frame or page locator root). */
async function goals(scope) {
  return scope.locator('.exercise-goals li').evaluateAll((items) => items.map((li) => ({
    met: li.dataset.met === 'true',
    value: li.querySelector('.goal-value')?.textContent ?? '',
  })));
}

/** Enter `value` in the numeric field of slider `id` (what a student typing does). */
async function enter(scope, id, value) {
  const field = scope.locator(`#${id}-value`);
  await field.fill(String(value));
}

await mkdir(artifacts, { recursive: true });
const site = await mkdtemp(join(tmpdir(), 'servodyn-exercise-'));
await cp(join(root, 'www', 'dist'), join(site, 'dist'), { recursive: true });
// A tampered copy of a shipped exercise: a free range far beyond the catalogue's.
const original = JSON.parse(await readFile(join(site, 'dist', 'exercises', 'root-locus-gain.json'), 'utf8'));
const tampered = { ...original, parameters: [{ key: 'controller.K_P', lower: 0.05, upper: 1e9 }] };
await writeFile(join(site, 'dist', 'exercises', 'tampered.json'), JSON.stringify(tampered));
const server = await serve(site);
const app = `${server.url}dist/`;
const browser = await launch();
const problems = [];
try {
  await check('a teacher makes an exercise; a page with the copied line runs it for a student', async () => {
    const ctx = await browser.newContext({ viewport: { width: 1280, height: 2400 }, acceptDownloads: true });
    const teacher = watch(await ctx.newPage(), problems, { label: 'teacher' });
    await teacher.goto(`${app}index.html`, { waitUntil: 'load' });
    // Exercise authoring opens as a drawer beside the plots (issue 11).
    await teacher.locator('#drawer-tab-exercise').click();
    await teacher.locator('#author-open').click();
    await teacher.locator('#author-id').fill('teacher-lpm');
    await teacher.locator('#author-title').fill('Raise the resonance');
    await teacher.locator('#author-statement').fill('Choose A so that ν_r ≥ 28 rad/s.');
    await teacher.locator('[id="author-free-plant.A"]').check();
    await teacher.locator('#author-figure').selectOption({ label: 'study figure: resonance frequency' });
    const offered = Number(await teacher.locator('#author-value').inputValue());
    assert(Math.abs(offered - 22.81) < 0.01, `the current ν_r is offered as the starting bound: ${offered}`);
    await teacher.locator('#author-side').selectOption('min');
    await teacher.locator('#author-value').fill('28');
    await teacher.locator('#author-add').click();
    await teacher.locator('#author-attain').click();
    const verdict = await teacher.locator('#author-verdict').innerText();
    assert(verdict === 'Attainable within the free ranges.', `verdict: ${verdict}`);
    await teacher.locator('#author-preview-button').click();
    await teacher.locator('#author-preview .exercise-goals li').first().waitFor({ timeout: 20000 });
    await teacher.locator('#author-copy-element').click();
    const line = await teacher.locator('#author-output').inputValue();
    assert(line === '<servodyn-panel exercise="exercises/teacher-lpm.json"></servodyn-panel>', `line: ${line}`);
    const [file] = await Promise.all([teacher.waitForEvent('download'), teacher.locator('#author-download').click()]);
    await writeFile(join(site, 'dist', 'exercises', 'teacher-lpm.json'), await readFile(await file.path()));
    await writeFile(join(site, 'dist', 'teacher-page.html'), `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>lesson</title>
<script type="module" src="servodyn-panel.js"></script></head><body><p>Lesson text.</p>${line}</body></html>`);
    const student = watch(await ctx.newPage(), problems, { label: 'student' });
    await student.goto(`${app}teacher-page.html`, { waitUntil: 'load' });
    await student.evaluate(() => { window.__solved = []; document.addEventListener('servodyn-solved', (e) => window.__solved.push(e.detail)); });
    const box = student.locator('servodyn-panel');
    await box.locator('.exercise-goals li').first().waitFor({ timeout: 30000 });
    assert(await box.locator('#p-V').isDisabled(), 'V is locked in the teacher\'s exercise');
    await enter(box, 'p-A', 75);
    await student.waitForFunction(() => document.querySelector('servodyn-panel').shadowRoot.querySelector('.exercise-checklist')?.dataset.solved === 'true', null, { timeout: 10000 });
    await box.locator('.exercise-check').click();
    await student.waitForFunction(() => window.__solved.length === 1);
    const solved = await student.evaluate(() => window.__solved[0]);
    assert(solved.id === 'teacher-lpm' && solved.values['plant.A'] === 75, JSON.stringify(solved));
    assert(solved.goals[0].met && solved.goals[0].value >= 28, JSON.stringify(solved.goals));
    await ctx.close();
  });

  const context = await browser.newContext({ viewport: { width: 1280, height: 2400 } });
  const page = watch(await context.newPage(), problems, { label: 'course' });
  await page.goto(`${app}course.html`, { waitUntil: 'load' });
  const locus = page.locator('#ex-root-locus');

  await check('the course page shows its three exercises with their checklists', async () => {
    for (const id of ['#ex-response-time', '#ex-loss-flow', '#ex-root-locus']) {
      await page.locator(`${id} .exercise-goals li`).first().waitFor({ timeout: 30000 });
    }
    const titles = await page.locator('.exercise-title').allInnerTexts();
    assert(titles.length === 3, `titles: ${titles}`);
    const start = await goals(locus);
    assert(start.length === 2 && !start[1].met, `root locus at the start: ${JSON.stringify(start)}`);
  });

  await check('the checklist follows a slider moved every frame (study-figure goals, scored in the worker)', async () => {
    const r = await page.evaluate(async () => {
      const host = document.querySelector('#ex-response-time').shadowRoot;
      const range = host.querySelector('#p-m');
      const list = host.querySelector('.exercise-goals');
      const seen = new Set();
      const observer = new MutationObserver(() => seen.add(list.querySelector('.goal-value')?.textContent));
      observer.observe(list, { childList: true, subtree: true });
      const t0 = performance.now();
      let frames = 0;
      await new Promise((done) => {
        const step = () => {
          frames += 1;
          range.value = String(200 + ((frames * 7) % 600));
          range.dispatchEvent(new Event('input', { bubbles: true }));
          if (performance.now() - t0 < 2000) requestAnimationFrame(step);
          else done();
        };
        requestAnimationFrame(step);
      });
      await new Promise((done) => setTimeout(done, 300));
      observer.disconnect();
      return { fps: frames / ((performance.now() - 300 - t0) / 1000), values: seen.size, frames };
    });
    console.log(`       checklist while dragging: ${r.values} distinct t_r values over ${r.frames} frames, ${r.fps.toFixed(1)} fps`);
    assert(r.fps >= 20, `the slider must stay interactive: ${r.fps.toFixed(1)} fps`);
    assert(r.values >= 10, `the checklist must follow the slider: ${r.values} values`);
  });

  await check('locked parameters are disabled and the model is fixed', async () => {
    assert(await locus.locator('#b0-K_I').isDisabled(), 'the plant block K_I is locked');
    assert(await locus.locator('#model').isDisabled(), 'the model select is locked');
    assert(!(await locus.locator('#c-K_P').isDisabled()), 'K_P is free');
  });

  await check('the student moves K_P until every goal is met; Check fires servodyn-solved', async () => {
    await page.evaluate(() => {
      window.__reports = [];
      for (const t of ['servodyn-attempt', 'servodyn-solved']) document.addEventListener(t, (e) => window.__reports.push(e.detail));
    });
    // Too slow, then too oscillatory, then inside the window.
    for (const [k, solved] of [[0.3, false], [1.2, false], [0.66, true]]) {
      await enter(locus, 'c-K_P', k);
      await page.waitForFunction(([sel, want]) => {
        const box = document.querySelector(sel).shadowRoot.querySelector('.exercise-checklist');
        return box?.dataset.solved === String(want);
      }, ['#ex-root-locus', solved], { timeout: 10000 });
    }
    const now = await goals(locus);
    const refusal = await locus.locator('.exercise-refusal').innerText();
    assert(now.every((g) => g.met), `checklist: ${JSON.stringify(now)} ${refusal}`);
    await locus.locator('.exercise-check').click();
    await page.waitForFunction(() => window.__reports.some((r) => r.type === 'servodyn-solved'));
    const reports = await page.evaluate(() => window.__reports);
    const solved = reports.find((r) => r.type === 'servodyn-solved');
    assert(solved.id === 'root-locus-gain' && solved.solved && solved.attempt === 1, JSON.stringify(solved));
    assert(Math.abs(solved.values['controller.K_P'] - 0.66) < 1e-12, `values: ${JSON.stringify(solved.values)}`);
    const rise = solved.goals[1];
    assert(rise.met && rise.value > 1.9 && rise.value <= 2.3, `rise time: ${JSON.stringify(rise)}`);
    assert(reports.some((r) => r.type === 'servodyn-attempt'), 'an attempt was reported too');
    await page.locator('#gradebook li[data-type="servodyn-solved"]').waitFor();
    await locus.screenshot({ path: join(artifacts, 'exercise-solved.png') });
  });

  await check('progress is autosaved per exercise and restored on reload', async () => {
    await page.reload({ waitUntil: 'load' });
    await page.locator('#ex-root-locus .exercise-goals li').first().waitFor({ timeout: 30000 });
    await page.waitForFunction(() => document.querySelector('#ex-root-locus').shadowRoot.querySelector('.exercise-checklist')?.dataset.solved === 'true', null, { timeout: 10000 });
    const text = await locus.locator('.exercise-attempts').innerText();
    assert(text === '1 check', `attempts after reload: ${text}`);
    assert(await locus.locator('.exercise-solved').isVisible(), 'the solved state is shown');
  });

  await check('a tampered saved progress is dropped with a message, the exercise still runs', async () => {
    const entry = await page.evaluate(() => window.localStorage.getItem('servodyn-exercise:root-locus-gain'));
    const saved = JSON.parse(entry);
    saved.state.blocks = 'not a chain';
    await page.evaluate((t) => window.localStorage.setItem('servodyn-exercise:root-locus-gain', t), JSON.stringify(saved));
    await page.reload({ waitUntil: 'load' });
    await page.locator('#ex-root-locus .exercise-goals li').first().waitFor({ timeout: 30000 });
    const text = await locus.locator('.exercise-notice').innerText();
    assert(text.startsWith('The saved progress could not be read'), `notice: ${text}`);
    const start = await goals(locus);
    assert(start.length === 2 && !start[1].met, `back at the start: ${JSON.stringify(start)}`);
  });

  await check('the core refuses a design outside the exercise with one line', async () => {
    await enter(locus, 'c-K_P', 7);
    const message = locus.locator('.exercise-refusal');
    await message.waitFor({ state: 'visible' });
    const text = await message.innerText();
    assert(text === 'controller.K_P = 7 is outside the allowed range [0.05, 5]', `message: ${text}`);
  });
  await context.close();

  // ── the iframe variant on another origin ──────────────────────────────────────────────────
  const hostDir = await mkdtemp(join(tmpdir(), 'servodyn-host-'));
  const host = await serve(hostDir);
  const hostOrigin = new URL(host.url).origin;
  await writeFile(join(hostDir, 'index.html'), `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>LMS</title></head><body>
<iframe id="frame" src="${app}exercise.html?exercise=exercises/root-locus-gain.json&parent=${encodeURIComponent(hostOrigin)}" width="100%" height="1800" sandbox="allow-scripts allow-same-origin" title="exercise"></iframe>
<script>window.__messages = []; window.addEventListener('message', (e) => window.__messages.push({ origin: e.origin, data: e.data }));</script>
</body></html>`);
  await writeFile(join(hostDir, 'other.html'), `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>wrong parent</title></head><body>
<iframe id="frame" src="${app}exercise.html?exercise=exercises/root-locus-gain.json&parent=https://elsewhere.example" width="100%" height="1800" sandbox="allow-scripts allow-same-origin" title="exercise"></iframe>
<script>window.__messages = []; window.addEventListener('message', (e) => window.__messages.push({ origin: e.origin, data: e.data }));</script>
</body></html>`);
  try {
    await check('the iframe posts servodyn-solved to the declared parent origin only', async () => {
      const lms = await browser.newContext({ viewport: { width: 1280, height: 2000 } });
      for (const [pageName, delivered] of [['index.html', true], ['other.html', false]]) {
        const p = watch(await lms.newPage(), problems, { label: `lms-${pageName}` });
        await p.goto(`${host.url}${pageName}`, { waitUntil: 'load' });
        const frame = await (await p.$('#frame')).contentFrame();
        await frame.locator('.exercise-goals li').first().waitFor({ timeout: 30000 });
        await enter(frame, 'c-K_P', 0.66);
        await frame.waitForFunction(() => document.querySelector('.exercise-checklist')?.dataset.solved === 'true', null, { timeout: 10000 });
        await frame.locator('.exercise-check').click();
        await p.waitForTimeout(500);
        const messages = await p.evaluate(() => window.__messages);
        const solved = messages.filter((m) => m.data?.type === 'servodyn-solved');
        if (delivered) {
          assert(solved.length === 1, `messages: ${JSON.stringify(messages)}`);
          assert(solved[0].origin === new URL(app).origin, `sender origin: ${solved[0].origin}`);
          assert(solved[0].data.source === 'servodyn' && solved[0].data.id === 'root-locus-gain', JSON.stringify(solved[0].data));
          assert(Math.abs(solved[0].data.values['controller.K_P'] - 0.66) < 1e-12, JSON.stringify(solved[0].data.values));
        } else {
          assert(messages.length === 0, `a frame told another parent must post nothing: ${JSON.stringify(messages)}`);
        }
        await p.close();
      }
      await lms.close();
    });
  } finally {
    await host.close();
  }

  await check('a tampered exercise shows its message, nothing else', async () => {
    const ctx = await browser.newContext();
    const p = watch(await ctx.newPage(), [], { label: 'tampered' });
    await p.goto(`${app}exercise.html?exercise=exercises/tampered.json`, { waitUntil: 'load' });
    const box = p.locator('.exercise-error');
    await box.waitFor({ timeout: 30000 });
    const text = await box.innerText();
    assert(text === 'This exercise cannot be used: parameters[0].upper = 1e9 is outside the allowed range [-1000000, 1000000]', `message: ${text}`);
    assert((await p.locator('.exercise-instrument').count()) === 0, 'no instrument for a refused exercise');
    await ctx.close();
  });

  await check('no console errors, page errors or failed requests', async () => {
    assert(problems.length === 0, problems.join('\n'));
  });
} finally {
  await browser.close();
  await server.close();
}
finish('exercise');
