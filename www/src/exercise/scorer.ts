// Scoring the student's design: one checklist per frame from the exercise's worker (worker.ts),
// at most one job in flight — while the worker is busy only the newest design waits, so a slow
// checklist never queues up behind the slider. Without a worker (a host page's CSP may forbid
// it) the same call runs on the page.
import type { Core, Checklist, LoopRequest } from '../core';
import { errorMessage } from '../core';

/** A job for the worker: the exercise's text (first job only) and a design. */
export interface ScoreRequest { id: number; text?: string; design: LoopRequest }

/** The worker's answer. */
export type ScoreReply = { id: number; ok: true; checklist: Checklist } | { id: number; ok: false; error: string };

/** A checklist of a design, or the core's one-line refusal. */
export type Score = { design: LoopRequest; checklist: Checklist } | { design: LoopRequest; error: string };

/** Score designs of the exercise `local` parsed from `text` (the worker parses its own copy);
 *  `onScore` gets each answer for the newest design sent. */
export function createScorer(local: InstanceType<Core['Exercise']>, text: string, onScore: (s: Score) => void): { score(design: LoopRequest): void } {
  let worker: Worker | null = null;
  try {
    worker = new Worker(new URL('./worker.ts', import.meta.url), { type: 'module' });
  } catch {
    worker = null;
  }
  const onPage = (design: LoopRequest): void => {
    try {
      onScore({ design, checklist: local.evaluate(design) });
    } catch (err) {
      onScore({ design, error: errorMessage(err) });
    }
  };
  let nextId = 1;
  let inFlight: { id: number; design: LoopRequest } | null = null;
  let waiting: LoopRequest | null = null;
  let first = true;
  const send = (design: LoopRequest): void => {
    if (!worker) { onPage(design); return; }
    inFlight = { id: nextId++, design };
    const job: ScoreRequest = first ? { id: inFlight.id, text, design } : { id: inFlight.id, design };
    first = false;
    worker.postMessage(job);
  };
  worker?.addEventListener('message', (event: MessageEvent<ScoreReply>) => {
    const reply = event.data;
    if (!inFlight || reply.id !== inFlight.id) return;
    const design = inFlight.design;
    inFlight = null;
    if (waiting) {
      const next = waiting;
      waiting = null;
      send(next);
      return; // this answer is already stale
    }
    onScore(reply.ok ? { design, checklist: reply.checklist } : { design, error: reply.error });
  });
  // A worker that cannot start: score on the page from now on.
  worker?.addEventListener('error', () => {
    worker = null;
    const pending = waiting ?? inFlight?.design ?? null;
    inFlight = null;
    waiting = null;
    if (pending) onPage(pending);
  });
  return {
    score: (design) => {
      if (inFlight) waiting = design;
      else send(design);
    },
  };
}
