//! Helpers shared by the browser tests (`crate/tests/web*.rs`, wasm32 only): JSON in as the plain
//! objects JavaScript passes, fields, samples and error messages out. Each test file uses a subset.
#![allow(dead_code)]

use js_sys::{Float64Array, Reflect, JSON};
use wasm_bindgen::{JsCast, JsValue};

/// `json` as the plain object a page would pass.
pub fn js(json: &str) -> JsValue {
    JSON::parse(json).expect("test JSON is valid")
}

/// The field `name` of a result object.
pub fn field(object: &JsValue, name: &str) -> JsValue {
    Reflect::get(object, &JsValue::from_str(name)).expect("object has the field")
}

/// The bulk samples `name` of a result object (a `Float64Array`).
pub fn samples(object: &JsValue, name: &str) -> Vec<f64> {
    field(object, name)
        .dyn_into::<Float64Array>()
        .expect("bulk samples are a Float64Array")
        .to_vec()
}

/// The message of the JS `Error` a refused call throws.
pub fn message(err: wasm_bindgen::JsError) -> String {
    let err = JsValue::from(err).dyn_into::<js_sys::Error>();
    String::from(err.expect("a JS Error").message())
}

/// The message of the JS `Error` a call that must fail returns.
pub fn error_message(result: Result<JsValue, wasm_bindgen::JsError>) -> String {
    message(result.expect_err("the call must fail"))
}
