// Run www/dist/bench.html in headless Chromium and print its JSON (part of `npm run bench`).
//   node scripts/bench-browser.mjs [BATCHES]
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

import { launch } from './browser.mjs';
import { serve } from './serve.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const batches = Number(process.argv[2] ?? 31);
const server = await serve(join(root, 'www', 'dist'));
const browser = await launch();
try {
  const page = await browser.newPage();
  const errors = [];
  page.on('pageerror', (err) => errors.push(err.message));
  page.on('console', (msg) => msg.type() === 'error' && errors.push(msg.text()));
  await page.goto(`${server.url}bench.html?repeat=${batches}`);
  await page.waitForSelector('#result[data-done]', { timeout: 300000 });
  if (errors.length) throw new Error(`bench page errors:\n${errors.join('\n')}`);
  console.log(await page.innerText('#result'));
} finally {
  await browser.close();
  await server.close();
}
