// A parameter control built from the core's metadata: a range slider and a numeric field bound
// together, the unit of the chosen system, the range, a tooltip with the description, a reset
// to the study's value and an "assumed" marker where the study gives no value. Values are kept
// internal (daN–cm–s); the display unit only scales what is shown, by the core's SI factor.
import type { ParamSpec, UnitInfo } from '../core';
import { el } from '../dom';
import { formatNumber } from '../format';
import { coreParam, t } from '../i18n';
import type { UnitSystemKey } from '../panelState';

/** Slider steps of the range input. */
const STEPS = 1000;

/** Display unit and factor of a quantity in a unit system. */
export function unitOf(units: readonly UnitInfo[], quantity: string, system: UnitSystemKey): { unit: string; factor: number } {
  const info = units.find((u) => u.quantity === quantity);
  if (!info) return { unit: '', factor: 1 };
  return system === 'si' ? { unit: info.si, factor: info.si_factor } : { unit: info.dancms, factor: 1 };
}

/** A slider for `spec`; `onInput(value)` gets internal units on every move. */
export function paramSlider(
  idPrefix: string,
  spec: ParamSpec,
  value: number,
  units: readonly UnitInfo[],
  system: UnitSystemKey,
  onInput: (value: number) => void,
  /** Whose parameter it is (`model.lpm`, `law.pid`, `block.pt2`): its translation's id. */
  owner = 'param',
): HTMLElement {
  const { unit, factor } = unitOf(units, spec.quantity, system);
  // Wide positive ranges move logarithmically so every decade gets its share of the track; wide
  // ranges around zero (gains of ±10⁶) move as a signed logarithm from ±0.001·|typical| outwards,
  // zero at the middle. The track is only a way to pick a value: the field holds the exact one.
  const log = spec.min > 0 && spec.max / spec.min > 100;
  const scale = 1e-3 * Math.max(Math.abs(spec.default), 1);
  const signedLog = spec.min < 0 && spec.max > 0 && Math.max(-spec.min, spec.max) / scale > 1e5;
  const decades = Math.log10(Math.max(-spec.min, spec.max) / scale + 1);
  const toPos = (v: number): number => {
    if (log) return (Math.log(v / spec.min) / Math.log(spec.max / spec.min)) * STEPS;
    if (signedLog) return ((Math.sign(v) * Math.log10(Math.abs(v) / scale + 1)) / decades + 1) * (STEPS / 2);
    return ((v - spec.min) / (spec.max - spec.min || 1)) * STEPS;
  };
  const fromPos = (p: number): number => {
    if (log) return spec.min * (spec.max / spec.min) ** (p / STEPS);
    if (signedLog) {
      const u = p / (STEPS / 2) - 1;
      return Math.min(spec.max, Math.max(spec.min, Math.sign(u) * scale * (10 ** (Math.abs(u) * decades) - 1)));
    }
    return spec.min + (p / STEPS) * (spec.max - spec.min);
  };
  const id = `${idPrefix}-${spec.key}`;
  const { name, description } = coreParam(owner, spec);
  const range = el('input', {
    type: 'range', id, min: 0, max: STEPS, step: 'any', value: toPos(value),
    'aria-describedby': `${id}-desc`, 'aria-valuetext': formatNumber(value * factor, unit),
    'data-key': spec.key,
  });
  const field = el('input', {
    type: 'number', id: `${id}-value`, value: Number((value * factor).toPrecision(6)), step: 'any',
    'aria-label': `${name} (${unit || t('slider.noUnit')})`, class: 'num',
  });
  const reset = el('button', { type: 'button', class: 'small reset', title: t('slider.resetTitle', { value: formatNumber(spec.default * factor, unit) }), 'aria-label': t('slider.reset', { name }) }, '↺');
  const error = el('span', { class: 'field-error', role: 'alert' });
  const set = (v: number, from: 'range' | 'field' | 'reset'): void => {
    if (from !== 'range') range.value = String(toPos(v));
    if (from !== 'field') field.value = String(Number((v * factor).toPrecision(6)));
    range.setAttribute('aria-valuetext', formatNumber(v * factor, unit));
    onInput(v);
  };
  range.addEventListener('input', () => set(fromPos(Number(range.value)), 'range'));
  field.addEventListener('input', () => {
    const v = Number(field.value) / factor;
    if (field.value.trim() === '' || !Number.isFinite(v)) return;
    set(v, 'field');
  });
  reset.addEventListener('click', () => set(spec.default, 'reset'));
  return el(
    'div',
    { class: 'slider', title: description, 'data-param': spec.key },
    el('label', { for: id }, el('span', { class: 'symbol' }, spec.symbol), ` ${name}`, spec.assumed ? el('span', { class: 'assumed', title: t('slider.assumedTitle') }, t('slider.assumed')) : ''),
    el('div', { class: 'slider-row' }, range, field, el('span', { class: 'unit' }, unit), reset),
    el('p', { class: 'hint', id: `${id}-desc` }, `${description} · ${formatNumber(spec.min * factor)} … ${formatNumber(spec.max * factor, unit)}`),
    error,
  );
}
