// The record against the design: the error figures of each measured characteristic with the
// study's 10 % criterion as PASS/FAIL, and the dynamic figures of the record beside the same
// figures of the design. Every number comes from the core's comparison (worker); the curves
// are on the instrument's time plots.
import type { DesignComparison, ErrorFigures, MeasuredFigures, SideFigures } from '../core';
import { el } from '../dom';
import { formatNumber } from '../format';
import { t } from '../i18n';
import '../i18n/en-measured';
import { characteristicName } from './plots';

/** The cells of one row of error figures. */
export function errorCells(f: ErrorFigures): HTMLTableCellElement[] {
  return [
    el('td', { class: 'value' }, formatNumber(f.fit_percent, '%')),
    el('td', { class: 'value' }, formatNumber(f.max_error_percent, '%')),
    el('td', { class: 'value' }, formatNumber(f.rmse)),
    el('td', { class: 'value' }, formatNumber(f.relative_error_percent, '%')),
    el('td', { class: f.passes ? 'verdict pass' : 'verdict fail' }, f.passes ? t('measured.pass') : t('measured.fail')),
  ];
}

/** The header of an error-figures table. */
export function errorHead(): HTMLTableSectionElement {
  return el('thead', {},
    el('tr', {}, ...[t('measured.colCharacteristic'), t('measured.colFit'), t('measured.colMaxError'), 'RMSE', t('measured.colRelative'), '≤ 10 %'].map((h) => el('th', {}, h))));
}

/** The comparison section; `update` shows a new comparison. */
export function createComparisonView(): { element: HTMLElement; update(c: DesignComparison): void } {
  const errors = el('table', { class: 'figures', id: 'error-figures' });
  const dynamic = el('table', { class: 'figures', id: 'dynamic-figures' });
  const notes = el('ul', { class: 'notes', id: 'compare-notes' });
  const element = el('div', { class: 'comparison' }, el('div', { class: 'figures-panel' }, errors, dynamic), notes);
  return {
    element,
    update(c) {
      errors.replaceChildren(
        el('caption', {}, t('measured.errorCaption', { samples: String(c.samples) }), el('span', { class: 'note' }, t('measured.errorNote'))),
        errorHead(),
        el('tbody', {}, ...c.channels.map((ch) => el('tr', { 'data-characteristic': ch.characteristic },
          el('th', {}, ch.unit ? `${characteristicName(ch.characteristic)} (${ch.unit})` : characteristicName(ch.characteristic)),
          ...(ch.figures ? errorCells(ch.figures) : [el('td', { colspan: 5, class: 'note' }, ch.reason ?? '')])))),
      );
      dynamic.replaceChildren(el('caption', {}, t('measured.dynamicCaption')), ...dynamicRows(c));
      notes.replaceChildren(...c.notes.map((m) => el('li', {}, m)));
    },
  };
}

function dynamicRows(c: DesignComparison): HTMLElement[] {
  // Both sides in the record's units (the model's internal ones when the file is in cm).
  const z = c.channels.find((ch) => ch.characteristic === 'displacement')?.unit ?? '';
  const a = c.channels.find((ch) => ch.characteristic === 'acceleration')?.unit ?? (z ? `${z}/s²` : '');
  const value = (side: SideFigures, read: (f: MeasuredFigures) => number | null, unit: string): string =>
    side.figures ? formatNumber(read(side.figures), unit) : '—';
  const figures: [string, (f: MeasuredFigures) => number | null, string][] = [
    [t('measured.rise'), (f) => f.displacement.rise_time, 's'],
    [t('measured.settling'), (f) => f.displacement.settling_time, 's'],
    [t('measured.overshoot'), (f) => f.displacement.overshoot_percent, '%'],
    [t('measured.peak'), (f) => f.displacement.peak, z],
    [t('measured.steady'), (f) => f.displacement.steady_state, z],
    [t('measured.amax'), (f) => f.max_acceleration.value, a],
  ];
  const head = el('thead', {}, el('tr', {}, el('th', {}, t('measured.colFigure')), el('th', {}, t('series.measuredRecord')), el('th', {}, t('measured.colDesign'))));
  const body = el('tbody', {}, ...figures.map(([name, read, unit]) =>
    el('tr', {}, el('th', {}, name), el('td', { class: 'value' }, value(c.measured, read, unit)), el('td', { class: 'value' }, value(c.simulated, read, unit)))));
  const reasons = [c.measured.reason, c.simulated.reason].filter((r): r is string => !!r);
  return [head, body, ...(reasons.length ? [el('tfoot', {}, el('tr', {}, el('td', { colspan: 3, class: 'note' }, reasons.join('; '))))] : [])];
}
