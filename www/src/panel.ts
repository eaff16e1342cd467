// The instrument: mounts the front panel into a root element and implements `Panel` (see
// panelState.ts). Linear designs recompute and redraw once per animation frame while a slider
// moves (input events are coalesced with requestAnimationFrame; charts are reused via setData);
// the nonlinear simulation, sweeps, the influence table and the locus run in a Web Worker and
// stale answers are dropped by request id. Every number comes from the WebAssembly core.
import type { Catalogue, Core, LocusResult, ParamSpec, SweepResult, SystemDescription } from './core';
import { errorMessage, loadCore } from './core';
import { el } from './dom';
import { analysedSystem, designDescription, inputSignal, simulationHorizon } from './instrument/design';
import { chainEditor } from './instrument/chain';
import { controlForm, numberField } from './instrument/controlForm';
import { definitionsForm, definitionsOf, figuresView } from './instrument/figuresView';
import { createJobClient, type JobClient } from './instrument/jobs';
import { plotsView, type DesignCurves } from './instrument/plotsView';
import { optimiseView } from './instrument/optimiseView';
import { paramSlider, unitOf } from './instrument/slider';
import { sweepView } from './instrument/sweepView';
import { defaultPanelState, type DesignState, type ModelKind, type Panel, type PanelState, type ViewKey } from './panelState';
import { mountTransferFunctionPage } from './views/transferFunctionPage';

const MODELS: { kind: ModelKind; label: string }[] = [
  { kind: 'lpm', label: 'Pneumatic motor (LPM)' },
  { kind: 'lhmpd', label: 'Hydraulic motor, linearised (LHMPD)' },
  { kind: 'lhmpd_nonlinear', label: 'Hydraulic motor, nonlinear simulation' },
  { kind: 'blocks', label: 'Chain of elementary blocks' },
  { kind: 'tf', label: 'Transfer function (typed)' },
];

const VIEWS: { key: ViewKey; label: string }[] = [
  { key: 'time', label: 'Time' }, { key: 'bode', label: 'Bode' }, { key: 'nyquist', label: 'Nyquist' },
  { key: 'roots', label: 'Root plane' }, { key: 'figures', label: 'Figures' }, { key: 'sweep', label: 'Sweeps & influence' },
];

/** Command amplitude that suits each model's input (LPM flow cm³/s, LHMPD current A). */
function defaultAmplitude(model: ModelKind, catalogue: Catalogue): number {
  if (model === 'lpm') return catalogue.lpm.input?.default ?? 50;
  if (model === 'lhmpd') return 0.01; // a deviation from the operating current
  if (model === 'lhmpd_nonlinear') return 0.06; // the spool current the study steps to
  return 1;
}

const clone = <T>(value: T): T => JSON.parse(JSON.stringify(value)) as T;

