// The keyboard help overlay: a modal `<dialog>` (it keeps the focus inside; Esc closes it) listing
// the page shortcuts and the keys of the controls themselves (the browser's own behaviour).
// Fetched with the shortcuts on first use (keys.ts), with its messages.
import './help.css';

import { el } from '../dom';
import { t, type MessageKey } from '../i18n';
import '../i18n/en-help';
import type { Shortcut } from './shortcuts';

/** The keys of the controls, for the help text. */
const CONTROL_KEYS: readonly [string, MessageKey][] = [
  ['Tab / Shift+Tab', 'help.tab'],
  ['← → ↑ ↓', 'help.arrows'],
  ['PageUp / PageDown', 'help.page'],
  ['Home / End', 'help.homeEnd'],
  ['Enter / Space', 'help.enter'],
  ['Esc', 'help.escape'],
  ['?', 'help.open'],
];

/** The overlay for `shortcuts` (a digit goes to a view: its label is the view's name). */
export function helpDialog(shortcuts: readonly Shortcut[]): HTMLDialogElement {
  const row = (keys: string, text: string): HTMLElement => el('tr', {}, el('th', { scope: 'row' }, el('kbd', {}, keys)), el('td', {}, text));
  const close = el('button', { type: 'button', class: 'help-close' }, t('help.close'));
  const dialog = el('dialog', { id: 'help', class: 'help', 'aria-labelledby': 'help-title' },
    el('h2', { id: 'help-title' }, t('help.title')),
    el('table', {},
      el('caption', {}, t('help.pageKeys')),
      el('tbody', {}, ...shortcuts.map((s) => row(s.key, /^\d$/.test(s.key) ? t('help.toView', { view: t(s.label) }) : t(s.label))))),
    el('table', {},
      el('caption', {}, t('help.controlKeys')),
      el('tbody', {}, ...CONTROL_KEYS.map(([keys, label]) => row(keys, t(label))))),
    el('p', { class: 'hint' }, t('help.plots')),
    close);
  close.addEventListener('click', () => dialog.close());
  return dialog;
}
