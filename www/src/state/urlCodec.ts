// The state in a URL fragment: `#v1=<base64url of JSON>`, where the JSON holds only the top-level
// fields that differ from `defaultPanelState()` (a default instrument is `#v1=e30`, "{}").
// Versioned by the `v1` key: a future shape gets `v2=` and a migration in `project.ts`.
// The fragment never reaches a server, so a shared link leaks nothing to the host's logs.
import { defaultPanelState } from '../panelState';
import type { PanelState } from '../panelState';
import { record, shallow, StateError } from './check';
import type { Vocabulary } from './panelSchema';
import { checkPanelState } from './panelSchema';

/** Key of the fragment parameter that carries the state. */
export const URL_KEY = 'v1';
/** Longest fragment accepted (characters): far above any real state, far below a browser limit. */
const MAX_FRAGMENT = 32_000;

/** Bytes → base64url without padding (RFC 4648 §5). */
export function toBase64Url(bytes: Uint8Array): string {
  let binary = '';
  for (const byte of bytes) binary += String.fromCharCode(byte);
  return btoa(binary).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

/** base64url (padding optional) → bytes; null if the text is not base64url. */
export function fromBase64Url(text: string): Uint8Array | null {
  if (!/^[A-Za-z0-9_-]*$/.test(text) || text.length % 4 === 1) return null;
  const binary = atob(text.replace(/-/g, '+').replace(/_/g, '/'));
  return Uint8Array.from(binary, (c) => c.charCodeAt(0));
}

/** JSON text of `value` with object keys sorted, so equal data compares equal in any key order. */
function canonical(value: unknown): string {
  return JSON.stringify(value, (_key, v: unknown) =>
    typeof v === 'object' && v !== null && !Array.isArray(v)
      ? Object.fromEntries(Object.entries(v).sort(([a], [b]) => (a < b ? -1 : a > b ? 1 : 0)))
      : v,
  );
}

/** The top-level fields of `state` that differ from the defaults. */
export function diffFromDefault(state: PanelState): Partial<PanelState> {
  const base = defaultPanelState() as unknown as Record<string, unknown>;
  const out: Record<string, unknown> = {};
  for (const [key, value] of Object.entries(state)) {
    if (canonical(value) !== canonical(base[key])) out[key] = value;
  }
  return out as Partial<PanelState>;
}

/** Fragment text (without `#`) for `state`. */
export function encodeState(state: PanelState): string {
  const json = JSON.stringify(diffFromDefault(state));
  return `${URL_KEY}=${toBase64Url(new TextEncoder().encode(json))}`;
}

/** Merge fields over the defaults and check the result as a complete state. */
export function completeState(fields: unknown, path: string, catalogue?: Vocabulary): PanelState {
  const obj = record(fields, path);
  return checkPanelState({ ...defaultPanelState(), ...obj }, catalogue);
}

/**
 * Read a fragment (with or without `#`): null when it carries no state (empty, or other
 * parameters only); a checked state; or a thrown `StateError` saying what is wrong with it.
 */
export function decodeState(fragment: string, catalogue?: Vocabulary): PanelState | null {
  const text = fragment.startsWith('#') ? fragment.slice(1) : fragment;
  if (text === '') return null;
  if (text.length > MAX_FRAGMENT) {
    throw new StateError('link', `at most ${MAX_FRAGMENT} characters after #`, `${text.length} characters`);
  }
  const params = new URLSearchParams(text);
  const other = [...params.keys()].find((key) => /^v\d+$/.test(key) && key !== URL_KEY);
  if (!params.has(URL_KEY)) {
    if (other !== undefined) throw new StateError('link', `a ${URL_KEY}= state (this one is ${other}=)`, other);
    return null;
  }
  const bytes = fromBase64Url(params.get(URL_KEY) ?? '');
  if (!bytes) throw new StateError('link', `base64url text after ${URL_KEY}=`, params.get(URL_KEY));
  let json: unknown;
  try {
    json = JSON.parse(new TextDecoder('utf-8', { fatal: true }).decode(bytes));
  } catch {
    throw new StateError('link', 'the encoded state (JSON) — the link is cut short or altered', 'unreadable text');
  }
  return completeState(shallow(json, 'link'), '', catalogue);
}
