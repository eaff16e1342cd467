// The dynamic figures as numbers, each with its definition: step metrics and stability margins.
import type { MarginsReport, StepInfo } from '../core';
import { el } from '../dom';
import { formatNumber } from '../format';

interface Row<T> {
  name: string;
  definition: string;
  value: (record: T) => string;
}

const STEP_ROWS: Row<StepInfo>[] = [
  {
    name: 'Rise time',
    definition: 'time to go from 10 % to 90 % of the steady-state value',
    value: (s) => formatNumber(s.rise_time, 's'),
  },
  {
    name: 'Settling time',
    definition: 'time after which the response stays within ±2 % of the steady-state value',
    value: (s) => formatNumber(s.settling_time, 's'),
  },
  {
    name: 'Overshoot',
    definition: '(peak − steady state) / |steady state|, in %',
    value: (s) => formatNumber(s.overshoot, '%'),
  },
  {
    name: 'Undershoot',
    definition: 'largest excursion opposite to the steady state, / |steady state|, in %',
    value: (s) => formatNumber(s.undershoot, '%'),
  },
  { name: 'Peak', definition: 'largest absolute value of the response', value: (s) => formatNumber(s.peak) },
  { name: 'Peak time', definition: 'time at which the peak occurs', value: (s) => formatNumber(s.peak_time, 's') },
  {
    name: 'Steady state',
    definition: 'final value of the step response (the DC gain)',
    value: (s) => formatNumber(s.steady_state),
  },
];

const MARGIN_ROWS: Row<MarginsReport>[] = [
  {
    name: 'Gain margin',
    definition: '1 / |G(jω₁₈₀)| at the phase crossover ω₁₈₀ (phase −180°)',
    value: (m) => (m.gain_margin === null ? '—' : `${formatNumber(m.gain_margin)} (${formatNumber(m.gain_margin_db, 'dB')})`),
  },
  {
    name: 'Phase crossover ω₁₈₀',
    definition: 'frequency where the phase crosses −180°',
    value: (m) => formatNumber(m.phase_crossover, 'rad/s'),
  },
  {
    name: 'Phase margin',
    definition: '180° + ∠G(jω_c) at the gain crossover ω_c (|G| = 1)',
    value: (m) => formatNumber(m.phase_margin, '°'),
  },
  {
    name: 'Gain crossover ω_c',
    definition: 'frequency where |G(jω)| = 1 (0 dB)',
    value: (m) => formatNumber(m.gain_crossover, 'rad/s'),
  },
  {
    name: 'Delay margin',
    definition: 'extra dead time the loop tolerates: phase margin (rad) / ω_c',
    value: (m) => formatNumber(m.delay_margin, 's'),
  },
  {
    name: 'Bandwidth',
    definition: 'lowest frequency where |G| falls 3 dB below its DC value',
    value: (m) => formatNumber(m.bandwidth, 'rad/s'),
  },
];

const NO_STEP_METRICS =
  'No step metrics: the system is unstable or integrating (no steady state), its steady state is zero, or the response never rises toward it.';

/** Two tables of figures; `update` refreshes every value. */
export interface Figures {
  readonly element: HTMLElement;
  /** Refresh; `stepInfo` is null where the core finds no step metrics. */
  update(stepInfo: StepInfo | null, margins: MarginsReport): void;
}

function table<T>(caption: string, note: string, rows: Row<T>[]): { element: HTMLElement; update(r: T | null): void } {
  const cells = rows.map(() => el('td', { class: 'value' }, '—'));
  const element = el(
    'table',
    { class: 'figures' },
    el('caption', {}, caption, el('span', { class: 'note' }, note)),
    el('tbody', {}, ...rows.map((row, i) => el('tr', {}, el('th', { scope: 'row' }, row.name), cells[i] as HTMLElement, el('td', { class: 'definition' }, row.definition)))),
  );
  return {
    element,
    update: (record) =>
      rows.forEach((row, i) => ((cells[i] as HTMLElement).textContent = record === null ? '—' : row.value(record))),
  };
}

/** Build the figures panel. */
export function createFigures(): Figures {
  const step = table('Step response', 'unit step at t = 0; — where a metric does not exist', STEP_ROWS);
  const undefinedNote = el('p', { class: 'note', hidden: true }, NO_STEP_METRICS);
  const margins = table('Stability margins', 'G taken as the open loop of a unity negative-feedback loop; — where a margin does not exist', MARGIN_ROWS);
  const element = el(
    'div',
    { class: 'figures-panel', 'aria-live': 'polite' },
    el('div', {}, step.element, undefinedNote),
    margins.element,
  );
  return {
    element,
    update: (stepInfo, m) => {
      step.update(stepInfo);
      undefinedNote.hidden = stepInfo !== null;
      margins.update(m);
    },
  };
}
