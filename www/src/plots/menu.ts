// The per-plot menu: reset zoom, PNG and CSV (and any view toggles) folded behind one small
// button at the plot's top right, so they stay available without crowding the plot.
import { el } from '../dom';
import { t } from '../i18n';

/** A `<details>` menu holding `items` (buttons, labelled checkboxes); it closes after a click. */
export function plotMenu(name: string, ...items: HTMLElement[]): HTMLElement {
  const list = el('div', { class: 'chart-tools', role: 'group', 'aria-label': t('plot.tools', { name }) }, ...items);
  const menu = el('details', { class: 'chart-menu' }, el('summary', { title: t('plot.toolsTitle'), 'aria-label': t('plot.tools', { name }) }, '⋯'), list);
  list.addEventListener('click', (e) => {
    if ((e.target as HTMLElement).tagName === 'BUTTON') menu.removeAttribute('open');
  });
  return closeOnOutside(menu);
}

/** Close an open `<details>` menu when the pointer goes down outside it or Escape is pressed
 *  (in its own document or shadow root); returns `menu`. */
export function closeOnOutside(menu: HTMLDetailsElement): HTMLDetailsElement {
  const outside = (e: Event): void => {
    if (!e.composedPath().includes(menu)) menu.open = false;
  };
  const escape = (e: Event): void => {
    if ((e as KeyboardEvent).key === 'Escape' && menu.open) {
      menu.open = false;
      menu.querySelector('summary')?.focus();
    }
  };
  menu.addEventListener('toggle', () => {
    const root = menu.getRootNode();
    if (menu.open) {
      root.addEventListener('pointerdown', outside);
      root.addEventListener('keydown', escape);
    } else {
      root.removeEventListener('pointerdown', outside);
      root.removeEventListener('keydown', escape);
    }
  });
  return menu;
}
