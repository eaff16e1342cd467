//! TypeScript of the objects crossing the boundary that are not (yet) Rust types.
//!
//! Every core request and record declares its TypeScript by deriving `tsify::Tsify` beside its
//! serde derives, on the wasm32 target only:
//!
//! ```ignore
//! #[derive(Serialize, Deserialize)]
//! #[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
//! pub struct Controller { … }
//! ```
//!
//! wasm-bindgen then writes `export interface Controller { … }` (with the `///` docs as TSDoc)
//! into `www/pkg/servodyn.d.ts`, and a binding names it in `unchecked_param_type` /
//! `unchecked_return_type`. Serde attributes are followed (`default` or
//! `skip_serializing_if` make a field optional, `Option` is `T | null`, maps are `Record`).
//! What is still written by hand below is being moved to Rust types; add nothing here.

use wasm_bindgen::prelude::*;

#[wasm_bindgen(typescript_custom_section)]
const TYPES: &str = r#"
/** A complex number as [re, im]. */
export type Complex = [number, number];

/** G(s) = num(s)/den(s)·e^(−s·delay); coefficients highest power of s first, delay in s (≥ 0). */
export interface TransferFunctionInput { num: number[]; den: number[]; delay?: number }

/** ẋ = A x + B u, y = C x + D u, output delayed by `delay` s; `a` is a list of rows. */
export interface StateSpaceInput {
  a: number[][]; b: number[] | number[][]; c: number[] | number[][];
  d?: number | [number] | [[number]]; delay?: number;
}

/** A block diagram node (serde external tagging). */
export type BlockNode =
  | { block: { kind: string; params?: Record<string, number> } }
  | { series: BlockNode[] }
  | { parallel: BlockNode[] }
  | { feedback: { forward: BlockNode; feedback: BlockNode; sign?: 'negative' | 'positive' } };

/** A drive model: the pneumatic motor or the linearised hydraulic motor. */
export type DriveModelInput =
  | { model: 'lpm'; params?: Record<string, number>; input?: 'flow' | 'force';
      output?: 'displacement' | 'velocity' | 'acceleration' | 'pressure' }
  | { model: 'lhmpd'; params?: Record<string, number>; current?: number;
      output?: string };

/** A SISO linear system. */
export type LtiSystem =
  | { tf: TransferFunctionInput } | { ss: StateSpaceInput }
  | { blocks: BlockNode; pade_order?: number } | DriveModelInput;

/** A command signal (model's input unit; times in s). */
export type InputSignal =
  | { kind: 'step'; base: number; amplitude: number; t_start: number }
  | { kind: 'ramp'; base: number; amplitude: number; t_start: number; rise_time: number }
  | { kind: 'pulse'; base: number; amplitude: number; t_start: number; width: number }
  | { kind: 'cycle'; base: number; amplitude: number; t_start: number; stroke_time: number;
      dwell: number; return_time: number };

/** A drive simulation request (the CLI's `simulate` JSON). */
export type SimulationRequest = DriveModelInput & { signal: InputSignal; t_end: number; dt: number };

/** A drive simulation: the three characteristics and the model's own signals. */
export interface Simulation {
  t: Float64Array; displacement: Float64Array; velocity: Float64Array;
  acceleration: Float64Array; [signal: string]: unknown;
}

/** Motion of a linear design under a command. */
export interface Motion {
  t: Float64Array; displacement: Float64Array; velocity?: Float64Array;
  acceleration?: Float64Array;
}

/** A figure or the reason it does not exist. */
export type FigureValue = { status: 'defined'; value: number } | { status: 'undefined'; reason: string };

/** Definitions of the figures. */
export interface FigureDefinitions {
  response_time: { kind: 'settling'; band: number } | { kind: 'rise'; low: number; high: number }
    | { kind: 'reach'; fraction: number };
  critical_frequency: 'phase_crossover' | 'bandwidth';
  settling_band: number; amplitude: number; samples: number;
}

/** Figures of one characteristic. */
export interface CharacteristicFigures {
  characteristic: 'displacement' | 'velocity' | 'acceleration';
  steady_state: FigureValue; response_time: FigureValue; settling_time: FigureValue;
  overshoot: FigureValue; undershoot: FigureValue; peak: FigureValue; peak_time: FigureValue;
  resonance_frequency: FigureValue; resonance_peak: FigureValue; bandwidth: FigureValue;
}

