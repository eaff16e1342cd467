//! Identification from the browser: the least-squares fit of a model's parameters to an
//! imported record ([`crate::identify`]) with progress and cancellation, and the pneumatic
//! motor's parameter specs (default starts and bounds). Tables, mappings and windows are read as in [`super::data`].

use js_sys::Function;
use wasm_bindgen::prelude::*;

use super::data::{kept_measurement, measured};
use super::from_js;
use super::js_error;
use super::progress::JsProgress;
use super::to_js;
use crate::frame::DesignFitProblem;
use crate::identify::{identify, FitProblem};
use crate::models::pneumatic;

/// Fit `problem` (`{system, parameters: [{key, start, lower, upper}], input, fit, options?}`,
/// the JSON of `servodyn fit` without `data`) to the measurement of `table` under `mapping` and
/// `window` ([`crate::identify::identify`]). `onProgress`, if given, is called after every
/// accepted step with `{iteration, evaluations, best_x, best_value, size}` (cost ½‖r‖²) and
/// cancels the fit by returning `true` (the best point so far is then reported, termination
/// `"cancelled"`); if it throws, the fit stops with that error. Returns the `FitReport`.
#[wasm_bindgen(js_name = fit, unchecked_return_type = "FitReport")]
pub fn fit(
    #[wasm_bindgen(unchecked_param_type = "ImportedTable")] table: JsValue,
    #[wasm_bindgen(unchecked_param_type = "ColumnMapping")] mapping: JsValue,
    #[wasm_bindgen(unchecked_param_type = "TimeWindow")] window: JsValue,
    #[wasm_bindgen(unchecked_param_type = "FitProblem")] problem: JsValue,
    #[wasm_bindgen(unchecked_optional_param_type = "(p: FitProgress) => boolean")]
    on_progress: Option<Function>,
) -> Result<JsValue, JsError> {
    let m = measured(table, mapping, window)?;
    let problem: FitProblem = from_js(problem, "fit problem")?;
    let mut progress = JsProgress::new(on_progress);
    let report = identify(&problem, &m, |p| progress.report(p));
    progress.finish()?;
    to_js(&report.map_err(js_error)?)
}

/// Fit design keys of the instrument's design (`problem`: `{design, command, nonlinear?,
/// parameters: [{key, start, lower, upper}], fit, options?}`, keys as `plant.m`, `plant.b0.K`,
/// `controller.K_P`) to the record this instance keeps, under `mapping` and `window`
/// ([`crate::frame::measured::fit_design`]); progress and cancellation as [`fit`]. Returns the
/// `FitReport` (its keys are the design's).
#[wasm_bindgen(js_name = keptFitDesign, unchecked_return_type = "FitReport")]
pub fn kept_fit_design(
    #[wasm_bindgen(unchecked_param_type = "ColumnMapping")] mapping: JsValue,
    #[wasm_bindgen(unchecked_param_type = "TimeWindow")] window: JsValue,
    #[wasm_bindgen(unchecked_param_type = "DesignFitProblem")] problem: JsValue,
    #[wasm_bindgen(unchecked_optional_param_type = "(p: FitProgress) => boolean")]
    on_progress: Option<Function>,
) -> Result<JsValue, JsError> {
    let m = kept_measurement(mapping, window)?;
    let problem: DesignFitProblem = from_js(problem, "design fit")?;
    let mut progress = JsProgress::new(on_progress);
    let report = crate::frame::fit_design(&problem, &m, |p| progress.report(p));
    progress.finish()?;
    to_js(&report.map_err(js_error)?)
}

/// The pneumatic motor's parameter specs (`{key, symbol, name, quantity, default, min, max,
/// description, kind, assumed}`, internal daN–cm–s units): the fit's default starts and bounds.
/// The panel's `catalogue().lpm.params` carries the same list.
#[wasm_bindgen(js_name = lpmParameters, unchecked_return_type = "ParamSpec[]")]
pub fn lpm_parameters() -> Result<JsValue, JsError> {
    to_js(&pneumatic::PARAMS)
}
