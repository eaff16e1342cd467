// The views column of the instrument: the view toggles, the status line and one section per
// view (time, Bode, Nyquist, root plane, figures with their definitions, sweeps & influence).
// A typed transfer function shows its own page instead.
import type { Catalogue, Core } from '../core';
import { el } from '../dom';
import { t } from '../i18n';
import type { PanelState, ViewKey } from '../panelState';
import { mountTransferFunctionPage } from '../views/transferFunctionPage';
import { definitionsForm, type figuresView } from './figuresView';
import type { FrameLoop } from './frameLoop';
import type { plotsView } from './plotsView';
import { profileOf } from './profiles';
import { sweepView, type SweepView } from './sweepView';

const VIEWS: { key: ViewKey; label: () => string }[] = [
  { key: 'time', label: () => t('view.time') }, { key: 'bode', label: () => t('view.bode') }, { key: 'nyquist', label: () => t('view.nyquist') },
  { key: 'roots', label: () => t('view.roots') }, { key: 'figures', label: () => t('view.figures') }, { key: 'sweep', label: () => t('view.sweep') },
];

/** What the views need from the panel. */
export interface ViewsContext {
  core: Core;
  catalogue: Catalogue;
  state: () => PanelState;
  loop: FrameLoop;
  plots: ReturnType<typeof plotsView>;
  figures: ReturnType<typeof figuresView>;
  status: HTMLElement;
  announce: HTMLElement;
  /** Whether the swept family is overlaid (edited by the sweep view). */
  familyBox: { on: boolean };
}

/** The content of each view. */
function viewContent(ctx: ViewsContext, sweeps: SweepView): Record<ViewKey, HTMLElement> {
  const { plots, state } = ctx;
  const s = state();
  // The form edits a copy; the state holds definitions only once the user chose some (absent:
  // the core's defaults), so an untouched design's link and autosave stay as they were.
  const choice = { ...(s.definitions ?? { responseTime: 'settling', responseBand: 0.05, settlingBand: 0.02, criticalFrequency: 'phase_crossover' }) };
  return {
    time: el('div', {}, plots.time),
    bode: el('div', {}, plots.bode),
    nyquist: el('div', {}, plots.nyquist),
    roots: el('div', {}, plots.roots, plots.intervals, el('p', { class: 'hint' }, t('view.roots.hint'))),
    figures: el('div', {}, definitionsForm(choice, () => { s.definitions = choice; ctx.loop.changed(); }), ctx.figures.element),
    sweep: sweeps.element,
  };
}

/** Fill `views` for the present state; returns the sweep view (none on the typed page). */
export function buildViews(views: HTMLElement, ctx: ViewsContext): SweepView | undefined {
  const state = ctx.state();
  if (profileOf(ctx.catalogue, state.model).typed) {
    const classic = el('div', { class: 'classic' });
    views.replaceChildren(classic);
    mountTransferFunctionPage(classic, ctx.core);
    return undefined;
  }
  const sweeps = sweepView(state.sweep, ctx.familyBox, () => { state.sweepOn = ctx.familyBox.on; ctx.loop.changed(); });
  const content = viewContent(ctx, sweeps);
  const sections = new Map<ViewKey, HTMLElement>();
  const toggles = el('fieldset', { class: 'view-toggles' }, el('legend', {}, t('view.legend')),
    ...VIEWS.map((v) => {
      const box = el('input', { type: 'checkbox', id: `view-${v.key}-on`, checked: state.views.includes(v.key) });
      box.addEventListener('change', () => {
        state.views = VIEWS.map((x) => x.key).filter((k) => (k === v.key ? box.checked : state.views.includes(k)));
        sections.forEach((s, k) => { s.hidden = !state.views.includes(k); });
        ctx.loop.changed();
      });
      return el('label', {}, box, ` ${v.label()}`);
    }));
  VIEWS.forEach((v) => sections.set(v.key,
    el('section', { class: 'view', id: `view-${v.key}`, 'aria-label': v.label(), hidden: !state.views.includes(v.key) }, el('h2', {}, v.label()), content[v.key])));
  views.replaceChildren(toggles, ctx.status, ctx.announce, ...sections.values());
  return sweeps;
}
