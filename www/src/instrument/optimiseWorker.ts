// The optimisation worker: its own copy of the WebAssembly core runs `optimizeDesign` and posts
// each iteration's best value. Cancelling terminates this worker (a running optimisation
// cannot read messages), so the progress callback never asks the core to stop.
import { errorMessage, loadCore } from '../core';
import type { OptimiseJob, OptimiseReply } from './optimise';

const ready = loadCore();
const post = (reply: OptimiseReply): void => (self as unknown as Worker).postMessage(reply);

self.addEventListener('message', (event: MessageEvent<OptimiseJob>) => {
  const { id, request } = event.data;
  void ready.then((core) => {
    try {
      const result = core.optimizeDesign(request, (p) => {
        post({ id, kind: 'progress', step: { iteration: p.iteration, evaluations: p.evaluations, best_value: p.best_value } });
        return false;
      });
      post({ id, kind: 'done', result });
    } catch (err) {
      post({ id, kind: 'error', message: errorMessage(err) });
    }
  });
});
