//! Control loops: the loop description of `servodyn loop` ([`LoopRequest`]: plant, damper,
//! control law, placement, open/closed structure, sensor) realised as state-space descriptions
//! that every other binding accepts; the loss-flow correction.

use serde_json::{json, Value};
use wasm_bindgen::prelude::*;

use super::records::to_js;
use super::{from_js, js_error};
use crate::control::loss_flow::LossFlowRequest;
use crate::control::request::LoopRequest;
use crate::lti::StateSpace;

/// A state space as the description `{ss: {a, b, c, d, delay}}`.
fn ss_description(sys: &StateSpace) -> Value {
    let rows: Vec<Vec<f64>> = sys
        .a
        .row_iter()
        .map(|r| r.iter().copied().collect())
        .collect();
    json!({"ss": {
        "a": rows,
        "b": sys.b.as_slice(),
        "c": sys.c.iter().copied().collect::<Vec<f64>>(),
        "d": sys.d,
        "delay": sys.delay,
    }})
}

/// The loop of a request as descriptions: `reference` (z/r, the command-to-displacement
/// channel with the law, corrections and structure) and `loop` (L = C_y·H·P, for Nyquist and
/// margins). Errors are the core's (a law parameter out of range names `law.key`).
#[wasm_bindgen(js_name = loopSystems, unchecked_return_type = "LoopSystems")]
pub fn loop_systems(
    #[wasm_bindgen(unchecked_param_type = "LoopRequest")] request: JsValue,
) -> Result<JsValue, JsError> {
    let request: LoopRequest = from_js(request, "loop request")?;
    let sys = request.systems().map_err(js_error)?;
    to_js(&json!({
        "reference": ss_description(&sys.reference),
        "loop": ss_description(&sys.loop_tf),
    }))
}

/// The loss-flow-gradient correction (`{model, gradient: "a_m" | "b_m", field, samples?}`): the
/// gradient's present value and poles, the ranges with every pole in the precision field, and
/// the in-field value nearest the present one (`after`, `null` when out of reach).
#[wasm_bindgen(js_name = lossFlow, unchecked_return_type = "LossFlowCorrection")]
pub fn loss_flow(
    #[wasm_bindgen(unchecked_param_type = "LossFlowRequest")] request: JsValue,
) -> Result<JsValue, JsError> {
    let request: LossFlowRequest = from_js(request, "loss-flow request")?;
    to_js(&request.run().map_err(js_error)?)
}
