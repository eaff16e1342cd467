// Column mapping and time window of an imported table: which column is the time (or a sample
// rate), displacement, velocity, acceleration and input; the time offset and the trimming.
// Column names come from the file and are inserted as text only (el() builds text nodes).
import type { ColumnMapping, TableSummary, TimeWindow } from '../core';
import { el } from '../dom';
import { t } from '../i18n';
import '../i18n/en-measured';
import { characteristicName } from './plots';

type Channel = 'displacement' | 'velocity' | 'acceleration' | 'input';
const CHANNELS: readonly Channel[] = ['displacement', 'velocity', 'acceleration', 'input'];

/** The form; `element` is mounted by the view. */
export interface MappingForm {
  element: HTMLElement;
  /** Show the columns of `table` with `mapping` selected and the window cleared. */
  show(table: TableSummary, mapping: ColumnMapping): void;
  mapping(): ColumnMapping;
  window(): TimeWindow;
}

const columnLabel = (table: TableSummary, k: number): string => {
  const c = table.columns[k];
  return c ? `${k + 1}: ${c.name}${c.unit ? ` [${c.unit}]` : ''}` : String(k + 1);
};

/** A number input's value, `null` when empty, NaN (reported by the core) when not a number. */
const valueOf = (input: HTMLInputElement): number | null => (input.value.trim() === '' ? null : Number(input.value));

/** Create the form; `onChange` runs after every edit. */
export function createMappingForm(onChange: () => void): MappingForm {
  const time = el('select', { id: 'map-time', 'aria-label': t('mapping.timeColumn') });
  const rate = el('input', { id: 'map-rate', type: 'number', min: 0, step: 'any', value: '1000', 'aria-label': t('mapping.rate') });
  const selects = new Map<Channel, HTMLSelectElement>(
    CHANNELS.map((c) => [c, el('select', { id: `map-${c}`, 'aria-label': t('mapping.column', { channel: characteristicName(c) }) })]),
  );
  const offset = el('input', { id: 'win-offset', type: 'number', step: 'any', value: '0' });
  const start = el('input', { id: 'win-start', type: 'number', step: 'any', placeholder: t('mapping.first') });
  const end = el('input', { id: 'win-end', type: 'number', step: 'any', placeholder: t('mapping.last') });
  const row = (label: string, ...control: HTMLElement[]): HTMLElement =>
    el('div', { class: 'mapping-row' }, el('label', { for: control[0]?.id ?? '' }, label), ...control);
  const element = el(
    'div',
    { class: 'mapping' },
    row(t('mapping.time'), time, rate, el('span', { class: 'hint' }, 'Hz')),
    ...CHANNELS.map((c) => row(characteristicName(c), selects.get(c) as HTMLSelectElement)),
    row(t('mapping.offset'), offset),
    row(t('mapping.from'), start),
    row(t('mapping.to'), end),
  );
  for (const input of [time, rate, offset, start, end, ...selects.values()]) input.addEventListener('change', onChange);
  const syncRate = (): void => {
    rate.disabled = time.value !== 'rate';
  };
  time.addEventListener('change', syncRate);

  return {
    element,
    show(table, mapping) {
      const options = (withNone: boolean): HTMLOptionElement[] => [
        ...(withNone ? [el('option', { value: '' }, `— ${t('mapping.none')} —`)] : []),
        ...table.columns.map((_, k) => el('option', { value: String(k) }, columnLabel(table, k))),
      ];
      time.replaceChildren(...options(false), el('option', { value: 'rate' }, t('mapping.rateOption')));
      if (mapping.time?.kind === 'sample_rate') {
        time.value = 'rate';
        rate.value = String(mapping.time.hz);
      } else {
        time.value = mapping.time ? String(mapping.time.index) : 'rate';
      }
      for (const c of CHANNELS) {
        const select = selects.get(c) as HTMLSelectElement;
        select.replaceChildren(...options(true));
        const index = mapping[c];
        select.value = index === null ? '' : String(index);
      }
      offset.value = '0';
      start.value = '';
      end.value = '';
      syncRate();
    },
    mapping() {
      const channel = (c: Channel): number | null => {
        const v = (selects.get(c) as HTMLSelectElement).value;
        return v === '' ? null : Number(v);
      };
      return {
        time: time.value === 'rate' ? { kind: 'sample_rate', hz: Number(rate.value) } : { kind: 'column', index: Number(time.value) },
        displacement: channel('displacement'),
        velocity: channel('velocity'),
        acceleration: channel('acceleration'),
        input: channel('input'),
      };
    },
    window() {
      return { offset: valueOf(offset) ?? 0, start: valueOf(start), end: valueOf(end) };
    },
  };
}
