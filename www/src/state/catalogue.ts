// The core's vocabulary (`catalogue()` of the WebAssembly bindings, crate/src/catalogue.rs) that
// states from outside are checked against: models, blocks, laws, placements, signals, figure
// definitions and every range. Nothing is restated here.
import type { Core } from '../core';
import type { Vocabulary } from './panelSchema';

/** The vocabulary from a loaded core, or undefined (with a console warning) if it has none. */
export function coreVocabulary(core: Core): Vocabulary | undefined {
  try {
    return core.catalogue();
  } catch (err) {
    console.warn('servodyn: no catalogue from the core; states are checked without its vocabulary', err);
    return undefined;
  }
}
