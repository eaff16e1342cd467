// The page's side of the worker: one request at a time, answered by a promise; progress goes to
// a callback. Cancelling terminates the worker (a fit running inside it cannot read messages)
// and starts a fresh one for the next request.
import type { ColumnMapping, FitProblem, FitReport, ImportedTable, ImportOptions, TimeWindow } from '../core';
import type { FitStep, Reply, Request } from './protocol';

/** An import's progress: bytes read of `total`, rows parsed. */
export interface ImportProgress {
  bytes: number;
  total: number;
  rows: number;
}

/** An imported table with the time the worker took. */
export interface Imported {
  table: ImportedTable;
  bytes: number;
  ms: number;
}

/** Thrown (rejected) when a request is cancelled. */
export class Cancelled extends Error {
  constructor() {
    super('cancelled');
  }
}

type Pending = {
  resolve: (value: never) => void;
  reject: (err: Error) => void;
  progress: (reply: Reply) => void;
};

/** A worker that imports files and runs fits. */
export class MeasuredWorker {
  private worker: Worker;
  private nextId = 1;
  private pending = new Map<number, Pending>();

  constructor() {
    this.worker = this.spawn();
  }

  /** Stream `file` through the core's CsvImport in the worker. */
  importFile(file: Blob, options: ImportOptions, onProgress: (p: ImportProgress) => void): Promise<Imported> {
    return this.send<Imported>({ id: 0, kind: 'import', file, options }, (reply) => {
      if (reply.kind === 'import-progress') onProgress({ bytes: reply.bytes, total: reply.total, rows: reply.rows });
    });
  }

  /** Fit `problem` to the table's measurement in the worker. */
  fit(
    table: ImportedTable,
    mapping: ColumnMapping,
    window: TimeWindow,
    problem: FitProblem,
    onProgress: (step: FitStep) => void,
  ): Promise<FitReport> {
    return this.send<FitReport>({ id: 0, kind: 'fit', table, mapping, window, problem }, (reply) => {
      if (reply.kind === 'fit-progress') onProgress(reply.step);
    });
  }

  /** Stop whatever runs: its promise rejects with `Cancelled`; the worker is replaced. */
  cancel(): void {
    this.worker.terminate();
    for (const p of this.pending.values()) p.reject(new Cancelled());
    this.pending.clear();
    this.worker = this.spawn();
  }

  private send<T>(request: Request, progress: (reply: Reply) => void): Promise<T> {
    const id = this.nextId++;
    return new Promise<T>((resolve, reject) => {
      this.pending.set(id, { resolve: resolve as (value: never) => void, reject, progress });
      this.worker.postMessage({ ...request, id });
    });
  }

  private spawn(): Worker {
    const worker = new Worker(new URL('./worker.ts', import.meta.url), { type: 'module' });
    worker.onmessage = (event: MessageEvent<Reply>) => {
      const reply = event.data;
      const p = this.pending.get(reply.id);
      if (!p) return;
      switch (reply.kind) {
        case 'imported':
          this.pending.delete(reply.id);
          p.resolve({ table: reply.table, bytes: reply.bytes, ms: reply.ms } as never);
          break;
        case 'fitted':
          this.pending.delete(reply.id);
          p.resolve(reply.report as never);
          break;
        case 'error':
          this.pending.delete(reply.id);
          p.reject(new Error(reply.message));
          break;
        default:
          p.progress(reply);
      }
    };
    worker.onerror = (event) => {
      for (const p of this.pending.values()) p.reject(new Error(`the worker failed: ${event.message}`));
      this.pending.clear();
    };
    return worker;
  }
}
