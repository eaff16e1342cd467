// The page-side runner of the core's assisted optimisation (`optimizeDesign`, i.e. `servodyn
// optimize`). Its request and result are the core's types (crate/src/control/optimise.rs),
// generated into core.ts. A run cannot read messages while it works, so cancelling terminates
// the worker and starts a fresh one (as the measured-data view does for fits).
import type { FitProgress, OptimiseRequest, OptimiseResult } from '../core';

export type { Constraint, DesignParameter, LoopMetrics, Objective, OptimiseRequest, OptimiseResult } from '../core';

/** One progress report: iteration, evaluations so far and the best value. */
export type OptimiseStep = Pick<FitProgress, 'iteration' | 'evaluations' | 'best_value'>;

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
