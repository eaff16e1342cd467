// The exercise's Web Worker: it holds the parsed exercise and scores the design of each frame
// off the main thread, so that a slider keeps the frame rate even when a goal needs the study
// figures (their dense characteristics cost as much as the figure table, which runs in the
// panel's worker for the same reason). Replies echo the request id (scorer.ts drops stale ones).
import type { Core } from '../core';
import { errorMessage, loadCore } from '../core';
import type { ScoreReply, ScoreRequest } from './scorer';

const ready = loadCore();
let exercise: InstanceType<Core['Exercise']> | null = null;

self.addEventListener('message', (event: MessageEvent<ScoreRequest>) => {
  const job = event.data;
  void ready.then((core) => {
    let reply: ScoreReply;
    try {
      if (job.text !== undefined) exercise = new core.Exercise(job.text);
      if (!exercise) throw new Error('no exercise loaded');
      reply = { id: job.id, ok: true, checklist: exercise.evaluate(job.design) };
    } catch (err) {
      reply = { id: job.id, ok: false, error: errorMessage(err) };
    }
    (self as unknown as Worker).postMessage(reply);
  });
});
