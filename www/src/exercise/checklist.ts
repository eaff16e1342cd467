// The live checklist of an exercise: one row per goal (met or not, the current value beside the
// bound), redrawn in place every frame. Values and bounds are the core's, in its units.
import type { Bound, Checklist } from '../core';
import { el } from '../dom';
import { formatNumber } from '../format';
import { coreSentence, t } from '../i18n';
import '../i18n/en-exercise';

/** The bound as text: "≤ 1 s", "≥ 45°", "in [1, 2] s". */
export function boundText(bound: Bound | null, unit: string, tolerance: number): string {
  if (!bound) return '';
  const tol = tolerance > 0 ? ` (± ${formatNumber(tolerance, unit)})` : '';
  if ('max' in bound) return `≤ ${formatNumber(bound.max, unit)}${tol}`;
  if ('min' in bound) return `≥ ${formatNumber(bound.min, unit)}${tol}`;
  return t('exercise.between', { low: formatNumber(bound.between[0]), high: formatNumber(bound.between[1], unit), tolerance: tol });
}

/** The checklist element and its update. */
export function checklistView(): { element: HTMLElement; update(c: Checklist): void; refuse(message: string): void } {
  const list = el('ul', { class: 'exercise-goals', 'aria-live': 'off' });
  const message = el('p', { class: 'field-error exercise-refusal', role: 'alert' });
  const element = el('div', { class: 'exercise-checklist' }, list, message);
  return {
    element,
    update(c) {
      message.textContent = '';
      list.replaceChildren(...c.goals.map((g, i) => el(
        'li',
        { class: g.met ? 'goal met' : 'goal unmet', 'data-goal': i, 'data-met': String(g.met) },
        el('span', { class: 'goal-mark', 'aria-hidden': 'true' }, g.met ? '✔' : '✘'),
        el('span', { class: 'goal-label' }, coreSentence(g.label)),
        el('span', { class: 'goal-value' }, g.value === null ? `— (${g.undefined ? coreSentence(g.undefined) : t('figures.undefined')})` : formatNumber(g.value, g.unit)),
        el('span', { class: 'goal-bound' }, boundText(g.bound, g.unit, g.tolerance)),
        el('span', { class: 'visually-hidden' }, g.met ? t('exercise.met') : t('exercise.notMet')),
      )));
      element.dataset['solved'] = String(c.solved);
    },
    refuse(text) {
      message.textContent = text;
      element.dataset['solved'] = 'false';
      list.querySelectorAll('li').forEach((li) => { li.className = 'goal unmet'; li.dataset['met'] = 'false'; });
    },
  };
}
