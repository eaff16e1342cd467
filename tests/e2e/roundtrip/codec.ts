// The app's own state codecs and the core's catalogue, bundled by tests/e2e/roundtrip.mjs for an
// in-page round trip of hundreds of states (a page reload per state would take minutes).
// Not part of the site.
import { loadCore } from '../../../www/src/core';
import { defaultPanelState } from '../../../www/src/panelState';
import { loadAutosave, saveNow } from '../../../www/src/state/autosave';
import { coreVocabulary } from '../../../www/src/state/catalogue';
import { projectFile, readProject } from '../../../www/src/state/project';
import { decodeState, encodeState } from '../../../www/src/state/urlCodec';

const codec = { loadCore, coreVocabulary, defaultPanelState, encodeState, decodeState, projectFile, readProject, saveNow, loadAutosave };

declare global {
  interface Window {
    servodynCodec: typeof codec;
  }
}

window.servodynCodec = codec;
