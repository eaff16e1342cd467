// A parameter control built from the core's metadata: a range slider and a numeric field bound
// together, the unit of the chosen system, the range, a tooltip with the description, a reset
// to the study's value and an "assumed" marker where the study gives no value. Values are kept
// internal (daN–cm–s); the display unit only scales what is shown, by the core's SI factor.
import type { ParamSpec, UnitInfo } from '../core';
import { el } from '../dom';
import { formatNumber } from '../format';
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
): HTMLElement {
  const { unit, factor } = unitOf(units, spec.quantity, system);
  // Wide positive ranges move logarithmically so every decade gets its share of the track.
  const log = spec.min > 0 && spec.max / spec.min > 100;
  const toPos = (v: number): number =>
    log
      ? (Math.log(v / spec.min) / Math.log(spec.max / spec.min)) * STEPS
      : ((v - spec.min) / (spec.max - spec.min || 1)) * STEPS;
  const fromPos = (p: number): number =>
    log ? spec.min * (spec.max / spec.min) ** (p / STEPS) : spec.min + (p / STEPS) * (spec.max - spec.min);
  const id = `${idPrefix}-${spec.key}`;
  const range = el('input', {
    type: 'range', id, min: 0, max: STEPS, step: 'any', value: toPos(value),
    'aria-describedby': `${id}-desc`, 'aria-valuetext': `${formatNumber(value * factor)} ${unit}`,
    'data-key': spec.key,
  });
  const field = el('input', {
    type: 'number', id: `${id}-value`, value: Number((value * factor).toPrecision(6)), step: 'any',
    'aria-label': `${spec.name} (${unit || 'no unit'})`, class: 'num',
  });
  const reset = el('button', { type: 'button', class: 'small reset', title: `Reset to the study's value ${formatNumber(spec.default * factor)} ${unit}`, 'aria-label': `Reset ${spec.name}` }, '↺');
  const error = el('span', { class: 'field-error', role: 'alert' });
  const set = (v: number, from: 'range' | 'field' | 'reset'): void => {
    if (from !== 'range') range.value = String(toPos(v));
    if (from !== 'field') field.value = String(Number((v * factor).toPrecision(6)));
    range.setAttribute('aria-valuetext', `${formatNumber(v * factor)} ${unit}`);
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
    { class: 'slider', title: spec.description, 'data-param': spec.key },
    el('label', { for: id }, el('span', { class: 'symbol' }, spec.symbol), ` ${spec.name}`, spec.assumed ? el('span', { class: 'assumed', title: 'the study gives no value; servodyn assumed a plausible one' }, 'assumed') : ''),
    el('div', { class: 'slider-row' }, range, field, el('span', { class: 'unit' }, unit), reset),
    el('p', { class: 'hint', id: `${id}-desc` }, `${spec.description} · ${formatNumber(spec.min * factor)} … ${formatNumber(spec.max * factor)} ${unit}`),
    error,
  );
}
