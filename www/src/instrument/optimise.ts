// The optimisation's documents (the core's `optimizeDesign`, i.e. `servodyn optimize`) and the
// page-side runner. The core's binding is typed `object` in its .d.ts; these are its records
// (crate/src/control/optimise.rs). A run cannot read messages while it works, so cancelling
// terminates the worker and starts a fresh one (as the measured-data view does for fits).
import type { LoopRequest, PrecisionField } from '../core';

/** One varied parameter: `controller.K_P`, `plant.A`, … within [lower, upper]. */
export interface DesignParameter { key: string; lower: number; upper: number; start?: number }

/** What to minimise. */
export type Objective = { kind: 'ise' | 'itae' | 'rise_time' | 'settling_time' };

/** A constraint `g ≤ 0` (overshoot in %, phase margin in °, gain margin as a ratio,
 *  bandwidth in rad/s, or every closed-loop pole inside a precision field). */
export type Constraint =
  | { kind: 'overshoot_max' | 'phase_margin_min' | 'gain_margin_min' | 'bandwidth_min'; value: number }
  | { kind: 'field'; field: PrecisionField };

/** The request (`OptimiseRequest`). */
export interface OptimiseRequest {
  design: LoopRequest;
  parameters: DesignParameter[];
  objective: Objective;
  constraints: Constraint[];
  options: { max_iterations: number };
}

/** A design's figures (the subset the panel shows). */
export interface LoopMetrics {
  rise_time: number | null; settling_time: number | null; overshoot: number | null; ise: number; itae: number;
  bandwidth: number | null; gain_margin: number | null; phase_margin: number | null; stable: boolean; in_field: boolean;
}

/** The result (`OptimiseResult`). */
export interface OptimiseResult {
  keys: string[];
  x: number[];
  value: number;
  constraints: { value: number; holds: boolean }[];
  feasible: boolean;
  termination: string;
  iterations: number;
  evaluations: number;
  history: number[];
  before: { x: number[]; metrics: LoopMetrics };
  after: { x: number[]; metrics: LoopMetrics };
}

/** One progress report: iteration, evaluations so far and the best value. */
export interface OptimiseStep { iteration: number; evaluations: number; best_value: number }

/** Page → worker. */
export interface OptimiseJob { id: number; request: OptimiseRequest }

/** Worker → page. */
export type OptimiseReply =
  | { id: number; kind: 'progress'; step: OptimiseStep }
  | { id: number; kind: 'done'; result: OptimiseResult }
  | { id: number; kind: 'error'; message: string };

/** Thrown (rejected) when a run is cancelled. */
export class Cancelled extends Error {
  constructor() {
    super('cancelled');
  }
}

/** Runs one optimisation at a time in its own worker. */
export class Optimiser {
  private worker: Worker;
  private nextId = 1;
  private pending: { id: number; resolve: (r: OptimiseResult) => void; reject: (e: Error) => void; progress: (s: OptimiseStep) => void } | null = null;

  constructor() {
    this.worker = this.spawn();
  }

  /** Run `request`; `onProgress` after every iteration. */
  run(request: OptimiseRequest, onProgress: (s: OptimiseStep) => void): Promise<OptimiseResult> {
    if (this.pending) this.cancel();
    const id = this.nextId++;
    return new Promise((resolve, reject) => {
      this.pending = { id, resolve, reject, progress: onProgress };
      this.worker.postMessage({ id, request } satisfies OptimiseJob);
    });
  }

  /** Stop the run: its promise rejects with `Cancelled`; the worker is replaced. */
  cancel(): void {
    this.worker.terminate();
    this.pending?.reject(new Cancelled());
    this.pending = null;
    this.worker = this.spawn();
  }

  private spawn(): Worker {
    const worker = new Worker(new URL('./optimiseWorker.ts', import.meta.url), { type: 'module' });
    worker.onmessage = (event: MessageEvent<OptimiseReply>) => {
      const reply = event.data;
      const p = this.pending;
      if (!p || p.id !== reply.id) return;
      if (reply.kind === 'progress') { p.progress(reply.step); return; }
      this.pending = null;
      if (reply.kind === 'done') p.resolve(reply.result);
      else p.reject(new Error(reply.message));
    };
    worker.onerror = (event) => {
      this.pending?.reject(new Error(`the optimisation worker failed: ${event.message || 'it could not be loaded'}`));
      this.pending = null;
    };
    return worker;
  }
}
