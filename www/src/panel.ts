// The instrument: mounts the front panel into a root element and implements `Panel` (see
// panelState.ts). Three parts: the controller (instrument/frameLoop.ts: one `core.frame` call per
// animation frame, the deferred views and background families in the Web Worker, stale answers
// dropped by request id), the controls column (instrument/controlsView.ts) and the front
// (instrument/viewsView.ts: key figures and the plot views), both built from the core's catalogue
// and model profiles; secondary work opens in drawers (instrument/drawers.ts) in the controls'
// place, among them the measured record (measured/measuredPanel.ts: overlaid on the time plots,
// compared with the design, fitted to it; its code loads once the first figures are on screen).
// Every number comes from the WebAssembly core.
import type { Core } from './core';
import { errorMessage, loadCore } from './core';
import { el } from './dom';
import { language, setLanguage, t } from './i18n';
import { controlSections } from './instrument/controlsView';
import { figuresView } from './instrument/figuresView';
import { createDrawers, type Drawers } from './instrument/drawers';
import { createFrameLoop, type RecordHook } from './instrument/frameLoop';
import { createJobClient } from './instrument/jobs';
import type { OptimiseView } from './instrument/optimiseView';
import { plotsView } from './instrument/plotsView';
import type { SweepView } from './instrument/sweepView';
import { arrangementOf, buildViews, setArrangement } from './instrument/viewsView';
import { afterFirstFigures } from './platform/firstFigures';
import { profileOf } from './instrument/profiles';
import { defaultPanelState, type Panel, type PanelState } from './panelState';
import { chooseTheme } from './plots/theme';
import { catalogue } from './state/catalogue';

const clone = <T>(value: T): T => JSON.parse(JSON.stringify(value)) as T;

/** The core's functions before its module is in: until `ready` resolves, each call throws
 *  "Loading the core…" (shown where the core's messages go); then each is the core's. The panel
 *  is built with it while the module downloads and compiles (README, "Weight and load time"). */
function pendingCore(ready: Promise<Core>): Core {
  let loaded: Core | undefined;
  void ready.then((core) => { loaded = core; }, () => undefined);
  const loading = (): never => { throw new Error(t('app.loading')); };
  return new Proxy({} as Core, { get: (_target, name) => (loaded ? loaded[name as keyof Core] : loading) });
}

/** Wire the controller and both columns into `root` at once (the core's functions answer once
 *  `ready` has resolved; the first frame waits for it); returns the rebuild to run after
 *  `setState`. */
