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
  return menu;
}
