//! Time responses: `step` and `impulse`, samples as `Float64Array`s.

use js_sys::{Float64Array, Object, Reflect};
use wasm_bindgen::prelude::*;

use super::{js_error, system::state_space};
use crate::error::Error;
use crate::lti::time_grid::TimeGrid;
use crate::lti::time_response::{impulse_response, step_response, TimeResponse};
use crate::lti::StateSpace;

/// Unit-step response on `samples` points from 0 to `tEnd` (s), or on the core's automatic grid
/// when both are omitted. Returns `{ t, y }` (`Float64Array`s, t in s).
#[wasm_bindgen(js_name = step, unchecked_return_type = "TimeResponse")]
pub fn step(
    #[wasm_bindgen(unchecked_param_type = "LtiSystem")] system: JsValue,
    #[wasm_bindgen(js_name = tEnd)] t_end: Option<f64>,
    samples: Option<usize>,
) -> Result<JsValue, JsError> {
    respond(system, t_end, samples, step_response)
}

/// Unit-impulse response (the Dirac part of a feed-through left out), grid as for [`step`].
/// Returns `{ t, y }`.
#[wasm_bindgen(js_name = impulse, unchecked_return_type = "TimeResponse")]
pub fn impulse(
    #[wasm_bindgen(unchecked_param_type = "LtiSystem")] system: JsValue,
    #[wasm_bindgen(js_name = tEnd)] t_end: Option<f64>,
    samples: Option<usize>,
) -> Result<JsValue, JsError> {
    respond(system, t_end, samples, impulse_response)
}

fn respond(
    system: JsValue,
    t_end: Option<f64>,
    samples: Option<usize>,
    response: fn(&StateSpace, TimeGrid) -> crate::Result<TimeResponse>,
) -> Result<JsValue, JsError> {
    let sys = state_space(system)?;
    let grid = time_grid(&sys, t_end, samples).map_err(js_error)?;
    let r = response(&sys, grid).map_err(js_error)?;
    arrays(&[("t", &r.t), ("y", &r.y)])
}

/// The grid the caller asked for: both `tEnd` and `samples`, or neither (automatic).
pub(super) fn time_grid(
    sys: &StateSpace,
    t_end: Option<f64>,
    samples: Option<usize>,
) -> crate::Result<TimeGrid> {
    match (t_end, samples) {
        (None, None) => TimeGrid::auto(sys),
        (Some(t_end), Some(n)) => TimeGrid::from_end(t_end, n),
        _ => Err(Error::Invalid {
            what: "give both tEnd and samples, or neither for the automatic grid".into(),
        }),
    }
}

/// A plain JS object whose fields are `Float64Array` copies of the given slices.
pub(super) fn arrays(fields: &[(&str, &[f64])]) -> Result<JsValue, JsError> {
    let object = Object::new();
    for (name, values) in fields {
        Reflect::set(&object, &JsValue::from_str(name), &Float64Array::from(*values))
            .map_err(|_| JsError::new("could not build the result object"))?;
    }
    Ok(object.into())
}
