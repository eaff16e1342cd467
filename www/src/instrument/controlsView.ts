// The controls column of the instrument: model, units and theme; the design (parameter sliders
// or block chain, from the model's profile); the command; control and corrections; the pinned
// comparison (optimisation opens as a drawer, panel.ts). Each section edits the live state in place and tells the controller.
import type { Catalogue, Core, ModelProfile } from '../core';
import { el } from '../dom';
import { coreText, t } from '../i18n';
import type { DesignState, ModelKind, PanelState } from '../panelState';
import { chainEditor } from './chain';
import { controlForm, numberField } from './controlForm';
import type { FrameLoop } from './frameLoop';
import { profileOf } from './profiles';
import { createTransferFunctionForm } from './transferFunctionForm';
import { paramSlider, unitOf } from './slider';

/** What the controls need from the panel. */
export interface ControlsContext {
  core: Core;
  catalogue: Catalogue;
  /** The live state (edited in place). */
  state: () => PanelState;
  loop: FrameLoop;
  /** Re-list the optimiser's parameters (model or law changed; nothing before its code loaded). */
  refreshOptimise: () => void;
  /** Rebuild the controls only (law changed, correction applied). */
  rebuildControls: () => void;
  /** Rebuild controls and views (model or units changed). */
  rebuildAll: () => void;
  applyTheme: () => void;
}

const clone = <T>(value: T): T => JSON.parse(JSON.stringify(value)) as T;

/** A titled section; `key` names it for scripts in any language (`data-section`). */
const section = (key: string, title: string, ...children: (Node | string)[]): HTMLElement =>
  el('section', { class: 'group', 'data-section': key, 'aria-label': title }, el('h2', {}, title), ...children);

/** The design part of a state (what a pinned reference stores). */
function designOf(s: PanelState): DesignState {
  return clone({
    model: s.model, params: s.params, ...(s.current === undefined ? {} : { current: s.current }), blocks: s.blocks, tf: s.tf,
    controller: s.controller, loop: s.loop, command: s.command,
  });
}

/** Model (from the core's profiles), units and theme. */
function modelSection(ctx: ControlsContext): HTMLElement {
  const state = ctx.state();
  const model = el('select', { id: 'model' },
    ...ctx.catalogue.models.map((m) => el('option', { value: m.kind, selected: m.kind === state.model }, coreText(`model.${m.kind}`, m.label))));
  model.addEventListener('change', () => {
    state.model = model.value as ModelKind;
    state.params = {};
    state.command.amplitude = profileOf(ctx.catalogue, state.model).input.amplitude;
    ctx.loop.reset();
    ctx.rebuildAll();
    ctx.loop.changed();
  });
  const units = el('select', { id: 'units' },
    el('option', { value: 'dancms', selected: state.units === 'dancms' }, t('controls.units.dancms')),
    el('option', { value: 'si', selected: state.units === 'si' }, t('controls.units.si')));
  units.addEventListener('change', () => { state.units = units.value as PanelState['units']; ctx.rebuildAll(); ctx.loop.changed(); });
  const themeText = (): string => t('controls.theme', { theme: t(`controls.theme.${state.theme}`) });
  const theme = el('button', { type: 'button', id: 'theme', title: t('controls.theme.title') }, themeText());
  theme.addEventListener('click', () => {
    state.theme = state.theme === 'auto' ? 'dark' : state.theme === 'dark' ? 'light' : 'auto';
    theme.textContent = themeText();
    ctx.applyTheme();
    ctx.loop.changed(false);
  });
  return section('model', t('controls.model'), el('label', { for: 'model', class: 'visually-hidden' }, t('controls.model')), model,
    el('div', { class: 'inline-field' }, el('label', { for: 'units' }, t('controls.units')), units), theme);
}

/** The design's own controls: the block chain, the typed coefficients, or the drive's sliders
 *  and operating current. */
