// What the record is compared with: a drive model with parameter values and the input signal
// that drove the record. Plain data, edited by the view, applied to by a fit.
import type { InputSignal } from '../core';

/** The simulated side of a comparison. */
export interface SimulationSetup {
  model: 'lpm' | 'lhmpd';
  /** Parameter values by key (internal daN–cm–s units); absent keys take the model's defaults. */
  params: Record<string, number>;
  /** The input (LPM flow cm³/s, LHMPD current A), times on the record's shifted axis. */
  signal: InputSignal;
}

/** A plain setup for a file of unknown origin: the LPM with defaults, a flow step at t = 0. */
export function defaultSetup(): SimulationSetup {
  return { model: 'lpm', params: {}, signal: { kind: 'step', base: 0, amplitude: 50, t_start: 0 } };
}
