// The browser benchmark (bench.html): the same work as the criterion benchmarks, timed in this
// browser's WebAssembly. Prints JSON into #result and the console.
import { errorMessage, loadCore } from './core';
import type { Core, LtiSystem } from './core';

/** Result of one benchmark: per-call times in milliseconds. */
interface BenchResult {
  name: string;
  median_ms: number;
  min_ms: number;
  max_ms: number;
  batches: number;
  calls_per_batch: number;
}

/** Coefficients (highest power first) of the product of the given polynomial factors. */
function multiply(factors: number[][]): number[] {
  return factors.reduce<number[]>(
    (acc, f) => {
      const out = new Array<number>(acc.length + f.length - 1).fill(0);
      acc.forEach((a, i) => f.forEach((b, j) => (out[i + j] = (out[i + j] ?? 0) + a * b)));
      return out;
    },
    [1],
  );
}

/** 3 states: a real pole and a lightly damped pair, 1/((s + 1)(s² + 0.8 s + 4)). */
const THREE_STATE: LtiSystem = { tf: { num: [4], den: multiply([[1, 1], [1, 0.8, 4]]), delay: 0 } };
/** 6-state loop: servo-like K/(s (s + 2)(s² + 0.6 s + 9)(s² + 4 s + 100)) · (s + 1). */
const SIX_STATE: LtiSystem = {
  tf: { num: [900, 900], den: multiply([[1, 0], [1, 2], [1, 0.6, 9], [1, 4, 100]]), delay: 0 },
};
/** 10 states: five damped pairs spread over two decades. */
const TEN_STATE: LtiSystem = {
  tf: {
    num: [1],
    den: multiply([1, 3, 10, 30, 100].map((w) => [1, 0.4 * w, w * w])),
    delay: 0,
  },
};

/** Median of a non-empty list. */
function median(values: number[]): number {
  const sorted = [...values].sort((a, b) => a - b);
  const mid = sorted.length >> 1;
  return sorted.length % 2 ? (sorted[mid] as number) : ((sorted[mid - 1] as number) + (sorted[mid] as number)) / 2;
}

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

function runAll(core: Core, batches: number): BenchResult[] {
  const frequencies = Float64Array.from({ length: 1000 }, (_, i) => 10 ** (-2 + (5 * i) / 999));
  return [
    bench('step_3_states_10000_samples', batches, () => core.step({ ...THREE_STATE, t_end: 20, n: 10000 })),
    bench('bode_6_state_loop_1000_frequencies', batches, () => core.bode({ ...SIX_STATE, w: frequencies })),
    bench('poles_10_states', batches, () => core.poles(TEN_STATE)),
  ];
}

const output = document.getElementById('result');
if (!output) throw new Error('bench.html has no #result element');
const batches = Math.max(1, Number(new URLSearchParams(location.search).get('repeat') ?? 31) || 31);

loadCore()
  .then((core) => {
    const json = JSON.stringify({ user_agent: navigator.userAgent, benchmarks: runAll(core, batches) }, null, 2);
    output.textContent = json;
    output.dataset['done'] = '';
    console.log(json);
  })
  .catch((err: unknown) => {
    output.textContent = `benchmark failed: ${errorMessage(err)}`;
    throw err;
  });