/** Every dynamic figure of a design. */
export interface Figures {
  definitions: FigureDefinitions; characteristics: CharacteristicFigures[];
  primary: 'displacement' | 'velocity' | 'acceleration';
  response_time: FigureValue; max_acceleration: FigureValue; resonance_frequency: FigureValue;
  critical_frequency: FigureValue; steady_state_velocity: FigureValue; damping_ratio: FigureValue;
  natural_frequency: FigureValue; gain_margin: FigureValue; phase_margin: FigureValue;
  stable: boolean; unstable: boolean;
}

/** Sweep values. */
export type SweepValues = { kind: 'list'; values: number[] }
  | { kind: 'linear' | 'log'; from: number; to: number; n: number };

/** A sweep request (the CLI's `sweep` JSON). */
export interface SweepRequest {
  system: SystemDescription; parameter: string; values: SweepValues;
  definitions?: Partial<FigureDefinitions>; time_samples?: number; frequency_samples?: number;
}

/** One member of a family. */
export interface SweepMember {
  value: number; responses: { t: number[]; y: number[] }[];
  frequency: { w: number[]; mag: number[]; mag_db: number[]; phase_deg: number[]; re: number[]; im: number[] };
  poles: Complex[]; figures: Figures;
}

/** A family. */
export interface SweepResult { parameter: string; members: SweepMember[] }

/** An influence request (the CLI's `influence` JSON). */
export interface InfluenceRequest {
  preset?: 'table1'; system?: SystemDescription;
  sweeps?: { key: string; base: number; values: number[] }[]; figures?: string[];
  definitions?: Partial<FigureDefinitions>;
}

/** An influence cell. */
export interface InfluenceCell { r_pcf: number; r_pcd: number | null; c: number | null; undefined_reason: string | null }

/** The influence-coefficient table. */
export interface InfluenceTable {
  figures: string[]; symbols: string[]; definitions: FigureDefinitions;
  rows: { key: string; values: number[]; figure_values: FigureValue[][]; overall: InfluenceCell[];
          steps: InfluenceCell[][]; elasticity: FigureValue[]; row_max: number | null }[];
  column_max: (number | null)[]; reading: string[];
}

/** A loop around a plant (the CLI's `servodyn loop` JSON). */
export interface LoopRequest {
  plant: DriveModelInput | { blocks: BlockNode };
  damper?: { kind: 'viscous' | 'kelvin_voigt' | 'maxwell'; placement: 'frame' | 'series';
             damping: number; stiffness?: number; load_mass?: number };
  controller?: { law: string; params?: Record<string, number> };
  placement?: 'forward' | 'feedback'; structure?: 'open' | 'closed';
  sensor?: { K: number; T: number };
}

/** A loop realised as descriptions: z/r and the loop transfer function L. */
export interface LoopSystems { reference: SystemDescription; loop: SystemDescription }

/** A loss-flow correction request. */
export interface LossFlowRequest {
  model: DriveModelInput; gradient: 'a_m' | 'b_m'; field: PrecisionField; samples?: number;
}

/** The loss-flow correction: before/after values and poles, in-field ranges. */
export interface LossFlowCorrection {
  key: string; before: number; poles_before: Complex[]; in_field_before: boolean;
  intervals: { from: number; to: number }[]; after: number | null; poles_after: Complex[] | null;
}

/** A precision field of the root plane. */
export interface PrecisionField {
  zeta_min?: number; sigma_min?: number; omega_min?: number; omega_max?: number; include_origin?: boolean;
}

/** A locus request (the CLI's `locus` JSON). */
export interface LocusRequest {
  system: SystemDescription; gains?: SweepValues; parameter?: string; values?: SweepValues;
  field?: PrecisionField;
}

/** A traced locus. */
export interface LocusResult {
  locus: { parameter: string; values: number[]; branches: Complex[][]; zeros: Complex[] };
  intervals: { from: number; to: number }[] | null;
}

/** Optional grid requests: time `t_end` (s) with `n` samples (default 1001) or step `dt` (s);
 *  frequencies `w` (rad/s, ascending) or `w_min`, `w_max` with `n_w` (default 1000).
 *  Absent: the core's automatic grids. */
export interface GridRequest {
  t_end?: number; n?: number; dt?: number;
  w?: number[] | Float64Array; w_min?: number; w_max?: number; n_w?: number;
}

