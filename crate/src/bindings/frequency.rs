//! Frequency responses: `bode` and `nyquist`, samples as `Float64Array`s.

use wasm_bindgen::prelude::*;

use super::arrays::FrequencyResponseArrays;
use super::arrays::NyquistResponseArrays;
use super::to_js;
use super::{js_error, system::described};
use crate::lti::frequency_response::frequency_response;
use crate::lti::nyquist::{nyquist_response, DEFAULT_INDENT_RADIUS};

/// Bode data at the description's frequencies (`w`, or `w_min`/`w_max`/`n_w`; automatic when
/// absent). Returns `{ w, mag, mag_db, phase_deg, re, im }` (`Float64Array`s; phase in degrees,
/// unwrapped, including the dead time).
#[wasm_bindgen(js_name = bode, unchecked_return_type = "FrequencyResponseArrays")]
pub fn bode(
    #[wasm_bindgen(unchecked_param_type = "Description")] description: JsValue,
) -> Result<JsValue, JsError> {
    let (description, sys) = described(description)?;
    let w = description.frequencies(&sys).map_err(js_error)?;
    let r = frequency_response(&sys, &w).map_err(js_error)?;
    to_js(&FrequencyResponseArrays::from(&r))
}

/// Nyquist data along `s = jω` (ω ≥ 0) at the description's frequencies, indented around
/// imaginary-axis poles with the core's default radius. Returns `{ s_re, s_im, re, im }`
/// (`Float64Array`s): the contour point `s` and `G(s)`, and `encirclements`, the net clockwise
/// encirclements of −1 ([`crate::lti::nyquist::NyquistResponse::encirclements`]).
#[wasm_bindgen(js_name = nyquist, unchecked_return_type = "NyquistResponseArrays")]
pub fn nyquist(
    #[wasm_bindgen(unchecked_param_type = "Description")] description: JsValue,
) -> Result<JsValue, JsError> {
    let (description, sys) = described(description)?;
    let w = description.frequencies(&sys).map_err(js_error)?;
    let r = nyquist_response(&sys, &w, DEFAULT_INDENT_RADIUS).map_err(js_error)?;
    to_js(&NyquistResponseArrays::from(&r))
}
