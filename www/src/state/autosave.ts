// Autosave to local storage: the latest state is written at most every AUTOSAVE_MS while the user
// works (and at once when the page is hidden), and read back when the page is reopened without
// a state in its URL. Storage can be missing or refuse (file://, sandboxed iframes, a full
// quota): autosave then just does nothing, the instrument keeps working.
import type { PanelState } from '../panelState';
import type { Vocabulary } from './panelSchema';
import { readProject, projectFile } from './project';

/** Local-storage key; the value is a project file, so it migrates like one. */
export const AUTOSAVE_KEY = 'servodyn.autosave';
/** Local-storage key of an autosave that could not be read, kept aside so that the next save
 *  (which overwrites AUTOSAVE_KEY) loses nothing; offered for download until replaced. */
export const REFUSED_KEY = 'servodyn.autosave.refused';
/** Longest time (ms) a change waits before it is written. */
export const AUTOSAVE_MS = 400;

function storage(): Storage | null {
  try {
    return window.localStorage;
  } catch {
    return null; // access denied (e.g. an opaque-origin iframe)
  }
}

/** The autosave's text: null when there is none or storage is refused. */
export function autosaveText(): string | null {
  try {
    return storage()?.getItem(AUTOSAVE_KEY) ?? null;
  } catch {
    return null;
  }
}

/** The autosaved state: null when there is none; throws a `StateError` when it is corrupt. */
export function loadAutosave(catalogue?: Vocabulary): PanelState | null {
  const text = autosaveText();
  return text === null ? null : readProject(text, catalogue);
}

/** Keep `text`, an autosave that could not be read, under REFUSED_KEY; false if storage refused. */
export function keepRefused(text: string): boolean {
  try {
    storage()?.setItem(REFUSED_KEY, text);
    return storage() !== null;
  } catch {
    return false;
  }
}

/** Write `state` now; false if storage refused. */
export function saveNow(state: PanelState): boolean {
  try {
    const store = storage();
    store?.setItem(AUTOSAVE_KEY, projectFile(state));
    return store !== null;
  } catch {
    return false;
  }
}

/** A debounced saver: `schedule(s)` after every change; `flush()` writes a pending state now. */
export interface Autosaver {
  schedule(state: PanelState): void;
  flush(): void;
}

/** Start autosaving; a pending state is flushed when the page is hidden or closed. */
export function createAutosaver(): Autosaver {
  let pending: PanelState | null = null;
  let timer: ReturnType<typeof setTimeout> | undefined;
  const flush = (): void => {
    clearTimeout(timer);
    timer = undefined;
    if (pending) saveNow(pending);
    pending = null;
  };
  document.addEventListener('visibilitychange', () => {
    if (document.visibilityState === 'hidden') flush();
  });
  window.addEventListener('pagehide', flush);
  return {
    schedule: (state) => {
      // Throttled, not debounced: a long drag is still saved every AUTOSAVE_MS.
      pending = state;
      timer ??= setTimeout(flush, AUTOSAVE_MS);
    },
    flush,
  };
}