/** A system and what to compute about it: the CLI's JSON description format. */
export type SystemDescription = LtiSystem & GridRequest;

/** Output samples `y` at the uniform times `t` (s), starting at 0. */
export interface TimeResponse { t: Float64Array; y: Float64Array }

/** Frequency response at `w` (rad/s): |G| (ratio and dB), unwrapped phase (°), Re and Im of G. */
export interface FrequencyResponse {
  w: Float64Array; mag: Float64Array; mag_db: Float64Array; phase_deg: Float64Array;
  re: Float64Array; im: Float64Array;
}

/** Nyquist contour points s = s_re + j·s_im (ω ≥ 0, indented around axis poles) and G(s), and
 *  the net clockwise encirclements of −1 by the whole contour (python-control's `count`). */
export interface NyquistResponse {
  s_re: Float64Array; s_im: Float64Array; re: Float64Array; im: Float64Array; encirclements: number;
}

/** Step-metric thresholds as fractions of the steady state (defaults 0.02, 0.1, 0.9). */
export interface StepThresholds { settling: number; rise_low: number; rise_high: number }

/** Step metrics (python-control's step_info definitions); times in s, over/undershoot in %. */
export interface StepInfo {
  rise_time: number; settling_time: number | null; settling_min: number; settling_max: number;
  overshoot: number; undershoot: number; peak: number; peak_time: number | null; steady_state: number;
}

/** One crossing: its frequency (rad/s) and the margin there (gain ratio, or phase in °). */
export interface Crossing { frequency: number; margin: number }

/** Margins of the loop under unity negative feedback; null where a margin does not exist. */
export interface Margins {
  gain_margin: number | null; gain_margin_db: number | null; phase_margin: number | null;
  phase_crossover: number | null; gain_crossover: number | null; delay_margin: number | null;
  phase_crossings: Crossing[]; gain_crossings: Crossing[]; bandwidth: number | null;
}

/** Resonance peak: largest |G(jω)| at an interior frequency. */
export interface Resonance { peak: number; peak_db: number; frequency: number }

/** Everything `analyze` computes (the CLI's output); samples as plain arrays here. */
export interface Report {
  poles: Complex[]; zeros: Complex[]; dcgain: number | null; dcgain_infinite: boolean;
  stable: boolean; step_info: StepInfo | null; margins: Margins; resonance: Resonance | null;
  step: { t: number[]; y: number[] };
  bode: { w: number[]; mag_db: number[]; phase_deg: number[] };
}
"#;

/// Types of the measured-data and identification bindings (`crate::bindings::data`).
#[wasm_bindgen(typescript_custom_section)]
const DATA_TYPES: &str = r#"
/** Options of `new CsvImport(options)`; absent fields are sniffed. */
export interface ImportOptions { delimiter?: ',' | ';' | '\t'; header_rows?: 0 | 1 | 2; skip_lines?: number }

/** Progress of a chunked import: bytes pushed and data rows parsed so far. */
export interface ImportProgress { bytes: number; rows: number }

/** How the file was written. */
export interface Dialect { delimiter: string; decimal_comma: boolean; header_rows: number }

/** One column: header name (or "column N"), unit from the header or null, the values. */
export interface MeasuredColumn { name: string; unit: string | null; values: Float64Array }

/** A parsed file; `lines[k]` is the 1-based file line of data row k. */
export interface ImportedTable { dialect: Dialect; columns: MeasuredColumn[]; lines: Uint32Array }

/** The time axis: a column (its unit converted to s) or equidistant samples at `hz`. */
export type TimeSourceInput = { kind: 'column'; index: number } | { kind: 'sample_rate'; hz: number };

/** Which 0-based column is which characteristic; null leaves it out. */
export interface ColumnMapping {
  time: TimeSourceInput | null; displacement: number | null; velocity: number | null;
  acceleration: number | null; input: number | null;
}

/** t = t_file − offset (s), then kept on [start, end] (s; null = no limit). */
export interface TimeWindowInput { offset?: number; start?: number | null; end?: number | null }

/** Spacing of the kept samples (s); uniform when dt_max − dt_min ≤ 1 % of dt_mean. */
export interface Sampling { dt_mean: number; dt_min: number; dt_max: number; uniform: boolean }

