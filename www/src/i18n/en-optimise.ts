// The English messages of the optimiser's drawer (instrument/optimiseView.ts, fetched when the
// drawer is first opened or the page is idle after its first figures), kept out of the first
// screen's catalogue: that module imports this file, which adds them to English. The keys the
// measured record's fit and the exercise editor share with it stay in en.ts.
import { addEnglish } from '.';

export const enOptimise = {
  'optimise.objective.itae': 'ITAE ∫t·|e|',
  'optimise.objective.ise': 'ISE ∫e²',
  'optimise.objective.rise_time': 'rise time',
  'optimise.objective.settling_time': 'settling time',
  'optimise.constraint.overshoot_max': 'overshoot ≤',
  'optimise.constraint.phase_margin_min': 'phase margin ≥',
  'optimise.constraint.gain_margin_min': 'gain margin ≥',
  'optimise.constraint.bandwidth_min': 'bandwidth ≥',
  'optimise.constraint.field': 'poles in field ζ ≥',
  'optimise.limit': 'limit of the constraint {constraint}',
  'optimise.constraintN': 'constraint {n}',
  'optimise.run': 'Run',
  'optimise.plot': 'Best objective against iteration (log scale)',
  'optimise.tune': 'Tune',
  'optimise.nothing': 'Choose a control law (or a drive model) to have parameters to optimise.',
  'optimise.tuneTitle': 'A PID/PD2 start from the crossover and phase margin (core: tuneController)',
  'optimise.tuneNeeds': 'Tuning needs the PID or PD2 law',
  'optimise.best': 'best objective',
  'optimise.bestLog': 'best (log)',
  'optimise.objectiveRow': 'objective ({objective})',
  'optimise.doneFeasible': '{termination} after {iterations} iterations, {evaluations} evaluations; every constraint holds.',
  'optimise.doneViolated': '{termination} after {iterations} iterations, {evaluations} evaluations; a constraint is violated.',
  'optimise.termination.simplex_converged': 'simplex converged',
  'optimise.termination.cost_tolerance': 'cost tolerance',
  'optimise.termination.step_tolerance': 'step tolerance',
  'optimise.termination.gradient_tolerance': 'gradient tolerance',
  'optimise.termination.max_iterations': 'max iterations',
  'optimise.termination.max_evaluations': 'max evaluations',
  'optimise.termination.cancelled': 'cancelled',
  'optimise.tick': 'Tick at least one parameter.',
  'optimise.running': 'Running…',
  'optimise.progress': 'iteration {iteration} / {max}, {evaluations} evaluations, best {best}',
  'optimise.failed': 'Optimisation: {message}',
  'optimise.applied': 'Applied.',
  'optimise.discarded': 'Discarded.',
  'optimise.tuned': 'Tuned: {gains}',
  'optimise.tuneFailed': 'Tune: {message}',
  'optimise.crossover': 'crossover ω_c',
  'optimise.phaseMargin': 'phase margin',
  'optimise.parameters': 'Parameters (bounds)',
  'optimise.minimise': 'minimise',
  'optimise.constraints': 'Constraints',
  'optimise.maxIterations': 'max iterations',
  'optimise.hint': "The core's Nelder–Mead search (servodyn optimize) of the closed loop's unit step response, in a background worker; Cancel stops it. Apply writes the values into the sliders.",
} satisfies Record<string, string>;

addEnglish(enOptimise);
