// The check of a whole `PanelState` coming from outside (link, autosave, project file, preset):
// every field against the panel's types, and every choice (model, block, law, placement, loop,
// signal, unit system, figure definition) and every value with a range against the core's
// vocabulary (`catalogue()`, crate/src/catalogue.rs): adding a law or a field in Rust is the only
// edit. The result is built field by field, so when `PanelState` gains a field this file stops
// compiling instead of silently dropping it. Without a vocabulary (the core failed to load)
// choices are checked as keys and values as finite numbers; the core checks them again.
import type { Catalogue, ParamSpec } from '../core';
import { LANGUAGES } from '../i18n';
import type {
  Arrangement,
  BlockEntry,
  CommandState,
  ControllerState,
  DesignState,
  FigureChoice,
  PanelState,
  SweepEntry,
  TfText,
} from '../panelState';
import { DRAWERS } from '../panelState';
import { THEMES } from '../plots/theme';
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

/** What a state is checked against: the core's catalogue. */
export type Vocabulary = Pick<
  Catalogue,
  | 'models'
  | 'blocks'
  | 'laws'
  | 'placements'
  | 'structures'
  | 'dampers'
  | 'operating_current'
  | 'zeta_min'
  | 'signals'
  | 'figures'
  | 'unit_systems'
>;

/** Range of one value, in internal units (from the core's `ParamSpec`). */
export type ParamRange = Pick<ParamSpec, 'key' | 'min' | 'max'>;

/** The panel's own choices (layout, not physics). */
const PATHS = ['forward', 'parallel', 'feedback'] as const;
/** Every view the panel knows, in its default order. */
export const VIEWS = ['time', 'bode', 'nyquist', 'roots', 'figures', 'sweep'] as const;
/** The law key of "no controller" (the core's laws are the others). */
export const NO_LAW = 'none';

/** Generous limits that keep a hostile file from making the panel build thousands of nodes. */
const MAX_BLOCKS = 16;
const MAX_PARAMS = 64;
const MAX_SWEEP = 8;
const MAX_SWEEP_VALUES = 16;
const MAX_TEXT = 400;
/** Printable text on one line (no control characters). */
const LINE = /^[^\u0000-\u001f\u007f]*$/;

const nonNegative = { min: 0 };

/** One of `choices` when the vocabulary is known, else any key (checked later by the core). */
function choice<T extends string>(value: unknown, path: string, choices: readonly T[] | undefined): T {
  if (choices) return oneOf(value, path, choices);
  return string(value, path, 32, KEY_PATTERN, 'a key') as T;
}

/** A number inside `range` (when known). */
function inRange(value: unknown, path: string, range: ParamRange | undefined): number {
  return number(value, path, range ? { min: range.min, max: range.max } : {});
}

/** A number in [0, range.max]: 0 switches the correction off. */
function offOrInRange(value: unknown, path: string, range: ParamRange | undefined): number {
  return number(value, path, range ? { min: 0, max: range.max } : nonNegative);
}

/** Check a parameter record against `ranges` (when known) of `owner`; with `strict`, a key
 *  outside `ranges` is an error, else it is kept as a plain number (gains of another law). */
function params(
  value: unknown,
  path: string,
  owner: string,
  ranges: readonly ParamRange[] | undefined,
  strict = true,
): Record<string, number> {
  return numberRecord(value, path, MAX_PARAMS, (v, p, key) => {
    const range = ranges?.find((r) => r.key === key);
    if (ranges && !range && strict) {
      throw new StateError(p, `a parameter of ${owner} (known: ${ranges.map((r) => r.key).join(', ')})`, key);
    }
    return inRange(v, p, range);
  });
}

function tf(value: unknown, path: string): TfText {
  const obj = exactRecord(value, path, ['num', 'den', 'delay']);
  return {
    num: string(obj['num'], join(path, 'num'), MAX_TEXT, LINE, 'coefficients on one line'),
    den: string(obj['den'], join(path, 'den'), MAX_TEXT, LINE, 'coefficients on one line'),
    // Optional (added after v1's first release; absent: no dead time).
    ...(obj['delay'] === undefined ? {} : { delay: string(obj['delay'], join(path, 'delay'), MAX_TEXT, LINE, 'a number of seconds') }),
  };
}

