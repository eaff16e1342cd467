// The simulated side's controls: the drive's parameter values (LPM: every spec of the core,
// with its default and range as hints) and the input signal that drove the record.
import type { ParamSpec, InputSignal } from '../core';
import { el } from '../dom';
import type { SimulationSetup } from './setup';

/** The form; `setup()` reads it, `show()` fills it. */
export interface SetupForm {
  element: HTMLElement;
  show(setup: SimulationSetup): void;
  setup(): SimulationSetup;
}

const SIGNAL_FIELDS: Record<InputSignal['kind'], readonly string[]> = {
  step: ['base', 'amplitude', 't_start'],
  ramp: ['base', 'amplitude', 't_start', 'rise_time'],
  pulse: ['base', 'amplitude', 't_start', 'width'],
  cycle: ['base', 'amplitude', 't_start', 'stroke_time', 'dwell', 'return_time'],
};
const ALL_SIGNAL_FIELDS = ['base', 'amplitude', 't_start', 'rise_time', 'width', 'stroke_time', 'dwell', 'return_time'];

/** Create the form for the LPM specs `lpm`; `onChange` runs after every edit. */
export function createSetupForm(lpm: readonly ParamSpec[], onChange: () => void): SetupForm {
  let model: SimulationSetup['model'] = 'lpm';
  const modelName = el('p', { class: 'hint', id: 'sim-model' });
  const params = new Map<string, HTMLInputElement>(
    lpm.map((s) => [s.key, el('input', { id: `param-${s.key}`, type: 'number', step: 'any', value: String(s.default), title: `${s.name}: ${s.min} … ${s.max}` })]),
  );
  const paramBox = el(
    'div',
    { class: 'param-grid' },
    ...lpm.map((s) => el('label', { for: `param-${s.key}` }, s.symbol, params.get(s.key) as HTMLInputElement)),
  );
  const kind = el('select', { id: 'signal-kind' }, ...Object.keys(SIGNAL_FIELDS).map((k) => el('option', { value: k }, k)));
  const fields = new Map<string, HTMLInputElement>(
    ALL_SIGNAL_FIELDS.map((f) => [f, el('input', { id: `signal-${f}`, type: 'number', step: 'any', value: '0' })]),
  );
  const labels = new Map<string, HTMLElement>(
    ALL_SIGNAL_FIELDS.map((f) => [f, el('label', { for: `signal-${f}` }, f, fields.get(f) as HTMLInputElement)]),
  );
  const syncKind = (): void => {
    const shown = SIGNAL_FIELDS[kind.value as InputSignal['kind']];
    for (const [f, label] of labels) label.hidden = !shown.includes(f);
  };
  kind.addEventListener('change', syncKind);
  const element = el(
    'div',
    { class: 'setup' },
    modelName,
    paramBox,
    el('div', { class: 'param-grid' }, el('label', { for: 'signal-kind' }, 'input', kind), ...labels.values()),
  );
  for (const input of [kind, ...params.values(), ...fields.values()]) input.addEventListener('change', onChange);

  return {
    element,
    show(setup) {
      model = setup.model;
      modelName.textContent =
        model === 'lpm'
          ? 'Pneumatic motor (LPM), end-stop simulation; parameters in daN–cm–s, input flow Q in cm³/s.'
          : 'Hydraulic motor (LHMPD), nonlinear simulation with default parameters; input spool current in A.';
      paramBox.hidden = model !== 'lpm';
      for (const s of lpm) (params.get(s.key) as HTMLInputElement).value = String(setup.params[s.key] ?? s.default);
      kind.value = setup.signal.kind;
      const values = setup.signal as unknown as Record<string, number>;
      for (const [f, input] of fields) input.value = String(values[f] ?? 0);
      syncKind();
    },
    setup() {
      const signal: Record<string, number | string> = { kind: kind.value };
      for (const f of SIGNAL_FIELDS[kind.value as InputSignal['kind']]) signal[f] = Number((fields.get(f) as HTMLInputElement).value);
      const values: Record<string, number> = {};
      if (model === 'lpm') for (const [key, input] of params) values[key] = Number(input.value);
      return { model, params: values, signal: signal as unknown as InputSignal };
    },
  };
}