/** A mapped, shifted, trimmed record. */
export interface MeasuredRecord {
  t: Float64Array; displacement: MeasuredColumn | null; velocity: MeasuredColumn | null;
  acceleration: MeasuredColumn | null; input: MeasuredColumn | null;
  sampling: Sampling; notes: string[];
}

/** Step-figure thresholds (fractions of the step). */
export interface StepOptions {
  settling_band: number; steady_state_fraction: number; rise_low: number; rise_high: number;
}

/** Step figures of a measured characteristic (times in s, overshoot in %). */
export interface StepFigures {
  initial_value: number; steady_state: number; rise_time: number; rise_start: number;
  rise_end: number; settling_time: number | null; peak: number; peak_time: number;
  overshoot_percent: number;
}

/** Largest |value| and its time (s). */
export interface PeakAbs { value: number; time: number }

/** Figures of a measured record. */
export interface MeasuredFigures {
  displacement: StepFigures; max_acceleration: PeakAbs;
  acceleration_source: 'measured' | 'from_velocity' | 'from_displacement';
}

/** Error figures of one characteristic; `passes`: relative error ≤ 10 % (the study's criterion). */
export interface ErrorFigures {
  fit_percent: number; max_error_percent: number; rmse: number;
  relative_error_percent: number; passes: boolean;
}

/** The common span [start, end] (s) and the measured samples first .. first+count of total in it. */
export interface Overlap { start: number; end: number; first: number; count: number; total: number }

/** Measured against simulated, at the measured times of the common span. */
export interface Comparison {
  overlap: Overlap; figures: ErrorFigures; t: Float64Array; measured: Float64Array;
  simulated: Float64Array; residual: Float64Array;
}

/** A drive's input signal (flow cm³/s for the LPM, current A for the LHMPD), times in s. */
export type DriveSignal =
  | { kind: 'step'; base: number; amplitude: number; t_start: number }
  | { kind: 'ramp'; base: number; amplitude: number; t_start: number; rise_time: number }
  | { kind: 'pulse'; base: number; amplitude: number; t_start: number; width: number }
  | { kind: 'cycle'; base: number; amplitude: number; t_start: number; stroke_time: number;
      dwell: number; return_time: number };

/** A drive simulation from rest (the CLI's `servodyn simulate` request). */
export interface DriveSimulationRequest {
  model: 'lpm' | 'lhmpd'; params?: Record<string, number>; signal: DriveSignal;
  t_end: number; dt: number;
}

/** The study's three characteristics of a simulated drive (s, cm, cm/s, cm/s²). */
export interface DriveTrajectories {
  t: Float64Array; displacement: Float64Array; velocity: Float64Array; acceleration: Float64Array;
}

/** A model parameter's metadata (internal daN–cm–s units). */
export interface DriveParamSpec {
  key: string; symbol: string; name: string; quantity: string; default: number; min: number;
  max: number; description: string; kind: string; assumed: boolean;
}

export type Characteristic = 'displacement' | 'velocity' | 'acceleration';

/** A fit problem: `servodyn fit`'s request without `data`. */
export interface FitProblemInput {
  system: Record<string, unknown>;
  parameters: { key: string; start: number; lower: number; upper: number }[];
  input: { signal: DriveSignal } | { measured: { scale?: number } };
  fit: (Characteristic | { characteristic: Characteristic; weight?: number; scale?: number })[];
  options?: { ftol?: number; xtol?: number; gtol?: number; max_evaluations?: number | null;
    jacobian?: 'forward' | 'central' };
}

/** Reported after every accepted step; `best_value` is the cost ½‖r‖². */
export interface FitProgress {
  iteration: number; evaluations: number; best_x: Float64Array; best_value: number; size: number;
}

export interface FittedParameter {
  key: string; start: number; value: number; standard_error: number | null;
  lower: number; upper: number; at_bound: boolean;
}

export interface CharacteristicFit {
  characteristic: Characteristic; weight: number; before: ErrorFigures; after: ErrorFigures;
  t: number[]; measured: number[]; initial: number[]; fitted: number[];
}

/** The outcome of a fit (`servodyn fit`'s output). */
export interface FitReport {
  parameters: FittedParameter[];
  standard_errors: { status: 'defined'; values: number[] } | { status: 'undefined'; reason: string };
  characteristics: CharacteristicFit[]; history: number[]; termination: string;
  converged: boolean; iterations: number; evaluations: number; initial_cost: number;
  cost: number; samples: number; notes: string[];
}
"#;
