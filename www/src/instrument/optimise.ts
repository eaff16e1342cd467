// The core's assisted optimisation (`optimizeDesign`, i.e. `servodyn optimize`), run in the
// worker through jobs.ts (the `optimise` job, on the full module). Its request and result are
// the core's types (crate/src/control/optimise.rs), generated into core.ts.
import type { FitProgress } from '../core';

export type { Constraint, DesignParameter, LoopMetrics, Objective, OptimiseRequest, OptimiseResult } from '../core';

/** One progress report: iteration, evaluations so far and the best value. */
export type OptimiseStep = Pick<FitProgress, 'iteration' | 'evaluations' | 'best_value'>;
