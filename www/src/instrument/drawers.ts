// Secondary work in drawers: sweeps and the influence table, the figures with their definitions,
// optimisation, measured data, exercise authoring. A tab bar opens one drawer at a time in
// place of the controls column (wider than it), so the plots the work changes stay in sight;
// on a phone or tablet the drawer covers the panel's width (styles.css). The open drawer is
// part of the state (`arrangement.drawer`).
import { el } from '../dom';
import { t } from '../i18n';
import { DRAWERS, type DrawerKey } from '../panelState';

const keyOf = (tab: Element): DrawerKey => tab.id.replace('drawer-tab-', '') as DrawerKey;

/** The drawers of a panel. */
export interface Drawers {
  /** The tab bar (one button per drawer added). */
  readonly tabs: HTMLElement;
  /** Where the open drawer is shown. */
  readonly host: HTMLElement;
  /** Add (or replace) a drawer; it opens at once if the state asked for it. A `wide` drawer
   *  takes half the width (work with its own plots and tables: measured data, exercises).
   *  `opened` runs the first time the drawer is shown (a drawer whose code loads then). */
  add(key: DrawerKey, label: string, content: HTMLElement, wide?: boolean, opened?: () => void): void;
  /** Take a drawer away (its tab too); the state's wish stays for when it comes back. */
  remove(key: DrawerKey): void;
  /** Open `key` (null: close); a key not added yet opens when it is added. */
  open(key: DrawerKey | null): void;
  /** The drawer asked for (open, or waiting to be added). */
  current(): DrawerKey | null;
}

/** Create the drawers; `changed(key)` after the user opens or closes one. */
export function createDrawers(changed: (key: DrawerKey | null) => void): Drawers {
  const tabs = el('nav', { class: 'drawer-tabs', 'aria-label': t('drawers.label') });
  const title = el('h2', { id: 'drawer-title' });
  const close = el('button', { type: 'button', class: 'drawer-close', id: 'drawer-close', 'aria-label': t('drawers.close'), title: t('drawers.closeTitle') }, '×');
  const body = el('div', { class: 'drawer-body' });
  const host = el('section', { class: 'drawer', id: 'drawer', hidden: true, 'aria-labelledby': 'drawer-title' },
    el('div', { class: 'drawer-head' }, title, close), body);
  const entries = new Map<DrawerKey, { label: string; content: HTMLElement; tab: HTMLElement; wide: boolean; opened?: () => void }>();
  let wanted: DrawerKey | null = null;

  const show = (): void => {
    const entry = wanted === null ? undefined : entries.get(wanted);
    host.hidden = entry === undefined;
    entries.forEach((e, key) => {
      e.tab.setAttribute('aria-expanded', String(key === wanted && entry !== undefined));
      e.content.hidden = key !== wanted;
    });
    if (entry) title.textContent = entry.label;
    const opened = entry?.opened;
    if (entry) delete entry.opened;
    opened?.();
    // The grid gives the drawer the controls' place (styles.css: .drawer-open, .drawer-wide).
    host.closest('.instrument')?.classList.toggle('drawer-open', entry !== undefined);
    host.closest('.instrument')?.classList.toggle('drawer-wide', entry?.wide === true);
  };
  const open = (key: DrawerKey | null): void => { wanted = key; show(); };
  /** Opened or closed by the user: the focus goes into the drawer, and back to its tab. */
  const userOpens = (key: DrawerKey | null): void => {
    const from = wanted;
    open(key);
    changed(wanted);
    if (key !== null && !host.hidden) close.focus();
    else if (from !== null) entries.get(from)?.tab.focus();
  };

  close.addEventListener('click', () => userOpens(null));
  host.addEventListener('keydown', (e) => { if (e.key === 'Escape') { userOpens(null); } });

  return {
    tabs,
    host,
    remove: (key) => {
      entries.get(key)?.content.remove();
      entries.get(key)?.tab.remove();
      entries.delete(key);
      show();
    },
    add: (key, label, content, wide = false, opened) => {
      const old = entries.get(key);
      if (old?.content === content) return;
      old?.content.remove();
      const tab = el('button', { type: 'button', class: 'drawer-tab', id: `drawer-tab-${key}`, 'aria-controls': 'drawer', 'aria-expanded': 'false' }, label);
      tab.addEventListener('click', () => userOpens(wanted === key ? null : key));
      content.dataset['drawer'] = key;
      entries.set(key, { label, content, tab, wide, ...(opened ? { opened } : {}) });
      if (old) old.tab.replaceWith(tab);
      else tabs.append(tab);
      // Tabs in the fixed order of the state's vocabulary, whenever each was added.
      tabs.append(...[...tabs.children].sort((a, b) => DRAWERS.indexOf(keyOf(a)) - DRAWERS.indexOf(keyOf(b))));
      body.append(content);
      show();
    },
    open,
    current: () => wanted,
  };
}
