//! One frame of the instrument from the browser: the `servodyn frame` request in, the core's
//! [`Frame`] out, its samples as `Float64Array`s and its small records through serde.

use js_sys::{Object, Reflect};
use wasm_bindgen::prelude::*;

use super::arrays::{
    present_arrays, FrequencyResponseArrays, NyquistResponseArrays, Refill, Samples,
};
use super::to_js;
use super::{from_js, js_error, with_key};
use crate::frame::{Frame, FrameRequest, TimeView};

/// Everything one frame draws (see [`crate::frame`]): `{units, time, bode, nyquist, roots,
/// figures, stability, deferred}`, a view not asked for (or deferred) as `null`. One parse and
/// one model build per call; errors are the core's one line naming the field. `into`, an
/// earlier frame the caller no longer reads (a slider's frame before last), has its sample
/// arrays rewritten where they fit instead of new ones allocated ([`Refill`]).
#[wasm_bindgen(js_name = frame, unchecked_return_type = "Frame")]
pub fn frame(
    #[wasm_bindgen(unchecked_param_type = "FrameRequest")] request: JsValue,
    #[wasm_bindgen(unchecked_optional_param_type = "Frame | null")] into: Option<JsValue>,
) -> Result<JsValue, JsError> {
    let request: FrameRequest = from_js(request, "frame request")?;
    frame_js(
        request.run().map_err(js_error)?,
        &into.map_or_else(Refill::none, Refill::of),
    )
}

fn set(object: &Object, name: &'static str, value: JsValue) -> Result<(), JsError> {
    with_key(name, |name| Reflect::set(object, name, &value))
        .map(|_| ())
        .map_err(|_| JsError::new("could not build the frame object"))
}

fn time_js(t: &TimeView, refill: &Refill) -> Result<JsValue, JsError> {
    let object = present_arrays(
        &[
            ("t", Some(&t.t)),
            ("displacement", Some(&t.displacement)),
            ("velocity", t.velocity.as_deref()),
            ("acceleration", t.acceleration.as_deref()),
            ("pressure", t.pressure.as_deref()),
        ],
        refill,
    )?;
    let object: &Object = object.unchecked_ref();
    set(object, "source", to_js(&t.source)?)?;
    set(object, "t_end", JsValue::from_f64(t.t_end))?;
    set(object, "dt", JsValue::from_f64(t.dt))?;
    Ok(object.into())
}

fn frame_js(f: Frame, refill: &Refill) -> Result<JsValue, JsError> {
    let object = Object::new();
    let or_null = |v: Option<Result<JsValue, JsError>>| v.unwrap_or(Ok(JsValue::NULL));
    set(&object, "units", to_js(&f.units)?)?;
    set(
        &object,
        "time",
        or_null(f.time.as_ref().map(|t| time_js(t, &refill.at("time"))))?,
    )?;
    set(
        &object,
        "bode",
        or_null(
            f.bode
                .as_ref()
                .map(|r| to_js(&FrequencyResponseArrays::refilled(r, &refill.at("bode")))),
        )?,
    )?;
    let nyquist = f.nyquist.as_ref().map(|n| {
        let refill = refill.at("nyquist");
        let object = Object::new();
        set(&object, "of", to_js(&n.of)?)?;
        set(
            &object,
            "w",
            Samples::refilled(&refill, "w", &n.w).into_js(),
        )?;
        set(
            &object,
            "response",
            to_js(&NyquistResponseArrays::refilled(
                &n.response,
                &refill.at("response"),
            ))?,
        )?;
        Ok(object.into())
    });
    set(&object, "bode_marks", to_js(&f.bode_marks)?)?;
    set(&object, "nyquist", or_null(nyquist)?)?;
    set(&object, "roots", to_js(&f.roots)?)?;
    set(&object, "figures", to_js(&f.figures)?)?;
    set(&object, "stability", to_js(&f.stability)?)?;
    set(&object, "deferred", to_js(&f.deferred)?)?;
    Ok(object.into())
}
