// The language switch: a labelled menu of the build's languages, each named in itself.
import { el } from '../dom';
import { LANGUAGES, languageName, t } from '.';

/** A `<select id="lang">` showing `current`; `pick(code)` when the user chooses another. */
export function languageSwitch(current: string, pick: (code: string) => void): HTMLElement {
  const select = el('select', { id: 'lang' },
    ...LANGUAGES.map((code) => el('option', { value: code, lang: code, selected: code === current }, languageName(code))));
  select.addEventListener('change', () => pick(select.value));
  return el('span', { class: 'language-switch' }, el('label', { for: 'lang' }, t('language.label')), ' ', select);
}
