// The dynamic figures with their definitions, updated live; a warning where the design is
// unstable, the reason where a figure is undefined, and a polite announcement of the main
// figures once the user pauses (so a screen reader is not flooded while a slider moves).
import type { FigureDefinitions, Figures, FigureValue } from '../core';
import type { FigureChoice } from '../panelState';
import { el } from '../dom';
import { formatNumber } from '../format';

/** The definitions a figures record carries (every field present). */
type Definitions = Figures['definitions'];

interface Row {
  name: string;
  /** Unit; `L` stands for the display length unit (cm or m), whose factor then scales the value. */
  unit: string;
  value: (f: Figures) => FigureValue;
  definition: (d: Definitions) => string;
}

/** The display length unit and its factor from cm. */
export interface Length {
  unit: string;
  factor: number;
}

const pct = (x: number): string => `${formatNumber(x * 100)} %`;

function responseTimeDefinition(d: Definitions): string {
  const r = d.response_time;
  switch (r.kind) {
    case 'settling': return `time after which the primary characteristic stays within ±${pct(r.band)} of its steady state`;
    case 'rise': return `time from ${pct(r.low)} to ${pct(r.high)} of the steady state`;
    case 'reach': return `first time the response reaches ${pct(r.fraction)} of its steady state`;
  }
}

const primary = (f: Figures, pick: (c: Figures['characteristics'][number]) => FigureValue): FigureValue => {
  const c = f.characteristics.find((x) => x.characteristic === f.primary);
  return c ? pick(c) : { status: 'undefined', reason: 'no primary characteristic' };
};

const ROWS: Row[] = [
  { name: 't_r response time', unit: 's', value: (f) => f.response_time, definition: responseTimeDefinition },
  { name: 't_s settling time', unit: 's', value: (f) => primary(f, (c) => c.settling_time), definition: (d) => `time after which the primary characteristic stays within ±${pct(d.settling_band)} band` },
  { name: 'overshoot', unit: '%', value: (f) => primary(f, (c) => c.overshoot), definition: () => 'peak beyond the steady state of the primary characteristic, in % of it' },
  { name: 'a_max maximum acceleration', unit: 'L/s²', value: (f) => f.max_acceleration, definition: (d) => `largest |z̈| after an input step of ${formatNumber(d.amplitude)} (input units)` },
  { name: 'v_ss steady velocity', unit: 'L/s', value: (f) => f.steady_state_velocity, definition: (d) => `final ż after the step of ${formatNumber(d.amplitude)}` },
  { name: 'ν_r resonance frequency', unit: 'rad/s', value: (f) => f.resonance_frequency, definition: () => 'frequency of the peak of |G(jω)| of the primary characteristic' },
  { name: 'ν_c critical frequency', unit: 'rad/s', value: (f) => f.critical_frequency, definition: (d) => (d.critical_frequency === 'phase_crossover' ? 'phase crossover ω₁₈₀ of z (∠G = −180°)' : '−3 dB bandwidth of the primary characteristic') },
  { name: 'ζ damping ratio', unit: '', value: (f) => f.damping_ratio, definition: () => '−Re p/|p| of the dominant pole (nearest the imaginary axis, origin excluded)' },
  { name: 'ω_n natural frequency', unit: 'rad/s', value: (f) => f.natural_frequency, definition: () => '|p| of the dominant pole' },
  { name: 'gain margin', unit: '', value: (f) => f.gain_margin, definition: () => '1/|G(jω₁₈₀)| of z/input taken as a unity-feedback loop' },
  { name: 'phase margin', unit: '°', value: (f) => f.phase_margin, definition: () => '180° + ∠G(jω_c) where |G(jω_c)| = 1' },
];

/** The core's definitions for a panel choice (only the fields the user chose; the rest default). */
export function definitionsOf(choice: FigureChoice | undefined, amplitude: number): Partial<FigureDefinitions> {
  if (!choice) return { amplitude };
  const response_time: Definitions['response_time'] =
    choice.responseTime === 'settling' ? { kind: 'settling', band: choice.responseBand }
      : choice.responseTime === 'rise' ? { kind: 'rise', low: 0.1, high: 0.9 } : { kind: 'reach', fraction: 0.95 };
  return { amplitude, response_time, settling_band: choice.settlingBand, critical_frequency: choice.criticalFrequency };
}

