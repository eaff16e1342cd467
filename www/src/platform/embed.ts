// Entry of embed.html, the page for <iframe>s on course pages: the preset comes from the query
// (`embed.html?model=lpm&params=A=70&views=time,bode`, see presetQuery.ts) or, for an exact copy
// of a design, from a `#v1=…` fragment (which wins). Nothing is autosaved (a course page shows
// its preset every time) and the iframe adds no history entries to the host page's Back button;
// its own URL follows the design, so reloading the frame keeps it.
import 'uplot/dist/uPlot.min.css';
import '../styles.css';
import '../measured/measured.css';
import './platform.css';

import { loadCore } from '../core';
import { el } from '../dom';
import type { PanelState } from '../panelState';
import { coreVocabulary } from '../state/catalogue';
import { StateError } from '../state/check';
import { syncUrl } from '../state/history';
import { presetFromQuery, stateFromPreset } from '../state/presetQuery';
import { decodeState } from '../state/urlCodec';
import { mountPanel } from './mountPanel';
import { createNotices } from './notice';
import { registerServiceWorker } from './serviceWorker';
import { shareLink, unreadableMessage } from './share';

const root = document.getElementById('app');
if (!root) throw new Error('embed.html has no #app element');

const notices = createNotices();
const catalogue = await loadCore().then(coreVocabulary, () => undefined);
let initial: PanelState | null = null;
try {
  initial = decodeState(location.hash, catalogue) ?? stateFromPreset(presetFromQuery(location.search), catalogue);
} catch (err) {
  if (!(err instanceof StateError)) throw err;
  notices.show('link', unreadableMessage('The embedded preset', err), 'error');
}
const panel = mountPanel(root, initial ?? undefined);

const full = el('a', { href: '', target: '_blank', rel: 'noopener', class: 'open-full' }, 'Open in servodyn ↗');
const refresh = (state: PanelState): void => {
  full.href = shareLink(state, new URL('index.html', location.href).href);
};
refresh(panel.getState());
root.before(el('div', { class: 'servodyn-platform' }, full, notices.element));

const apply = (state: PanelState): void => {
  panel.setState(state);
  refresh(state);
};
const url = syncUrl(
  panel,
  apply,
  'replace',
  (err) => notices.show('link', unreadableMessage('The link', err), 'error'),
  catalogue,
);
panel.onChange((state) => {
  url.changed(state);
  refresh(state);
});
registerServiceWorker(notices);
