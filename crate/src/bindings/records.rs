//! Small records through serde: the whole `analyze` report, step metrics, stability margins,
//! poles and zeros.

use num_complex::Complex64;
use wasm_bindgen::prelude::*;

use super::{js_error, system, to_js};
use crate::lti::margins::{bandwidth, margins as loop_margins};
use crate::lti::step_metrics::{exact_step_info, StepThresholds};
use crate::lti::{DcGain, Stability};
use crate::report::analyze as report;
use crate::report::MarginsReport;

/// Every standard analysis of the description at once (the CLI's `servodyn analyze` output):
/// poles, zeros, DC gain, stability, step response and metrics, Bode data, margins, bandwidth,
/// resonance. Bulk samples are plain number arrays here.
#[wasm_bindgen(js_name = analyze, unchecked_return_type = "Report")]
pub fn analyze(
    #[wasm_bindgen(unchecked_param_type = "Description")] description: JsValue,
) -> Result<JsValue, JsError> {
    let description = system::description(description)?;
    to_js(&report(&description).map_err(js_error)?)
}

/// Step metrics (python-control's `step_info` definitions: rise 10–90 %, settling ±2 % unless
/// `thresholds` says otherwise) of the exact response, independent of any grid. `null` when they do not
/// exist: an unstable or integrating system (no steady state), a zero steady state, or a
/// response that never reaches the rise limits — the same rule as `analyze`.
#[wasm_bindgen(js_name = stepInfo, unchecked_return_type = "StepInfo | null")]
pub fn step_info(
    #[wasm_bindgen(unchecked_param_type = "Description")] description: JsValue,
    #[wasm_bindgen(unchecked_optional_param_type = "StepThresholds")] thresholds: Option<JsValue>,
) -> Result<JsValue, JsError> {
    let (_, sys) = system::described(description)?;
    let thresholds = match thresholds.filter(|t| !t.is_undefined() && !t.is_null()) {
        None => StepThresholds::default(),
        Some(t) => super::from_js(t, "thresholds")?,
    };
    let zpk = sys.zpk().map_err(js_error)?;
    let stable = Stability::of(&zpk.poles, zpk.scale()).is_stable();
    let info = match sys.dc_gain().map_err(js_error)? {
        DcGain::Finite(steady_state) if stable => {
            exact_step_info(&sys, steady_state, thresholds).map_err(js_error)?
        }
        _ => None,
    };
    to_js(&info)
}

/// Gain, phase and delay margins of the system taken as the open loop of a unity
/// negative-feedback loop, every crossing, and the −3 dB bandwidth (rad/s); `null` fields where
/// a margin does not exist.
#[wasm_bindgen(js_name = margins, unchecked_return_type = "MarginsReport")]
pub fn margins(
    #[wasm_bindgen(unchecked_param_type = "Description")] description: JsValue,
) -> Result<JsValue, JsError> {
    let (_, sys) = system::described(description)?;
    to_js(&MarginsReport {
        margins: loop_margins(&sys).map_err(js_error)?,
        bandwidth: bandwidth(&sys).map_err(js_error)?,
    })
}

/// Poles (eigenvalues of the state matrix) as `[re, im]` pairs, sorted by real then imaginary
/// part.
#[wasm_bindgen(js_name = poles, unchecked_return_type = "ComplexPair[]")]
pub fn poles(
    #[wasm_bindgen(unchecked_param_type = "Description")] description: JsValue,
) -> Result<JsValue, JsError> {
    let (_, sys) = system::described(description)?;
    to_js(&pairs(&sys.poles().map_err(js_error)?))
}

/// Transmission zeros as `[re, im]` pairs, sorted by real then imaginary part.
#[wasm_bindgen(js_name = zeros, unchecked_return_type = "ComplexPair[]")]
pub fn zeros(
    #[wasm_bindgen(unchecked_param_type = "Description")] description: JsValue,
) -> Result<JsValue, JsError> {
    let (_, sys) = system::described(description)?;
    to_js(&pairs(&sys.zeros().map_err(js_error)?))
}

fn pairs(values: &[Complex64]) -> Vec<[f64; 2]> {
    values.iter().map(|z| [z.re, z.im]).collect()
}