function designSection(ctx: ControlsContext, profile: ModelProfile): HTMLElement {
  const { core, catalogue, loop } = ctx;
  const state = ctx.state();
  if (profile.typed) {
    const form = createTransferFunctionForm(state.tf, (tf) => { state.tf = tf; loop.changed(); });
    // The core's message goes next to the field it names; the last good frame stays drawn.
    loop.onOutcome((message) => (message === null ? form.clearError() : form.showError(message)));
    return section('tf', t('tf.form'), form.element);
  }
  loop.onOutcome(null);
  if (profile.blocks) {
    return section('chain', t('controls.chain'), chainEditor(core, catalogue, state.blocks, catalogue.units, state.units, () => loop.changed()).element);
  }
  const sliders = profile.params.map((spec) =>
    paramSlider('p', spec, state.params[spec.key] ?? spec.default, catalogue.units, state.units, (v) => { state.params[spec.key] = v; loop.changed(); }, `model.${profile.drive ?? profile.kind}`));
  const extra: HTMLElement[] = [];
  if (profile.operating_current !== null) {
    extra.push(numberField(() => loop.changed(), 'current', t('controls.current'), state.current ?? profile.operating_current, 'A', (v) => { state.current = v; }));
  }
  if (profile.hint) extra.push(el('p', { class: 'hint' }, coreText(`model.${profile.kind}.hint`, profile.hint)));
  return section('parameters', t('controls.parameters'), ...extra, ...sliders);
}

/** The command signal, in the profile's input unit. */
function commandSection(ctx: ControlsContext, profile: ModelProfile): HTMLElement {
  const c = ctx.state().command;
  const changed = (): void => ctx.loop.changed();
  const unit = unitOf(ctx.catalogue.units, profile.input.quantity, 'dancms').unit;
  const kind = el('select', { id: 'command-kind' },
    ...ctx.catalogue.signals.map((s) => el('option', { value: s.kind, selected: s.kind === c.kind }, coreText(`signal.${s.kind}`, s.name))));
  const timing = el('div', { class: 'timing' });
  const buildTiming = (): void => {
    const fields: HTMLElement[] = [numberField(changed, 'cmd-t0', t('command.start'), c.t_start, 's', (v) => { c.t_start = v; })];
    if (c.kind === 'ramp') fields.push(numberField(changed, 'cmd-rise', t('command.riseTime'), c.rise_time, 's', (v) => { c.rise_time = v; }));
    if (c.kind === 'pulse') fields.push(numberField(changed, 'cmd-width', t('command.width'), c.width, 's', (v) => { c.width = v; }));
    if (c.kind === 'cycle') fields.push(
      numberField(changed, 'cmd-stroke', t('command.outStroke'), c.stroke_time, 's', (v) => { c.stroke_time = v; }),
      numberField(changed, 'cmd-dwell', t('command.dwell'), c.dwell, 's', (v) => { c.dwell = v; }),
      numberField(changed, 'cmd-return', t('command.return'), c.return_time, 's', (v) => { c.return_time = v; }));
    timing.replaceChildren(...fields);
  };
  buildTiming();
  kind.addEventListener('change', () => { c.kind = kind.value as typeof c.kind; buildTiming(); changed(); });
  return section('command', t('command.title'),
    el('div', { class: 'inline-field' }, el('label', { for: 'command-kind' }, t('command.signal')), kind),
    numberField(changed, 'cmd-amplitude', t('command.amplitude'), c.amplitude, unit, (v) => { c.amplitude = v; }),
    numberField(changed, 'cmd-base', t('command.base'), c.base, unit, (v) => { c.base = v; }),
    timing);
}

/** Pin the present design as the dashed reference, or clear it. */
function comparisonSection(ctx: ControlsContext): HTMLElement {
  const state = ctx.state();
  const pin = el('button', { type: 'button', id: 'pin' }, t('comparison.pin'));
  const unpin = el('button', { type: 'button', id: 'unpin', disabled: state.reference === null }, t('comparison.clear'));
  pin.addEventListener('click', () => { state.reference = designOf(state); ctx.loop.reference(); unpin.disabled = false; ctx.loop.changed(false); });
  unpin.addEventListener('click', () => { state.reference = null; ctx.loop.reference(); unpin.disabled = true; ctx.loop.changed(false); });
  return section('comparison', t('comparison.title'), pin, ' ', unpin, el('p', { class: 'hint' }, t('comparison.hint')));
}

/** Every section of the controls column for the present state. */
export function controlSections(ctx: ControlsContext): HTMLElement[] {
  const state = ctx.state();
  const profile = profileOf(ctx.catalogue, state.model);
  const sections = [modelSection(ctx)];
  ctx.refreshOptimise();
  sections.push(
    designSection(ctx, profile),
    commandSection(ctx, profile),
    section('control', t('control.title'), controlForm({
      catalogue: ctx.catalogue, state, profile, changed: (heavy) => ctx.loop.changed(heavy), rebuild: ctx.rebuildControls,
    })),
    comparisonSection(ctx),
  );
  return sections;
}
