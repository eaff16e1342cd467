// The browser benchmark (bench.html): the same work as the criterion benchmarks, timed in this
// browser's WebAssembly. Prints JSON into #result and the console. The single analyses run on
// the full module (the first screen's has no step, Bode, poles, influence or locus door); the
// panel's frame runs on the first screen's module, as on the instrument (benchPanel.ts).
import { runPeer } from './bench/peer';
import { median } from './bench/stats';
import { errorMessage, loadLabCore } from './core';
import type { Description, LabCore, LocusRequest } from './core';
import { benchPanelFrame } from './benchPanel';

/** Result of one benchmark: per-call times in milliseconds. */
interface BenchResult {
  name: string;
  median_ms: number;
  min_ms: number;
  max_ms: number;
  batches: number;
  calls_per_batch: number;
}

// The systems of crate/benches/lti.rs (criterion), so that native and browser figures compare.
/** 3 states: 60/(35.7 s³ + 464.3 s² + 3600.6 s + 100), 10,000 samples over 2 s. */
const THREE_STATE: Description = {
  tf: { num: [60], den: [35.7, 464.3, 3600.6, 100] },
  t_end: 2,
  n: 10000,
};
/** 6-state loop: PID-like (2.4 s² + 8.2 s + 4)/(0.05 s² + s) times 1/(s⁴ + 1.06 s³ + 3.8 s² +
 *  12.2 s + 4), as one transfer function whose denominator is the product of the two, written
 *  out (criterion connects the two in series in state space). */
const SIX_STATE: Description = {
  tf: { num: [2.4, 8.2, 4], den: [0.05, 1.053, 1.25, 4.41, 12.4, 4, 0] },
};
/** 10 states: denominator coefficients 1, 1.5, 2, …, 6. */
const TEN_STATE: Description = {
  tf: { num: [1], den: Array.from({ length: 11 }, (_, k) => 1 + 0.5 * k) },
};

// The workloads of crate/benches/analysis.rs (target: each < 20 ms, so the panel can recompute
// them while a slider moves).
/** The pneumatic motor under a proportional position loop (block diagram), poles against the
 *  IT2's time constant over 500 values. */
const P_LOOP_LOCUS: LocusRequest = {
  system: {
    blocks: {
      feedback: {
        forward: {
          series: [
            { block: { kind: 'p', params: { K: 300 } } },
            { block: { kind: 'it2', params: { K_I: 0.01667, T: 0.0407, zeta: 0.26 } } },
          ],
        },
        feedback: { block: { kind: 'p', params: { K: 1 } } },
      },
    },
  } as Description,
  parameter: 'b1.T',
  values: { kind: 'linear', from: 0.01, to: 0.1, n: 500 },
};

/** Warm-up time (ms): lets the engine tier the WebAssembly up to its optimising compiler. */
const WARM_UP_MS = 300;
/** Target duration of one timed batch (ms), well above performance.now()'s coarse resolution. */
const BATCH_MS = 20;

/** Time `run`: warm up, size a batch to last about BATCH_MS, then time `batches` batches. */
function bench(name: string, batches: number, run: () => unknown): BenchResult {
  let warmCalls = 0;
  const warmStart = performance.now();
  while (performance.now() - warmStart < WARM_UP_MS) {
    run();
    warmCalls += 1;
  }
  const estimate = (performance.now() - warmStart) / warmCalls;
  const calls = Math.max(1, Math.ceil(BATCH_MS / estimate));
  const perCall: number[] = [];
  for (let b = 0; b < batches; b++) {
    const start = performance.now();
    for (let i = 0; i < calls; i++) run();
    perCall.push((performance.now() - start) / calls);
  }
  return {
    name,
    median_ms: median(perCall),
    min_ms: Math.min(...perCall),
    max_ms: Math.max(...perCall),
    batches,
    calls_per_batch: calls,
  };
}

function runAll(core: LabCore, batches: number): BenchResult[] {
  const frequencies = Float64Array.from({ length: 1000 }, (_, i) => 10 ** (-2 + (5 * i) / 999));
  return [
    bench('step_3_states_10000_samples', batches, () => core.step(THREE_STATE)),
    bench('bode_6_states_1000_frequencies', batches, () => core.bode({ ...SIX_STATE, w: frequencies })),
    bench('poles_10_states', batches, () => core.poles(TEN_STATE)),
    bench('influence_table_lpm_3x3', Math.min(batches, 11), () => core.influence({ preset: 'table1' })),
    bench('parametric_locus_500_steps', Math.min(batches, 11), () => core.locus(P_LOOP_LOCUS)),
  ];
}

const output = document.getElementById('result');
if (!output) throw new Error('bench.html has no #result element');
const query = new URLSearchParams(location.search);
const batches = Math.max(1, Number(query.get('repeat') ?? 31) || 31);
// `?peer` (`&quick` for a smoke run): the peer benchmark's W1–W8 instead (src/bench/peer.ts).
const peer = query.has('peer');

// `?frame`: the panel's frame alone (for a profile of the drag, e.g. with Chromium's profiler).
const frameOnly = query.has('frame');

const run: Promise<unknown> = peer
  ? loadLabCore().then((lab) => runPeer(lab, query.has('quick')))
  : loadLabCore().then(async (core) => ({
      user_agent: navigator.userAgent,
      benchmarks: frameOnly ? [] : runAll(core, batches),
      frame: await benchPanelFrame(Math.max(30, 4 * batches)),
    }));
run
  .then((result) => {
    const json = JSON.stringify(result, null, 2);
    output.textContent = json;
    output.dataset['done'] = '';
    console.log(json);
  })
  .catch((err: unknown) => {
    output.textContent = `benchmark failed: ${errorMessage(err)}`;
    throw err;
  });
