// Keyboard access beyond Tab: page shortcuts (jump to a view, to the parameters, to the language
// switch), the help overlay that lists them with the keys of sliders, menus and plots (`?`),
// and a visible focus ring (access.css). A shortcut never fires while the user types in a field.
import './access.css';

import { el } from '../dom';
import { t, type MessageKey } from '../i18n';

/** A page shortcut: its key, what it does (a catalogue key) and the action. */
interface Shortcut {
  key: string;
  label: MessageKey;
  run: () => void;
}

/** Move the focus to `target` (made focusable for the script only) and bring it into view. */
function focusOn(target: HTMLElement | null): void {
  if (!target) return;
  if (target.tabIndex < 0 && !target.hasAttribute('tabindex')) target.tabIndex = -1;
  target.scrollIntoView({ block: 'nearest' });
  target.focus();
}

/** The views in shortcut order (`1` … `6`), by the id of their section. */
const VIEW_KEYS: readonly [string, MessageKey][] = [
  ['time', 'view.time'], ['bode', 'view.bode'], ['nyquist', 'view.nyquist'],
  ['roots', 'view.roots'], ['figures', 'view.figures'], ['sweep', 'view.sweep'],
];

/** The page shortcuts for the document `root` (the instrument's parts are found by id). */
function pageShortcuts(root: Document): Shortcut[] {
  return [
    ...VIEW_KEYS.map(([view, label], i): Shortcut => ({
      key: String(i + 1),
      label,
      run: () => focusOn(root.querySelector<HTMLElement>(`#view-${view}:not([hidden]) h2`)),
    })),
    { key: 'p', label: 'help.toParameters', run: () => focusOn(root.querySelector<HTMLElement>('.controls input[type="range"], .controls select')) },
    { key: 'l', label: 'help.toLanguage', run: () => focusOn(root.getElementById('lang')) },
  ];
}

/** The keys of the controls themselves (the browser's own behaviour), for the help text. */
const CONTROL_KEYS: readonly [string, MessageKey][] = [
  ['Tab / Shift+Tab', 'help.tab'],
  ['← → ↑ ↓', 'help.arrows'],
  ['PageUp / PageDown', 'help.page'],
  ['Home / End', 'help.homeEnd'],
  ['Enter / Space', 'help.enter'],
  ['Esc', 'help.escape'],
  ['?', 'help.open'],
];

/** True when a key press belongs to a field the user types into. */
function typing(target: EventTarget | null): boolean {
  if (!(target instanceof HTMLElement)) return false;
  if (target.isContentEditable || target instanceof HTMLTextAreaElement || target instanceof HTMLSelectElement) return true;
  return target instanceof HTMLInputElement && !['range', 'checkbox', 'radio', 'button', 'submit'].includes(target.type);
}

/** The help overlay (a modal `<dialog>`: it keeps the focus inside, Esc closes it). */
function helpDialog(shortcuts: readonly Shortcut[]): HTMLDialogElement {
  const row = (keys: string, text: string): HTMLElement => el('tr', {}, el('th', { scope: 'row' }, el('kbd', {}, keys)), el('td', {}, text));
  const close = el('button', { type: 'button', class: 'help-close' }, t('help.close'));
  const dialog = el('dialog', { id: 'help', class: 'help', 'aria-labelledby': 'help-title' },
    el('h2', { id: 'help-title' }, t('help.title')),
    el('table', {},
      el('caption', {}, t('help.pageKeys')),
      el('tbody', {}, ...shortcuts.map((s) => row(s.key, s.key.length === 1 && /\d/.test(s.key) ? t('help.toView', { view: t(s.label) }) : t(s.label))))),
    el('table', {},
      el('caption', {}, t('help.controlKeys')),
      el('tbody', {}, ...CONTROL_KEYS.map(([keys, label]) => row(keys, t(label))))),
    el('p', { class: 'hint' }, t('help.plots')),
    close);
  close.addEventListener('click', () => dialog.close());
  return dialog;
}

/** A button that opens the help overlay (for the page's tool bar). */
export function helpButton(): HTMLElement {
  const button = el('button', { type: 'button', id: 'help-open', 'aria-keyshortcuts': '?', title: t('help.title') }, `? ${t('help.button')}`);
  button.addEventListener('click', () => openHelp());
  return button;
}

let installed: { open: () => void } | null = null;

/** Open the help overlay (after `installShortcuts`). */
export function openHelp(): void {
  installed?.open();
}

/** Listen for the page shortcuts on `root` once; `?` opens the help, Esc also closes plot menus. */
export function installShortcuts(root: Document = document): void {
  if (installed) return;
  const shortcuts = pageShortcuts(root);
  let dialog: HTMLDialogElement | null = null;
  const open = (): void => {
    dialog ??= root.body.appendChild(helpDialog(shortcuts));
    if (!dialog.open) dialog.showModal();
  };
  installed = { open };
  root.addEventListener('keydown', (e) => {
    if (e.defaultPrevented || e.ctrlKey || e.metaKey || e.altKey) return;
    if (e.key === 'Escape') {
      root.querySelectorAll('details.chart-menu[open]').forEach((menu) => menu.removeAttribute('open'));
      return;
    }
    if (typing(e.target) || dialog?.open) return;
    if (e.key === '?') { e.preventDefault(); open(); return; }
    const shortcut = shortcuts.find((s) => s.key === e.key.toLowerCase());
    if (shortcut) { e.preventDefault(); shortcut.run(); }
  });
}
