// The one Web Worker, for work that cannot fit a frame: the views of a frame the core deferred
// (the dynamic figures on dense 10 000-sample characteristics, ≈ 11 ms; a nonlinear simulation), sweeps, influence tables, parametric loci, the
// assisted optimisation, CSV import (a File's byte stream pushed chunk by chunk through the core's
// csvImport*, the table kept in the core's memory: csvImportKeep), the kept record's comparison
// with the instrument's design and identification. Its first message is the WebAssembly module the page compiled
// (core.ts): the first screen's (the deferred views of a frame), or the full one (`lab`) for
// sweeps, influence tables, loci, the optimiser, CSV import and the fit, whose glue is loaded
// only then. Nothing is downloaded or compiled again here. Each job's
// replies echo its id, so the client (jobs.ts) can drop stale answers.
import type { CoreKind, LabCore } from '../core';
import { errorMessage, frame, instantiateCore, startLabCore } from '../core';
import { NO_RECORD, type Count, type FromWorker, type JobKind, type Jobs, type ToWorker } from './jobs';

/** Why a job of the full module fails on a worker of the first screen's. */
const FULL_ONLY = 'this job runs on the full module: this worker was started with the first screen\'s';

/** Fewest milliseconds between two progress messages of one import, sweep, influence table or
 *  locus. */
const PROGRESS_INTERVAL_MS = 30;

/** The full core when this worker was started with it; null with the first screen's, whose
 *  functions the handlers import by name (core.ts), so the bundle keeps only their glue. */
type Instance = LabCore | null;

type Handler<K extends JobKind> = (lab: Instance, request: Jobs[K]['request'], progress: (p: Jobs[K]['progress']) => void) => Jobs[K]['result'] | Promise<Jobs[K]['result']>;

const post = (reply: FromWorker): void => (self as unknown as Worker).postMessage(reply);

/** Whether the core keeps an imported record (the last import that succeeded). */
let kept = false;

/** The full core, or the error of a job sent to a worker of the first screen's module. */
function full(lab: Instance): LabCore {
  if (!lab) throw new Error(FULL_ONLY);
  return lab;
}

/** The full core with a kept record, or the error the page answers by importing its file again. */
function withRecord(lab: Instance): LabCore {
  const core = full(lab);
  if (!kept) throw new Error(NO_RECORD);
  return core;
}

/** Stream `file` through the core's import (csvImportStart/Push), the table kept in the core
 *  (csvImportKeep); progress at most every PROGRESS_INTERVAL_MS. */
const importFile: Handler<'import'> = async (lab, { file, options }, progress) => {
  if (!lab) throw new Error(FULL_ONLY);
  const started = performance.now();
  const parser = lab.csvImportStart(options);
  const reader = file.stream().getReader();
  let last = 0;
  try {
    for (;;) {
      const { done, value } = await reader.read();
      if (done) break;
      const read = lab.csvImportPush(parser, value);
      const now = performance.now();
      if (now - last >= PROGRESS_INTERVAL_MS) {
        last = now;
        progress({ bytes: read.bytes, rows: read.rows, total: file.size });
      }
    }
    const summary = lab.csvImportKeep(parser);
    kept = true;
    return { summary, bytes: file.size, ms: performance.now() - started };
  } finally {
    lab.csvImportAbort(parser); // a no-op after csvImportKeep
    reader.releaseLock();
  }
};

/** The exercise last scored, parsed once for all the frames that score it (the core's handle). */
let exercise: { text: string; handle: number } | null = null;

/** The handle of the exercise of `text`, opened (parsed and validated) on its first job only;
 *  the one scored before is closed. */
function exerciseOf(lab: LabCore, text: string): number {
  if (exercise?.text !== text) {
    const handle = lab.exerciseOpen(text);
    if (exercise) lab.exerciseClose(exercise.handle);
    exercise = { text, handle };
  }
  return exercise.handle;
}

/** The core's `(done, total)` callback of a sweep, influence table or locus, posted at most every
 *  PROGRESS_INTERVAL_MS (and always at the last value). */
function counted(progress: (p: Count) => void): (done: number, total: number) => void {
  let last = -Infinity;
  return (done, total) => {
    const now = performance.now();
    if (done < total && now - last < PROGRESS_INTERVAL_MS) return;
    last = now;
    progress({ done, total });
  };
}

// A running optimisation or fit cannot read messages: cancelling terminates this worker, so the
// progress callbacks never ask the core to stop (they return false).
const HANDLERS: { [K in JobKind]: Handler<K> } = {
  simulate: (lab, request) => (lab ?? { frame }).frame(request),
  sweep: (lab, request, progress) => full(lab).sweep(request, counted(progress)),
  influence: (lab, request, progress) => full(lab).influence(request, counted(progress)),
  locus: (lab, request, progress) => full(lab).locus(request, counted(progress)),
  figures: (lab, request) => (lab ?? { frame }).frame(request),
  optimise: (lab, request, progress) => {
    return full(lab).optimizeDesign(request, (p) => {
      progress({ iteration: p.iteration, evaluations: p.evaluations, best_value: p.best_value });
      return false;
    }) as Jobs['optimise']['result'];
  },
  import: importFile,
  score: (lab, { text, design }) => {
    const core = full(lab);
    return core.exerciseEvaluate(exerciseOf(core, text), design);
  },
  compare: (lab, { mapping, window, request }) => withRecord(lab).keptCompareDesign(mapping, window, request),
  fit: (lab, { mapping, window, problem }, progress) =>
    withRecord(lab).keptFitDesign(mapping, window, problem, (p) => {
      progress({ iteration: p.iteration, evaluations: p.evaluations, best_x: Array.from(p.best_x), best_value: p.best_value });
      return false;
    }),
};

let ready: Promise<Instance> = Promise.reject(new Error('the worker was sent a job before the core'));
ready.catch(() => undefined);

/** Start the instance from the page's compiled module. */
async function start(module: WebAssembly.Module, variant: CoreKind): Promise<Instance> {
  if (variant === 'lab') return startLabCore(module);
  await instantiateCore(module);
  return null;
}

async function perform<K extends JobKind>(job: { id: number; kind: K; request: Jobs[K]['request'] }): Promise<void> {
  const { id, kind } = job;
  let reply: FromWorker;
  try {
    const lab = await ready;
    const progress = (p: Jobs[K]['progress']): void => post({ id, kind, state: 'progress', progress: p } as FromWorker);
    const result = await HANDLERS[kind](lab, job.request, progress);
    reply = { id, kind, state: 'done', result } as FromWorker;
  } catch (err) {
    // A trap (panic, out of memory) leaves the instance unusable: the page restarts this worker.
    const fatal = err instanceof WebAssembly.RuntimeError;
    reply = { id, kind, state: 'error', error: errorMessage(err), ...(fatal ? { fatal } : {}) };
  }
  post(reply);
}

self.addEventListener('message', (event: MessageEvent<ToWorker>) => {
  const message = event.data;
  if (message.kind === 'core') ready = start(message.module, message.variant);
  else void perform(message);
});
