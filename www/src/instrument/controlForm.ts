// The control section of the panel: the law from the core's catalogue with its parameter
// sliders, open or closed loop, derivative placement, the viscous damper and the loss-flow
// correction (the core proposes the gradient that moves the drive's poles into the precision
// field). Everything is computed by the core (`loopSystems`, `lossFlow`; the correction on the
// full module).
import type { Catalogue, LossFlowCorrection, LossFlowRequest, ModelProfile, Placement } from '../core';
import { errorMessage, loadLabCore } from '../core';
import { el } from '../dom';
import { formatNumber } from '../format';
import { coreText, t, type MessageKey } from '../i18n';
import type { PanelState } from '../panelState';
import { designDescription } from './design';
import { paramSlider } from './slider';

/** What the section needs from the panel. */
export interface ControlContext {
  catalogue: Catalogue;
  /** The live state (edited in place). */
  state: PanelState;
  /** The design's model profile (which corrections apply). */
  profile: ModelProfile;
  /** Schedule a recompute (`heavy`: background work too). */
  changed: (heavy?: boolean) => void;
  /** Rebuild the controls (after a change of law or applied correction). */
  rebuild: () => void;
}

/** A labelled numeric field; `set(v)` then `changed()` on every valid edit. */
export function numberField(changed: () => void, id: string, label: string, value: number, unit: string, set: (v: number) => void): HTMLElement {
  const input = el('input', { type: 'number', id, value, step: 'any', class: 'num' });
  input.addEventListener('input', () => {
    const v = Number(input.value);
    if (input.value.trim() !== '' && Number.isFinite(v)) { set(v); changed(); }
  });
  return el('div', { class: 'inline-field' }, el('label', { for: id }, label), input, el('span', { class: 'unit' }, unit));
}

/** Menu names of the derivative placements (the catalogue lists the keys). */
/** Where a law's derivative terms act, as the menu names it. */
const PLACEMENT_NAMES: Record<Placement, MessageKey> = { forward: 'control.onError', feedback: 'control.onMeasurement' };

/** Law (from the core's catalogue), its parameter sliders, placement, open/closed loop and
 *  the viscous damper correction. */
export function controlForm(ctx: ControlContext): HTMLElement {
  const { catalogue, state, changed, rebuild } = ctx;
  const ctl = state.controller;
  const law = el('select', { id: 'control-law' }, el('option', { value: 'none', selected: ctl.law === 'none' }, t('control.lawNone')),
    ...catalogue.laws.map((l) => el('option', { value: l.law, selected: l.law === ctl.law }, `${coreText(`law.${l.law}`, l.name)}: ${l.form}`)));
  const info = catalogue.laws.find((l) => l.law === ctl.law);
  const gains = (info?.params ?? []).map((spec) =>
    paramSlider('c', spec, ctl.gains[spec.key] ?? spec.default, catalogue.units, state.units, (v) => { ctl.gains[spec.key] = v; changed(); }, `law.${ctl.law}`));
  law.addEventListener('change', () => {
    ctl.law = law.value as typeof ctl.law;
    ctl.gains = {};
    if (ctl.law !== 'none') state.loop = 'closed';
    rebuild();
    changed();
  });
  const loop = el('select', { id: 'control-loop', disabled: ctl.law === 'none' },
    el('option', { value: 'closed', selected: state.loop === 'closed' }, t('control.closed')),
    el('option', { value: 'open', selected: state.loop === 'open' }, t('control.open')));
  loop.addEventListener('change', () => { state.loop = loop.value as PanelState['loop']; changed(); });
  const placement = el('select', { id: 'control-placement', disabled: ctl.law === 'none' },
    ...catalogue.placements.map((p) => el('option', { value: p, selected: (ctl.placement ?? catalogue.placements[0]) === p }, t(PLACEMENT_NAMES[p]))));
  placement.addEventListener('change', () => { ctl.placement = placement.value as Placement; changed(); });
  const damperAllowed = ctx.profile.damper;
  const lossFlow = damperAllowed ? lossFlowForm(ctx) : el('span', {});
  return el('div', {},
    el('div', { class: 'inline-field' }, el('label', { for: 'control-law' }, t('control.law')), law),
    el('div', { class: 'inline-field' }, el('label', { for: 'control-loop' }, t('control.loop')), loop),
    el('div', { class: 'inline-field' }, el('label', { for: 'control-placement' }, t('control.derivative')), placement),
    ...gains,
    damperAllowed
      ? numberField(changed, 'control-damper', t('control.damper'), ctl.damper, 'daN·s/cm', (v) => { ctl.damper = Math.max(0, v); })
      : el('p', { class: 'hint' }, t('control.damperChain')),
    lossFlow,
    el('p', { class: 'hint' }, t('control.hint')));
}

