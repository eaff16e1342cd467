//! Browser tests of the control bindings (`crate::bindings::control`), run by `wasm-pack test
//! --headless --chrome crate --test web_control`: each request goes in as the plain object
//! JavaScript passes, and its numbers are checked against closed forms.
#![cfg(target_arch = "wasm32")]

#[path = "support/web.rs"]
mod web;

use js_sys::{Function, JSON};
use servodyn::bindings::{control_laws, control_loop, optimize_design, tune_controller};
use wasm_bindgen::JsValue;
use wasm_bindgen_test::{wasm_bindgen_test, wasm_bindgen_test_configure};
use web::{field, js};

wasm_bindgen_test_configure!(run_in_browser);

/// K/(s(T·s + 1)) with K = 4, T = 1 under unity feedback is the PT2 with ζ = 0.25: overshoot
/// e^{−πζ/√(1−ζ²)} = 44.43 % (sampled peak on 20 001 samples: 1e-4).
#[wasm_bindgen_test]
fn control_loop_of_an_it1_is_the_exact_pt2() {
    let out = control_loop(js(
        r#"{"plant": {"blocks": {"block": {"kind": "it1", "params": {"K_I": 4, "T": 1}}}},
            "t_end": 30, "n": 20001}"#,
    ))
    .expect("loop");
    let metrics = field(&out, "metrics");
    let overshoot = field(&metrics, "overshoot").as_f64().expect("overshoot") / 100.0;
    let zeta: f64 = 0.25;
    let expected = (-std::f64::consts::PI * zeta / (1.0 - zeta * zeta).sqrt()).exp();
    assert!(
        (overshoot - expected).abs() < 1e-4,
        "{overshoot} vs {expected}"
    );
}

/// The tuned PID puts a gain crossover where it was asked (1e-6 relative).
#[wasm_bindgen_test]
fn tuned_pid_hits_the_crossover() {
    let controller = tune_controller(js(
        r#"{"plant": {"model": "lpm", "params": {"p": 6}}, "law": "pid",
            "crossover": 20, "phase_margin": 50}"#,
    ))
    .expect("tuning");
    let params = field(&controller, "params");
    let kp = field(&params, "K_P").as_f64().expect("K_P");
    assert!(kp.is_finite() && kp > 0.0, "K_P = {kp}");
    let request = format!(
        r#"{{"plant": {{"model": "lpm", "params": {{"p": 6}}}},
             "controller": {}, "structure": "open"}}"#,
        JSON::stringify(&controller)
            .expect("stringify")
            .as_string()
            .expect("text")
    );
    let out = control_loop(js(&request)).expect("open loop");
    // The resonant drive crosses |L| = 1 more than once: one crossing is the requested one.
    let crossings = js_sys::Array::from(&field(&field(&out, "margins"), "gain_crossings"));
    let nearest = crossings
        .iter()
        .map(|c| field(&c, "frequency").as_f64().expect("frequency"))
        .fold(f64::INFINITY, |best, w| {
            if (w - 20.0).abs() < (best - 20.0).abs() {
                w
            } else {
                best
            }
        });
    assert!((nearest - 20.0).abs() < 1e-6 * 20.0, "{nearest}");
}

/// Optimisation reports progress to JS and stops when the callback answers `true`.
#[wasm_bindgen_test]
fn optimisation_progress_can_cancel() {
    let request = js(r#"{"design": {"plant": {"blocks": {"block": {"kind": "pt2",
          "params": {"K": 1, "T": 1, "zeta": 0.5}}}},
          "controller": {"law": "pi", "params": {"K_P": 1, "K_I": 1}}},
        "parameters": [{"key": "controller.K_P", "lower": 0.1, "upper": 10, "start": 1},
                       {"key": "controller.K_I", "lower": 0.1, "upper": 10, "start": 1}],
        "objective": {"kind": "ise"}, "t_end": 20, "n": 2001}"#);
    let cancel_at_three = Function::new_with_args("p", "return p.iteration >= 3;");
    let out = optimize_design(request, Some(cancel_at_three)).expect("optimisation");
    assert_eq!(
        field(&out, "termination").as_string().as_deref(),
        Some("cancelled")
    );
    let laws = control_laws().expect("laws");
    assert!(js_sys::Array::from(&laws).length() >= 9);
}

/// A bad request names the field.
#[wasm_bindgen_test]
fn bad_sensor_is_named() {
    let err: JsValue = control_loop(js(
        r#"{"plant": {"model": "lpm"}, "sensor": {"K": 1, "T": -1}}"#,
    ))
    .expect_err("negative sensor lag")
    .into();
    let message = field(&err, "message").as_string().expect("message");
    assert!(message.contains("T"), "{message}");
}

/// The loop request's compensators reach the core: a bad forward lead is named by field.
#[wasm_bindgen_test]
fn bad_forward_compensator_is_named() {
    let err: JsValue = control_loop(js(r#"{"plant": {"model": "lpm"},
            "forward": {"block": {"kind": "lead", "params": {"T": -1}}}}"#))
    .expect_err("negative lead time constant")
    .into();
    let message = field(&err, "message").as_string().expect("message");
    assert!(message.contains("forward.b0.T"), "{message}");
}
