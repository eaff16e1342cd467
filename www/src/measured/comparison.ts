// Measured against simulated: per characteristic an overlay and a residual plot, the error
// figures with the study's 10 % criterion as PASS/FAIL, and the dynamic figures of the measured
// record beside the same figures of the simulation. Every number comes from the core.
import type { Characteristic, ComparisonArrays, Core, DriveTrajectories, ErrorFigures, MeasuredFigures, MeasuredRecord } from '../core';
import { errorMessage } from '../core';
import { el } from '../dom';
import { formatNumber } from '../format';
import { createMultiPlot, MEASURED, RESIDUAL, SIMULATED, type MultiPlot } from './plots';

const CHARACTERISTICS: readonly Characteristic[] = ['displacement', 'velocity', 'acceleration'];

/** The comparison section. */
export interface ComparisonView {
  element: HTMLElement;
  update(record: MeasuredRecord, sim: DriveTrajectories, measuredFigures: MeasuredFigures | string, simulatedFigures: MeasuredFigures | string): void;
}

/** One row of the error-figures table. */
export function errorRow(name: string, f: ErrorFigures): HTMLTableRowElement {
  return el(
    'tr',
    { 'data-characteristic': name },
    el('th', {}, name),
    el('td', { class: 'value' }, formatNumber(f.fit_percent, '%')),
    el('td', { class: 'value' }, formatNumber(f.max_error_percent, '%')),
    el('td', { class: 'value' }, formatNumber(f.rmse)),
    el('td', { class: 'value' }, formatNumber(f.relative_error_percent, '%')),
    el('td', { class: f.passes ? 'verdict pass' : 'verdict fail' }, f.passes ? 'PASS' : 'FAIL'),
  );
}

/** The header of an error-figures table. */
export function errorHead(): HTMLTableSectionElement {
  return el(
    'thead',
    {},
    el('tr', {}, ...['characteristic', 'fit (NRMSE)', 'max error', 'RMSE', 'relative modelling error', '≤ 10 %'].map((h) => el('th', {}, h))),
  );
}

/** Create the section; `core` computes the comparisons. */
export function createComparisonView(core: Core): ComparisonView {
  const errors = el('table', { class: 'figures', id: 'error-figures' });
  const dynamic = el('table', { class: 'figures', id: 'dynamic-figures' });
  const plots = el('div', { class: 'compare-plots' });
  const notes = el('ul', { class: 'notes', id: 'compare-notes' });
  const element = el(
    'div',
    { class: 'comparison' },
    el('div', { class: 'figures-panel' }, errors, dynamic),
    notes,
    plots,
  );
  let charts: MultiPlot[] = [];

  return {
    element,
    update(record, sim, measuredFigures, simulatedFigures) {
      charts.forEach((c) => c.destroy());
      charts = [];
      plots.replaceChildren();
      const rows: HTMLTableRowElement[] = [];
      const messages: string[] = [...record.notes];
      for (const c of CHARACTERISTICS) {
        const channel = record[c];
        if (!channel) continue;
        let comparison: ComparisonArrays;
        try {
          comparison = core.compare(record.t, channel.values, sim.t, sim[c]);
        } catch (err) {
          messages.push(`${c}: ${errorMessage(err)}`);
          continue;
        }
        rows.push(errorRow(c, comparison.figures));
        const unit = channel.unit ? ` (${channel.unit})` : '';
        const overlayBox = el('div', { class: 'plot', id: `overlay-${c}` });
        const residualBox = el('div', { class: 'plot', id: `residual-${c}` });
        plots.append(el('h3', {}, `${c}: measured and simulated`), overlayBox, el('h3', {}, `${c}: residual`), residualBox);
        const overlay = createMultiPlot(overlayBox, 't (s)', `${c}${unit}`, [MEASURED, SIMULATED]);
        overlay.update(comparison.t, [comparison.measured, comparison.simulated]);
        const residual = createMultiPlot(residualBox, 't (s)', `residual${unit}`, [RESIDUAL]);
        residual.update(comparison.t, [comparison.residual]);
        charts.push(overlay, residual);
      }
      errors.replaceChildren(
        el('caption', {}, 'Error figures', el('span', { class: 'note' }, 'relative modelling error = ‖y − ŷ‖₂/‖y‖₂, the study’s criterion ≤ 10 %')),
        errorHead(),
        el('tbody', {}, ...rows),
      );
      dynamic.replaceChildren(el('caption', {}, 'Dynamic figures (displacement)'), ...dynamicRows(measuredFigures, simulatedFigures, record));
      notes.replaceChildren(...messages.map((m) => el('li', {}, m)));
    },
  };
}

function dynamicRows(m: MeasuredFigures | string, s: MeasuredFigures | string, record: MeasuredRecord): HTMLElement[] {
  // The simulation is in cm; the figures compare like with like only when the file is too.
  const z = record.displacement?.unit ?? '';
  const a = record.acceleration?.unit ?? (z ? `${z}/s²` : '');
  const head = el('thead', {}, el('tr', {}, el('th', {}, 'figure'), el('th', {}, 'measured'), el('th', {}, 'simulated')));
  const value = (f: MeasuredFigures | string, read: (f: MeasuredFigures) => number | null, unit: string): string =>
    typeof f === 'string' ? '—' : formatNumber(read(f), unit);
  const figures: [string, (f: MeasuredFigures) => number | null, string][] = [
    ['rise time t_r (10–90 %)', (f) => f.displacement.rise_time, 's'],
    ['settling time (±2 %)', (f) => f.displacement.settling_time, 's'],
    ['overshoot', (f) => f.displacement.overshoot_percent, '%'],
    ['peak', (f) => f.displacement.peak, z],
    ['steady state', (f) => f.displacement.steady_state, z],
    ['max |acceleration| a_max', (f) => f.max_acceleration.value, a],
  ];
  const body = el(
    'tbody',
    {},
    ...figures.map(([name, read, unit]) =>
      el('tr', {}, el('th', {}, name), el('td', { class: 'value' }, value(m, read, unit)), el('td', { class: 'value' }, value(s, read, unit))),
    ),
  );
  const reasons = [m, s].filter((f): f is string => typeof f === 'string');
  const note = reasons.length ? [el('tfoot', {}, el('tr', {}, el('td', { colspan: 3, class: 'note' }, reasons.join('; '))))] : [];
  return [head, body, ...note];
}