/** The loss-flow correction: the core proposes the a_m or b_m nearest the present value
 *  that puts every pole of the drive into the precision field ζ ≥ ζ_min; "Apply" sets it. */
function lossFlowForm(ctx: ControlContext): HTMLElement {
  const { state, changed, rebuild } = ctx;
  const ctl = state.controller;
  const gradients = ctx.profile.loss_flow;
  const label: Record<string, string> = { a_m: t('lossFlow.a_m'), b_m: t('lossFlow.b_m') };
  const gradient = el('select', { id: 'lossflow-gradient' },
    ...gradients.map((g, i) => el('option', { value: g, selected: i === gradients.length - 1 }, label[g] ?? g)));
  // ζ_min of the precision field: the state's, else the core's default, within its range.
  const zetaSpec = ctx.catalogue.zeta_min;
  const zeta = el('input', { type: 'number', id: 'lossflow-zeta', value: ctl.lossFlow > 0 ? ctl.lossFlow : zetaSpec.default, step: 'any', min: zetaSpec.min, max: zetaSpec.max, class: 'num' });
  const propose = el('button', { type: 'button', id: 'lossflow-propose' }, t('lossFlow.propose'));
  const apply = el('button', { type: 'button', id: 'lossflow-apply', disabled: true }, t('common.apply'));
  const result = el('p', { class: 'hint', id: 'lossflow-result', 'aria-live': 'polite' });
  let proposal: { key: string; value: number } | null = null;
  /** The latest proposal asked for: an earlier answer arriving late is dropped. */
  let asked = 0;
  const answer = (ask: number, text: string, next: typeof proposal): void => {
    if (ask !== asked) return;
    proposal = next;
    result.textContent = text;
    apply.disabled = proposal === null;
    changed(false);
  };
  propose.addEventListener('click', () => {
    ctl.lossFlow = Number(zeta.value);
    const model = designDescription(state, ctx.profile);
    const ask = ++asked;
    // The correction runs on the full module (fetched now if the page has not yet: README,
    // "Weight and load time").
    loadLabCore().then((lab) => {
      if (!('model' in model) || model.model === undefined) throw new Error(t('lossFlow.needsModel'));
      const request: LossFlowRequest = { model: model as Extract<typeof model, { model: string }>, gradient: gradient.value as 'a_m' | 'b_m', field: { zeta_min: ctl.lossFlow } };
      // The core's lossFlow is typed `object` in its .d.ts; its record is LossFlowCorrection.
      const r = lab.lossFlow(request) as LossFlowCorrection;
      const ranges = r.intervals.map((iv) => `[${formatNumber(iv.from)}; ${formatNumber(iv.to)}]`).join(', ');
      answer(ask, r.after === null
        ? t('lossFlow.none', { key: r.key, zeta: formatNumber(ctl.lossFlow) })
        : t(r.in_field_before ? 'lossFlow.proposalInside' : 'lossFlow.proposal', { key: r.key, before: formatNumber(r.before), after: formatNumber(r.after), ranges }),
      r.after === null ? null : { key: r.key, value: r.after });
    }).catch((err: unknown) => answer(ask, errorMessage(err), null));
  });
  apply.addEventListener('click', () => {
    if (!proposal) return;
    state.params[proposal.key] = proposal.value;
    rebuild();
    changed();
  });
  return el('div', { class: 'lossflow' },
    el('div', { class: 'inline-field' }, el('label', { for: 'lossflow-gradient' }, t('lossFlow.label')), gradient),
    el('div', { class: 'inline-field' }, el('label', { for: 'lossflow-zeta' }, t('lossFlow.field')), zeta, propose, apply),
    result);
}
