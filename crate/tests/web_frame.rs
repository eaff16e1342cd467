//! Browser tests of `frame`, the instrument's one call per animation frame: the same numbers as
//! the per-analysis bindings it replaces (`loopSystems` + `bode`, `nyquist`, `poles`, `motion`),
//! samples as `Float64Array`s, heavy views deferred, errors as one line.
#![cfg(target_arch = "wasm32")]

use js_sys::{Array, Float64Array, Reflect, JSON};
use servodyn::bindings;
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

/// Same arithmetic on both paths: equal to round-off.
const SAME: f64 = 1e-12;

const PID_LOOP: &str = r#"{"plant": {"model": "lpm"}, "structure": "closed",
    "controller": {"law": "pid", "params": {"K_P": 2, "K_I": 1, "K_D": 0.1}}}"#;
const STEP: &str = r#"{"kind": "step", "base": 0, "amplitude": 50, "t_start": 0}"#;

fn js(json: &str) -> JsValue {
    JSON::parse(json).expect("test JSON is valid")
}

fn field(object: &JsValue, name: &str) -> JsValue {
    Reflect::get(object, &JsValue::from_str(name)).expect("object has the field")
}

fn samples(object: &JsValue, name: &str) -> Vec<f64> {
    field(object, name)
        .dyn_into::<Float64Array>()
        .expect("bulk samples are a Float64Array")
        .to_vec()
}

fn same(got: &[f64], want: &[f64], what: &str) {
    assert_eq!(got.len(), want.len(), "{what}: lengths");
    for (g, w) in got.iter().zip(want) {
        assert!(
            (g - w).abs() <= SAME * w.abs().max(1.0),
            "{what}: {g} vs {w}"
        );
    }
}

fn frame(extra: &str) -> JsValue {
    let text = format!(r#"{{"design": {PID_LOOP}, "command": {STEP}{extra}}}"#);
    bindings::frame(js(&text)).expect("the frame runs")
}

#[wasm_bindgen_test]
fn a_frame_equals_loop_systems_then_bode_nyquist_poles_and_motion() {
    let f = frame(r#", "interactive": true"#);
    let systems = bindings::loop_systems(js(PID_LOOP)).unwrap();
    // The per-call bindings at the frequencies the frame chose.
    let reference = field(&systems, "reference");
    Reflect::set(&reference, &"w".into(), &field(&field(&f, "bode"), "w")).unwrap();
    let bode = bindings::bode(reference.clone()).unwrap();
    same(
        &samples(&field(&f, "bode"), "mag_db"),
        &samples(&bode, "mag_db"),
        "|z/r|",
    );
    let fn_ = field(&f, "nyquist");
    let l = field(&systems, "loop");
    Reflect::set(&l, &"w".into(), &field(&fn_, "w")).unwrap();
    let nyquist = bindings::nyquist(l).unwrap();
    assert_eq!(field(&fn_, "of").as_string().unwrap(), "loop");
    same(
        &samples(&field(&fn_, "response"), "im"),
        &samples(&nyquist, "im"),
        "Im L",
    );
    let motion = bindings::motion(reference.clone(), js(STEP)).unwrap();
    let time = field(&f, "time");
    same(
        &samples(&time, "displacement"),
        &samples(&motion, "displacement"),
        "z",
    );
    same(
        &samples(&time, "acceleration"),
        &samples(&motion, "acceleration"),
        "z̈",
    );
    let poles = Array::from(&bindings::poles(reference).unwrap()).length();
    let roots = field(&f, "roots");
    assert_eq!(Array::from(&field(&roots, "poles")).length(), poles);
    assert_eq!(field(&roots, "zeta_min").as_f64(), Some(0.5));
    assert_eq!(field(&f, "stability").as_string().unwrap(), "stable");
    assert!(field(&f, "figures").is_null(), "figures are deferred");
    assert_eq!(
        Array::from(&field(&f, "deferred"))
            .get(0)
            .as_string()
            .unwrap(),
        "figures"
    );
}

#[wasm_bindgen_test]
fn the_deferred_figures_come_in_display_units_with_their_definitions() {
    let f = frame(r#", "views": ["figures"], "units": "si""#);
    assert!(field(&f, "time").is_null() && field(&f, "bode").is_null());
    let rows = Array::from(&field(&field(&f, "figures"), "rows"));
    let a_max = rows
        .iter()
        .find(|r| field(r, "symbol").as_string().as_deref() == Some("a_max"))
        .expect("an a_max row");
    assert_eq!(field(&a_max, "unit").as_string().unwrap(), "m/s²");
    assert!(field(&a_max, "definition")
        .as_string()
        .unwrap()
        .contains("step of 50"));
    assert_eq!(
        field(&field(&f, "units"), "length_factor").as_f64(),
        Some(0.01)
    );
}

#[wasm_bindgen_test]
fn a_bad_frame_is_a_js_error_naming_the_field() {
    let text = format!(
        r#"{{"design": {PID_LOOP}, "command": {{"kind": "pulse", "base": 0, "amplitude": 1, "t_start": 0, "width": -1}}}}"#
    );
    let err = JsValue::from(bindings::frame(js(&text)).expect_err("a negative width fails"));
    let message = String::from(err.dyn_into::<js_sys::Error>().unwrap().message());
    assert!(
        message.contains("input.width") && !message.contains('\n'),
        "{message}"
    );
}
