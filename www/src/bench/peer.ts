// The peer benchmark's workloads W1–W8 (tests/fixtures/peer/PEER.md) in this browser's
// WebAssembly, through the core's doors on the full module (the one the page's heavy jobs run
// on; the first screen's module has the frame but none of these single analyses), timed by
// the peer's rule.
// `bench.html?peer` runs them; scripts/peer-bench.mjs reads the JSON and forms the ratios.
//
// The doors take system descriptions, and the core has no door for transfer-function algebra,
// so this page writes the workloads' systems as coefficient lists the way PEER.md defines them:
// Gv = A/(a2 s² + a1 s + a0) with c = V/(χ p_eff), the PID C, L = C·Gz and T = L/(1 + L) (a few
// polynomial products, built inside the timed call wherever the peer builds them too). Every
// response, figure, pole and zero is computed by the core.
// W7 is not run here: the fit door keeps each parameter inside the drive model's stand range
// (m ≥ 0.1 daN·s²/cm), and W7 starts at m = 0.08 with bounds (1e-6, ∞).
import type { Description, LabCore as Core } from '../core';
import w3Text from '../../../tests/fixtures/peer/data/w3_systems.json?raw';

/** Timing of one workload in the peer's JSON layout (seconds). */
interface PeerTiming {
  median_s: number;
  min_s: number;
  mean_s: number;
  max_s: number;
  repeats: number;
  warmup: number;
  /** Back-to-back calls per timed sample (> 1 only for calls near the timer's resolution). */
  calls_per_sample: number;
  description: string;
  check?: Record<string, unknown>;
}

type Poly = number[];

/** Product of two polynomials (highest power first). */
function mul(a: Poly, b: Poly): Poly {
  const out = new Array<number>(a.length + b.length - 1).fill(0);
  a.forEach((x, i) => b.forEach((y, j) => (out[i + j] = (out[i + j] ?? 0) + x * y)));
  return out;
}

/** Sum of two polynomials (highest power first). */
function add(a: Poly, b: Poly): Poly {
  const n = Math.max(a.length, b.length);
  const at = (p: Poly, k: number): number => p[k - (n - p.length)] ?? 0;
  return Array.from({ length: n }, (_, k) => at(a, k) + at(b, k));
}

interface Pneumatic {
  A: number;
  V: number;
  m: number;
  b_m: number;
  a_m: number;
}
/** lpm.BASE of the peer. */
const BASE: Pneumatic = { A: 60, V: 500, m: 0.1, b_m: 1.3, a_m: 0.45 };

/** a2 s² + a1 s + a0 of PEER.md (p_eff = 1, χ = 1.4). */
function bracket(p: Pneumatic): Poly {
  const c = p.V / 1.4;
  return [c * p.m, c * p.b_m + p.m * p.a_m, p.A * p.A + p.a_m * p.b_m];
}

/** The PID with second-order roll-off (Kp 300, Ti 1, Td 0.1, Tf 0.01). */
const C_NUM: Poly = [300 * 0.1, 300, 300];
const C_DEN: Poly = [1e-4, 0.02, 1, 0];

const STEP_GRID = { t_end: 2, n: 10000 };
const logspace = (from: number, to: number, n: number): Float64Array =>
  Float64Array.from({ length: n }, (_, i) => 10 ** (from + ((to - from) * i) / (n - 1)));
const W_BODE = logspace(-2, 3, 1000);
/** W_NYQ without its ω = 0 point: the core's contour starts at s = 1e-4 itself (PEER.md W2). */
const W_NYQ = logspace(-2, 3, 999);

interface Systems {
  gv: Description;
  gz: Description;
  open: Description;
  closed: Description;
}

