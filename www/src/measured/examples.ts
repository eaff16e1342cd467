// The shipped example records (www/public/examples/, all SYNTHETIC: simulated with noise and a
// small unmodelled effect, see their README) with the set-up each was generated from, as its
// file header states it: the instrument takes that drive and command when one is loaded.
// Fetched with relative URLs so the site works under any sub-path.
import type { ColumnMapping } from '../core';
import type { MessageKey } from '../i18n';
import '../i18n/en-measured';
import type { CommandState, ModelKind } from '../panelState';

/** One example record. */
export interface Example {
  file: string;
  /** Its name (a message key: shown in the language in force). */
  label: MessageKey;
  /** Mapping entries the header cannot tell (a sample rate). */
  mapping?: Partial<ColumnMapping>;
  /** The instrument's model (a profile of the core's catalogue). */
  model: ModelKind;
  /** Parameter values by key (internal daN–cm–s units); absent keys take the model's defaults. */
  params: Record<string, number>;
  /** The input that drove the record (LPM flow cm³/s, LHMPD current A), on its time axis. */
  command: Partial<CommandState>;
}

export const EXAMPLES: readonly Example[] = [
  {
    file: 'lpm_flow_step.csv',
    label: 'example.lpmFlowStep',
    model: 'lpm_nonlinear', params: {}, command: { kind: 'step', base: 0, amplitude: 50, t_start: 0.1 },
  },
  {
    file: 'lpm_velocity_1kHz.txt',
    label: 'example.lpmVelocity',
    mapping: { time: { kind: 'sample_rate', hz: 1000 } },
    model: 'lpm_nonlinear', params: { F: 0 }, command: { kind: 'step', base: 0, amplitude: 40, t_start: 0 },
  },
  {
    file: 'lpm_cycle_semicolon.csv',
    label: 'example.lpmCycle',
    model: 'lpm_nonlinear',
    params: {},
    command: { kind: 'cycle', base: 0, amplitude: 100, t_start: 1, stroke_time: 22, dwell: 3, return_time: 22 },
  },
  {
    file: 'lhmpd_current_step.tsv',
    label: 'example.lhmpdStep',
    model: 'lhmpd_nonlinear', params: {}, command: { kind: 'step', base: 0, amplitude: 0.06, t_start: 0.05 },
  },
];

/** Fetch an example's bytes (relative to the page). */
export async function fetchExample(example: Example): Promise<Blob> {
  const response = await fetch(`./examples/${example.file}`);
  if (!response.ok) throw new Error(`could not load the example ${example.file}: HTTP ${response.status}`);
  return response.blob();
}
