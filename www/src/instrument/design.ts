// From the panel state to the core's JSON documents: the frame request (the whole design, its
// command, units and views), the system description of the open design (what sweeps refer to),
// the loop request and the block tree. Only data is assembled here; every number — horizons,
// grids, unit factors — is chosen by the core.
import type { Node, FigureDefinitions, FrameRequest, FrameView, InputSignal, LoopRequest, ModelProfile, Description } from '../core';
import { parseCoefficients } from '../coefficients';
import type { BlockEntry, CommandState, DesignState, UnitSystemKey } from '../panelState';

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

/** The open-loop design as a description (what sweeps and parameter keys refer to), built as
 *  its model profile says: a drive model, a block tree or typed coefficients. */
export function designDescription(d: DesignState, profile: ModelProfile): Description {
  if (profile.drive === 'lpm') return { model: 'lpm', params: { ...d.params } };
  if (profile.drive === 'lhmpd') return { model: 'lhmpd', params: { ...d.params }, current: d.current };
  if (profile.blocks) return { blocks: blockTree(d.blocks) };
  return { tf: { num: parseCoefficients(d.tf.num), den: parseCoefficients(d.tf.den), delay: 0 } };
}

/** The design as the core's loop request (`LoopRequest`: law, placement, open/closed
 *  structure, viscous damper around the drive or chain); a typed transfer function has none. */
export function loopRequest(d: DesignState, profile: ModelProfile): LoopRequest {
  const open = designDescription(d, profile);
  const { law, gains, damper, placement } = d.controller;
  if (profile.typed) throw new Error('a typed transfer function takes no controller here: build it as a block chain');
  const plant: LoopRequest['plant'] = 'blocks' in open ? { blocks: open.blocks } : (open as LoopRequest['plant']);
  return {
    plant,
    structure: law === 'none' ? 'open' : d.loop,
    placement: placement ?? 'forward',
    ...(law === 'none' ? {} : { controller: { law, params: { ...gains } } }),
    ...(damper > 0 ? { damper: { kind: 'viscous' as const, placement: 'frame' as const, damping: damper } } : {}),
  };
}

/** What a frame asks for besides the design. */
export interface FrameOptions {
  units: UnitSystemKey;
  views: FrameView[];
  definitions: Partial<FigureDefinitions>;
  /** Leave the heavy views to the worker (the core lists them in `deferred`). */
  interactive: boolean;
}

/** The design as the core's frame request: one call answers everything a frame draws. */
export function frameRequest(d: DesignState, profile: ModelProfile, o: FrameOptions): FrameRequest {
  return {
    design: loopRequest(d, profile),
    nonlinear: profile.nonlinear,
    command: inputSignal(d.command),
    ...(d.command.t_end > 0 ? { t_end: d.command.t_end } : {}),
    ...o,
  };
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
