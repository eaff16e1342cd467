// Sharing and keeping a design: "Copy link" (the page URL with the state in its fragment),
// "Copy embed code" (an <iframe> of embed.html for a course page), and export/import of a
// project file. A file that cannot be read is reported and the panel is left untouched.
import { el } from '../dom';
import { t } from '../i18n';
import type { Panel, PanelState } from '../panelState';
import { StateError } from '../state/check';
import type { Vocabulary } from '../state/panelSchema';
import { presetQuery } from '../state/presetQuery';
import { MAX_PROJECT_BYTES, projectFile, projectFileName, readProject } from '../state/project';
import { diffFromDefault, encodeState } from '../state/urlCodec';
import type { NoticeAction, Notices } from './notice';

/** The single-file build beside the page (scripts/build-standalone.mjs). */
const STANDALONE = 'servodyn-standalone.html';

/** Fields a readable `embed.html?…` preset can carry (see presetQuery.ts). */
const READABLE = new Set(['model', 'params', 'views', 'lang']);

/** Address of this page showing `state` (the fragment carries it; `page` defaults to here). */
export function shareLink(state: PanelState, page: string = location.href): string {
  const url = new URL(page);
  url.hash = encodeState(state);
  return url.href;
}

/** Address of embed.html (beside this page) showing `state`: readable when it can be. */
export function embedLink(state: PanelState, page: string = location.href): string {
  const url = new URL('embed.html', page);
  const readable = Object.keys(diffFromDefault(state)).every((key) => READABLE.has(key));
  if (readable) url.search = presetQuery(state);
  else url.hash = encodeState(state);
  return url.href;
}

/** Escape text for an HTML attribute value in double quotes. */
export function attribute(text: string): string {
  return text.replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;');
}

/** The one-line <iframe> a course author pastes (sandbox as documented in docs/embedding.md). */
export function embedCode(state: PanelState, page: string = location.href): string {
  return (
    `<iframe src="${attribute(embedLink(state, page))}" title="servodyn servo-drive instrument" ` +
    `width="100%" height="720" loading="lazy" sandbox="allow-scripts allow-same-origin"></iframe>`
  );
}

/** Put `text` on the clipboard; false when the browser refuses (the caller shows the text). */
export async function copyText(text: string): Promise<boolean> {
  try {
    await navigator.clipboard.writeText(text);
    return true;
  } catch {
    return false;
  }
}

/** Offer `text` as a file download named `name`. */
export function download(name: string, text: string, type = 'application/json'): void {
  const url = URL.createObjectURL(new Blob([text], { type }));
  const link = el('a', { href: url, download: name });
  link.click();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

/** Message for a state that could not be read from `source` (a link, a file, the autosave). */
export function unreadableMessage(source: string, err: StateError, kept = t('notice.unchanged')): string {
  return t('notice.unreadable', { source, message: err.message, kept });
}

/** The notice button that downloads `text` (a state that was refused) as `name`: nothing the
 *  user brought is lost, even when it cannot be opened. */
export function refusedDownload(name: string, text: string): NoticeAction {
  return { label: t('notice.downloadRefused'), run: () => download(name, text, 'text/plain') };
}

/** Options of the share bar. */
export interface ShareBarOptions {
  catalogue?: Vocabulary;
  /** Also offer export and import of a project file (default true). */
  files?: boolean;
}

/**
 * The bar of sharing buttons for `panel`; an opened project goes in through `apply` (which also
 * updates the URL and the autosave); results and errors go to `notices`.
 */
export function createShareBar(
  panel: Panel,
  apply: (state: PanelState) => void,
  notices: Notices,
  options: ShareBarOptions = {},
): HTMLElement {
  const button = (id: string, label: string, title: string, run: () => void): HTMLButtonElement => {
    const b = el('button', { type: 'button', id, title }, label);
    b.addEventListener('click', run);
    return b;
  };
  const copy = (what: string, text: string): void => {
    void copyText(text).then((ok) =>
      notices.show('share', ok ? t('share.copied', { what }) : t('share.copyThis', { what, text }), 'info'),
    );
  };
  const bar = el(
    'div',
    { class: 'servodyn-share', role: 'toolbar', 'aria-label': t('share.bar') },
    button('copy-link', t('share.copyLink'), t('share.copyLinkTitle'), () =>
      copy(t('share.link'), shareLink(panel.getState())),
    ),
  );
  // The standalone file (file://) has no embed.html beside it to point an iframe at, and is
  // itself what the download link offers (the service worker never caches it: it is 1 MB that
  // most visitors never need).
  if (location.protocol !== 'file:') {
    bar.append(
      button('copy-embed', t('share.copyEmbed'), t('share.copyEmbedTitle'), () =>
        copy(t('share.embed'), embedCode(panel.getState())),
      ),
      el(
        'a',
        { id: 'download-standalone', href: STANDALONE, download: STANDALONE, title: t('share.standaloneTitle') },
        t('share.standalone'),
      ),
    );
  }
  if (options.files === false) return bar;

  const input = el('input', { type: 'file', accept: '.json,application/json', hidden: true, id: 'import-file' });
  input.addEventListener('change', () => {
    const file = input.files?.[0];
    input.value = '';
    if (!file) return;
    if (file.size > MAX_PROJECT_BYTES) {
      const err = new StateError('file', `a project file of at most ${MAX_PROJECT_BYTES} bytes`, `${file.size} bytes`);
      notices.show('import', unreadableMessage(t('source.projectFile', { name: file.name }), err), 'error');
      return;
    }
    file.text().then(
      (text) => {
        try {
          apply(readProject(text, options.catalogue));
          notices.clear('import');
          notices.show('share', t('share.opened', { name: file.name }), 'info');
        } catch (err) {
          if (!(err instanceof StateError)) throw err;
          notices.clear('share');
          notices.show('import', unreadableMessage(t('source.projectFile', { name: file.name }), err), 'error', refusedDownload(`refused-${file.name}`, text));
        }
      },
      () => notices.show('import', t('share.fileUnreadable', { name: file.name }), 'error'),
    );
  });
  bar.append(
    button('export-project', t('share.export'), t('share.exportTitle'), () => {
      const state = panel.getState();
      download(projectFileName(state), projectFile(state));
    }),
    button('import-project', t('share.import'), t('share.importTitle'), () => input.click()),
    input,
  );
  return bar;
}
