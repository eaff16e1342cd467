// The three runs of `npm run bench:peer`, back to back (scripts/peer-bench.sh builds first):
// the peer (tests/fixtures/peer/peer_bench.py, run from a temporary copy because it rewrites its
// data/), servodyn native (crate/benches/peer.rs) and servodyn WebAssembly (www/dist/bench.html?peer
// in headless Chromium). Reads /proc/loadavg and /proc/stat around each run, then prints (and
// writes to OUTDIR/peer-bench.md) the medians, the ratios t_peer/t_servodyn and the load.
//   node scripts/peer-bench.mjs PYTHON OUTDIR        (PEER_QUICK=1: smoke run)
import { spawnSync } from 'node:child_process';
import { cpSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { cpus, tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

import { launch } from './browser.mjs';
import { serve } from './serve.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const [python, out] = process.argv.slice(2);
if (!python || !out) throw new Error('usage: node scripts/peer-bench.mjs PYTHON OUTDIR');
const quick = Boolean(process.env.PEER_QUICK);

/** Wall clock (s), the 1-minute load average and the machine's busy CPU-seconds. */
function snapshot() {
  const [user, nice, system, , , irq, softirq] = readFileSync('/proc/stat', 'utf8')
    .split('\n')[0]
    .trim()
    .split(/\s+/)
    .slice(1)
    .map(Number);
  return {
    wall: performance.now() / 1000,
    loadavg: Number(readFileSync('/proc/loadavg', 'utf8').split(' ')[0]),
    busy: (user + nice + system + irq + softirq) / 100, // USER_HZ = 100 on Linux
  };
}

const runs = [];
/** Run `fn` and record the load around it under `name`. */
async function measured(name, fn) {
  process.stderr.write(`[servodyn] ${name} …\n`);
  const a = snapshot();
  const result = await fn();
  const b = snapshot();
  const wall = b.wall - a.wall;
  runs.push({ name, wall, busy: (b.busy - a.busy) / wall, before: a.loadavg, after: b.loadavg });
  return result;
}

function run(command, args, env = {}) {
  const r = spawnSync(command, args, { cwd: root, stdio: ['ignore', 'ignore', 'inherit'], env: { ...process.env, ...env } });
  if (r.status !== 0) throw new Error(`${command} ${args.join(' ')} exited with ${r.status}`);
}

const peerJson = join(out, 'peer.json');
const nativeJson = join(out, 'native.json');
const wasmJson = join(out, 'wasm.json');

await measured('peer (python-control / scipy)', () => {
  const copy = mkdtempSync(join(tmpdir(), 'servodyn-peer-'));
  try {
    cpSync(join(root, 'tests', 'fixtures', 'peer'), copy, { recursive: true });
    run(python, [join(copy, 'peer_bench.py'), '--out', peerJson, ...(quick ? ['--quick'] : [])]);
  } finally {
    rmSync(copy, { recursive: true, force: true });
  }
});
await measured('servodyn native', () =>
  run('cargo', ['bench', '-q', '-p', 'servodyn', '--bench', 'peer'], {
    SERVODYN_PEER_JSON: nativeJson,
    ...(quick ? { SERVODYN_PEER_QUICK: '1' } : {}),
  }),
);
await measured('servodyn WebAssembly (Chromium)', async () => {
  const server = await serve(join(root, 'www', 'dist'));
  const browser = await launch();
  try {
    const page = await browser.newPage();
    const errors = [];
    page.on('pageerror', (err) => errors.push(err.message));
    await page.goto(`${server.url}bench.html?peer${quick ? '&quick' : ''}`);
    await page.waitForSelector('#result[data-done]', { timeout: 900000 });
    if (errors.length) throw new Error(`bench page errors:\n${errors.join('\n')}`);
    writeFileSync(wasmJson, (await page.innerText('#result')) + '\n');
  } finally {
    await browser.close();
    await server.close();
  }
});

const peer = JSON.parse(readFileSync(peerJson, 'utf8'));
const native = JSON.parse(readFileSync(nativeJson, 'utf8'));
const wasm = JSON.parse(readFileSync(wasmJson, 'utf8'));

/** A time in ms with 3 significant digits. */
const ms = (s) => (s === undefined ? '–' : (s * 1e3).toPrecision(3));
const ratio = (a, b) => (a === undefined || b === undefined ? '–' : (a / b).toPrecision(3));

// The WebAssembly page's check values against the peer's, from this very run.
const close = (got, want, rel) => Math.abs(got - want) <= rel * Math.abs(want);
const pc = (key) => peer[key]?.check ?? {};
const checks = [
  ['W1 Gv(2)', wasm.W1?.check?.Gv_end, pc('W1').Gv_y?.['2'], 1e-9],
  ['W1 max Gv', wasm.W1?.check?.Gv_max, pc('W1').Gv_max, 1e-9],
  ['W2 GM', wasm.W2?.check?.gm, pc('W2').margins?.gain_margin, 1e-6],
  ['W2 PM', wasm.W2?.check?.pm, pc('W2').margins?.phase_margin_deg, 1e-6],
  ['W2 count', wasm.W2?.check?.count, pc('W2').nyquist_count, 0],
  ['W4 z(0.5) (rest state p_s = p_r, 1e-3)', wasm['W4.LSODA']?.check?.z_end, pc('W4.LSODA').z?.['0.5'], 1e-3],
  ['W5 rise time A = 60', wasm.W5?.check?.firstRow?.[0], pc('W5').rows?.[0]?.RiseTime, 1e-9],
  ['W6 max Re', wasm.W6?.check?.max_real_part, pc('W6').max_real_part, 1e-9],
  ['W8 GM', wasm.W8?.check?.gm, pc('W8').gm, 1e-6],
  ['W8 count', wasm.W8?.check?.count, pc('W8').nyquist_count, 0],
].map(([what, got, want, rel]) => ({ what, ok: typeof got === 'number' && typeof want === 'number' && close(got, want, rel), got, want }));

const lines = [];
const cpu = cpus()[0]?.model ?? 'unknown CPU';
lines.push(`Machine: ${cpu}, ${cpus().length} logical CPUs; ${peer._meta?.date ?? new Date().toISOString()}${quick ? ' (QUICK smoke run: not for reporting)' : ''}.`);
lines.push(`Peer: CPython ${peer._meta?.python}, numpy ${peer._meta?.numpy}, scipy ${peer._meta?.scipy}, python-control ${peer._meta?.control}, BLAS threads ${peer._meta?.blas_env?.OPENBLAS_NUM_THREADS ?? 'as found'}. WebAssembly: ${wasm._meta?.user_agent?.match(/(Headless)?Chrome\/[\d.]+/)?.[0] ?? 'Chromium'}.`);
lines.push('');
lines.push('| workload | peer median ms | native median ms | wasm median ms | peer/native | peer/wasm | peer/native (min) | peer/wasm (min) |');
lines.push('|---|---:|---:|---:|---:|---:|---:|---:|');
for (const [key, p] of Object.entries(peer)) {
  if (key.startsWith('_') || (!native[key] && !wasm[key])) continue;
  const n = native[key];
  const w = wasm[key];
  lines.push(
    `| ${key} | ${ms(p.median_s)} | ${ms(n?.median_s)} | ${ms(w?.median_s)} | ${ratio(p.median_s, n?.median_s)} | ${ratio(p.median_s, w?.median_s)} | ${ratio(p.min_s, n?.min_s)} | ${ratio(p.min_s, w?.min_s)} |`,
  );
}
const w7 = native.W7;
if (w7 && peer.W7) {
  lines.push('');
  lines.push(`W7 per residual call: peer ${ms(peer.W7.time_per_residual_call_s)} ms (${peer.W7.check?.residual_calls_total} calls), native ${ms(w7.time_per_residual_call_s)} ms (${w7.check?.residual_calls_total} calls).`);
}
lines.push('');
lines.push('Load during each run (busy = CPU-seconds of the whole machine per second, this run included; the peer and native runs use one core):');
lines.push('');
lines.push('| run | wall s | busy cores | load avg (1 min) before → after | other cores during timing (max over workloads) |');
lines.push('|---|---:|---:|---|---:|');
const otherMax = (json) => {
  const v = Object.values(json).map((e) => e?.cpu_during_timing?.other_cores).filter((x) => typeof x === 'number');
  return v.length ? Math.max(...v).toFixed(2) : '–';
};
const others = [otherMax(peer), otherMax(native), '–'];
runs.forEach((r, k) => {
  lines.push(`| ${r.name} | ${r.wall.toFixed(1)} | ${r.busy.toFixed(2)} | ${r.before.toFixed(2)} → ${r.after.toFixed(2)} | ${others[k]} |`);
});
lines.push('');
const failed = checks.filter((c) => !c.ok);
lines.push(`WebAssembly check values against the peer's: ${checks.length - failed.length}/${checks.length} agree` +
  (failed.length ? `; differing: ${failed.map((c) => `${c.what} (${c.got} vs ${c.want})`).join(', ')}` : '') +
  '. Native check values: `cargo test -p servodyn --test peer_workloads`.');
const text = lines.join('\n');
writeFileSync(join(out, 'peer-bench.md'), text + '\n');
console.log(text);
if (failed.length) process.exitCode = 1;
