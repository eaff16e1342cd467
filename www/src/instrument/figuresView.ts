// The dynamic figures with their definitions, updated live; a warning where the design is
// unstable, the reason where a figure is undefined, and a polite announcement of the main
// figures once the user pauses (so a screen reader is not flooded while a slider moves).
import type { FigureDefinitions, FigureKey, FigureRow, FigureTable } from '../core';
import type { FigureChoice } from '../panelState';
import { el } from '../dom';
import { formatNumber } from '../format';
import { coreSentence, coreText, t as tr } from '../i18n';

/** The rows the panel always shows (the core's table order); the spoken summary reads the first
 *  seven. Values, units and definitions all come from the core's frame. */
const SUMMARY_ROWS = 7;

/** The core's definitions for a panel choice (only the fields the user chose; the rest default;
 *  a frame takes the step amplitude from its command, a sweep from `amplitude`). */
export function definitionsOf(choice: FigureChoice | undefined, amplitude?: number): Partial<FigureDefinitions> {
  const step = amplitude === undefined ? {} : { amplitude };
  if (!choice) return step;
  const response_time: FigureDefinitions['response_time'] =
    choice.responseTime === 'settling' ? { kind: 'settling', band: choice.responseBand }
      : choice.responseTime === 'rise' ? { kind: 'rise', low: 0.1, high: 0.9 } : { kind: 'reach', fraction: 0.95 };
  return { ...step, response_time, settling_band: choice.settlingBand, critical_frequency: choice.criticalFrequency };
}

/** Controls for the definitions; `changed` after each edit of `choice` (edited in place). */
export function definitionsForm(choice: FigureChoice, changed: () => void): HTMLElement {
  const rt = el('select', { id: 'def-tr' },
    el('option', { value: 'settling', selected: choice.responseTime === 'settling' }, tr('definitions.settling')),
    el('option', { value: 'rise', selected: choice.responseTime === 'rise' }, tr('definitions.rise')),
    el('option', { value: 'reach', selected: choice.responseTime === 'reach' }, tr('definitions.reach')));
  const band = el('input', { type: 'number', id: 'def-tr-band', value: choice.responseBand * 100, step: 'any', min: 0.01, max: 50, class: 'num' });
  const ts = el('input', { type: 'number', id: 'def-ts-band', value: choice.settlingBand * 100, step: 'any', min: 0.01, max: 50, class: 'num' });
  const nu = el('select', { id: 'def-nuc' },
    el('option', { value: 'phase_crossover', selected: choice.criticalFrequency === 'phase_crossover' }, tr('definitions.phaseCrossover')),
    el('option', { value: 'bandwidth', selected: choice.criticalFrequency === 'bandwidth' }, tr('definitions.bandwidth')));
  rt.addEventListener('change', () => { choice.responseTime = rt.value as FigureChoice['responseTime']; changed(); });
  nu.addEventListener('change', () => { choice.criticalFrequency = nu.value as FigureChoice['criticalFrequency']; changed(); });
  band.addEventListener('input', () => { if (Number(band.value) > 0) { choice.responseBand = Number(band.value) / 100; changed(); } });
  ts.addEventListener('input', () => { if (Number(ts.value) > 0) { choice.settlingBand = Number(ts.value) / 100; changed(); } });
  return el('fieldset', { class: 'definitions' }, el('legend', {}, tr('definitions.title')),
    el('div', { class: 'inline-field' }, el('label', { for: 'def-tr' }, 't_r'), rt, el('label', { for: 'def-tr-band' }, tr('definitions.band')), band, el('span', { class: 'unit' }, '%')),
    el('div', { class: 'inline-field' }, el('label', { for: 'def-ts-band' }, tr('definitions.settlingBand')), ts, el('span', { class: 'unit' }, '%')),
    el('div', { class: 'inline-field' }, el('label', { for: 'def-nuc' }, 'ν_c'), nu));
}

/** The figures the front panel's strip shows (the rest are in the Figures drawer). */
const KEY_FIGURES: readonly FigureKey[] = [
  'response_time', 'settling_time', 'overshoot', 'max_acceleration', 'resonance_frequency', 'critical_frequency', 'gain_margin', 'phase_margin',
];

