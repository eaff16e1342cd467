// The platform around the panel on a page of its own (index.html, the standalone file): choose
// the state to open with (the URL's, else the autosave, else the study's defaults), keep the URL
// and the autosave in step, offer sharing and project files, register the service worker.
import './platform.css';

import { helpButton, installShortcuts } from '../access/shortcuts';
import { loadCore, loadLabCore } from '../core';
import { el } from '../dom';
import { browserLanguage, language, setLanguage, t, translatePage } from '../i18n';
import { languageSwitch } from '../i18n/switch';
import type { MountPanel, Panel, PanelState } from '../panelState';
import { type Autosaver, createAutosaver, loadAutosave } from '../state/autosave';
import { coreVocabulary } from '../state/catalogue';
import { StateError } from '../state/check';
import { syncUrl, type UrlSync } from '../state/history';
import type { Vocabulary } from '../state/panelSchema';
import { decodeState } from '../state/urlCodec';
import { createNotices } from './notice';
import { afterFirstFigures } from './firstFigures';
import { registerServiceWorker } from './serviceWorker';
import { createShareBar, unreadableMessage } from './share';

/** Options of `startPlatform`. */
export interface PlatformOptions {
  /** Parameter ranges to check states from outside against; default: the core's catalogue. */
  catalogue?: Vocabulary;
}

/** A state that could not be read: reported once the language is known. */
interface Unreadable {
  source: () => string;
  topic: string;
  err: StateError;
}

/** Read a state from `source`, keeping a bad one's error in `failed` (and returning null). */
function attempt(read: () => PanelState | null, source: () => string, topic: string, failed: Unreadable[]): PanelState | null {
  try {
    return read();
  } catch (err) {
    if (!(err instanceof StateError)) throw err;
    failed.push({ source, topic, err });
    return null;
  }
}

/** Reopen the page in `state`'s language: the state goes to the URL and the autosave first, so
 *  the reload opens exactly this design (every view is rebuilt with the new catalogue). */
function reopenIn(state: PanelState, url: UrlSync, autosaver: Autosaver): void {
  autosaver.schedule(state);
  autosaver.flush();
  url.changed(state);
  url.flush();
  location.reload();
}

/**
 * Mount the panel into `root` with `mountPanel` (once the core's catalogue is at hand), the share
 * bar and messages just above it, and connect URL, autosave and the service worker.
 */
export async function startPlatform(
  root: HTMLElement,
  mountPanel: MountPanel,
  options: PlatformOptions = {},
): Promise<Panel> {
  // A core that fails to load is reported by the panel itself; states are then checked without ranges.
  const catalogue = options.catalogue ?? (await loadCore().then(coreVocabulary, () => undefined));
  const failed: Unreadable[] = [];
  const fromUrl = attempt(() => decodeState(location.hash, catalogue), () => t('source.link'), 'link', failed);
  const initial =
    fromUrl ?? attempt(() => loadAutosave(catalogue), () => t('source.autosave'), 'autosave', failed) ?? undefined;
  // A saved state keeps its language (English when it has none); a first visit takes the browser's.
  const lang = initial?.lang ?? browserLanguage();
  await setLanguage(lang);
  translatePage();
  const notices = createNotices();
  failed.forEach((f) => notices.show(f.topic, unreadableMessage(f.source(), f.err), 'error'));
  const panel = mountPanel(root, initial ?? { lang });

  const autosaver = createAutosaver();
  // A state put in by the platform (a file, Back/Forward) is saved like a change by the user.
  const apply = (state: PanelState): void => {
    if (state.lang !== language()) {
      reopenIn(state, url, autosaver);
      return;
    }
    panel.setState(state);
    changed(panel.getState());
  };
  const url = syncUrl(panel, apply, 'push', (err) => notices.show('link', unreadableMessage(t('source.link'), err), 'error'), catalogue);
  const changed = (state: PanelState): void => {
    autosaver.schedule(state);
    url.changed(state);
  };
  panel.onChange(changed);

  const bar = createShareBar(panel, apply, notices, catalogue ? { catalogue } : {});
  bar.append(languageSwitch(lang, (code) => reopenIn({ ...panel.getState(), lang: code }, url, autosaver)), helpButton());
  installShortcuts();
  const platform = el('div', { class: 'servodyn-platform' }, bar, notices.element);
  root.before(platform);
  // The teacher's "Make an exercise from this design" (www/src/exercise/author.ts), a drawer of
  // the panel: it checks exercises with the full module, so it is fetched once the first
  // figures are on screen.
  afterFirstFigures(() => void Promise.all([loadLabCore(), import('../exercise/author')])
    .then(([core, author]) => panel.addDrawer('exercise', t('drawers.exercise'), author.authorView(core, panel), true), () => undefined));
  registerServiceWorker(notices);
  return panel;
}
