// The project file: `{"servodyn": "project", "schema": 1, "saved": "<ISO time>", "state": {…}}`.
// `schema` numbers the file format; a file of an older schema is brought up to date by the
// chain of MIGRATIONS before it is checked, a newer one is refused with a clear message.
import type { PanelState } from '../panelState';
import { exactRecord, number, shallow, StateError } from './check';
import type { Vocabulary } from './panelSchema';
import { checkPanelState } from './panelSchema';

/** The schema this build writes. */
export const PROJECT_SCHEMA = 1;
/** Largest file read (bytes): a real project is a few kB. */
export const MAX_PROJECT_BYTES = 1_000_000;

/**
 * `MIGRATIONS[n]` turns the `state` of a schema-n file into that of schema n + 1. None yet: when
 * `PanelState` changes shape, bump PROJECT_SCHEMA (and the URL key in urlCodec.ts), and add the
 * step here, e.g. `1: (s) => ({ ...record(s, 'state'), newField: 0 })`.
 */
const MIGRATIONS: Readonly<Record<number, (state: unknown) => unknown>> = {};

/** The file text for `state`. */
export function projectFile(state: PanelState, saved = new Date()): string {
  return `${JSON.stringify({ servodyn: 'project', schema: PROJECT_SCHEMA, saved: saved.toISOString(), state }, null, 2)}\n`;
}

/** A file name for a download, e.g. `servodyn-lpm-2026-12-12.json`. */
export function projectFileName(state: PanelState, saved = new Date()): string {
  return `servodyn-${state.model}-${saved.toISOString().slice(0, 10)}.json`;
}

/** Read a project file's text; throws a `StateError` naming what is wrong (path `file` or a field). */
export function readProject(text: string, catalogue?: Vocabulary): PanelState {
  if (text.length > MAX_PROJECT_BYTES) {
    throw new StateError('file', `a project file of at most ${MAX_PROJECT_BYTES} bytes`, `${text.length} bytes`);
  }
  let json: unknown;
  try {
    json = JSON.parse(text);
  } catch (err) {
    const detail = err instanceof Error ? err.message : String(err);
    throw new StateError('file', `JSON (${detail})`, 'text that is not JSON');
  }
  const file = exactRecord(shallow(json, 'file'), 'file', ['servodyn', 'schema', 'saved', 'state']);
  if (file['servodyn'] !== 'project') {
    throw new StateError('file.servodyn', 'the marker "project" (this is not a servodyn project file)', file['servodyn']);
  }
  const schema = number(file['schema'], 'file.schema', { min: 1, integer: true });
  if (schema > PROJECT_SCHEMA) {
    throw new StateError('file.schema', `schema ≤ ${PROJECT_SCHEMA}: the file was saved by a newer servodyn`, schema);
  }
  let state = file['state'];
  for (let s = schema; s < PROJECT_SCHEMA; s++) {
    const step = MIGRATIONS[s];
    if (!step) throw new StateError('file.schema', `a schema this build can migrate`, s);
    state = step(state);
  }
  return checkPanelState(state, catalogue);
}
