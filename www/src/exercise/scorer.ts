// Scoring the student's design: one checklist per frame from the instrument's one Web Worker
// (instrument/worker.ts, job `score` on the full module), at most one job in flight — while the
// worker is busy only the newest design waits, so a slow checklist never queues up behind the
// slider. When the worker cannot run (a host page's CSP may forbid it) the same call runs on
// the page.
import type { Checklist, LabCore, LoopRequest } from '../core';
import { errorMessage } from '../core';
import { createJobClient, WORKER_FAILED } from '../instrument/jobs';

/** A checklist of a design, or the core's one-line refusal. */
export type Score = { design: LoopRequest; checklist: Checklist } | { design: LoopRequest; error: string };

/** Score designs of the exercise `text`, open on the page as `core`'s handle `local` (the worker
 *  opens its own copy); `onScore` gets each answer for the newest design sent. */
export function createScorer(core: LabCore, local: number, text: string, onScore: (s: Score) => void): { score(design: LoopRequest): void } {
  const jobs = createJobClient(() => undefined, 'lab');
  let onPageOnly = false;
  const onPage = (design: LoopRequest): void => {
    try {
      onScore({ design, checklist: core.exerciseEvaluate(local, design) });
    } catch (err) {
      onScore({ design, error: errorMessage(err) });
    }
  };
  let inFlight: LoopRequest | null = null;
  let waiting: LoopRequest | null = null;
  const settle = (design: LoopRequest, score: Score | null): void => {
    inFlight = null;
    if (waiting) {
      const next = waiting;
      waiting = null;
      send(next);
      return; // this answer is already stale
    }
    if (score) onScore(score);
    else onPage(design);
  };
  const send = (design: LoopRequest): void => {
    if (onPageOnly) { onPage(design); return; }
    inFlight = design;
    jobs.run('score', { text, design }).then(
      (checklist) => settle(design, { design, checklist }),
      (err: unknown) => {
        const message = errorMessage(err);
        // A worker that cannot start: score on the page from now on.
        if (message.startsWith(WORKER_FAILED)) onPageOnly = true;
        settle(design, onPageOnly ? null : { design, error: message });
      },
    );
  };
  return {
    score: (design) => {
      if (inFlight) waiting = design;
      else send(design);
    },
  };
}