/** Gv, Gz, L = C·Gz and T = feedback(L, 1) as transfer functions. */
function systems(p: Pneumatic): Systems {
  const den = bracket(p);
  const gzDen = [...den, 0];
  const lNum = mul(C_NUM, [p.A]);
  const lDen = mul(C_DEN, gzDen);
  return {
    gv: { tf: { num: [p.A], den } },
    gz: { tf: { num: [p.A], den: gzDen } },
    open: { tf: { num: lNum, den: lDen } },
    closed: { tf: { num: lNum, den: add(lDen, lNum) } },
  };
}

function w1(core: Core, s: Systems): [Float64Array, Float64Array] {
  return [core.step({ ...s.gv, ...STEP_GRID }).y, core.step({ ...s.gz, ...STEP_GRID }).y];
}

function w2(core: Core, s: Systems) {
  const bode = core.bode({ ...s.closed, w: W_BODE });
  const margins = core.margins(s.open);
  const nyquist = core.nyquist({ ...s.open, w: W_NYQ });
  return { bode, margins, nyquist };
}

const W3 = JSON.parse(w3Text) as Record<'tf10' | 'ss10' | 'lhmpd7', Record<string, number[] | number[][]>>;
const ss = (v: Record<string, number[] | number[][]>): Description => ({
  ss: { a: v['A'] as number[][], b: v['B'] as number[][], c: v['C'] as number[][], d: 0 },
});
const W3_SYSTEMS: Description[] = [
  { tf: { num: W3.tf10['num'] as number[], den: W3.tf10['den'] as number[] } },
  ss(W3.ss10),
  ss(W3.lhmpd7),
];

function poleZero(core: Core, d: Description) {
  return [core.poles(d), core.zeros(d)];
}

/** W5: step + metrics of Gv, Bode and margins of Gz for 9 systems; then the coefficients. The
 *  stepInfo door gives the core's exact figures (crossings and extrema refined on the
 *  closed-form response), which differ from the peer's sample times by less than a sample. */
function w5(core: Core) {
  const sweeps: [keyof Pneumatic, number[]][] = [
    ['A', [60, 70, 80]],
    ['V', [500, 700, 1000]],
    ['m', [0.1, 0.2, 0.3]],
  ];
  const coefficients: Record<string, number[]> = {};
  let firstRow: number[] = [];
  for (const [key, values] of sweeps) {
    const rows = values.map((v) => {
      const s = systems({ ...BASE, [key]: v });
      core.step({ ...s.gv, ...STEP_GRID });
      const info = core.stepInfo(s.gv);
      core.bode({ ...s.gz, w: W_BODE });
      const m = core.margins(s.gz);
      if (!info) throw new Error('W5: no step metrics');
      return [info.rise_time, info.settling_time ?? NaN, info.overshoot, info.peak, info.peak_time ?? NaN,
        m.gain_margin ?? NaN, m.phase_crossover ?? NaN, m.gain_crossover ?? NaN];
    });
    const [r0 = [], r1 = [], r2 = []] = rows;
    if (key === 'A') firstRow = r0;
    const v0 = values[0] ?? NaN;
    const c = (r: number[], v: number) => r0.map((x, k) => (x - (r[k] ?? NaN)) / x / ((v0 - v) / v0));
    coefficients[`${key}.first_to_second`] = c(r1, values[1] ?? NaN);
    coefficients[`${key}.first_to_last`] = c(r2, values[2] ?? NaN);
  }
  return { firstRow, coefficients };
}

/** W4: the LHMPD under 0.06 A from t = 0, 0.5 s, rtol 1e-6 and the peer's per-state atol
 *  (lhmpd.ATOL), output every 0.25 ms (2001 points), from lhmpd.x_init: spools centred, the
 *  chamber pressure balancing the load, p_s0 = (F + A2 p_r)/A1 with the model's F = 10 daN,
 *  p_r = 1 daN/cm², D_m = 6.3 cm and d_rod = 3.6 cm (the core's own rest state has p_s = p_r). */
