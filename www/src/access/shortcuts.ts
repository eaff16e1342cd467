// The page shortcuts (jump to a view or open a drawer, go to the parameters or the language
// switch, `?` for the help overlay), fetched on the first key press or click (keys.ts).
import { type MessageKey } from '../i18n';
import { helpDialog } from './help';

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
    { key: '?', label: 'help.open', run: () => openHelp(root) },
  ];
}

let dialog: HTMLDialogElement | null = null;

/** Open the help overlay (built on first use). */
export function openHelp(root: Document): void {
  dialog ??= root.body.appendChild(helpDialog(pageShortcuts(root).filter((s) => s.key !== '?')));
  if (!dialog.open) dialog.showModal();
}

/** Do what the shortcut `key` does. */
export function run(root: Document, key: string): void {
  pageShortcuts(root).find((s) => s.key === key)?.run();
}
