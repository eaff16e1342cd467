// Launch Debian's Chromium through playwright-core (which never downloads a browser of its own).
// Shared by the smoke test (tests/e2e) and the browser benchmark (scripts/bench-browser.mjs).
import { existsSync } from 'node:fs';
import { chromium } from 'playwright-core';

/** Path of the system Chromium (override with CHROMIUM=/path/to/chromium). */
export const CHROMIUM = process.env.CHROMIUM ?? '/usr/bin/chromium';

/** Start headless Chromium with the flags this sandboxed, offline machine needs (and `extraArgs`). */
export async function launch(extraArgs = []) {
  if (!existsSync(CHROMIUM)) {
    throw new Error(`Chromium not found at ${CHROMIUM}: run scripts/setup.sh --with-browser`);
  }
  return chromium.launch({
    executablePath: CHROMIUM,
    headless: true,
    args: [
      '--no-sandbox', // running as root in CI
      '--headless',
      '--disable-gpu',
      '--disable-background-networking', // no network but loopback here
      '--disable-component-update',
      '--disable-sync',
      '--no-first-run',
      ...extraArgs,
    ],
  });
}
