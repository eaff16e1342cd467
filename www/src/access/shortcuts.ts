// Keyboard access beyond Tab: page shortcuts (jump to a view, to the parameters, to the language
// switch) and `?` for the help overlay that lists them with the keys of sliders, menus and plots
// (help.ts, fetched when it first opens), and a visible focus ring (access.css). A shortcut never
// fires while the user types in a field.

import { el } from '../dom';
import { t, type MessageKey } from '../i18n';

/** A page shortcut: its key, what it does (a catalogue key) and the action. */
export interface Shortcut {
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

/** The views in shortcut order (`1` … `6`), by the id of their section (or drawer tab). */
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
      // A plot view's title, or a drawer's (figures, sweeps): its tab opens it first.
      run: () => {
        const tab = root.getElementById(`drawer-tab-${view}`);
        if (tab && tab.getAttribute('aria-expanded') !== 'true') tab.click();
        focusOn(root.querySelector<HTMLElement>(`#view-${view}:not([hidden]) h2`) ?? (tab ? root.getElementById('drawer-title') : null));
      },
    })),
    { key: 'p', label: 'help.toParameters', run: () => focusOn(root.querySelector<HTMLElement>('.controls input[type="range"], .controls select')) },
    { key: 'l', label: 'help.toLanguage', run: () => focusOn(root.getElementById('lang')) },
  ];
}

/** True when a key press belongs to a field the user types into. */
function typing(target: EventTarget | null): boolean {
  if (!(target instanceof HTMLElement)) return false;
  if (target.isContentEditable || target instanceof HTMLTextAreaElement || target instanceof HTMLSelectElement) return true;
  return target instanceof HTMLInputElement && !['range', 'checkbox', 'radio', 'button', 'submit'].includes(target.type);
}

let installed: { open: () => void } | null = null;

/** A button that opens the help overlay (for the page's tool bar). */
export function helpButton(): HTMLElement {
  const button = el('button', { type: 'button', id: 'help-open', 'aria-keyshortcuts': '?', title: t('help.title') }, `? ${t('help.button')}`);
  button.addEventListener('click', () => installed?.open());
  return button;
}

/** Listen for the page shortcuts on `root` once; `?` opens the help, Esc also closes plot menus. */
export function installShortcuts(root: Document = document): void {
  if (installed) return;
  const shortcuts = pageShortcuts(root);
  let dialog: HTMLDialogElement | null = null;
  const open = (): void => {
    void import('./help').then((help) => {
      dialog ??= root.body.appendChild(help.helpDialog(shortcuts));
      if (!dialog.open) dialog.showModal();
    });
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
