// Messages between the page and the worker, and the page-side client that drops stale replies:
// each kind of job keeps only its latest request id, and an older reply is ignored.
import type {
  Frame, FrameRequest, InfluenceRequest, InfluenceTable, LocusRequest, LocusResult, SweepRequest, SweepResult,
} from '../core';

/** A job for the worker. `figures` and `simulate` are the views of a frame the core deferred
 *  (the same frame request, `views` set to them): two kinds, so a slow nonlinear simulation
 *  never holds back the figures of the latest frame. */
export type Job =
  | { id: number; kind: 'simulate'; request: FrameRequest }
  | { id: number; kind: 'sweep'; request: SweepRequest }
  | { id: number; kind: 'influence'; request: InfluenceRequest }
  | { id: number; kind: 'locus'; request: LocusRequest }
  | { id: number; kind: 'figures'; request: FrameRequest };

interface Results {
  simulate: Frame;
  sweep: SweepResult;
  influence: InfluenceTable;
  locus: LocusResult;
  figures: Frame;
}

/** The worker's answer. */
export type JobReply =
  | { [K in keyof Results]: { id: number; kind: K; ok: true; result: Results[K] } }[keyof Results]
  | { id: number; kind: Job['kind']; ok: false; error: string };

/** Runs jobs in the worker; `run` resolves with the latest job's result or rejects with the
 *  core's message; a superseded job's promise never settles. */
export interface JobClient {
  run<K extends keyof Results>(kind: K, request: Extract<Job, { kind: K }>['request']): Promise<Results[K]>;
  /** Jobs sent and not yet answered (for a busy indicator). */
  pending(): number;
}

/** Start the worker. */
export function createJobClient(onBusy: (busy: number) => void): JobClient {
  const worker = new Worker(new URL('./worker.ts', import.meta.url), { type: 'module' });
  let nextId = 1;
  const latest = new Map<string, number>();
  const waiting = new Map<number, { resolve: (r: unknown) => void; reject: (e: Error) => void }>();
  // A worker that cannot start (e.g. blocked by a host page's CSP) fails every waiting job.
  worker.addEventListener('error', (event) => {
    const message = `the background worker failed: ${event.message || 'it could not be loaded'}`;
    waiting.forEach((h) => h.reject(new Error(message)));
    waiting.clear();
    onBusy(0);
  });
  worker.addEventListener('message', (event: MessageEvent<JobReply>) => {
    const reply = event.data;
    const handlers = waiting.get(reply.id);
    waiting.delete(reply.id);
    onBusy(waiting.size);
    if (!handlers || latest.get(reply.kind) !== reply.id) return; // stale: dropped
    if (reply.ok) handlers.resolve(reply.result);
    else handlers.reject(new Error(reply.error));
  });
  return {
    run: (kind, request) =>
      new Promise((resolve, reject) => {
        const id = nextId++;
        latest.set(kind, id);
        waiting.set(id, { resolve: resolve as (r: unknown) => void, reject });
        onBusy(waiting.size);
        worker.postMessage({ id, kind, request } as Job);
      }),
    pending: () => waiting.size,
  };
}
