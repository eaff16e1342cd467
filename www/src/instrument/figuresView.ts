// The dynamic figures with their definitions, updated live; a warning where the design is
// unstable, the reason where a figure is undefined, and a polite announcement of the main
// figures once the user pauses (so a screen reader is not flooded while a slider moves).
import type { CriticalFrequencyDef, FigureCatalogue, FigureKey, FigureRow, FigureTable, ParamSpec } from '../core';
import type { FigureChoice } from '../panelState';
import { el } from '../dom';
import { throttled } from '../plots/describe';
import { setAttr, setClass, setHidden, setText } from '../plots/domWrites';
import { formatNumber } from '../format';
import { coreSentence, coreText, t as tr, type MessageKey } from '../i18n';

/** The rows the panel always shows (the core's table order); the spoken summary reads the first
 *  seven. Values, units and definitions all come from the core's frame. */
const SUMMARY_ROWS = 7;

/** The panel's choice when the user made none: the catalogue's first definitions and defaults. */
export function defaultChoice(figures: FigureCatalogue): FigureChoice {
  const first = figures.response_time[0];
  return {
    responseTime: first?.kind ?? 'settling',
    responseBand: figures.response_time.find((r) => r.kind === 'settling')?.params.find((p) => p.key === 'band')?.default ?? figures.settling_band.default,
    settlingBand: figures.settling_band.default,
    criticalFrequency: figures.critical_frequency[0] ?? 'phase_crossover',
  };
}

/** Menu names of the critical-frequency definitions (the catalogue lists the keys). */
const CRITICAL_NAMES: Record<CriticalFrequencyDef, MessageKey> = { phase_crossover: 'definitions.phaseCrossover', bandwidth: 'definitions.bandwidth' };

/** A band (fraction) as a percent input within its spec's range. */
const percentInput = (id: string, value: number, spec: ParamSpec | undefined): HTMLInputElement =>
  el('input', { type: 'number', id, value: value * 100, step: 'any', class: 'num', ...(spec ? { min: spec.min * 100, max: spec.max * 100 } : {}) });

/** Controls for the definitions (menus and ranges from the catalogue); `changed` after each
 *  edit of `choice` (edited in place). */
export function definitionsForm(figures: FigureCatalogue, choice: FigureChoice, changed: () => void): HTMLElement {
  const rt = el('select', { id: 'def-tr' },
    ...figures.response_time.map((r) => el('option', { value: r.kind, selected: choice.responseTime === r.kind }, coreText(`responseTime.${r.kind}`, r.name))));
  const bandSpec = figures.response_time.find((r) => r.kind === 'settling')?.params.find((p) => p.key === 'band');
  const band = percentInput('def-tr-band', choice.responseBand, bandSpec);
  const ts = percentInput('def-ts-band', choice.settlingBand, figures.settling_band);
  const nu = el('select', { id: 'def-nuc' },
    ...figures.critical_frequency.map((k) => el('option', { value: k, selected: choice.criticalFrequency === k }, tr(CRITICAL_NAMES[k]))));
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
  /** The chips' titles (each figure's definition, read on hover) of the latest table, rewritten
   *  at most every DESCRIBE_MS while a slider moves; the values follow every frame. */
  let latest: FigureTable | null = null;
  const titles = throttled(() => latest?.rows.forEach((r) => {
    const c = chips.get(r.key);
    if (c) setAttr(c.chip, 'title', `${coreText(`figure.${r.key}`, r.name)}: ${coreSentence(r.definition)}${r.value.status === 'undefined' ? ` — ${tr('figures.undefinedBecause', { reason: coreSentence(r.value.reason) })}` : ''}`);
  }));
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
        setText(c.symbol, coreText(`figure.${r.key}.symbol`, r.symbol));
        setText(c.value, shown(r));
        setClass(c.chip, 'undefined', r.value.status === 'undefined');
      });
      latest = t;
      titles();
      setHidden(alarm, !t.figures.unstable);
      if (alarm.firstElementChild) setText(alarm.firstElementChild, t.figures.unstable ? tr('figures.alarm') : '');
    },
  };
}