function block(value: unknown, path: string, vocabulary?: Vocabulary): BlockEntry {
  const obj = exactRecord(value, path, ['kind', 'params', 'path']);
  const kind = choice(obj['kind'], join(path, 'kind'), vocabulary?.blocks.map((b) => b.kind));
  return {
    kind,
    params: params(obj['params'], join(path, 'params'), kind, vocabulary?.blocks.find((b) => b.kind === kind)?.params),
    path: oneOf(obj['path'], join(path, 'path'), PATHS),
  };
}

function controller(value: unknown, path: string, vocabulary?: Vocabulary): ControllerState {
  const obj = exactRecord(value, path, ['law', 'gains', 'damper', 'lossFlow', 'placement']);
  const laws = vocabulary && [NO_LAW, ...vocabulary.laws.map((l) => l.law)] as const;
  const law = choice(obj['law'], join(path, 'law'), laws);
  const ranges = law === NO_LAW ? [] : vocabulary?.laws.find((l) => l.law === law)?.params;
  const damping = vocabulary?.dampers.params.find((p) => p.key === 'damping');
  const placement =
    obj['placement'] === undefined ? {} : { placement: choice(obj['placement'], join(path, 'placement'), vocabulary?.placements) };
  return {
    law,
    // Gains of the other laws stay (a switch back restores them); the law's own are range-checked.
    gains: params(obj['gains'], join(path, 'gains'), law, ranges, false),
    damper: offOrInRange(obj['damper'], join(path, 'damper'), damping),
    lossFlow: offOrInRange(obj['lossFlow'], join(path, 'lossFlow'), vocabulary?.zeta_min),
    ...placement,
  };
}

/** The time fields of a command and their ranges: each signal's own, over every signal. */
const TIME_FIELDS = ['t_start', 'rise_time', 'width', 'stroke_time', 'dwell', 'return_time'] as const;

