// The platform around the panel on a page of its own (index.html, the standalone file): choose
// the state to open with (the URL's, else the autosave, else the study's defaults), keep the URL
// and the autosave in step, offer sharing and project files, register the service worker.
import './platform.css';

import { loadCore, loadLabCore } from '../core';
import { el } from '../dom';
import type { MountPanel, Panel, PanelState } from '../panelState';
import { autosaveText, createAutosaver, keepRefused } from '../state/autosave';
import { coreVocabulary } from '../state/catalogue';
import { StateError } from '../state/check';
import { syncUrl } from '../state/history';
import type { Vocabulary } from '../state/panelSchema';
import { readProject } from '../state/project';
import { decodeState } from '../state/urlCodec';
import { createNotices } from './notice';
import type { Notices } from './notice';
import { afterFirstFigures } from './firstFigures';
import { registerServiceWorker } from './serviceWorker';
import { createShareBar, refusedDownload, unreadableMessage } from './share';

/** Options of `startPlatform`. */
export interface PlatformOptions {
  /** Parameter ranges to check states from outside against; default: the core's catalogue. */
  catalogue?: Vocabulary;
}

/** What a state from outside came as, to offer back when it is refused. */
interface Refusable {
  /** The text as it came (a link, the autosave). */
  text: string;
  /** The name of its download. */
  name: string;
  /** The sentence after the message: what was kept. */
  kept?: string;
  /** Called once when it is refused (e.g. to keep a refused autosave aside). */
  onRefused?: () => void;
}

/** Read a state from `source`, reporting a bad one on `notices` with the refused text offered
 *  for download (and returning null). */
function attempt(read: () => PanelState | null, source: string, topic: string, notices: Notices, came: Refusable): PanelState | null {
  try {
    return read();
  } catch (err) {
    if (!(err instanceof StateError)) throw err;
    came.onRefused?.();
    notices.show(topic, unreadableMessage(source, err, came.kept), 'error', refusedDownload(came.name, came.text));
    return null;
  }
}

/** The whole address of this page with `fragment`: what a refused link is saved as. */
const linkWith = (fragment: string): string => `${location.origin}${location.pathname}${location.search}#${fragment.replace(/^#/, '')}`;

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
  const notices = createNotices();
  const fromUrl = attempt(() => decodeState(location.hash, catalogue), 'The link', 'link', notices, {
    text: linkWith(location.hash),
    name: 'servodyn-refused-link.txt',
  });
  // A refused autosave is kept aside before anything can overwrite it (the next change saves).
  const saved = autosaveText();
  const fromAutosave = (): PanelState | null =>
    attempt(() => (saved === null ? null : readProject(saved, catalogue)), 'The autosaved work', 'autosave', notices, {
      text: saved ?? '',
      name: 'servodyn-refused-autosave.json',
      kept: 'It is kept aside in this browser; download it to keep it for good.',
      onRefused: () => keepRefused(saved ?? ''),
    });
  const initial = fromUrl ?? fromAutosave() ?? undefined;
  const panel = mountPanel(root, initial);

  const autosaver = createAutosaver();
  // A state put in by the platform (a file, Back/Forward) is saved like a change by the user.
  const apply = (state: PanelState): void => {
    panel.setState(state);
    changed(panel.getState());
  };
  const url = syncUrl(
    panel,
    apply,
    'push',
    (err, fragment) =>
      notices.show('link', unreadableMessage('The link', err), 'error', refusedDownload('servodyn-refused-link.txt', linkWith(fragment))),
    catalogue,
  );
  const changed = (state: PanelState): void => {
    autosaver.schedule(state);
    url.changed(state);
  };
  panel.onChange(changed);

  const bar = createShareBar(panel, apply, notices, catalogue ? { catalogue } : {});
  const platform = el('div', { class: 'servodyn-platform' }, bar, notices.element);
  root.before(platform);
  // The teacher's "Make an exercise from this design" (www/src/exercise/author.ts), a drawer of
  // the panel: it checks exercises with the full module, so it is fetched once the first
  // figures are on screen.
  afterFirstFigures(() => void Promise.all([loadLabCore(), import('../exercise/author')])
    .then(([core, author]) => panel.addDrawer('exercise', 'Exercise', author.authorView(core, panel), true), () => undefined));
  registerServiceWorker(notices);
  return panel;
}
