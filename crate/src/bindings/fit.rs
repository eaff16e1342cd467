//! Identification from the browser: the least-squares fit of a model's parameters to an
//! imported record ([`crate::identify`]) with progress and cancellation, the drive simulation
//! the record is compared with, and the pneumatic motor's parameter specs (default starts and
//! bounds). Tables, mappings and windows are read as in [`super::data`].

use js_sys::Function;
use serde::Deserialize;
use wasm_bindgen::prelude::*;

use super::data::measured;
use super::from_js;
use super::js_error;
use super::progress::JsProgress;
use super::records::to_js;
use super::time::arrays;
use crate::description::Description;
use crate::identify::{identify, FitInput, FitParameter, FitProblem, Target};
use crate::models::description::{Simulation, SimulationRequest};
use crate::models::pneumatic;
use crate::optimize::LeastSquaresOptions;

/// A fit problem ([`FitProblem`]) as JS gives it: the model, the parameters with start and
/// bounds, the input, the characteristics, the least-squares options.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FitProblemInput {
    system: Description,
    parameters: Vec<FitParameter>,
    input: FitInput,
    fit: Vec<Target>,
    #[serde(default)]
    options: LeastSquaresOptions,
}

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
    #[wasm_bindgen(unchecked_param_type = "TimeWindowInput")] window: JsValue,
    #[wasm_bindgen(unchecked_param_type = "FitProblemInput")] problem: JsValue,
    #[wasm_bindgen(unchecked_optional_param_type = "(p: FitProgress) => boolean")]
    on_progress: Option<Function>,
) -> Result<JsValue, JsError> {
    let m = measured(&table, mapping, window)?;
    let p: FitProblemInput = from_js(problem, "fit problem")?;
    let problem = FitProblem {
        system: p.system,
        parameters: p.parameters,
        input: p.input,
        fit: p.fit,
        options: p.options,
    };
    let mut progress = JsProgress::new(on_progress);
    let report = identify(&problem, &m, |p| progress.report(p));
    progress.finish()?;
    to_js(&report.map_err(js_error)?)
}

/// Simulate a drive from rest for comparison with a record (`{model: "lpm" | "lhmpd", params,
/// signal, t_end, dt}`, the CLI's `servodyn simulate` request; the LPM with its end stops, the
/// LHMPD nonlinear). Returns `{t, displacement, velocity, acceleration}` as `Float64Array`s (s,
/// cm, cm/s, cm/s²). The panel's `simulate` (branch `panel`) takes the same request and returns
/// these fields among others; once it is on main this function should go.
#[wasm_bindgen(js_name = simulateDrive, unchecked_return_type = "DriveTrajectories")]
pub fn simulate_drive(
    #[wasm_bindgen(unchecked_param_type = "DriveSimulationRequest")] request: JsValue,
) -> Result<JsValue, JsError> {
    let request: SimulationRequest = from_js(request, "simulation request")?;
    let (t, z, v, a) = match request.run().map_err(js_error)? {
        Simulation::Lpm(r) => (r.t, r.displacement, r.velocity, r.acceleration),
        Simulation::Lhmpd(r) => (r.t, r.displacement, r.velocity, r.acceleration),
    };
    arrays(&[
        ("t", &t),
        ("displacement", &z),
        ("velocity", &v),
        ("acceleration", &a),
    ])
}

/// The pneumatic motor's parameter specs (`{key, symbol, name, quantity, default, min, max,
/// description, kind, assumed}`, internal daN–cm–s units): the fit's default starts and bounds.
/// The panel's `catalogue().lpm.params` carries the same list.
#[wasm_bindgen(js_name = lpmParameters, unchecked_return_type = "DriveParamSpec[]")]
pub fn lpm_parameters() -> Result<JsValue, JsError> {
    to_js(&pneumatic::PARAMS)
}
