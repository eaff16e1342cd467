// The Web Worker for work that cannot fit a frame: the views of a frame the core deferred (the
// dynamic figures on dense 10 000-sample characteristics, ≈ 11 ms; a nonlinear simulation), sweeps, influence tables and parametric loci. It loads the same WebAssembly core; each message carries a
// request id that the reply echoes, so the page can drop stale answers.
import { errorMessage, loadCore } from '../core';
import type { Job, JobReply } from './jobs';

const ready = loadCore();

self.addEventListener('message', (event: MessageEvent<Job>) => {
  const job = event.data;
  void ready.then((core) => {
    let reply: JobReply;
    try {
      switch (job.kind) {
        case 'simulate':
        case 'figures':
          reply = { id: job.id, kind: job.kind, ok: true, result: core.frame(job.request) };
          break;
        case 'sweep':
          reply = { id: job.id, kind: job.kind, ok: true, result: core.sweep(job.request) };
          break;
        case 'influence':
          reply = { id: job.id, kind: job.kind, ok: true, result: core.influence(job.request) };
          break;
        case 'locus':
          reply = { id: job.id, kind: job.kind, ok: true, result: core.locus(job.request) };
          break;
      }
    } catch (err) {
      reply = { id: job.id, kind: job.kind, ok: false, error: errorMessage(err) };
    }
    (self as unknown as Worker).postMessage(reply);
  });
});