const A1 = (Math.PI / 4) * 6.3 ** 2;
const A2 = A1 - (Math.PI / 4) * 3.6 ** 2;
const W4_REQUEST = {
  model: 'lhmpd' as const,
  signal: { kind: 'step' as const, base: 0, amplitude: 0.06, t_start: 0 },
  t_end: 0.5,
  dt: 0.5 / 2000,
  x0: [0, 0, 0, 0, (10 + A2 * 1) / A1, 0, 0],
  solver: { rtol: 1e-6, state_atol: [1e-8, 1e-5, 1e-8, 1e-5, 1e-5, 1e-6, 1e-5] },
};
/** The core's solvers standing in for scipy's RK45, Radau and LSODA (peer key, method, what). */
const W4_METHODS = [
  ['RK45', 'dopri5', 'Dormand–Prince 5(4), the tableau of RK45'],
  ['Radau', 'rodas4', "RODAS4, servodyn's stiff method"],
  ['LSODA', 'auto', 'Dopri5 switching to RODAS4 on stiffness'],
] as const;

const W6_AREAS = Array.from({ length: 500 }, (_, k) => 40 + (60 * k) / 499);

/** W6: poles of feedback(300·Gz(A), 1) for 500 areas (the closed loop as python-control's
 *  `feedback` forms it: den + num). */
function w6(core: Core): number {
  let maxRe = -Infinity;
  for (const A of W6_AREAS) {
    const gzDen = [...bracket({ ...BASE, A }), 0];
    const num = [300 * A];
    for (const [re] of core.poles({ tf: { num, den: add(gzDen, num) } })) maxRe = Math.max(maxRe, re);
  }
  return maxRe;
}

function w8(core: Core, p: Pneumatic) {
  const s = systems(p);
  const steps = w1(core, s);
  const frequency = w2(core, s);
  const pz = [s.gv, s.gz, s.closed].map((d) => poleZero(core, d));
  return { steps, frequency, pz };
}

/** Smallest step of performance.now() seen in a short busy loop (ms). */
function timerResolution(): number {
  let best = Infinity;
  for (let i = 0; i < 20; i++) {
    const a = performance.now();
    let b = a;
    while (b === a) b = performance.now();
    best = Math.min(best, b - a);
  }
  return best;
}

/** Shortest timed sample (ms): a page that is not cross-origin isolated gets performance.now()
 *  in steps of 100 µs, so a sample of 10 ms is read to 1 %. */
const MIN_SAMPLE_MS = 10;
/** Least warm-up (ms) on top of the peer's 3 calls, so V8 has tiered the module up. */
const MIN_WARMUP_MS = 300;

/** The peer's timing rule: 3 warm-up calls (here for at least MIN_WARMUP_MS), an estimate of one
 *  call (here the warm-up's mean), then max(20, ⌈3 s/estimate⌉) samples capped at 2000. A call
 *  shorter than MIN_SAMPLE_MS is repeated back to back inside each sample and the sample divided
 *  by the count (the page's clock is too coarse to time it alone). */
function timePeer(description: string, run: () => unknown, quick: boolean): PeerTiming {
  const [minRepeats, targetMs, maxRepeats, warmup] = quick ? [5, 300, 50, 2] : [20, 3000, 2000, 3];
  const warmStart = performance.now();
  let warmCalls = 0;
  while (warmCalls < warmup || performance.now() - warmStart < MIN_WARMUP_MS) {
    run();
    warmCalls += 1;
  }
  const estimate = (performance.now() - warmStart) / warmCalls;
  const calls = Math.max(1, Math.ceil(MIN_SAMPLE_MS / estimate));
  const n = Math.min(maxRepeats, Math.max(minRepeats, Math.ceil(targetMs / (estimate * calls))));
  const times: number[] = [];
  for (let r = 0; r < n; r++) {
    const start = performance.now();
    for (let c = 0; c < calls; c++) run();
    times.push((performance.now() - start) / calls / 1000);
  }
  const sorted = [...times].sort((a, b) => a - b);
  const mid = n >> 1;
  const median = n % 2 ? (sorted[mid] ?? NaN) : ((sorted[mid - 1] ?? NaN) + (sorted[mid] ?? NaN)) / 2;
  return {
    median_s: median,
    min_s: sorted[0] ?? NaN,
    mean_s: times.reduce((a, b) => a + b, 0) / n,
    max_s: sorted[n - 1] ?? NaN,
    repeats: n,
    warmup: warmCalls,
    calls_per_sample: calls,
    description,
  };
}