/** Mount the panel into `root`; returns at once, drawing once the core has loaded. */
export function mountPanel(root: HTMLElement, initial: Partial<PanelState> = {}): Panel {
  let state: PanelState = { ...defaultPanelState(), ...clone(initial) };
  const listeners: ((s: PanelState) => void)[] = [];
  let rebuild: (() => void) | undefined;
  root.replaceChildren(el('p', {}, 'Loading the core…'));
  loadCore().then(
    (core) => { rebuild = start(core); },
    (err: unknown) => { root.textContent = `The WebAssembly core could not be loaded: ${errorMessage(err)}`; },
  );

  const start = (core: Core): (() => void) => {
    const catalogue = core.catalogue();
    const jobs: JobClient = createJobClient((busy) => sweeps?.setBusy(busy > 0));
    const plots = plotsView();
    const figures = figuresView();
    const announce = el('p', { class: 'visually-hidden', 'aria-live': 'polite', id: 'announce' });
    const status = el('p', { class: 'status field-error', role: 'alert', id: 'status' });
    const controls = el('aside', { class: 'controls', 'aria-label': 'Controls' });
    const views = el('div', { class: 'views' });
    const classic = el('div', { class: 'classic' });
    let sweeps: ReturnType<typeof sweepView> | undefined;
    let family: SweepResult | null = null;
    let locus: LocusResult | null = null;
    let live: DesignCurves = { motion: null, bode: null, nyquist: null, poles: [], zeros: [] };
    let reference: DesignCurves | null = null;
    let frame = 0;
    let announceTimer = 0;
    let jobTimer = 0;
    const familyBox = { on: state.sweepOn };

    const specs = (): ParamSpec[] =>
      state.model === 'lpm' ? catalogue.lpm.params : state.model === 'lhmpd' || state.model === 'lhmpd_nonlinear' ? catalogue.lhmpd.params : [];
    const lengthFactor = (): { unit: string; factor: number } => unitOf(catalogue.units, 'length', state.units);
    const optimise = optimiseView({ core, catalogue, state: () => state, modelSpecs: specs, applied: () => { buildControls(); changed(); } });

    /** The curves of a design (linear part live, the nonlinear time part comes from the worker). */
    const curvesOf = (d: DesignState): { curves: DesignCurves; system: SystemDescription } => {
      const { system: sys, loop } = analysedSystem(core, d);
      const { factor } = lengthFactor();
      const scale = (a: Float64Array | undefined): Float64Array | undefined => (a && factor !== 1 ? a.map((x) => x * factor) : a);
      const motion = d.model === 'lhmpd_nonlinear' ? null : core.motion(sys, inputSignal(d.command));
      return {
        curves: {
          motion: motion ? { t: motion.t, z: scale(motion.displacement) ?? motion.displacement, v: scale(motion.velocity), a: scale(motion.acceleration) } : live.motion,
          bode: core.bode(sys),
          nyquist: core.nyquist(loop ?? sys),
          poles: core.poles(sys),
          modes: core.poleModes(sys),
          frequency: core.frequencyFigures(sys),
          loopFrequency: loop ? core.frequencyFigures(loop) : null,
          zeros: core.zeros(sys),
        },
        system: sys,
      };
    };

    const redraw = (): void => {
      if (state.model === 'tf') return; // the classic page draws itself; late worker answers are ignored
      plots.draw(live, reference, familyBox.on && family ? { result: family, factor: lengthFactor().factor } : null, locus, lengthFactor().unit);
    };

    const compute = (): void => {
      frame = 0;
      if (state.model === 'tf') return;
      // Marked for the e2e frame-time report (performance.getEntriesByName('panel-frame')).
      const started = performance.now();
      try {
        const { curves, system } = curvesOf(state);
        live = curves;
        status.textContent = '';
        redraw();
        // The figures (dense grids, ≈ 11 ms) come from the worker a frame later; stale ones are dropped.
        jobs.run('figures', { system, definitions: definitionsOf(state.definitions, state.command.amplitude || 1) }).then(
          (f) => {
            figures.update(f, lengthFactor());
            window.clearTimeout(announceTimer);
            announceTimer = window.setTimeout(() => { announce.textContent = `Figures: ${figures.summary(f)}`; }, 600);
          },
          (err: unknown) => { status.textContent = `Figures: ${errorMessage(err)}`; },
        );
      } catch (err) {
        status.textContent = errorMessage(err);
      }
      performance.measure('panel-frame', { start: started });
      const snapshot = getState();
      listeners.forEach((cb) => cb(snapshot));
    };

    const background = (): void => {
      window.clearTimeout(jobTimer);
      jobTimer = window.setTimeout(() => {
        if (state.model === 'tf') return;
        if (state.model === 'lhmpd_nonlinear') {
          const c = state.command;
          const t_end = simulationHorizon(c);
          jobs.run('simulate', { model: 'lhmpd', params: { ...state.params }, signal: inputSignal(c), t_end, dt: t_end / 1000 }).then(
            (r) => {
              const { factor } = lengthFactor();
              const s = (a: Float64Array): Float64Array => (factor === 1 ? a : a.map((x) => x * factor));
              live = { ...live, motion: { t: r.t, z: s(r.displacement), v: s(r.velocity), a: s(r.acceleration) } };
              redraw();
            },
            (err: unknown) => { status.textContent = `Simulation: ${errorMessage(err)}`; },
          );
        }
        const wantSweep = state.views.includes('sweep') || familyBox.on;
        const entries = state.sweep.filter((e) => e.key !== '' && e.values.length > 0);
        const first = entries[0];
        if (!wantSweep || !first) return;
        const system = designDescription(state);
        const definitions = definitionsOf(state.definitions, state.command.amplitude || 1);
        jobs.run('sweep', { system, parameter: first.key, values: { kind: 'list', values: first.values }, definitions }).then(
          (r) => { family = r; redraw(); },
          (err: unknown) => { family = null; sweeps?.showError(`Sweep: ${errorMessage(err)}`); redraw(); },
        );
        jobs.run('influence', { system, sweeps: entries.map((e) => ({ key: e.key, base: e.values[0] ?? 0, values: e.values })), definitions }).then(
          (t) => sweeps?.showTable(t),
          (err: unknown) => sweeps?.showError(`Influence: ${errorMessage(err)}`),
        );
        const lo = Math.min(...first.values);
        const hi = Math.max(...first.values);
        if (hi > lo) {
          jobs.run('locus', { system, parameter: first.key, values: { kind: 'linear', from: lo, to: hi, n: 80 }, field: { zeta_min: 0.5 } }).then(
            (l) => { locus = l; redraw(); },
            (err: unknown) => { locus = null; sweeps?.showError(`Locus: ${errorMessage(err)}`); redraw(); },
          );
        }
      }, 120);
    };

    /** After every user edit: redraw in the next frame; background work after a pause. */
    const changed = (heavy = true): void => {
      if (frame === 0) frame = requestAnimationFrame(compute);
      if (heavy) background();
    };

    const section = (title: string, ...children: (Node | string)[]): HTMLElement =>
      el('section', { class: 'group', 'aria-label': title }, el('h2', {}, title), ...children);

    const buildControls = (): void => {
      const model = el('select', { id: 'model' }, ...MODELS.map((m) => el('option', { value: m.kind, selected: m.kind === state.model }, m.label)));
      model.addEventListener('change', () => {
        state.model = model.value as ModelKind;
        state.params = {};
        state.command.amplitude = defaultAmplitude(state.model, catalogue);
        family = null;
        locus = null;
        live = { motion: null, bode: null, nyquist: null, poles: [], zeros: [] };
        buildAll();
        changed();
      });
      const unitsSelect = el('select', { id: 'units' }, el('option', { value: 'dancms', selected: state.units === 'dancms' }, 'daN–cm–s (the study)'), el('option', { value: 'si', selected: state.units === 'si' }, 'SI (N–m–s)'));
      unitsSelect.addEventListener('change', () => { state.units = unitsSelect.value as PanelState['units']; buildAll(); changed(); });
      const theme = el('button', { type: 'button', id: 'theme', title: 'Colour theme: auto (follows the system), dark, light' }, `Theme: ${state.theme}`);
      theme.addEventListener('click', () => {
        state.theme = state.theme === 'auto' ? 'dark' : state.theme === 'dark' ? 'light' : 'auto';
        theme.textContent = `Theme: ${state.theme}`;
        applyTheme();
        changed(false);
      });

      const groups: HTMLElement[] = [
        section('Model', el('label', { for: 'model', class: 'visually-hidden' }, 'Model'), model,
          el('div', { class: 'inline-field' }, el('label', { for: 'units' }, 'Units'), unitsSelect), theme),
      ];
      if (state.model === 'tf') {
        controls.replaceChildren(...groups);
        return;
      }
      if (state.model === 'blocks') {
        groups.push(section('Block chain', chainEditor(core, catalogue, state.blocks, catalogue.units, state.units, () => changed()).element));
      } else {
        const sliders = specs().map((spec) =>
          paramSlider('p', spec, state.params[spec.key] ?? spec.default, catalogue.units, state.units, (v) => { state.params[spec.key] = v; changed(); }));
        const extra: HTMLElement[] = [];
        if (state.model === 'lhmpd' || state.model === 'lhmpd_nonlinear') {
          extra.push(numberField(changed, 'current', 'Operating current', state.current, 'A', (v) => { state.current = v; }));
        }
        if (state.model === 'lhmpd_nonlinear') {
          extra.push(el('p', { class: 'hint' }, 'Time plots: the nonlinear model simulated from rest (in the background). Frequency plots, root plane and figures: its linearisation at the operating current.'));
        }
        groups.push(section('Parameters', ...extra, ...sliders));
      }
      // Command.
      const c = state.command;
      const inputUnit = state.model === 'lpm' ? 'cm³/s' : state.model === 'blocks' ? '' : 'A';
      const kind = el('select', { id: 'command-kind' }, ...(['step', 'ramp', 'pulse', 'cycle'] as const).map((k) => el('option', { value: k, selected: k === c.kind }, k === 'cycle' ? 'movement cycle' : k)));
      const timing = el('div', { class: 'timing' });
      const buildTiming = (): void => {
        const fields: HTMLElement[] = [numberField(changed, 'cmd-t0', 'start', c.t_start, 's', (v) => { c.t_start = v; })];
        if (c.kind === 'ramp') fields.push(numberField(changed, 'cmd-rise', 'rise time', c.rise_time, 's', (v) => { c.rise_time = v; }));
        if (c.kind === 'pulse') fields.push(numberField(changed, 'cmd-width', 'width', c.width, 's', (v) => { c.width = v; }));
        if (c.kind === 'cycle') fields.push(
          numberField(changed, 'cmd-stroke', 'out-stroke', c.stroke_time, 's', (v) => { c.stroke_time = v; }),
          numberField(changed, 'cmd-dwell', 'dwell', c.dwell, 's', (v) => { c.dwell = v; }),
          numberField(changed, 'cmd-return', 'return', c.return_time, 's', (v) => { c.return_time = v; }));
        timing.replaceChildren(...fields);
      };
      buildTiming();
      kind.addEventListener('change', () => { c.kind = kind.value as typeof c.kind; buildTiming(); changed(); });
      groups.push(section('Command',
        el('div', { class: 'inline-field' }, el('label', { for: 'command-kind' }, 'signal'), kind),
        numberField(changed, 'cmd-amplitude', 'amplitude', c.amplitude, inputUnit, (v) => { c.amplitude = v; }),
        numberField(changed, 'cmd-base', 'base', c.base, inputUnit, (v) => { c.base = v; }),
        timing));
      groups.push(section('Control & corrections', controlForm({ core, catalogue, state, changed, rebuild: buildControls })));
      optimise.refresh();
      groups.push(section('Optimise', optimise.element));
      // Comparison.
      const pin = el('button', { type: 'button', id: 'pin' }, 'Pin as reference');
      const unpin = el('button', { type: 'button', id: 'unpin', disabled: state.reference === null }, 'Clear reference');
      pin.addEventListener('click', () => { state.reference = designOf(state); computeReference(); unpin.disabled = false; changed(false); });
      unpin.addEventListener('click', () => { state.reference = null; reference = null; unpin.disabled = true; changed(false); });
      groups.push(section('Comparison', pin, ' ', unpin, el('p', { class: 'hint' }, 'The pinned design is overlaid dashed in every plot.')));
      controls.replaceChildren(...groups);
    };

    const designOf = (s: PanelState): DesignState => clone({
      model: s.model, params: s.params, current: s.current, blocks: s.blocks, tf: s.tf,
      controller: s.controller, loop: s.loop, command: s.command,
    });
    const computeReference = (): void => {
      try {
        reference = state.reference ? curvesOf(state.reference).curves : null;
      } catch (err) {
        reference = null;
        status.textContent = `Reference: ${errorMessage(err)}`;
      }
    };

    const viewSections = new Map<ViewKey, HTMLElement>();
    const buildViews = (): void => {
      if (state.model === 'tf') {
        views.replaceChildren(classic);
        mountTransferFunctionPage(classic, core);
        return;
      }
      sweeps = sweepView(state.sweep, familyBox, () => { state.sweepOn = familyBox.on; changed(); });
      const content: Record<ViewKey, HTMLElement> = {
        time: el('div', {}, plots.time),
        bode: el('div', {}, plots.bode),
        nyquist: el('div', {}, plots.nyquist),
        roots: el('div', {}, plots.roots, plots.intervals, el('p', { class: 'hint' }, 'Green: stability field Re s < 0. Blue sector: precision field ζ ≥ 0.5. Lines: locus branches of the first swept parameter.')),
        figures: el('div', {}, definitionsForm(state.definitions ??= { responseTime: 'settling', responseBand: 0.05, settlingBand: 0.02, criticalFrequency: 'phase_crossover' }, () => changed()), figures.element),
        sweep: sweeps.element,
      };
      const toggles = el('fieldset', { class: 'view-toggles' }, el('legend', {}, 'Views'),
        ...VIEWS.map((v) => {
          const box = el('input', { type: 'checkbox', id: `view-${v.key}-on`, checked: state.views.includes(v.key) });
          box.addEventListener('change', () => {
            state.views = VIEWS.map((x) => x.key).filter((k) => (k === v.key ? box.checked : state.views.includes(k)));
            viewSections.forEach((s, k) => { s.hidden = !state.views.includes(k); });
            changed();
          });
          return el('label', {}, box, ` ${v.label}`);
        }));
      viewSections.clear();
      const sections = VIEWS.map((v) => {
        const s = el('section', { class: 'view', id: `view-${v.key}`, 'aria-label': v.label, hidden: !state.views.includes(v.key) }, el('h2', {}, v.label), content[v.key]);
        viewSections.set(v.key, s);
        return s;
      });
      views.replaceChildren(toggles, status, announce, ...sections);
    };

    const applyTheme = (): void => {
      if (state.theme === 'auto') delete document.documentElement.dataset['theme'];
      else document.documentElement.dataset['theme'] = state.theme;
    };

    const buildAll = (): void => {
      applyTheme();
      buildControls();
      buildViews();
    };

    root.replaceChildren(controls, views);
    root.classList.add('instrument');
    buildAll();
    computeReference();
    changed();
    return () => {
      familyBox.on = state.sweepOn;
      family = null;
      locus = null;
      buildAll();
      computeReference();
      changed();
    };
  };

  const getState = (): PanelState => clone(state);
  return {
    getState,
    setState: (s) => {
      state = clone(s);
      rebuild?.();
    },
    onChange: (cb) => { listeners.push(cb); },
  };
}
