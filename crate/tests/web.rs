//! Browser tests of the exported WebAssembly API (`wasm-pack test --headless --chrome crate
//! --test web`). Every exported function is called as JavaScript would call it, with systems
//! given as JS objects, and its numbers are checked against closed forms.
#![cfg(target_arch = "wasm32")]

use js_sys::{Array, Float64Array, Reflect, JSON};
use servodyn::bindings;
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

/// Tolerance for closed forms evaluated by exact discretisation or exact `G(jω)`: a few ulps of
/// the matrix exponential and complex arithmetic, far below any modelling effect.
const EXACT: f64 = 1e-10;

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

fn number(object: &JsValue, name: &str) -> Option<f64> {
    field(object, name).as_f64()
}

/// The `[re, im]` pairs of a `Complex[]` result.
fn complex_list(value: &JsValue) -> Vec<(f64, f64)> {
    Array::from(value)
        .iter()
        .map(|pair| {
            let pair = Array::from(&pair);
            (pair.get(0).as_f64().unwrap(), pair.get(1).as_f64().unwrap())
        })
        .collect()
}

/// The JS `Error` a failing call returns, and its message.
fn error_message(result: Result<JsValue, wasm_bindgen::JsError>) -> String {
    let err = JsValue::from(result.expect_err("the call must fail"));
    let err = err.dyn_into::<js_sys::Error>().expect("a JS Error");
    String::from(err.message())
}

fn close(got: f64, want: f64, tol: f64, what: &str) {
    assert!(
        (got - want).abs() <= tol,
        "{what}: got {got}, want {want} (±{tol})"
    );
}

const PT1: &str = r#"{"tf": {"num": [1], "den": [2, 1]}}"#; // 1/(2s + 1), T = 2 s

#[wasm_bindgen_test]
fn step_of_a_first_order_lag_reaches_1_minus_1_over_e_at_its_time_constant() {
    let r = bindings::step(js(PT1), Some(10.0), Some(1001)).unwrap();
    let (t, y) = (samples(&r, "t"), samples(&r, "y"));
    assert_eq!(t.len(), 1001);
    close(t[200], 2.0, EXACT, "t[200]");
    close(y[200], 1.0 - (-1f64).exp(), EXACT, "y(T)");
    close(y[0], 0.0, EXACT, "y(0)");
}

