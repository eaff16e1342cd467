// Keeping the URL in step with the panel: after a burst of changes (a slider drag) has been
// quiet for HISTORY_MS, the state is written to the fragment as one new history entry, so Back
// and Forward step through settled designs, not through every frame of a drag. Back/Forward
// (and a fragment edited by hand) put the entry's state back into the panel, after checking it.
import type { Panel, PanelState } from '../panelState';
import { StateError } from './check';
import type { Vocabulary } from './panelSchema';
import { decodeState, encodeState } from './urlCodec';

/** Quiet time (ms) after the last change before the URL is written. */
export const HISTORY_MS = 300;

/** `push`: one history entry per settled change (a page); `replace`: never add entries (an iframe). */
export type HistoryMode = 'push' | 'replace';

/** What `syncUrl` reports: a state read from the URL that could not be applied, and the
 *  fragment it came in (so that it can be offered for download). */
export type UrlErrorHandler = (err: StateError, fragment: string) => void;

/** The URL of the current page with `fragment` as its fragment. */
function withFragment(fragment: string): string {
  return `${location.pathname}${location.search}#${fragment}`;
}

/** Marker of the history entries written here (their `history.state`). */
interface Entry {
  servodyn: string;
}

function isEntry(value: unknown): value is Entry {
  return typeof value === 'object' && value !== null && typeof (value as Entry).servodyn === 'string';
}

/** The URL side of the panel: call `changed` on every panel change; `flush` writes at once. */
export interface UrlSync {
  changed(state: PanelState): void;
  flush(): void;
}

/**
 * Mirror `panel` into the URL and back (a state read from the URL goes in through `apply`).
 * The current entry is first replaced by the panel's present state, so that Back to it restores
 * exactly what was shown when the page opened.
 */
export function syncUrl(
  panel: Pick<Panel, 'getState'>,
  apply: (state: PanelState) => void,
  mode: HistoryMode,
  onError: UrlErrorHandler,
  catalogue?: Vocabulary,
): UrlSync {
  let shown = encodeState(panel.getState());
  history.replaceState({ servodyn: shown } satisfies Entry, '', withFragment(shown));
  let pending: PanelState | null = null;
  let timer: ReturnType<typeof setTimeout> | undefined;

  const flush = (): void => {
    clearTimeout(timer);
    if (!pending) return;
    const fragment = encodeState(pending);
    pending = null;
    if (fragment === shown) return;
    shown = fragment;
    const entry: Entry = { servodyn: fragment };
    if (mode === 'push') history.pushState(entry, '', withFragment(fragment));
    else history.replaceState(entry, '', withFragment(fragment));
  };

  const changed = (state: PanelState): void => {
    pending = state;
    clearTimeout(timer);
    timer = setTimeout(flush, HISTORY_MS);
  };

  const restore = (fragment: string): void => {
    if (fragment === shown) return;
    try {
      const state = decodeState(fragment, catalogue);
      if (!state) return;
      clearTimeout(timer);
      pending = null;
      // The canonical spelling of this state, so that the next change compares against it.
      shown = encodeState(state);
      if (shown !== fragment) history.replaceState({ servodyn: shown } satisfies Entry, '', withFragment(shown));
      apply(state);
    } catch (err) {
      if (!(err instanceof StateError)) throw err;
      // Keep the work: put the URL of what is shown back, so the address bar matches the panel.
      history.replaceState({ servodyn: shown } satisfies Entry, '', withFragment(shown));
      onError(err, fragment);
    }
  };
  window.addEventListener('popstate', (event) => {
    restore(isEntry(event.state) ? event.state.servodyn : location.hash.slice(1));
  });
  window.addEventListener('hashchange', () => restore(location.hash.slice(1)));
  window.addEventListener('pagehide', flush);
  return { changed, flush };
}