/** The strip of key figures: one chip per figure of KEY_FIGURES, the definition as its title,
 *  and an alarm chip while the design is unstable. */
function keyFigures(): { element: HTMLElement; update(t: FigureTable): void } {
  const alarm = el('li', { class: 'key-figure alarm', hidden: true }, el('span', { class: 'value' }, ''));
  const chips = new Map<FigureKey, { chip: HTMLElement; symbol: HTMLElement; value: HTMLElement }>(KEY_FIGURES.map((key) => {
    const symbol = el('span', { class: 'symbol' });
    const value = el('span', { class: 'value' }, '—');
    return [key, { chip: el('li', { class: 'key-figure', 'data-key': key }, symbol, value), symbol, value }];
  }));
  return {
    element: el('ul', { class: 'key-figures', id: 'key-figures', 'aria-label': tr('figures.key') }, alarm, ...[...chips.values()].map((c) => c.chip)),
    update: (t) => {
      t.rows.forEach((r) => {
        const c = chips.get(r.key);
        if (!c) return;
        c.symbol.textContent = coreText(`figure.${r.key}.symbol`, r.symbol);
        c.value.textContent = shown(r);
        c.chip.title = `${coreText(`figure.${r.key}`, r.name)}: ${coreSentence(r.definition)}${r.value.status === 'undefined' ? ` — ${tr('figures.undefinedBecause', { reason: coreSentence(r.value.reason) })}` : ''}`;
        c.chip.classList.toggle('undefined', r.value.status === 'undefined');
      });
      alarm.hidden = !t.figures.unstable;
      alarm.firstElementChild?.replaceChildren(t.figures.unstable ? tr('figures.alarm') : '');
    },
  };
}

const shown = (r: FigureRow): string => (r.value.status === 'defined' ? formatNumber(r.value.value, r.unit) : '—');

/** The figures table of a frame; `update` refreshes it (rows built on the first table). */
export function figuresView(): { element: HTMLElement; strip: HTMLElement; update(t: FigureTable): void; summary(t: FigureTable): string } {
  const body = el('tbody', {});
  const strip = keyFigures();
  const cells = new Map<string, { value: HTMLElement; definition: HTMLElement }>();
  const warning = el('p', { class: 'warning', role: 'status', hidden: true });
  const table = el('table', { class: 'fig-table' },
    el('caption', {}, tr('figures.caption'), el('span', { class: 'note' }, tr('figures.captionNote'))),
    body);
  const rowFor = (r: FigureRow): { value: HTMLElement; definition: HTMLElement } => {
    const existing = cells.get(r.key);
    if (existing) return existing;
    const made = { value: el('td', { class: 'value' }, '—'), definition: el('td', { class: 'definition' }) };
    cells.set(r.key, made);
    body.append(el('tr', { 'data-figure': r.symbol }, el('th', { scope: 'row' }, `${coreText(`figure.${r.key}.symbol`, r.symbol)} ${coreText(`figure.${r.key}`, r.name)}`), made.value, made.definition));
    return made;
  };
  return {
    element: el('div', { class: 'figures-view' }, warning, table),
    strip: strip.element,
    summary: (t) => t.rows.slice(0, SUMMARY_ROWS).map((r) => `${r.symbol} ${r.value.status === 'defined' ? shown(r) : tr('figures.undefined')}`).join(', '),
    update: (t) => {
      strip.update(t);
      t.rows.forEach((r) => {
        const { value, definition } = rowFor(r);
        value.textContent = shown(r);
        value.title = r.value.status === 'defined' ? '' : coreSentence(r.value.reason);
        definition.textContent = coreSentence(r.definition) + (r.value.status === 'undefined' ? ` — ${tr('figures.undefinedBecause', { reason: coreSentence(r.value.reason) })}` : '');
        value.parentElement?.classList.toggle('undefined', r.value.status === 'undefined');
      });
      const f = t.figures;
      warning.hidden = !f.unstable && f.stable;
      warning.textContent = f.unstable
        ? tr('figures.unstable')
        : f.stable ? '' : tr('figures.marginal', { primary: f.primary });
      warning.classList.toggle('danger', f.unstable);
    },
  };
}
