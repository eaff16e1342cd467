// From an exercise's starting design (the core's `LoopRequest`, as written in the document) to
// the panel's state, so that the instrument opens on it; the panel's state goes back to the core
// through instrument/design.ts's `loopRequest`, and the core decides whether it is still the
// exercise's design. Only data is moved here: no number is computed.
import type { Catalogue, LoopRequest, Node as BlockNode } from '../core';
import { profileOfDrive } from '../instrument/profiles';
import type { BlockEntry, PanelState, ViewKey } from '../panelState';

/** The blocks of a plant tree the panel's chain editor can hold (forward blocks in series). */
function chainOf(node: BlockNode): BlockEntry[] {
  const blocks = 'series' in node ? node.series : [node];
  return blocks.flatMap((b) =>
    'block' in b ? [{ kind: b.block.kind, params: { ...(b.block.params ?? {}) }, path: 'forward' as const }] : []);
}

/** The panel state that shows `design` with `views` (a drive by its profile in `catalogue`). */
export function panelStateOf(design: LoopRequest, views: readonly ViewKey[], catalogue: Catalogue): Partial<PanelState> {
  const plant = design.plant;
  const law = design.controller?.law ?? 'none';
  const base: Partial<PanelState> = {
    views: [...views],
    loop: design.structure ?? 'closed',
    controller: {
      law: law as PanelState['controller']['law'],
      gains: { ...(design.controller?.params ?? {}) },
      damper: design.damper?.damping ?? 0,
      lossFlow: 0,
      // Only when the design sets it: the panel's state omits the default placement.
      ...(design.placement ? { placement: design.placement } : {}),
    },
  };
  if ('blocks' in plant) return { ...base, model: 'blocks', blocks: chainOf(plant.blocks), params: {} };
  if ('tf' in plant) {
    const { num, den, delay } = plant.tf;
    return { ...base, model: 'tf', tf: { num: num.join(' '), den: den.join(' '), ...(delay ? { delay: String(delay) } : {}) }, params: {} };
  }
  const model = profileOfDrive(catalogue, plant.model).kind;
  const current = 'current' in plant && typeof plant.current === 'number' ? { current: plant.current } : {};
  return { ...base, model, params: { ...(plant.params ?? {}) }, ...current };
}
