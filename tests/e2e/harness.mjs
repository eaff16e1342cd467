// What every end-to-end script shares: the repository paths, named checks that record their
// outcome and keep going, and the closing `<suite>: N passed, M failed` line that the test runner
// counts (with the exit code set accordingly).
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
/** Repository root. */
export const root = join(here, '..', '..');
/** Where screenshots go (git-ignored). */
export const artifacts = join(here, 'artifacts');

const results = [];

/** Run one named check; a throw marks it failed with its message and the script carries on. */
export async function check(name, fn) {
  try {
    await fn();
    results.push({ name, ok: true });
    console.log(`ok     ${name}`);
  } catch (err) {
    results.push({ name, ok: false });
    console.log(`FAILED ${name}\n       ${String(err?.message ?? err).split('\n').join('\n       ')}`);
  }
}

/** Throw `message` unless `condition` holds. */
export function assert(condition, message) {
  if (!condition) throw new Error(message);
}

/** Number of painted (non-transparent) pixels of the canvas inside `selector`. */
export async function paintedPixels(page, selector) {
  return page.$eval(`${selector} canvas`, (canvas) => {
    const data = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height).data;
    let painted = 0;
    for (let i = 3; i < data.length; i += 4) if (data[i] > 0) painted += 1;
    return painted;
  });
}

/** Record console errors, page errors and HTTP errors of `page` into `problems` (labelled), except
 *  the `/favicon.ico` a bare test host page makes the browser ask for. */
export function watch(page, problems, label) {
  const icon = (url) => url.endsWith('/favicon.ico');
  page.on('console', (msg) => {
    if (msg.type() === 'error' && !icon(msg.location().url)) problems.push(`${label}: console error: ${msg.text()} (${msg.location().url})`);
  });
  page.on('pageerror', (err) => problems.push(`${label}: page error: ${err.message}`));
  page.on('response', (res) => {
    if (res.status() >= 400 && !icon(res.url())) problems.push(`${label}: HTTP ${res.status()}: ${res.url()}`);
  });
  return page;
}

/** Print the summary line of `suite` and set the exit code. */
export function finish(suite) {
  const passed = results.filter((r) => r.ok).length;
  console.log(`screenshots in ${artifacts}`);
  console.log(`${suite}: ${passed} passed, ${results.length - passed} failed`);
  process.exitCode = passed === results.length ? 0 : 1;
}
