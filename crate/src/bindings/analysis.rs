//! The analysis engine: dynamic figures, sweeps, influence tables and root loci, taking the
//! same JSON documents as the CLI (`servodyn figures | sweep | influence | locus`, see
//! [`crate::analysis::requests`]), and the motion of a linear design under a command signal.

use wasm_bindgen::prelude::*;

#[cfg(feature = "lab")]
use super::arrays::MotionArrays;
use super::from_js;
use super::js_error;
use super::records::to_js;
use super::system::described;
#[cfg(feature = "lab")]
use crate::analysis::figures::{figures as design_figures, FigureDefinitions};
#[cfg(feature = "lab")]
use crate::analysis::motion::{commanded_motion, motion_grid};
use crate::analysis::requests::{InfluenceRequest, LocusRequest, SweepRequest};
use crate::description::TfSpec;
#[cfg(feature = "lab")]
use crate::models::input::InputSignal;

/// Every dynamic figure of the design (input → displacement): t_r, a_max, ν_r, ν_c, ζ, ω_n,
/// margins, the per-characteristic figures, stability, each figure either
/// `{status: "defined", value}` or `{status: "undefined", reason}`, plus the definitions used
/// (`definitions` overrides [`FigureDefinitions::default`] field by field).
#[cfg(feature = "lab")]
#[wasm_bindgen(js_name = figures, unchecked_return_type = "Figures")]
pub fn figures(
    #[wasm_bindgen(unchecked_param_type = "Description")] description: JsValue,
    #[wasm_bindgen(unchecked_optional_param_type = "FigureDefinitions")] definitions: Option<
        JsValue,
    >,
) -> Result<JsValue, JsError> {
    let (_, sys) = described(description)?;
    let defs: FigureDefinitions = match definitions {
        Some(d) if !d.is_undefined() && !d.is_null() => from_js(d, "figure definitions")?,
        _ => FigureDefinitions::default(),
    };
    to_js(&design_figures(&sys, &defs).map_err(js_error)?)
}

/// A one-parameter family (`{system, parameter, values, definitions?, time_samples?,
/// frequency_samples?}`): per member the value, the displacement/velocity/acceleration step
/// responses on a shared grid, the frequency response on shared frequencies, poles and figures.
#[wasm_bindgen(js_name = sweep, unchecked_return_type = "SweepResult")]
pub fn sweep(
    #[wasm_bindgen(unchecked_param_type = "SweepRequest")] request: JsValue,
) -> Result<JsValue, JsError> {
    let request: SweepRequest = from_js(request, "sweep request")?;
    to_js(&request.run().map_err(js_error)?)
}

/// The influence-coefficient table (`{system, sweeps, figures?, definitions?}` or
/// `{preset: "table1"}`) with row and column maxima and the plain-language reading.
#[wasm_bindgen(js_name = influence, unchecked_return_type = "InfluenceTable")]
pub fn influence(
    #[wasm_bindgen(unchecked_param_type = "InfluenceRequest")] request: JsValue,
) -> Result<JsValue, JsError> {
    let request: InfluenceRequest = from_js(request, "influence request")?;
    to_js(&request.run().map_err(js_error)?)
}

/// A root locus against the loop gain (`{system, gains}`) or a parameter (`{system, parameter,
/// values, field?}`), with the precision-field intervals of a parametric locus.
#[wasm_bindgen(js_name = locus, unchecked_return_type = "LocusResult")]
pub fn locus(
    #[wasm_bindgen(unchecked_param_type = "LocusRequest")] request: JsValue,
) -> Result<JsValue, JsError> {
    let request: LocusRequest = from_js(request, "locus request")?;
    to_js(&request.run().map_err(js_error)?)
}

/// Response of a linear design (input → displacement) to a command `signal`, from rest:
/// `{t, displacement, velocity?, acceleration?}` (`Float64Array`s; a derivative that would be
/// improper is `null`), computed by [`commanded_motion`] on the description's grid (`t_end`
/// with `n` or `dt`) or else on the core's [`motion_grid`].
#[cfg(feature = "lab")]
#[wasm_bindgen(js_name = motion, unchecked_return_type = "MotionArrays")]
pub fn motion(
    #[wasm_bindgen(unchecked_param_type = "Description")] description: JsValue,
    #[wasm_bindgen(unchecked_param_type = "InputSignal")] signal: JsValue,
) -> Result<JsValue, JsError> {
    let (description, sys) = described(description)?;
    let signal: InputSignal = from_js(signal, "input signal")?;
    let grid = match description.t_end {
        Some(_) => description.time_grid(&sys),
        None => motion_grid(&sys, &signal, None),
    }
    .map_err(js_error)?;
    to_js(&MotionArrays::from(
        &commanded_motion(&sys, &signal, grid).map_err(js_error)?,
    ))
}

/// The design's transfer function `{num, den, delay}` (coefficients highest power first, delay
/// in s), converted from its state-space realisation, for typesetting the result of a chain.
#[wasm_bindgen(js_name = transferFunction, unchecked_return_type = "TfSpec")]
pub fn transfer_function(
    #[wasm_bindgen(unchecked_param_type = "Description")] description: JsValue,
) -> Result<JsValue, JsError> {
    let (_, sys) = described(description)?;
    let tf = sys.to_transfer_function().map_err(js_error)?;
    to_js(&TfSpec {
        num: tf.num().coeffs().to_vec(),
        den: tf.den().coeffs().to_vec(),
        delay: tf.delay(),
    })
}
