//! Control laws, loops, tuning, corrections and assisted optimisation from the browser: each
//! takes the same JSON request as its CLI command (`servodyn loop | tune | compare | loss-flow |
//! optimize | laws`, see [`crate::control`]) as a plain object and returns the core's record;
//! `loopSystems` gives a loop's channels as state-space descriptions every other binding accepts.
//! All in the full module only (feature `lab`): the page's controls call the tuning rule and the
//! loss-flow correction on it when asked (core.ts's `loadLabCore`).

#[cfg(feature = "lab")]
use js_sys::Function;
#[cfg(feature = "lab")]
use serde::de::DeserializeOwned;
use serde::Serialize;
use tsify::Tsify;
#[cfg(feature = "lab")]
use wasm_bindgen::prelude::*;

#[cfg(feature = "lab")]
use super::from_js;
#[cfg(feature = "lab")]
use super::js_error;
#[cfg(feature = "lab")]
use super::progress::JsProgress;
#[cfg(feature = "lab")]
use super::to_js;
#[cfg(feature = "lab")]
use crate::control::claims::ComparisonRequest;
#[cfg(feature = "lab")]
use crate::control::laws::law_catalogue;
#[cfg(feature = "lab")]
use crate::control::loss_flow::LossFlowRequest;
#[cfg(feature = "lab")]
use crate::control::optimise::OptimiseRequest;
#[cfg(feature = "lab")]
use crate::control::request::LoopRequest;
#[cfg(feature = "lab")]
use crate::control::tuning::TuningRequest;
use crate::description::{Scalar, SsSpec, Vector};
use crate::lti::StateSpace;

#[cfg(feature = "lab")]
/// Read a request `Req` (named `what` in errors), run it, return its record.
fn run<Req: DeserializeOwned, Out: Serialize>(
    request: JsValue,
    what: &str,
    run: impl Fn(&Req) -> crate::Result<Out>,
) -> Result<JsValue, JsError> {
    let request: Req = from_js(request, what)?;
    to_js(&run(&request).map_err(js_error)?)
}

#[cfg(feature = "lab")]
/// A loop (`servodyn loop`): plant, optional damper, controller and placement, open or closed,
/// optional sensor; returns metrics, reference/disturbance/command responses, margins, L/S/T.
#[wasm_bindgen(js_name = controlLoop, unchecked_return_type = "LoopResult")]
pub fn control_loop(
    #[wasm_bindgen(unchecked_param_type = "LoopRequest")] request: JsValue,
) -> Result<JsValue, JsError> {
    run(request, "loop request", LoopRequest::run)
}

#[cfg(feature = "lab")]
/// Loop-shaping PID/PD2 gains for a target crossover and phase margin (`servodyn tune`).
#[wasm_bindgen(js_name = tuneController, unchecked_return_type = "Controller")]
pub fn tune_controller(
    #[wasm_bindgen(unchecked_param_type = "TuningRequest")] request: JsValue,
) -> Result<JsValue, JsError> {
    run(request, "tuning request", TuningRequest::run)
}

#[cfg(feature = "lab")]
/// Designs compared in closed loop (`servodyn compare`): overshoot, decay ratio, bandwidth and
/// their ratios to the baseline.
#[wasm_bindgen(js_name = compareDesigns, unchecked_return_type = "ComparisonRow[]")]
pub fn compare_designs(
    #[wasm_bindgen(unchecked_param_type = "ComparisonRequest")] request: JsValue,
) -> Result<JsValue, JsError> {
    run(request, "comparison request", ComparisonRequest::run)
}

#[cfg(feature = "lab")]
/// The loss-flow-gradient correction (`servodyn loss-flow`): poles before, the gradient's
/// intervals inside the precision field, the proposed value and the poles after.
#[wasm_bindgen(js_name = lossFlow, unchecked_return_type = "LossFlowCorrection")]
pub fn loss_flow(
    #[wasm_bindgen(unchecked_param_type = "LossFlowRequest")] request: JsValue,
) -> Result<JsValue, JsError> {
    run(request, "loss-flow request", LossFlowRequest::run)
}

#[cfg(feature = "lab")]
/// The control laws with their parameter metadata (`servodyn laws`).
#[wasm_bindgen(js_name = controlLaws, unchecked_return_type = "LawInfo[]")]
pub fn control_laws() -> Result<JsValue, JsError> {
    to_js(&law_catalogue())
}

#[cfg(feature = "lab")]
/// Assisted optimisation (`servodyn optimize`): the best point, each constraint's status, the
/// history and the figures before and after. `onProgress` as for `fit`: called every iteration
/// with `{iteration, evaluations, best_x, best_value, size}`; returning `true` cancels (the best
/// point so far is returned, termination `"cancelled"`).
#[wasm_bindgen(js_name = optimizeDesign, unchecked_return_type = "OptimiseResult")]
pub fn optimize_design(
    #[wasm_bindgen(unchecked_param_type = "OptimiseRequest")] request: JsValue,
    #[wasm_bindgen(unchecked_optional_param_type = "(p: FitProgress) => boolean")]
    on_progress: Option<Function>,
) -> Result<JsValue, JsError> {
    let request: OptimiseRequest = from_js(request, "optimisation request")?;
    let mut progress = JsProgress::new(on_progress);
    let result = request.run_with_progress(|p| progress.report(p));
    progress.finish()?;
    to_js(&result.map_err(js_error)?)
}

/// A state space as the description `{ss: {a, b, c, d, delay}}`.
#[derive(Serialize, Tsify)]
// Built by `loopSystems` (full module only); its TypeScript is declared in both.
#[cfg_attr(not(feature = "lab"), allow(dead_code))]
pub struct SsDescription {
    /// The realisation.
    ss: SsSpec,
}

impl From<&StateSpace> for SsDescription {
    fn from(sys: &StateSpace) -> Self {
        let a = sys
            .a
            .row_iter()
            .map(|r| r.iter().copied().collect())
            .collect();
        SsDescription {
            ss: SsSpec {
                a,
                b: Vector::Flat(sys.b.iter().copied().collect()),
                c: Vector::Flat(sys.c.iter().copied().collect()),
                d: Scalar::Number(sys.d),
                delay: sys.delay,
            },
        }
    }
}

/// A loop realised as descriptions: `reference` (z/r) and `loop` (L = C_y·H·P).
#[derive(Serialize, Tsify)]
#[cfg_attr(not(feature = "lab"), allow(dead_code))]
pub struct LoopSystems {
    /// z/r with the law, corrections and structure.
    reference: SsDescription,
    /// The loop transfer function, for Nyquist and margins.
    #[serde(rename = "loop")]
    loop_tf: SsDescription,
}

/// The loop of a `servodyn loop` request realised as descriptions every other binding accepts
/// (the panel analyses them like any design): `reference` (z/r, with the law, corrections and
/// structure) and `loop` (L = C_y·H·P, for Nyquist and margins). Errors are the core's (a law
/// parameter out of range names `law.key`).
#[cfg(feature = "lab")]
#[wasm_bindgen(js_name = loopSystems, unchecked_return_type = "LoopSystems")]
pub fn loop_systems(
    #[wasm_bindgen(unchecked_param_type = "LoopRequest")] request: JsValue,
) -> Result<JsValue, JsError> {
    let request: LoopRequest = from_js(request, "loop request")?;
    let sys = request.systems().map_err(js_error)?;
    to_js(&LoopSystems {
        reference: (&sys.reference).into(),
        loop_tf: (&sys.loop_tf).into(),
    })
}
