//! Time responses: `step` and `impulse`, samples as `Float64Array`s.

use wasm_bindgen::prelude::*;

use super::arrays::TimeResponseArrays;
use super::to_js;
use super::{js_error, system::described};
use crate::lti::time_grid::TimeGrid;
use crate::lti::time_response::impulse_response;
use crate::lti::time_response::{step_response, TimeResponse};
use crate::lti::StateSpace;

/// Unit-step response on the description's grid (`t_end` with `n` or `dt`; automatic when
/// absent). Returns `{ t, y }` (`Float64Array`s, t in s).
#[wasm_bindgen(js_name = step, unchecked_return_type = "TimeResponseArrays")]
pub fn step(
    #[wasm_bindgen(unchecked_param_type = "Description")] description: JsValue,
) -> Result<JsValue, JsError> {
    respond(description, step_response)
}

/// Unit-impulse response (the Dirac part of a feed-through left out), grid as for [`step`].
/// Returns `{ t, y }`.
#[wasm_bindgen(js_name = impulse, unchecked_return_type = "TimeResponseArrays")]
pub fn impulse(
    #[wasm_bindgen(unchecked_param_type = "Description")] description: JsValue,
) -> Result<JsValue, JsError> {
    respond(description, impulse_response)
}

fn respond(
    description: JsValue,
    response: fn(&StateSpace, TimeGrid) -> crate::Result<TimeResponse>,
) -> Result<JsValue, JsError> {
    let (description, sys) = described(description)?;
    let grid = description.time_grid(&sys).map_err(js_error)?;
    let r = response(&sys, grid).map_err(js_error)?;
    to_js(&TimeResponseArrays::from(&r))
}