const shown = (r: FigureRow): string => (r.value.status === 'defined' ? formatNumber(r.value.value, r.unit) : '—');

/** "± x" of a figure read on a simulation (its achieved accuracy, in the figure's unit), else ''. */
const accuracyOf = (r: FigureRow): string =>
  r.value.status === 'defined' && r.accuracy !== null && r.accuracy !== undefined ? `± ${formatNumber(r.accuracy, r.unit, 2)}` : '';

/** The cells of a figure's row in the table. */
interface TableRow { row: HTMLElement; value: HTMLElement; accuracy: HTMLElement; definition: HTMLElement }

/** The figures table of a frame; `update` refreshes it (rows built on the first table). */
export function figuresView(): { element: HTMLElement; strip: HTMLElement; update(t: FigureTable): void; summary(t: FigureTable): string } {
  const body = el('tbody', {});
  const strip = keyFigures();
  const cells = new Map<string, TableRow>();
  const warning = el('p', { class: 'warning', role: 'status', hidden: true });
  const table = el('table', { class: 'fig-table' },
    el('caption', {}, tr('figures.caption'), el('span', { class: 'note' }, tr('figures.captionNote'))),
    body);
  const rowFor = (r: FigureRow): TableRow => {
    const existing = cells.get(r.key);
    if (existing) return existing;
    const [value, accuracy, definition] = [el('span', {}, '—'), el('small', { class: 'accuracy' }), el('td', { class: 'definition' })];
    const row = el('tr', { 'data-figure': r.symbol }, el('th', { scope: 'row' }, `${coreText(`figure.${r.key}.symbol`, r.symbol)} ${coreText(`figure.${r.key}`, r.name)}`),
      el('td', { class: 'value' }, value, accuracy), definition);
    const made = { row, value, accuracy, definition };
    cells.set(r.key, made);
    body.append(row);
    return made;
  };
  const element = el('div', { class: 'figures-view' }, warning, table);
  // The table is read where its drawer is open; while it is not on screen (the drawer closed)
  // it is rewritten at most every DESCRIBE_MS (the last figures always), not in every frame of
  // a drag. Whether it is on screen comes from an IntersectionObserver (no layout read here).
  let onScreen = false;
  let latest: FigureTable | null = null;
  const fill = (t: FigureTable): void => fillTable(t, rowFor, warning);
  const fillLater = throttled(() => { if (latest && !onScreen) fill(latest); });
  new IntersectionObserver((entries) => {
    onScreen = entries.some((e) => e.isIntersecting);
    if (onScreen && latest) fill(latest);
  }).observe(element);
  return {
    element,
    strip: strip.element,
    summary: (t) => t.rows.slice(0, SUMMARY_ROWS).map((r) => `${r.symbol} ${r.value.status === 'defined' ? shown(r) : tr('figures.undefined')}`).join(', '),
    update: (t) => {
      strip.update(t);
      latest = t;
      if (onScreen) fill(t);
      else fillLater();
    },
  };
}

/** The table's rows, values, definitions and warning for `t`. */
function fillTable(t: FigureTable, rowFor: (r: FigureRow) => TableRow, warning: HTMLElement): void {
  t.rows.forEach((r) => {
    const { row, value, accuracy, definition } = rowFor(r);
    setText(value, shown(r));
    setText(accuracy, accuracyOf(r));
    setAttr(value, 'title', r.value.status === 'defined' ? '' : coreSentence(r.value.reason));
    setText(definition, coreSentence(r.definition) + (r.value.status === 'undefined' ? ` — ${tr('figures.undefinedBecause', { reason: coreSentence(r.value.reason) })}` : ''));
    setClass(row, 'undefined', r.value.status === 'undefined');
  });
  const f = t.figures;
  setHidden(warning, !f.unstable && f.stable);
  setText(warning, f.unstable
    ? tr('figures.unstable')
    : f.stable ? '' : tr('figures.marginal', { primary: f.primary }));
  setClass(warning, 'danger', f.unstable);
}
