// The measured-data worker: loads its own copy of the WebAssembly core and runs imports (a
// File's byte stream pushed chunk by chunk through CsvImport, progress posted as it goes) and
// fits (progress after every accepted step), so the page never waits on either.
import init, { CsvImport, fit } from '../../pkg/servodyn.js';
import wasmUrl from '../../pkg/servodyn_bg.wasm?url';

import type { ImportedTable } from '../core';
import type { Reply, Request } from './protocol';

const ready = init({ module_or_path: wasmUrl });

/** Fewest milliseconds between two progress messages of one import. */
const PROGRESS_INTERVAL_MS = 30;

const post = (reply: Reply, transfer: Transferable[] = []): void => self.postMessage(reply, { transfer });

const message = (err: unknown): string => (err instanceof Error ? err.message : String(err));

async function importFile(id: number, file: Blob, options: Request & { kind: 'import' }): Promise<void> {
  const started = performance.now();
  const parser = new CsvImport(options.options);
  const reader = file.stream().getReader();
  let last = 0;
  try {
    for (;;) {
      const { done, value } = await reader.read();
      if (done) break;
      const progress = parser.push(value);
      const now = performance.now();
      if (now - last >= PROGRESS_INTERVAL_MS) {
        last = now;
        post({ id, kind: 'import-progress', bytes: progress.bytes, rows: progress.rows, total: file.size });
      }
    }
    const table: ImportedTable = parser.finish();
    const buffers = [...table.columns.map((c) => c.values.buffer), table.lines.buffer];
    post({ id, kind: 'imported', table, bytes: file.size, ms: performance.now() - started }, buffers);
  } finally {
    parser.free();
    reader.releaseLock();
  }
}

self.onmessage = async (event: MessageEvent<Request>): Promise<void> => {
  const request = event.data;
  try {
    await ready;
    if (request.kind === 'import') {
      await importFile(request.id, request.file, request);
    } else {
      const report = fit(request.table, request.mapping, request.window, request.problem, (p) => {
        post({
          id: request.id,
          kind: 'fit-progress',
          step: {
            iteration: p.iteration,
            evaluations: p.evaluations,
            best_x: Array.from(p.best_x),
            best_value: p.best_value,
          },
        });
        return false; // cancelling is done by terminating the worker (a running fit cannot read messages)
      });
      post({ id: request.id, kind: 'fitted', report });
    }
  } catch (err) {
    post({ id: request.id, kind: 'error', message: message(err) });
  }
};
