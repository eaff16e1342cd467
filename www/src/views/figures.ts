// The dynamic figures as numbers, each with its definition: step metrics and stability margins.
import type { MarginsReport, StepInfo } from '../core';
import { el } from '../dom';
import { formatNumber } from '../format';
import { t, type MessageKey } from '../i18n';

interface Row<T> {
  /** Message keys of the name and the definition. */
  name: MessageKey;
  definition: MessageKey;
  value: (record: T) => string;
}

const STEP_ROWS: Row<StepInfo>[] = [
  {
    name: 'tf.riseTime',
    definition: 'tf.riseTime.definition',
    value: (s) => formatNumber(s.rise_time, 's'),
  },
  {
    name: 'tf.settlingTime',
    definition: 'tf.settlingTime.definition',
    value: (s) => formatNumber(s.settling_time, 's'),
  },
  {
    name: 'tf.overshoot',
    definition: 'tf.overshoot.definition',
    value: (s) => formatNumber(s.overshoot, '%'),
  },
  {
    name: 'tf.undershoot',
    definition: 'tf.undershoot.definition',
    value: (s) => formatNumber(s.undershoot, '%'),
  },
  { name: 'tf.peak', definition: 'tf.peak.definition', value: (s) => formatNumber(s.peak) },
  { name: 'tf.peakTime', definition: 'tf.peakTime.definition', value: (s) => formatNumber(s.peak_time, 's') },
  {
    name: 'tf.steadyState',
    definition: 'tf.steadyState.definition',
    value: (s) => formatNumber(s.steady_state),
  },
];

const MARGIN_ROWS: Row<MarginsReport>[] = [
  {
    name: 'tf.gainMargin',
    definition: 'tf.gainMargin.definition',
    value: (m) => (m.gain_margin === null ? '—' : `${formatNumber(m.gain_margin)} (${formatNumber(m.gain_margin_db, 'dB')})`),
  },
  {
    name: 'tf.phaseCrossover',
    definition: 'tf.phaseCrossover.definition',
    value: (m) => formatNumber(m.phase_crossover, 'rad/s'),
  },
  {
    name: 'tf.phaseMargin',
    definition: 'tf.phaseMargin.definition',
    value: (m) => formatNumber(m.phase_margin, '°'),
  },
  {
    name: 'tf.gainCrossover',
    definition: 'tf.gainCrossover.definition',
    value: (m) => formatNumber(m.gain_crossover, 'rad/s'),
  },
  {
    name: 'tf.delayMargin',
    definition: 'tf.delayMargin.definition',
    value: (m) => formatNumber(m.delay_margin, 's'),
  },
  {
    name: 'tf.bandwidth',
    definition: 'tf.bandwidth.definition',
    value: (m) => formatNumber(m.bandwidth, 'rad/s'),
  },
];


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
    el('tbody', {}, ...rows.map((row, i) => el('tr', {}, el('th', { scope: 'row' }, t(row.name)), cells[i] as HTMLElement, el('td', { class: 'definition' }, t(row.definition))))),
  );
  return {
    element,
    update: (record) =>
      rows.forEach((row, i) => ((cells[i] as HTMLElement).textContent = record === null ? '—' : row.value(record))),
  };
}

/** Build the figures panel. */
export function createFigures(): Figures {
  const step = table(t('tf.stepTable'), t('tf.stepNote'), STEP_ROWS);
  const undefinedNote = el('p', { class: 'note', hidden: true }, t('tf.noStepMetrics'));
  const margins = table(t('tf.marginsTable'), t('tf.marginsNote'), MARGIN_ROWS);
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
