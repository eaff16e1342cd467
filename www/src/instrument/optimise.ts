// The optimisation's documents (the core's `optimizeDesign`, i.e. `servodyn optimize`), run in
// the worker through jobs.ts. The core's binding is typed `object` in its .d.ts; these are its
// records (crate/src/control/optimise.rs).
import type { LoopRequest, PrecisionField } from '../core';

/** One varied parameter: `controller.K_P`, `plant.A`, … within [lower, upper]. */
export interface DesignParameter { key: string; lower: number; upper: number; start?: number }

/** What to minimise. */
export type Objective = { kind: 'ise' | 'itae' | 'rise_time' | 'settling_time' };

/** A constraint `g ≤ 0` (overshoot in %, phase margin in °, gain margin as a ratio,
 *  bandwidth in rad/s, or every closed-loop pole inside a precision field). */
export type Constraint =
  | { kind: 'overshoot_max' | 'phase_margin_min' | 'gain_margin_min' | 'bandwidth_min'; value: number }
  | { kind: 'field'; field: PrecisionField };

/** The request (`OptimiseRequest`). */
export interface OptimiseRequest {
  design: LoopRequest;
  parameters: DesignParameter[];
  objective: Objective;
  constraints: Constraint[];
  options: { max_iterations: number };
}

/** A design's figures (the subset the panel shows). */
export interface LoopMetrics {
  rise_time: number | null; settling_time: number | null; overshoot: number | null; ise: number; itae: number;
  bandwidth: number | null; gain_margin: number | null; phase_margin: number | null; stable: boolean; in_field: boolean;
}

/** The result (`OptimiseResult`). */
export interface OptimiseResult {
  keys: string[];
  x: number[];
  value: number;
  constraints: { value: number; holds: boolean }[];
  feasible: boolean;
  termination: string;
  iterations: number;
  evaluations: number;
  history: number[];
  before: { x: number[]; metrics: LoopMetrics };
  after: { x: number[]; metrics: LoopMetrics };
}

/** One progress report: iteration, evaluations so far and the best value. */
export interface OptimiseStep { iteration: number; evaluations: number; best_value: number }
