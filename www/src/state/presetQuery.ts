// The readable preset of an embedded instrument: `model=lpm&params=A=70,V=500&views=time,bode`,
// as query parameters of embed.html or as attributes of <servodyn-panel>. Written by hand by
// course authors, so every mistake is reported with the attribute's name.
import type { PanelState } from '../panelState';
import { StateError } from './check';
import type { Vocabulary } from './panelSchema';
import { completeState, decodeState } from './urlCodec';

/** The attributes / query parameters a course author may set (all optional). */
export const PRESET_KEYS = ['model', 'params', 'views', 'units', 'loop', 'lang', 'state'] as const;
export type PresetKey = (typeof PRESET_KEYS)[number];
/** A preset as read from attributes or a query string: raw text per key. */
export type PresetText = Partial<Record<PresetKey, string>>;

/** Split "time, bode" or "time bode" into items. */
function items(text: string): string[] {
  return text.split(/[\s,;]+/).filter((t) => t !== '');
}

/** Parse `A=70,V=500` (separators `,`, `;` or spaces) into numbers by key. */
function paramList(text: string): Record<string, number> {
  const out: Record<string, number> = {};
  for (const item of items(text)) {
    const [key, value, extra] = item.split('=');
    const number = Number(value);
    if (!key || value === undefined || value === '' || extra !== undefined || !Number.isFinite(number)) {
      throw new StateError('params', 'KEY=NUMBER items separated by commas, e.g. A=70,V=500', item);
    }
    out[key] = number;
  }
  return out;
}

/**
 * The state a preset describes: `state` (a `v1=…` string, as in a shared link) first, then the
 * readable keys over it. Throws a `StateError` whose path is the attribute that is wrong.
 */
export function stateFromPreset(preset: PresetText, catalogue?: Vocabulary): PanelState | null {
  if (PRESET_KEYS.every((key) => preset[key] === undefined)) return null;
  const base = preset.state !== undefined ? decodeState(preset.state, catalogue) : null;
  const fields: Record<string, unknown> = { ...(base ?? {}) };
  if (preset.model !== undefined) fields['model'] = preset.model.trim();
  if (preset.params !== undefined) fields['params'] = paramList(preset.params);
  if (preset.views !== undefined) fields['views'] = items(preset.views);
  if (preset.units !== undefined) fields['units'] = preset.units.trim();
  if (preset.loop !== undefined) fields['loop'] = preset.loop.trim();
  if (preset.lang !== undefined) fields['lang'] = preset.lang.trim();
  return completeState(fields, '', catalogue);
}

/** The preset keys present in a query string (`?model=lpm&…`). */
export function presetFromQuery(search: string): PresetText {
  const query = new URLSearchParams(search);
  const out: PresetText = {};
  for (const key of PRESET_KEYS) {
    const value = query.get(key);
    if (value !== null) out[key] = value;
  }
  return out;
}

/** The readable query string (without `?`) of the preset part of `state`: model, params, views
 *  and a language other than English. */
export function presetQuery(state: PanelState): string {
  const params = Object.entries(state.params)
    .map(([key, value]) => `${key}=${value}`)
    .join(',');
  const query = new URLSearchParams({ model: state.model });
  if (params) query.set('params', params);
  query.set('views', state.views.join(','));
  if (state.lang !== 'en') query.set('lang', state.lang);
  // URLSearchParams escapes "=" and ","; both are legal in a query value and easier to read raw.
  return query.toString().replace(/%3D/g, '=').replace(/%2C/g, ',');
}