/** Controls for the definitions; `changed` after each edit of `choice` (edited in place). */
export function definitionsForm(choice: FigureChoice, changed: () => void): HTMLElement {
  const rt = el('select', { id: 'def-tr' },
    el('option', { value: 'settling', selected: choice.responseTime === 'settling' }, 'settling into a band'),
    el('option', { value: 'rise', selected: choice.responseTime === 'rise' }, 'rise 10 % → 90 %'),
    el('option', { value: 'reach', selected: choice.responseTime === 'reach' }, 'first reach of 95 %'));
  const band = el('input', { type: 'number', id: 'def-tr-band', value: choice.responseBand * 100, step: 'any', min: 0.01, max: 50, class: 'num' });
  const ts = el('input', { type: 'number', id: 'def-ts-band', value: choice.settlingBand * 100, step: 'any', min: 0.01, max: 50, class: 'num' });
  const nu = el('select', { id: 'def-nuc' },
    el('option', { value: 'phase_crossover', selected: choice.criticalFrequency === 'phase_crossover' }, 'phase crossover (−180°)'),
    el('option', { value: 'bandwidth', selected: choice.criticalFrequency === 'bandwidth' }, '−3 dB bandwidth'));
  rt.addEventListener('change', () => { choice.responseTime = rt.value as FigureChoice['responseTime']; changed(); });
  nu.addEventListener('change', () => { choice.criticalFrequency = nu.value as FigureChoice['criticalFrequency']; changed(); });
  band.addEventListener('input', () => { if (Number(band.value) > 0) { choice.responseBand = Number(band.value) / 100; changed(); } });
  ts.addEventListener('input', () => { if (Number(ts.value) > 0) { choice.settlingBand = Number(ts.value) / 100; changed(); } });
  return el('fieldset', { class: 'definitions' }, el('legend', {}, 'Definitions'),
    el('div', { class: 'inline-field' }, el('label', { for: 'def-tr' }, 't_r'), rt, el('label', { for: 'def-tr-band' }, 'band'), band, el('span', { class: 'unit' }, '%')),
    el('div', { class: 'inline-field' }, el('label', { for: 'def-ts-band' }, 't_s band ±'), ts, el('span', { class: 'unit' }, '%')),
    el('div', { class: 'inline-field' }, el('label', { for: 'def-nuc' }, 'ν_c'), nu));
}

/** The figures table; `update` refreshes it, `error` shows a failure keeping the last values. */
export function figuresView(): { element: HTMLElement; update(f: Figures, length: Length): void; summary(f: Figures): string } {
  let length: Length = { unit: 'cm', factor: 1 };
  const shown = (r: Row, v: number): string =>
    r.unit.startsWith('L') ? formatNumber(v * length.factor, length.unit + r.unit.slice(1)) : formatNumber(v, r.unit);
  const cells = ROWS.map(() => el('td', { class: 'value' }, '—'));
  const defs = ROWS.map(() => el('td', { class: 'definition' }));
  const warning = el('p', { class: 'warning', role: 'status', hidden: true });
  const table = el('table', { class: 'fig-table' },
    el('caption', {}, 'Dynamic figures', el('span', { class: 'note' }, 'each with its definition; — with the reason where a figure does not exist')),
    el('tbody', {}, ...ROWS.map((r, i) => el('tr', { 'data-figure': r.name.split(' ')[0] ?? r.name }, el('th', { scope: 'row' }, r.name), cells[i] as HTMLElement, defs[i] as HTMLElement))));
  const summary = (f: Figures): string =>
    ROWS.slice(0, 7).map((r) => {
      const v = r.value(f);
      return `${r.name.split(' ')[0]} ${v.status === 'defined' ? shown(r, v.value) : 'undefined'}`;
    }).join(', ');
  return {
    element: el('div', { class: 'figures-view' }, warning, table),
    summary,
    update: (f, l) => {
      length = l;
      ROWS.forEach((r, i) => {
        const v = r.value(f);
        const cell = cells[i] as HTMLElement;
        cell.textContent = v.status === 'defined' ? shown(r, v.value) : '—';
        cell.title = v.status === 'defined' ? '' : v.reason;
        (defs[i] as HTMLElement).textContent = r.definition(f.definitions) + (v.status === 'undefined' ? ` — undefined: ${v.reason}` : '');
        cell.parentElement?.classList.toggle('undefined', v.status === 'undefined');
      });
      warning.hidden = !f.unstable && f.stable;
      warning.textContent = f.unstable
        ? 'Unstable: a pole lies in the right half-plane; time figures are undefined.'
        : f.stable ? '' : 'Marginally stable: a pole on the imaginary axis (e.g. the integrator of a drive); figures are read from the first characteristic that settles (here ' + f.primary + ').';
      warning.classList.toggle('danger', f.unstable);
    },
  };
}