function command(value: unknown, path: string, vocabulary?: Vocabulary): CommandState {
  const keys = ['kind', 'base', 'amplitude', ...TIME_FIELDS, 't_end'];
  const obj = exactRecord(value, path, keys);
  const specs = vocabulary?.signals.flatMap((s) => s.params);
  const time = (key: (typeof TIME_FIELDS)[number]): number =>
    specs ? inRange(obj[key], join(path, key), specs.find((s) => s.key === key)) : number(obj[key], join(path, key), nonNegative);
  return {
    kind: choice(obj['kind'], join(path, 'kind'), vocabulary?.signals.map((s) => s.kind)),
    base: number(obj['base'], join(path, 'base')),
    amplitude: number(obj['amplitude'], join(path, 'amplitude')),
    t_start: time('t_start'),
    rise_time: time('rise_time'),
    width: time('width'),
    stroke_time: time('stroke_time'),
    dwell: time('dwell'),
    return_time: time('return_time'),
    // 0 = the core's automatic horizon.
    t_end: number(obj['t_end'], join(path, 't_end'), nonNegative),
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
  'arrangement',
  'lang',
] as const;

/** Compile-time guard: a field added to `PanelState` must be added (and checked) here too. */
type Never<T extends never> = T;
export type EveryPanelFieldIsChecked = Never<Exclude<keyof PanelState, (typeof PANEL_KEYS)[number]>>;

function design(obj: Record<string, unknown>, path: string, vocabulary?: Vocabulary): DesignState {
  const model = choice(obj['model'], join(path, 'model'), vocabulary?.models.map((m) => m.kind));
  const entry = vocabulary?.models.find((m) => m.kind === model);
  return {
    model,
    params: params(obj['params'], join(path, 'params'), model, entry?.params),
    ...(obj['current'] === undefined ? {} : { current: inRange(obj['current'], join(path, 'current'), vocabulary?.operating_current) }),
    blocks: list(obj['blocks'], join(path, 'blocks'), MAX_BLOCKS, (v, p) => block(v, p, vocabulary)),
    tf: tf(obj['tf'], join(path, 'tf')),
    controller: controller(obj['controller'], join(path, 'controller'), vocabulary),
    loop: choice(obj['loop'], join(path, 'loop'), vocabulary?.structures),
    command: command(obj['command'], join(path, 'command'), vocabulary),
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

/** A list of distinct views (`views`, `arrangement.collapsed`). */
function viewList(value: unknown, path: string): PanelState['views'] {
  const out = list(value, path, VIEWS.length, (v, p) => oneOf(v, p, VIEWS));
  const twice = out.find((v, i) => out.indexOf(v) !== i);
  if (twice !== undefined) throw new StateError(path, 'each view at most once', `${twice} twice`);
  return out;
}

function arrangement(value: unknown, path: string): Arrangement {
  const obj = exactRecord(value, path, ['collapsed', 'maximised', 'drawer', 'marks']);
  const orNull = <T extends string>(v: unknown, p: string, choices: readonly T[]): T | null => (v === null ? null : oneOf(v, p, choices));
  return {
    collapsed: viewList(obj['collapsed'], join(path, 'collapsed')),
    maximised: orNull(obj['maximised'], join(path, 'maximised'), VIEWS),
    drawer: orNull(obj['drawer'], join(path, 'drawer'), DRAWERS),
    marks: boolean(obj['marks'], join(path, 'marks')),
  };
}

function definitions(value: unknown, path: string, vocabulary?: Vocabulary): FigureChoice {
  const obj = exactRecord(value, path, ['responseTime', 'responseBand', 'settlingBand', 'criticalFrequency']);
  const band = { min: 0, minExclusive: true, max: 1 };
  const fraction = (key: string, range: ParamRange | undefined): number =>
    range ? inRange(obj[key], join(path, key), range) : number(obj[key], join(path, key), band);
  const figures = vocabulary?.figures;
  return {
    responseTime: choice(obj['responseTime'], join(path, 'responseTime'), figures?.response_time.map((r) => r.kind)),
    responseBand: fraction('responseBand', figures?.response_time.flatMap((r) => r.params).find((p) => p.key === 'band')),
    settlingBand: fraction('settlingBand', figures?.settling_band),
    criticalFrequency: choice(obj['criticalFrequency'], join(path, 'criticalFrequency'), figures?.critical_frequency),
  };
}

/** Check `value` as a complete `PanelState`; throws a `StateError` naming the first bad field. */
export function checkPanelState(value: unknown, vocabulary?: Vocabulary): PanelState {
  const obj = exactRecord(value, '', PANEL_KEYS);
  if (obj['version'] !== 1) throw new StateError('version', 'the state version 1', obj['version']);
  const reference = obj['reference'];
  // Optional: absent means the core's default definitions.
  const chosen =
    obj['definitions'] === undefined ? {} : { definitions: definitions(obj['definitions'], 'definitions', vocabulary) };
  // Optional too: absent means the default arrangement (states from before it existed).
  const arranged = obj['arrangement'] === undefined ? {} : { arrangement: arrangement(obj['arrangement'], 'arrangement') };
  return {
    ...chosen,
    ...arranged,
    ...design(obj, '', vocabulary),
    version: 1,
    units: choice(obj['units'], 'units', vocabulary?.unit_systems),
    views: viewList(obj['views'], 'views'),
    sweep: list(obj['sweep'], 'sweep', MAX_SWEEP, sweepEntry),
    sweepOn: boolean(obj['sweepOn'], 'sweepOn'),
    reference:
      reference === null ? null : design(exactRecord(reference, 'reference', DESIGN_KEYS), 'reference', vocabulary),
    theme: oneOf(obj['theme'], 'theme', THEMES),
    // Absent in states saved before languages existed: those open in English.
    lang: obj['lang'] === undefined ? 'en' : oneOf(obj['lang'], 'lang', LANGUAGES),
  };
}
