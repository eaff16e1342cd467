// The size budgets of issue 13, checked on the built site (www/dist): what the first screen of
// index.html and of embed.html downloads (scripts/first-screen.mjs), gzip-compressed as a static
// host serves it (zlib's default level 6), the WebAssembly module(s), and the single file
// servodyn-standalone.html, which must carry the core exactly once. Sizes are deterministic, so
// this is a test: it prints one line per check, a table of the first screen's files, and
// `size: N passed, M failed` (exit code 1 on a failure). `--json` prints the figures as JSON
// instead (for `npm run bench`). Node built-ins only.
//
//   node scripts/size-check.mjs [DIST] [--json]
import { readdir, readFile } from 'node:fs/promises';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { gzipSync } from 'node:zlib';

import { firstScreen } from './first-screen.mjs';

/** Budgets in bytes (1 kB = 1000 bytes). */
export const BUDGETS = {
  /** Everything the first screen of a page downloads, gzip. */
  firstScreen: 300_000,
  /** The single file on disk. */
  standalone: 1_500_000,
};

/**
 * Ceilings in force until the first-screen budget is met again: the size measured on 17 December
 * 2026 after merging issue 10's measured view (index.html 376.9 kB, embed.html 376.1 kB), with
 * the requests' single deserializer (crate/src/parse/tracked.rs, −16 kB) and the per-analysis
 * doors' move to the full module (−8 kB); then 385.8 kB after the one-screen front panel (drawers,
 * time marks, panel export, ≈ 5 kB) and the English catalogue with its keys (≈ 6 kB; Romanian is
 * fetched only when chosen) merged; then 392.8 kB with the progress of sweeps, influence and locus
 * (their progress binding joins the first module) and the simulated drive's figures; then 340.5 kB
 * once the sweeps, influence tables and loci (run by the panel's worker on the full module) and
 * the benchmark pages' single analyses left the first module (−52 kB), and less once the
 * optimiser's and the sweeps' drawers and the measured record's styles load on first use
 * (−4.3 kB, the pages' code; issue 13); then 328.8 kB (measured before that JS saving was
 * merged) without the tuning rule and the loss-flow correction (−12 kB); 331.8 kB on the merged
 * tree of session 4 (the module 258.7 kB: the exact simulated figures, the robust matrix
 * exponential and balancing, +6.7 kB); then 312.0 kB once the requests were read without serde's
 * buffered `Content` (−12.9 kB) and the chain editor asked the first module for a block tree's
 * transfer function only (`blockTransferFunction`; `transferFunction` moved to the full module,
 * −6.5 kB); then 290.8 kB, within the budget, once parameter maps were built by inserts
 * (−5.4 kB), the core's number lists sorted by one small heapsort (−3.9 kB) and wasm-opt's
 * one-caller inlining limited to 100 bytes (−11.1 kB); 297.3 kB on the merged tree of session 5
 * (the module 222.6 kB: margins from polynomial roots, the frame's families, the drawing's
 * changes); 299.4 kB on the merged tree of session 7 (the frame's arrays refilled, the core's
 * lighter horizon search, boot.ts's warm-up: +2.0 kB); 294.5 kB on the merged tree of session 9
 * (the first module with wasm-opt's one-caller inlining limited to 40 bytes: −5.5 kB). A check fails above its ceiling, so
 * nothing grows further; above the budget it prints `OVER`, so the distance to the budget is in
 * every run. The first screen's ceiling stays up to 1 kB above today's size and below the
 * budget (0.5 kB above since session 7), so that a merge that adds bytes is seen; the
 * standalone file is within its budget, so its ceilings are the budgets.
 */
export const CEILINGS = {
  firstScreen: 295_300,
  standalone: BUDGETS.standalone,
  wasmCopies: 1,
};

/** Chunks that load on first use or when the page is idle after its first figures (README,
 *  "Weight and load time"), by the name Vite gives their file: none may be on a first screen. */
export const LAZY = ['optimiseView', 'sweepView', 'measuredPanel', 'author', 'shortcuts', 'panelExport', 'labCore', 'labModule', 'ro'];

const root = join(fileURLToPath(import.meta.url), '..', '..');

/** Gzip size of a file of `dist` as a static host serves it. */
async function gzipSize(dist, path) {
  return gzipSync(await readFile(join(dist, path))).length;
}

