// The per-plot menu: reset zoom, PNG and CSV (and any view toggles) folded behind one small
// button at the plot's top right, so they stay available without crowding the plot.
import { el } from '../dom';

/** A `<details>` menu holding `items` (buttons, labelled checkboxes); it closes after a click. */
export function plotMenu(name: string, ...items: HTMLElement[]): HTMLElement {
  const list = el('div', { class: 'chart-tools', role: 'group', 'aria-label': `${name} plot tools` }, ...items);
  const menu = el('details', { class: 'chart-menu' }, el('summary', { title: 'Plot tools: reset zoom, PNG, CSV', 'aria-label': `${name} plot tools` }, '⋯'), list);
  list.addEventListener('click', (e) => {
    if ((e.target as HTMLElement).tagName === 'BUTTON') menu.removeAttribute('open');
  });
  return menu;
}
