// Checking values that come from outside (URL, local storage, project files) before they reach
// the panel. Each check names the field by its path (e.g. `command.width`, `blocks[2].kind`) and
// says what was expected and what was found, so a broken link or file explains itself.

/** A value from outside that does not fit: `path` names the field, `expected` what fits. */
export class StateError extends Error {
  constructor(
    readonly path: string,
    readonly expected: string,
    readonly found: unknown,
  ) {
    const where = path.length > MAX_PATH ? `${path.slice(0, MAX_PATH)}…` : path;
    super(oneLine(`${where || 'the state'}: expected ${expected}, found ${describe(found)}`));
    this.name = 'StateError';
  }
}

/** Longest message of a `StateError` (characters), and longest path in it (a key of a hostile
 *  file can be any text): the message stays readable and keeps what was expected. */
const MAX_MESSAGE = 300;
const MAX_PATH = 80;

/** `text` on one line: control and line-separator characters escaped (`\n`, `\u2028`), cut
 *  to MAX_MESSAGE characters. A key in a hostile file can hold anything. */
export function oneLine(text: string): string {
  const flat = text.replace(/[\u0000-\u001f\u007f\u2028\u2029]/g, (c) =>
    c === '\n' ? '\\n' : c === '\t' ? '\\t' : `\\u${c.charCodeAt(0).toString(16).padStart(4, '0')}`,
  );
  return flat.length > MAX_MESSAGE ? `${flat.slice(0, MAX_MESSAGE)}…` : flat;
}

/** Deepest nesting of objects and lists a state from outside may have (a real state has 4). */
export const MAX_DEPTH = 16;

/** Refuse `value` (from `path`) when it nests deeper than MAX_DEPTH, before any check walks it
 *  (a recursive walk of a hostile file could exhaust the stack). Iterative. */
export function shallow(value: unknown, path: string): unknown {
  const stack: [unknown, number][] = [[value, 0]];
  while (stack.length > 0) {
    const [v, depth] = stack.pop() as [unknown, number];
    if (typeof v !== 'object' || v === null) continue;
    if (depth >= MAX_DEPTH) throw new StateError(path, `nesting of at most ${MAX_DEPTH} levels`, 'deeper nesting');
    for (const item of Object.values(v)) stack.push([item, depth + 1]);
  }
  return value;
}

/** Short, safe description of a found value for a message (never longer than ~40 characters). */
export function describe(value: unknown): string {
  if (value === undefined) return 'nothing (the field is missing)';
  if (value === null) return 'null';
  if (Array.isArray(value)) return `a list of ${value.length}`;
  if (typeof value === 'object') return 'an object';
  if (typeof value === 'string') {
    const text = value.length > 30 ? `${value.slice(0, 30)}…` : value;
    return `the text ${JSON.stringify(text)}`;
  }
  return String(value);
}

/** Join a path and a key: `join('command', 'width')` is `command.width`. */
export function join(path: string, key: string | number): string {
  if (typeof key === 'number') return `${path}[${key}]`;
  return path ? `${path}.${key}` : key;
}

/** A plain object (not null, not an array); its keys are checked by the caller. */
export function record(value: unknown, path: string): Record<string, unknown> {
  if (typeof value !== 'object' || value === null || Array.isArray(value)) {
    throw new StateError(path, 'an object', value);
  }
  return value as Record<string, unknown>;
}

/** An object with exactly the `known` keys (no extras: a tampered field is reported, not dropped). */
export function exactRecord(value: unknown, path: string, known: readonly string[]): Record<string, unknown> {
  const obj = record(value, path);
  const extra = Object.keys(obj).find((key) => !known.includes(key));
  if (extra !== undefined) {
    throw new StateError(join(path, extra), `no such field (known: ${known.join(', ')})`, obj[extra]);
  }
  return obj;
}

/** Bounds of a number; both inclusive unless `minExclusive`. */
export interface Bounds {
  min?: number;
  max?: number;
  minExclusive?: boolean;
  integer?: boolean;
}

function boundsText(b: Bounds): string {
  const kind = b.integer ? 'an integer' : 'a finite number';
  const parts: string[] = [];
  if (b.min !== undefined) parts.push(`${b.minExclusive ? '>' : '≥'} ${b.min}`);
  if (b.max !== undefined) parts.push(`≤ ${b.max}`);
  return parts.length ? `${kind} ${parts.join(' and ')}` : kind;
}

/** A finite number within `bounds`. */
export function number(value: unknown, path: string, bounds: Bounds = {}): number {
  const ok =
    typeof value === 'number' &&
    Number.isFinite(value) &&
    (!bounds.integer || Number.isInteger(value)) &&
    (bounds.min === undefined || (bounds.minExclusive ? value > bounds.min : value >= bounds.min)) &&
    (bounds.max === undefined || value <= bounds.max);
  if (!ok) throw new StateError(path, boundsText(bounds), value);
  return value as number;
}

/** A boolean. */
export function boolean(value: unknown, path: string): boolean {
  if (typeof value !== 'boolean') throw new StateError(path, 'true or false', value);
  return value;
}

/** A string of at most `maxLength` characters matching `pattern` (described by `what`). */
export function string(value: unknown, path: string, maxLength: number, pattern?: RegExp, what?: string): string {
  const expected = `${what ?? 'a text'} of at most ${maxLength} characters`;
  if (typeof value !== 'string' || value.length > maxLength || (pattern && !pattern.test(value))) {
    throw new StateError(path, expected, value);
  }
  return value;
}

/** One of the `choices`. */
export function oneOf<T extends string>(value: unknown, path: string, choices: readonly T[]): T {
  if (typeof value !== 'string' || !(choices as readonly string[]).includes(value)) {
    throw new StateError(path, `one of ${choices.map((c) => `"${c}"`).join(', ')}`, value);
  }
  return value as T;
}

/** A list of at most `maxLength` items, each checked by `item`. */
export function list<T>(value: unknown, path: string, maxLength: number, item: (v: unknown, p: string) => T): T[] {
  if (!Array.isArray(value)) throw new StateError(path, 'a list', value);
  if (value.length > maxLength) throw new StateError(path, `a list of at most ${maxLength} items`, value);
  return value.map((v, i) => item(v, join(path, i)));
}

/** Keys of parameters, gains and blocks: an identifier such as `A`, `b_m`, `K_P`, `pt2`. */
export const KEY_PATTERN = /^[A-Za-z][A-Za-z0-9_]{0,31}$/;

/** An object of at most `maxKeys` numbers keyed by identifiers; `value(key)` checks each number. */
export function numberRecord(
  value: unknown,
  path: string,
  maxKeys: number,
  valueOf: (v: unknown, p: string, key: string) => number = (v, p) => number(v, p),
): Record<string, number> {
  const obj = record(value, path);
  const keys = Object.keys(obj);
  if (keys.length > maxKeys) throw new StateError(path, `at most ${maxKeys} entries`, value);
  const out: Record<string, number> = {};
  for (const key of keys) {
    if (!KEY_PATTERN.test(key)) throw new StateError(join(path, key), 'a key made of letters, digits and _', key);
    out[key] = valueOf(obj[key], join(path, key), key);
  }
  return out;
}
