// The core's parameter metadata (`catalogue()` of the WebAssembly bindings) as the ranges that
// states from outside are checked against: the pneumatic and hydraulic models' parameters and
// every catalogue block's. The ranges are the core's own; nothing is restated here.
import type { Catalogue, Core } from '../core';
import type { ParamCatalogue, ParamRange } from './panelSchema';

/** Ranges of the models `"lpm"` and `"lhmpd"` and of each block kind. The typed-in `tf` and the
 *  block chain have no model parameters of their own, so their `params` get no range check. */
export function rangesOf(catalogue: Catalogue): ParamCatalogue {
  const models = new Map<string, readonly ParamRange[]>([
    ['lpm', catalogue.lpm.params],
    ['lhmpd', catalogue.lhmpd.params],
  ]);
  const blocks = new Map<string, readonly ParamRange[]>(catalogue.blocks.map((b) => [b.kind, b.params]));
  return { model: (kind) => models.get(kind), block: (kind) => blocks.get(kind) };
}

/** The ranges from a loaded core, or undefined (with a console warning) if it has none. */
export function coreRanges(core: Core): ParamCatalogue | undefined {
  try {
    return rangesOf(core.catalogue());
  } catch (err) {
    console.warn('servodyn: no parameter catalogue from the core; states are checked without ranges', err);
    return undefined;
  }
}