/** Run every workload; the JSON uses the peer's keys (the solver of W4 is named in it). */
export function runPeer(core: Core, quick: boolean): Record<string, unknown> {
  const base = systems(BASE);
  const out: Record<string, unknown> = {
    _meta: {
      implementation: 'servodyn (WebAssembly in this browser)',
      user_agent: navigator.userAgent,
      timer_resolution_ms: timerResolution(),
      repeats_rule: `max(20, ceil(3 s / estimate)) samples capped at 2000; warm-up ≥ 3 calls and ≥ ${MIN_WARMUP_MS} ms (its mean is the estimate); calls under ${MIN_SAMPLE_MS} ms repeated back to back within a sample`,
      quick,
    },
  };
  const time = (key: string, what: string, run: () => unknown, check?: () => Record<string, unknown>) => {
    const t = timePeer(what, run, quick);
    if (check) t.check = check();
    out[key] = t;
  };
  time('W1', 'step of Gv and Gz, 10,000 samples', () => w1(core, base), () => {
    const [v, z] = w1(core, base);
    return { Gv_end: v[9999], Gz_end: z[9999], Gv_max: Math.max(...v) };
  });
  time('W1.control.step_response.PT2', 'step of Gv', () => core.step({ ...base.gv, ...STEP_GRID }));
  time('W1.control.step_response.IT2', 'step of Gz', () => core.step({ ...base.gz, ...STEP_GRID }));
  time('W2', 'bode of T, margins of L, nyquist of L (with encirclements)', () => w2(core, base), () => {
    const r = w2(core, base);
    return { gm: r.margins.gain_margin, pm: r.margins.phase_margin, count: r.nyquist.encirclements,
      mag_3_18: r.bode.mag[500], phase_1000: r.bode.phase_deg[999] };
  });
  time('W2.frequency_response', 'bode of T at 1000 w', () => core.bode({ ...base.closed, w: W_BODE }));
  time('W2.stability_margins', 'margins of L (and bandwidth)', () => core.margins(base.open));
  time('W2.nyquist_response', 'nyquist of L', () => core.nyquist({ ...base.open, w: W_NYQ }));
  time('W3', 'poles and zeros of G10, S10, LHMPD7', () => W3_SYSTEMS.map((d) => poleZero(core, d)), () => ({
    zeros: W3_SYSTEMS.map((d) => core.zeros(d).length),
  }));
  ['W3.tf10', 'W3.ss10', 'W3.lhmpd7'].forEach((key, k) => {
    const d = W3_SYSTEMS[k] as Description;
    time(key, `poles and zeros of ${key.slice(3)}`, () => poleZero(core, d));
  });
  for (const [key, method, what] of W4_METHODS) {
    const request = { ...W4_REQUEST, solver: { ...W4_REQUEST.solver, method } };
    time(`W4.${key}`, `simulate door, ${what}`, () => core.simulate(request), () => {
      const r = core.simulate(request);
      return { z_end: r.displacement[2000], n: r.t.length };
    });
  }
  time('W5', 'influence table, 9 systems (step, exact stepInfo, bode, margins)', () => w5(core), () => w5(core));
  time('W6', 'poles of feedback(300 Gz(A), 1), 500 areas', () => w6(core), () => ({ max_real_part: w6(core) }));
  time('W8', 'front-panel refresh: build, W1, W2, poles/zeros of Gv, Gz, T', () => w8(core, BASE), () => {
    const r = w8(core, BASE);
    return { gm: r.frequency.margins.gain_margin, count: r.frequency.nyquist.encirclements,
      T_poles: r.pz[2]?.[0] };
  });
  return out;
}
