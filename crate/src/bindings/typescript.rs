//! Hand-written TypeScript for the objects crossing the boundary, emitted into the generated
//! `.d.ts` (the functions' parameters and results refer to these names). They mirror
//! `crate::description` (inputs) and the core's serialised records (outputs).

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

/** A SISO linear system. */
export type LtiSystem = { tf: TransferFunctionInput } | { ss: StateSpaceInput };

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

/** Nyquist contour points s = s_re + j·s_im (ω ≥ 0, indented around axis poles) and G(s). */
export interface NyquistResponse { s_re: Float64Array; s_im: Float64Array; re: Float64Array; im: Float64Array }

/** Step-metric thresholds as fractions of the steady state (defaults 0.02, 0.1, 0.9). */
export interface StepThresholds { settling: number; rise_low: number; rise_high: number }

/** Step metrics (python-control's step_info definitions); times in s, over/undershoot in %. */
export interface StepInfo {
  rise_time: number; settling_time: number | null; settling_min: number; settling_max: number;
  overshoot: number; undershoot: number; peak: number; peak_time: number; steady_state: number;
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
