// The check of a whole `PanelState` coming from outside: every field against the panel's types,
// and the model, block and controller values against the ranges of the core's parameter
// metadata where a catalogue is given. The result is built field by field, so when the panel's
// `PanelState` type gains a field this file stops compiling instead of silently dropping it.
import type {
  BlockEntry,
  CommandState,
  ControllerState,
  DesignState,
  FigureChoice,
  PanelState,
  SweepEntry,
  TfText,
} from '../panelState';
import {
  boolean,
  exactRecord,
  join,
  KEY_PATTERN,
  list,
  number,
  numberRecord,
  oneOf,
  StateError,
  string,
} from './check';

/** Range of one parameter, in internal units (from the core's `ParamSpec`). */
export interface ParamRange {
  key: string;
  min: number;
  max: number;
}

/** The core's parameter metadata (see catalogue.ts). */
export interface ParamCatalogue {
  /** The parameters of model `kind` (`"lpm"`, `"lhmpd"`), or undefined where it has none. */
  model(kind: string): readonly ParamRange[] | undefined;
  /** The parameters of catalogue block `kind`, or undefined where there is no such block. */
  block(kind: string): readonly ParamRange[] | undefined;
}

const MODELS = ['lpm', 'lhmpd', 'lhmpd_nonlinear', 'blocks', 'tf'] as const;
const PATHS = ['forward', 'parallel', 'feedback'] as const;
const LAWS = ['none', 'p', 'pi', 'pd', 'pid', 'pd2', 'lead', 'lag'] as const;
const COMMANDS = ['step', 'ramp', 'pulse', 'cycle'] as const;
/** Every view the panel knows, in its default order. */
export const VIEWS = ['time', 'bode', 'nyquist', 'roots', 'figures', 'sweep'] as const;

/** Generous limits that keep a hostile file from making the panel build thousands of nodes. */
const MAX_BLOCKS = 16;
const MAX_PARAMS = 64;
const MAX_SWEEP = 8;
const MAX_SWEEP_VALUES = 16;
const MAX_TEXT = 400;
/** Printable text on one line (no control characters). */
const LINE = /^[^\u0000-\u001f\u007f]*$/;

const nonNegative = { min: 0 };

/** Check a parameter record against `ranges` (when known) of `owner`. */
function params(
  value: unknown,
  path: string,
  owner: string,
  ranges: readonly ParamRange[] | undefined,
): Record<string, number> {
  return numberRecord(value, path, MAX_PARAMS, (v, p, key) => {
    if (!ranges) return number(v, p);
    const range = ranges.find((r) => r.key === key);
    if (!range) {
      throw new StateError(p, `a parameter of ${owner} (known: ${ranges.map((r) => r.key).join(', ')})`, key);
    }
    return number(v, p, { min: range.min, max: range.max });
  });
}

function tf(value: unknown, path: string): TfText {
  const obj = exactRecord(value, path, ['num', 'den']);
  return {
    num: string(obj['num'], join(path, 'num'), MAX_TEXT, LINE, 'coefficients on one line'),
    den: string(obj['den'], join(path, 'den'), MAX_TEXT, LINE, 'coefficients on one line'),
  };
}

function block(value: unknown, path: string, catalogue?: ParamCatalogue): BlockEntry {
  const obj = exactRecord(value, path, ['kind', 'params', 'path']);
  const kind = string(obj['kind'], join(path, 'kind'), 32, KEY_PATTERN, 'a block kind');
  const ranges = catalogue?.block(kind);
  if (catalogue && !ranges) throw new StateError(join(path, 'kind'), 'a block of the catalogue', kind);
  return {
    kind,
    params: params(obj['params'], join(path, 'params'), kind, ranges),
    path: oneOf(obj['path'], join(path, 'path'), PATHS),
  };
}

function controller(value: unknown, path: string): ControllerState {
  const obj = exactRecord(value, path, ['law', 'gains', 'damper', 'lossFlow']);
  return {
    law: oneOf(obj['law'], join(path, 'law'), LAWS),
    gains: numberRecord(obj['gains'], join(path, 'gains'), MAX_PARAMS),
    damper: number(obj['damper'], join(path, 'damper'), nonNegative),
    lossFlow: number(obj['lossFlow'], join(path, 'lossFlow'), nonNegative),
  };
}

function command(value: unknown, path: string): CommandState {
  const keys = ['kind', 'base', 'amplitude', 't_start', 'rise_time', 'width', 'stroke_time', 'dwell', 'return_time', 't_end'];
  const obj = exactRecord(value, path, keys);
  const time = (key: string): number => number(obj[key], join(path, key), nonNegative);
  return {
    kind: oneOf(obj['kind'], join(path, 'kind'), COMMANDS),
    base: number(obj['base'], join(path, 'base')),
    amplitude: number(obj['amplitude'], join(path, 'amplitude')),
    t_start: time('t_start'),
    rise_time: time('rise_time'),
    width: time('width'),
    stroke_time: time('stroke_time'),
    dwell: time('dwell'),
    return_time: time('return_time'),
    t_end: time('t_end'),
  };
}