function start(root: HTMLElement, ready: Promise<Core>, state: () => PanelState, notify: () => void, drawers: Drawers): () => void {
  const core = pendingCore(ready);
  let sweeps: SweepView | undefined;
  const familyBox = { on: state().sweepOn };
  const jobs = createJobClient((busy) => sweeps?.setBusy(busy > 0));
  const plots = plotsView();
  const figures = figuresView();
  const announce = el('p', { class: 'visually-hidden', 'aria-live': 'polite', id: 'announce' });
  const status = el('p', { class: 'status field-error', role: 'alert', id: 'status' });
  const controls = el('aside', { class: 'controls', 'aria-label': t('panel.controls') });
  const views = el('div', { class: 'front views' });
  const record: { hook: RecordHook | null } = { hook: null };
  const measured = el('section', { id: 'measured', 'aria-label': t('measured.record') }, t('measured.loading'));
  const loop = createFrameLoop({
    core, catalogue, jobs, state, plots, figures, status, announce, notify,
    sweeps: () => sweeps, familyOn: () => familyBox.on, record: () => record.hook,
  });
  const rebuildControls = (): void => { controls.replaceChildren(...controlSections(controlsContext)); };
  // The optimiser's drawer: its code is fetched when the drawer is first opened or the page is
  // idle after its first figures, whichever comes first (README, "Weight and load time").
  const optimiseSection = el('section', { class: 'group optimise-drawer', 'aria-label': t('optimise.title') }, t('optimise.loading'));
  let optimise: OptimiseView | undefined;
  let optimiseLoading: Promise<void> | undefined;
  const loadOptimise = (): void => {
    optimiseLoading ??= import('./instrument/optimiseView').then((m) => {
      optimise = m.optimiseView({ catalogue, state, applied: () => { rebuildControls(); loop.changed(); } });
      optimiseSection.replaceChildren(optimise.element);
    }, (err: unknown) => { optimiseSection.textContent = errorMessage(err); });
  };
  const rebuildAll = (): void => {
    chooseTheme(state().theme);
    rebuildControls();
    drawers.add('optimise', t('optimise.title'), optimiseSection, false, loadOptimise);
    drawers.add('measured', t('drawers.measured'), measured, true);
    sweeps = buildViews(views, { core, catalogue, state, loop, plots, figures, drawers, status, announce, familyBox });
    drawers.open(arrangementOf(state()).drawer);
  };
  const controlsContext = { core, catalogue, state, loop, refreshOptimise: () => optimise?.refresh(), rebuildControls, rebuildAll, applyTheme: () => chooseTheme(state().theme) };
  root.replaceChildren(controls, drawers.host, views);
  root.classList.add('instrument');
  const rebuild = (): void => {
    familyBox.on = state().sweepOn;
    loop.reset();
    rebuildAll();
    loop.reference();
    loop.changed();
  };
  // The first build: the controls, the drawers and the views' frames are laid out while the
  // module downloads and compiles; its first frame (the plots, the figures) once it is in. A
  // block chain's formula, which asks the core, is written again then.
  familyBox.on = state().sweepOn;
  rebuildAll();
  void ready.then(() => {
    if (profileOf(catalogue, state().model).blocks) rebuildControls();
    loop.reference();
    loop.changed();
  }, () => undefined);
  afterFirstFigures(loadOptimise);
  afterFirstFigures(() => void import('./measured/measuredPanel').then((m) => {
    record.hook = m.mountMeasuredPanel(measured, {
      catalogue, state,
      request: () => loop.request(),
      applied: (structural) => {
        if (structural) { loop.reset(); rebuildAll(); } else rebuildControls();
        loop.changed();
      },
      redraw: () => loop.recordChanged(),
    });
  }, (err: unknown) => { measured.textContent = `The measured record could not load: ${errorMessage(err)}`; }));
  return rebuild;
}

/** Mount the panel into `root`; returns at once, builds it once its language is in and draws
 *  its first frame once the core has loaded. */
export function mountPanel(root: HTMLElement, initial: Partial<PanelState> = {}): Panel {
  let state: PanelState = { ...defaultPanelState(), ...clone(initial) };
  const listeners: ((s: PanelState) => void)[] = [];
  let rebuild: (() => void) | undefined;
  const getState = (): PanelState => clone(state);
  const notify = (): void => { const s = getState(); listeners.forEach((cb) => cb(s)); };
  const drawers = createDrawers((key) => {
    setArrangement(state, { ...arrangementOf(state), drawer: key });
    notify();
  });
  root.replaceChildren(el('p', {}, t('app.loading')));
  const ready = loadCore();
  // Built in a task of its own, which the browser runs while the module downloads and compiles
  // if it has the time, else when the core is in (so that the building never holds the core's
  // instantiation up).
  let built: Promise<void> | undefined;
  const build = (): Promise<void> => (built ??= setLanguage(state.lang).then(() => {
    root.lang = language();
    rebuild = start(root, ready, () => state, notify, drawers);
  }));
  window.setTimeout(build, 0);
  ready.then(build, build)
    .then(() => ready)
    .catch((err: unknown) => { root.textContent = t('app.coreFailed', { message: errorMessage(err) }); });
  return {
    getState,
    setState: (s) => {
      state = clone(s);
      rebuild?.();
    },
    onChange: (cb) => { listeners.push(cb); },
    addDrawer: (key, label, content, wide) => drawers.add(key, label, content, wide),
  };
}
