// From the panel state to the core's JSON documents: the system description of the design
// (open loop, or the unity loop with a P gain), the command signal and the block tree. Only
// data is assembled here; every number is computed by the core.
import type { Node, Core, InputSignal, LoopRequest, Description } from '../core';
import { parseCoefficients } from '../coefficients';
import type { BlockEntry, CommandState, DesignState } from '../panelState';

/** The block tree of a chain: forward blocks in series, the parallel branch added to them,
 *  the feedback blocks in a negative loop around the result. */
export function blockTree(blocks: readonly BlockEntry[]): Node {
  const nodes = (path: BlockEntry['path']): Node[] =>
    blocks.filter((b) => b.path === path).map((b) => ({ block: { kind: b.kind, params: { ...b.params } } }));
  const forward = nodes('forward');
  const parallel = nodes('parallel');
  const feedback = nodes('feedback');
  let node: Node = { series: forward.length > 0 ? forward : [{ block: { kind: 'p', params: { K: 1 } } }] };
  if (parallel.length > 0) node = { parallel: [node, { series: parallel }] };
  if (feedback.length > 0) node = { feedback: { forward: node, feedback: { series: feedback } } };
  return node;
}

/** The open-loop design as a description (what sweeps and parameter keys refer to). */
export function designDescription(d: DesignState): Description {
  switch (d.model) {
    case 'lpm':
      return { model: 'lpm', params: { ...d.params } };
    case 'lhmpd':
    case 'lhmpd_nonlinear':
      return { model: 'lhmpd', params: { ...d.params }, current: d.current };
    case 'blocks':
      return { blocks: blockTree(d.blocks) };
    case 'tf':
      return { tf: { num: parseCoefficients(d.tf.num), den: parseCoefficients(d.tf.den), delay: 0 } };
  }
}

/** The design as the core's loop request (`LoopRequest`: law, placement, open/closed
 *  structure, viscous damper around the drive or chain); a typed transfer function has none. */
export function loopRequest(d: DesignState): LoopRequest {
  const open = designDescription(d);
  const { law, gains, damper, placement } = d.controller;
  if (d.model === 'tf') throw new Error('a typed transfer function takes no controller here: build it as a block chain');
  const plant: LoopRequest['plant'] = 'blocks' in open ? { blocks: open.blocks } : (open as LoopRequest['plant']);
  return {
    plant,
    structure: law === 'none' ? 'open' : d.loop,
    placement: placement ?? 'forward',
    ...(law === 'none' ? {} : { controller: { law, params: { ...gains } } }),
    ...(damper > 0 ? { damper: { kind: 'viscous' as const, placement: 'frame' as const, damping: damper } } : {}),
  };
}

/** The analysed system: the design alone, or the core's loop (`loopRequest`) around it, with
 *  its loop transfer function L. */
export function analysedSystem(core: Core, d: DesignState): { system: Description; loop: Description | null } {
  const { law, damper } = d.controller;
  if (law === 'none' && !(damper > 0)) return { system: designDescription(d), loop: null };
  const systems = core.loopSystems(loopRequest(d));
  return { system: systems.reference, loop: law === 'none' || d.loop === 'open' ? null : systems.loop };
}

/** The command as the core's input signal. */
export function inputSignal(c: CommandState): InputSignal {
  const { base, amplitude, t_start } = c;
  switch (c.kind) {
    case 'step':
      return { kind: 'step', base, amplitude, t_start };
    case 'ramp':
      return { kind: 'ramp', base, amplitude, t_start, rise_time: c.rise_time };
    case 'pulse':
      return { kind: 'pulse', base, amplitude, t_start, width: c.width };
    case 'cycle':
      return {
        kind: 'cycle', base, amplitude, t_start,
        stroke_time: c.stroke_time, dwell: c.dwell, return_time: c.return_time,
      };
  }
}

/** Horizon of a nonlinear simulation (s): the command's own, or its last edge plus 5 s. */
export function simulationHorizon(c: CommandState): number {
  if (c.t_end > 0) return c.t_end;
  const edges: Record<CommandState['kind'], number> = {
    step: c.t_start,
    ramp: c.t_start + c.rise_time,
    pulse: c.t_start + c.width,
    cycle: c.t_start + c.stroke_time + c.dwell + c.return_time,
  };
  return edges[c.kind] + 5;
}