/** The fields of a `DesignState` (also the pinned reference's). */
const DESIGN_KEYS = ['model', 'params', 'current', 'blocks', 'tf', 'controller', 'loop', 'command'] as const;
/** The fields of a `PanelState`. */
export const PANEL_KEYS = [
  ...DESIGN_KEYS,
  'version',
  'units',
  'views',
  'sweep',
  'sweepOn',
  'reference',
  'theme',
  'definitions',
] as const;

/** Compile-time guard: a field added to `PanelState` must be added (and checked) here too. */
type Never<T extends never> = T;
export type EveryPanelFieldIsChecked = Never<Exclude<keyof PanelState, (typeof PANEL_KEYS)[number]>>;

function design(obj: Record<string, unknown>, path: string, catalogue?: ParamCatalogue): DesignState {
  const model = oneOf(obj['model'], join(path, 'model'), MODELS);
  // The linearised and the nonlinear hydraulic motor share one parameter set.
  const owner = model === 'lhmpd_nonlinear' ? 'lhmpd' : model;
  return {
    model,
    params: params(obj['params'], join(path, 'params'), owner, catalogue?.model(owner)),
    current: number(obj['current'], join(path, 'current'), nonNegative),
    blocks: list(obj['blocks'], join(path, 'blocks'), MAX_BLOCKS, (v, p) => block(v, p, catalogue)),
    tf: tf(obj['tf'], join(path, 'tf')),
    controller: controller(obj['controller'], join(path, 'controller')),
    loop: oneOf(obj['loop'], join(path, 'loop'), ['open', 'closed'] as const),
    command: command(obj['command'], join(path, 'command')),
  };
}

function sweepEntry(value: unknown, path: string): SweepEntry {
  const obj = exactRecord(value, path, ['key', 'values']);
  return {
    // Typed by the user in the sweep table (checked by the core when the sweep runs).
    key: string(obj['key'], join(path, 'key'), 32, LINE, 'a parameter key on one line'),
    values: list(obj['values'], join(path, 'values'), MAX_SWEEP_VALUES, (v, p) => number(v, p)),
  };
}

function views(value: unknown, path: string): PanelState['views'] {
  const out = list(value, path, VIEWS.length, (v, p) => oneOf(v, p, VIEWS));
  const twice = out.find((v, i) => out.indexOf(v) !== i);
  if (twice !== undefined) throw new StateError(path, 'each view at most once', `${twice} twice`);
  return out;
}

function definitions(value: unknown, path: string): FigureChoice {
  const obj = exactRecord(value, path, ['responseTime', 'responseBand', 'settlingBand', 'criticalFrequency']);
  const band = { min: 0, minExclusive: true, max: 1 };
  return {
    responseTime: oneOf(obj['responseTime'], join(path, 'responseTime'), ['settling', 'rise', 'reach'] as const),
    responseBand: number(obj['responseBand'], join(path, 'responseBand'), band),
    settlingBand: number(obj['settlingBand'], join(path, 'settlingBand'), band),
    criticalFrequency: oneOf(obj['criticalFrequency'], join(path, 'criticalFrequency'), [
      'phase_crossover',
      'bandwidth',
    ] as const),
  };
}

/** Check `value` as a complete `PanelState`; throws a `StateError` naming the first bad field. */
export function checkPanelState(value: unknown, catalogue?: ParamCatalogue): PanelState {
  const obj = exactRecord(value, '', PANEL_KEYS);
  if (obj['version'] !== 1) throw new StateError('version', 'the state version 1', obj['version']);
  const reference = obj['reference'];
  // Optional: absent means the core's default definitions.
  const chosen = obj['definitions'] === undefined ? {} : { definitions: definitions(obj['definitions'], 'definitions') };
  return {
    ...chosen,
    ...design(obj, '', catalogue),
    version: 1,
    units: oneOf(obj['units'], 'units', ['dancms', 'si'] as const),
    views: views(obj['views'], 'views'),
    sweep: list(obj['sweep'], 'sweep', MAX_SWEEP, sweepEntry),
    sweepOn: boolean(obj['sweepOn'], 'sweepOn'),
    reference:
      reference === null ? null : design(exactRecord(reference, 'reference', DESIGN_KEYS), 'reference', catalogue),
    theme: oneOf(obj['theme'], 'theme', ['auto', 'light', 'dark'] as const),
  };
}