/** The figures: first screens (per file), modules, standalone file. */
export async function sizes(dist = join(root, 'www', 'dist')) {
  const pages = {};
  for (const page of ['index.html', 'embed.html']) {
    const files = await firstScreen(dist, page);
    const perFile = {};
    for (const file of files) perFile[file] = await gzipSize(dist, file);
    pages[page] = { gzip: Object.values(perFile).reduce((a, b) => a + b, 0), files: perFile };
  }
  const modules = {};
  for (const name of await readdir(join(dist, 'assets'))) {
    if (!name.endsWith('.wasm')) continue;
    const bytes = await readFile(join(dist, 'assets', name));
    modules[`assets/${name}`] = { bytes: bytes.length, gzip: gzipSync(bytes).length };
  }
  const html = await readFile(join(dist, 'servodyn-standalone.html'));
  const text = html.toString('utf8');
  const standalone = {
    bytes: html.length,
    gzip: gzipSync(html).length,
    // A WebAssembly module starts with "\0asm", "AGFzbQ" in base64, and a gzip stream with
    // 1f 8b 08, "H4sI" in base64 (how the core is inlined): count the strings that start so.
    wasmCopies: (text.match(/["'`](AGFzbQ|H4sI)/g) ?? []).length,
  };
  return { pages, modules, standalone };
}

const kB = (n) => `${(n / 1000).toFixed(1)} kB`;

/** ` — within the budget of B` or ` — OVER the budget of B by D`. */
const over = (size, budget) => (size <= budget ? ` — within the budget of ${kB(budget)}` : ` — OVER the budget of ${kB(budget)} by ${kB(size - budget)}`);

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const dist = process.argv.slice(2).find((a) => !a.startsWith('--')) ?? join(root, 'www', 'dist');
  const figures = await sizes(dist);
  if (process.argv.includes('--json')) {
    console.log(JSON.stringify(figures, null, 2));
  } else {
    const results = [];
    const check = (ok, line) => {
      results.push(ok);
      console.log(`${ok ? 'ok    ' : 'FAILED'} ${line}`);
    };
    for (const [page, { gzip, files }] of Object.entries(figures.pages)) {
      for (const [file, size] of Object.entries(files)) console.log(`         ${kB(size).padStart(9)}  ${file}`);
      check(gzip <= CEILINGS.firstScreen, `first screen of ${page}: ${kB(gzip)} gzip (${Object.keys(files).length} files)${over(gzip, BUDGETS.firstScreen)}, ceiling ${kB(CEILINGS.firstScreen)}`);
    }
    const wasm = Object.entries(figures.modules);
    check(wasm.length >= 1, `WebAssembly module(s): ${wasm.map(([f, m]) => `${f} ${kB(m.bytes)}, ${kB(m.gzip)} gzip`).join('; ') || 'none'}`);
    for (const [page, { files }] of Object.entries(figures.pages)) {
      const lazy = Object.keys(files).filter((f) => LAZY.some((name) => f.startsWith(`assets/${name}-`)));
      check(lazy.length === 0, `the first screen of ${page} leaves out the code loaded on first use (${LAZY.join(', ')})${lazy.length ? `: it has ${lazy.join(', ')}` : ''}`);
    }
    const shellWasm = Object.keys(figures.pages['index.html'].files).filter((f) => f.endsWith('.wasm'));
    check(shellWasm.length === 1, `the first screen downloads one module (${shellWasm.join(', ') || 'none'})`);
    const s = figures.standalone;
    check(s.bytes <= CEILINGS.standalone, `servodyn-standalone.html: ${kB(s.bytes)}, ${kB(s.gzip)} gzip${over(s.bytes, BUDGETS.standalone)}, ceiling ${kB(CEILINGS.standalone)}`);
    check(s.wasmCopies <= CEILINGS.wasmCopies, `servodyn-standalone.html carries the core ${s.wasmCopies} time(s)${s.wasmCopies > 1 ? ' — OVER the budget of once' : ''}, ceiling ${CEILINGS.wasmCopies}`);
    const passed = results.filter(Boolean).length;
    console.log(`size: ${passed} passed, ${results.length - passed} failed`);
    process.exitCode = passed === results.length ? 0 : 1;
  }
}
