// The sweeps & influence drawer on the first screen: a stand-in for sweepView.ts, whose code is
// fetched when the drawer is first opened or the page is idle after its first figures (README,
// "Weight and load time"). Until then it keeps what the frame loop sends it (the last influence
// table or message, whether the families are being computed), and hands it over once the view is
// in, so the families never run twice for it.
import { el } from '../dom';
import { t } from '../i18n';
import type { InfluenceTable } from '../core';
import type { SweepEntry } from '../panelState';
import type { SweepView } from './sweepView';

/** The stand-in: a `SweepView` now, and `load()` to fetch (once) the real one. */
export interface SweepDrawer extends SweepView {
  load(): void;
}

/** The drawer for `entries` (edited in place by the view); `changed()` after each edit. */
export function sweepDrawer(entries: SweepEntry[], families: { on: boolean }, changed: () => void): SweepDrawer {
  const element = el('div', {}, t('sweep.loading'));
  let view: SweepView | undefined;
  let loading: Promise<void> | undefined;
  // What came before the view: the last answer (a table or a message) and the busy state.
  let last: { table: InfluenceTable } | { error: string } | null = null;
  let busy = false;
  return {
    element,
    showTable: (table) => { if (view) view.showTable(table); else last = { table }; },
    showError: (error) => { if (view) view.showError(error); else last = { error }; },
    setBusy: (b) => { if (view) view.setBusy(b); else busy = b; },
    showProgress: (what, p) => view?.showProgress(what, p),
    load: () => {
      loading ??= import('./sweepView').then((m) => {
        const v = m.sweepView(entries, families, changed);
        element.replaceChildren(v.element);
        if (last && 'table' in last) v.showTable(last.table);
        else if (last) v.showError(last.error);
        v.setBusy(busy);
        view = v;
      }, (err: unknown) => { element.textContent = err instanceof Error ? err.message : String(err); });
    },
  };
}
