// The simulated side of a comparison, behind one function so the panel's current model can
// replace it later: the drive of `setup` simulated from rest over the record's span.
import type { Core, DriveTrajectories, MeasuredRecord } from '../core';
import type { SimulationSetup } from './setup';

/** At most this many simulated samples; longer records are simulated at a wider step. */
const MAX_SIMULATED_SAMPLES = 20000;

/** Simulate `setup` from t = 0 to the record's last time, at its mean sample period or wider. */
export function simulateForRecord(core: Core, setup: SimulationSetup, record: MeasuredRecord): DriveTrajectories {
  const tEnd = record.t[record.t.length - 1] ?? 0;
  if (!(tEnd > 0)) {
    throw new Error(`the record ends at t = ${tEnd} s, before the simulation starts from rest at t = 0; reduce the time offset`);
  }
  const dt = Math.max(record.sampling.dt_mean, tEnd / MAX_SIMULATED_SAMPLES);
  return core.simulate({ model: setup.model, params: setup.params, signal: setup.signal, t_end: tEnd, dt });
}