#[wasm_bindgen_test]
fn step_with_dead_time_is_shifted_exactly() {
    let sys = js(r#"{"tf": {"num": [1], "den": [2, 1], "delay": 0.5}}"#);
    let r = bindings::step(sys, Some(10.0), Some(1001)).unwrap();
    let y = samples(&r, "y");
    close(y[50], 0.0, EXACT, "y(Tt)");
    close(y[250], 1.0 - (-1f64).exp(), EXACT, "y(Tt + T)");
}

#[wasm_bindgen_test]
fn automatic_grid_is_used_when_no_grid_is_given() {
    let r = bindings::step(js(PT1), None, None).unwrap();
    let (t, y) = (samples(&r, "t"), samples(&r, "y"));
    assert!(t.len() >= 500, "{} samples", t.len());
    // The automatic horizon is 7 time constants: the response is within e^-7 of 1.
    close(*y.last().unwrap(), 1.0, 1.0e-3, "y(t_end)");
}

#[wasm_bindgen_test]
fn impulse_of_a_first_order_lag_is_a_decaying_exponential() {
    let r = bindings::impulse(js(PT1), Some(10.0), Some(1001)).unwrap();
    let y = samples(&r, "y");
    close(y[0], 0.5, EXACT, "g(0) = 1/T");
    close(y[200], 0.5 * (-1f64).exp(), EXACT, "g(T)");
}

#[wasm_bindgen_test]
fn bode_of_a_first_order_lag_is_minus_3_db_and_minus_45_degrees_at_the_corner() {
    let w = Float64Array::from(&[0.5][..]).to_vec();
    let r = bindings::bode(js(PT1), Some(w)).unwrap();
    close(
        samples(&r, "mag_db")[0],
        -10.0 * 2f64.log10(),
        EXACT,
        "|G| dB",
    );
    close(samples(&r, "mag")[0], 0.5f64.sqrt(), EXACT, "|G|");
    close(samples(&r, "phase_deg")[0], -45.0, EXACT, "∠G");
}

#[wasm_bindgen_test]
fn bode_includes_the_dead_time_phase_and_has_automatic_frequencies() {
    let sys = js(r#"{"tf": {"num": [1], "den": [2, 1], "delay": 0.5}}"#);
    let r = bindings::bode(sys.clone(), Some(vec![0.5])).unwrap();
    close(
        samples(&r, "phase_deg")[0],
        -45.0 - (0.25f64).to_degrees(),
        EXACT,
        "∠G with e^(-0.5 s) at 0.5 rad/s",
    );
    let auto = bindings::bode(sys, None).unwrap();
    let w = samples(&auto, "w");
    assert_eq!(w.len(), 1000);
    assert!(w.windows(2).all(|p| p[1] > p[0]), "ascending frequencies");
}

#[wasm_bindgen_test]
fn nyquist_of_a_first_order_lag_at_the_corner_is_half_minus_half_j() {
    let r = bindings::nyquist(js(PT1), Some(vec![0.5])).unwrap();
    close(samples(&r, "re")[0], 0.5, EXACT, "Re G");
    close(samples(&r, "im")[0], -0.5, EXACT, "Im G");
    close(samples(&r, "s_im")[0], 0.5, EXACT, "contour on the axis");
}

#[wasm_bindgen_test]
fn step_info_of_a_first_order_lag() {
    let info = bindings::step_info(js(PT1), Some(20.0), Some(20001), None).unwrap();
    let dt = 20.0 / 20000.0; // metrics are sample times of the grid (python-control)
    close(number(&info, "steady_state").unwrap(), 1.0, EXACT, "y∞");
    close(number(&info, "overshoot").unwrap(), 0.0, EXACT, "overshoot");
    close(
        number(&info, "rise_time").unwrap(),
        2.0 * 9f64.ln(),
        2.0 * dt,
        "rise = T ln 9",
    );
    close(
        number(&info, "settling_time").unwrap(),
        2.0 * 50f64.ln(),
        2.0 * dt,
        "settle = T ln 50",
    );
}

#[wasm_bindgen_test]
fn step_info_thresholds_are_configurable() {
    let thresholds = js(r#"{"settling": 0.05, "rise_low": 0.1, "rise_high": 0.9}"#);
    let info = bindings::step_info(js(PT1), Some(20.0), Some(20001), Some(thresholds)).unwrap();
    close(
        number(&info, "settling_time").unwrap(),
        2.0 * 20f64.ln(),
        2e-3,
        "5 % settle = T ln 20",
    );
}

#[wasm_bindgen_test]
fn step_info_of_an_integrator_is_null() {
    let info = bindings::step_info(
        js(r#"{"tf": {"num": [1], "den": [1, 0]}}"#),
        None,
        None,
        None,
    );
    assert!(info.unwrap().is_null());
}

#[wasm_bindgen_test]
fn margins_of_one_over_s_times_s_plus_1_squared() {
    // G = 1/(s(s+1)²): phase −180° at ω = 1 where |G| = 1/2, so GM = 2 (6.02 dB); the gain
    // crossover solves ω(1 + ω²) = 1.
    let m = bindings::margins(js(r#"{"tf": {"num": [1], "den": [1, 2, 1, 0]}}"#)).unwrap();
    let tol = 1e-9; // bisection refined to 1e-13 relative width
    close(number(&m, "gain_margin").unwrap(), 2.0, tol, "GM");
    close(
        number(&m, "gain_margin_db").unwrap(),
        20.0 * 2f64.log10(),
        tol,
        "GM dB",
    );
    close(number(&m, "phase_crossover").unwrap(), 1.0, tol, "ω180");
    let wc = 0.682_327_803_828_019_3; // real root of ω³ + ω − 1
    close(number(&m, "gain_crossover").unwrap(), wc, tol, "ωc");
    let pm = 90.0 - 2.0 * wc.atan().to_degrees();
    close(number(&m, "phase_margin").unwrap(), pm, tol, "PM");
    close(
        number(&m, "delay_margin").unwrap(),
        pm.to_radians() / wc,
        tol,
        "DM",
    );
    assert!(field(&m, "bandwidth").is_null(), "integrator: no bandwidth");
}

#[wasm_bindgen_test]
fn margins_of_a_stable_lag_have_no_crossing_and_a_bandwidth() {
    let m = bindings::margins(js(PT1)).unwrap();
    assert!(field(&m, "gain_margin").is_null());
    assert!(field(&m, "phase_margin").is_null());
    // python-control's level is exactly −3 dB (10^(−3/20)), not 1/√2: ω·T = √(10^0.3 − 1).
    let bw = (10f64.powf(0.3) - 1.0).sqrt() / 2.0;
    close(
        number(&m, "bandwidth").unwrap(),
        bw,
        1e-9,
        "−3 dB bandwidth",
    );
}

#[wasm_bindgen_test]
fn poles_and_zeros_of_a_transfer_function() {
    let sys = js(r#"{"tf": {"num": [1, 3], "den": [1, 3, 2]}}"#);
    let poles = complex_list(&bindings::poles(sys.clone()).unwrap());
    assert_eq!(poles.len(), 2);
    close(poles[0].0, -2.0, EXACT, "p0");
    close(poles[1].0, -1.0, EXACT, "p1");
    let zeros = complex_list(&bindings::zeros(sys).unwrap());
    assert_eq!(zeros.len(), 1);
    close(zeros[0].0, -3.0, 1e-9, "z0");
}

#[wasm_bindgen_test]
fn state_space_input_is_accepted() {
    let sys = js(r#"{"ss": {"a": [[0, 1], [-4, -0.4]], "b": [0, 1], "c": [1, 0], "d": 0}}"#);
    let poles = complex_list(&bindings::poles(sys).unwrap());
    let (re, im) = (-0.2, (4.0f64 - 0.04).sqrt());
    close(poles[0].0, re, EXACT, "Re p");
    close(poles[0].1.abs(), im, EXACT, "|Im p|");
    close(poles[0].1 + poles[1].1, 0.0, EXACT, "conjugate pair");
}

#[wasm_bindgen_test]
fn a_zero_denominator_is_a_js_error_with_the_core_message() {
    let msg = error_message(bindings::step(
        js(r#"{"tf": {"num": [1], "den": [0, 0]}}"#),
        None,
        None,
    ));
    assert!(msg.starts_with("den"), "{msg}");
    assert!(msg.contains("zero"), "{msg}");
}

#[wasm_bindgen_test]
fn bad_inputs_are_js_errors_naming_the_field() {
    let improper = error_message(bindings::poles(js(
        r#"{"tf": {"num": [1, 0, 0], "den": [1, 1]}}"#,
    )));
    assert!(improper.contains("improper"), "{improper}");
    let delay = error_message(bindings::bode(
        js(r#"{"tf": {"num": [1], "den": [1, 1], "delay": -1}}"#),
        None,
    ));
    assert!(
        delay.starts_with("delay") && delay.contains("range"),
        "{delay}"
    );
    let shape = error_message(bindings::margins(js(
        r#"{"ss": {"a": [[0, 1]], "b": [1], "c": [1]}}"#,
    )));
    assert!(shape.contains("A"), "{shape}");
    let unknown = error_message(bindings::zeros(js(r#"{"zpk": {}}"#)));
    assert!(unknown.starts_with("system"), "{unknown}");
    let grid = error_message(bindings::step(js(PT1), Some(5.0), None));
    assert!(grid.contains("tEnd"), "{grid}");
    let w = error_message(bindings::bode(js(PT1), Some(vec![1.0, 0.5])));
    assert!(w.contains("ascending"), "{w}");
    let nan = error_message(bindings::step(
        js(r#"{"tf": {"num": [1], "den": [1, 1]}}"#),
        Some(f64::NAN),
        Some(10),
    ));
    assert!(nan.contains("t_end"), "{nan}");
}
