//! Small records through serde: step metrics, stability margins, poles and zeros.

use num_complex::Complex64;
use serde::Serialize;
use wasm_bindgen::prelude::*;

use super::{js_error, system::state_space, time::time_grid};
use crate::error::Error;
use crate::lti::margins::{bandwidth, margins as loop_margins, Margins};
use crate::lti::step_metrics::{step_info as metrics, StepThresholds};
use crate::lti::time_response::step_response;
use crate::lti::DcGain;

/// Step metrics (python-control's `step_info` definitions: rise 10–90 %, settling ±2 % unless
/// `thresholds` says otherwise) on the same grid as [`super::step`] with the same `tEnd` and
/// `samples`, or the automatic grid. `null` when they do not exist: an infinite DC gain (integrating system), a zero
/// steady state, or a response that never reaches the rise limits.
#[wasm_bindgen(js_name = stepInfo, unchecked_return_type = "StepInfo | null")]
pub fn step_info(
    #[wasm_bindgen(unchecked_param_type = "LtiSystem")] system: JsValue,
    #[wasm_bindgen(js_name = tEnd, unchecked_optional_param_type = "number")] t_end: Option<f64>,
    #[wasm_bindgen(unchecked_optional_param_type = "number")] samples: Option<usize>,
    #[wasm_bindgen(unchecked_optional_param_type = "StepThresholds")] thresholds: Option<JsValue>,
) -> Result<JsValue, JsError> {
    let sys = state_space(system)?;
    let thresholds = match thresholds {
        None => StepThresholds::default(),
        Some(t) => serde_wasm_bindgen::from_value(t).map_err(|e| {
            js_error(Error::Parse {
                what: format!("thresholds: {e}"),
            })
        })?,
    };
    let grid = time_grid(&sys, t_end, samples).map_err(js_error)?;
    let info = match sys.dc_gain().map_err(js_error)? {
        DcGain::Finite(steady_state) => {
            let response = step_response(&sys, grid).map_err(js_error)?;
            metrics(&response, steady_state, thresholds).map_err(js_error)?
        }
        DcGain::Infinite => None,
    };
    to_js(&info)
}

/// The core's margins plus the −3 dB bandwidth, as one record.
#[derive(Serialize)]
struct MarginsRecord {
    #[serde(flatten)]
    margins: Margins,
    bandwidth: Option<f64>,
}

/// Gain, phase and delay margins of `system` taken as the open loop of a unity negative-feedback
/// loop, every crossing, and the −3 dB bandwidth (rad/s). `null` fields where a margin does not
/// exist.
#[wasm_bindgen(js_name = margins, unchecked_return_type = "Margins")]
pub fn margins(
    #[wasm_bindgen(unchecked_param_type = "LtiSystem")] system: JsValue,
) -> Result<JsValue, JsError> {
    let sys = state_space(system)?;
    to_js(&MarginsRecord {
        margins: loop_margins(&sys).map_err(js_error)?,
        bandwidth: bandwidth(&sys).map_err(js_error)?,
    })
}

/// Poles (eigenvalues of the state matrix) as `[re, im]` pairs, sorted by real then imaginary
/// part.
#[wasm_bindgen(js_name = poles, unchecked_return_type = "Complex[]")]
pub fn poles(
    #[wasm_bindgen(unchecked_param_type = "LtiSystem")] system: JsValue,
) -> Result<JsValue, JsError> {
    let sys = state_space(system)?;
    to_js(&pairs(&sys.poles().map_err(js_error)?))
}

/// Transmission zeros as `[re, im]` pairs, sorted by real then imaginary part.
#[wasm_bindgen(js_name = zeros, unchecked_return_type = "Complex[]")]
pub fn zeros(
    #[wasm_bindgen(unchecked_param_type = "LtiSystem")] system: JsValue,
) -> Result<JsValue, JsError> {
    let sys = state_space(system)?;
    to_js(&pairs(&sys.zeros().map_err(js_error)?))
}

fn pairs(values: &[Complex64]) -> Vec<[f64; 2]> {
    values.iter().map(|z| [z.re, z.im]).collect()
}

/// Serialise as plain JS objects and arrays, `None` as `null` (JSON-compatible mode).
fn to_js<T: Serialize>(value: &T) -> Result<JsValue, JsError> {
    value
        .serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .map_err(|e| JsError::new(&format!("could not convert the result: {e}")))
}
