// The keyboard's way in, on the first screen: the help button and a listener for the page
// shortcuts. Both fetch the shortcuts themselves (shortcuts.ts, with the help overlay) on first
// use, so the first screen carries only this. A shortcut never fires while the user types in a
// field, nor with Ctrl, Alt or Meta held.
import { el } from '../dom';
import { t } from '../i18n';

/** The keys that are page shortcuts (shortcuts.ts says what each does). */
const KEYS = new Set(['?', '1', '2', '3', '4', '5', '6', 'p', 'l']);

let shortcuts: Promise<typeof import('./shortcuts')> | null = null;
const load = (): Promise<typeof import('./shortcuts')> => (shortcuts ??= import('./shortcuts'));

/** True when a key press belongs to a field the user types into. */
function typing(target: EventTarget | null): boolean {
  if (!(target instanceof HTMLElement)) return false;
  if (target.isContentEditable || target instanceof HTMLTextAreaElement || target instanceof HTMLSelectElement) return true;
  return target instanceof HTMLInputElement && !['range', 'checkbox', 'radio', 'button', 'submit'].includes(target.type);
}

/** A button that opens the help overlay (for the page's tool bar). */
export function helpButton(root: Document = document): HTMLElement {
  const button = el('button', { type: 'button', id: 'help-open', 'aria-keyshortcuts': '?', title: t('help.title') }, `? ${t('help.button')}`);
  button.addEventListener('click', () => void load().then((s) => s.openHelp(root)));
  return button;
}

let installed = false;

/** Listen for the page shortcuts on `root` (once). */
export function installShortcuts(root: Document = document): void {
  if (installed) return;
  installed = true;
  root.addEventListener('keydown', (e) => {
    if (e.defaultPrevented || e.ctrlKey || e.metaKey || e.altKey) return;
    const key = e.key.toLowerCase();
    if (!KEYS.has(key) || typing(e.target) || root.querySelector('dialog[open]')) return;
    e.preventDefault();
    void load().then((s) => s.run(root, key));
  });
}
