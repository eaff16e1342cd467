//! Browser tests of the exercise binding (`crate::bindings::exercise`), run by `wasm-pack test
//! --headless --chrome crate --test web_exercise`: the shipped root-locus exercise is parsed from
//! its text, designs go in as the plain objects the panel passes. The closed form: the loop
//! 5/(s(s + 1)(s + 5)) under K_P keeps ζ ≥ 0.5 up to K_P ≈ 0.70 and rises 10–90 % in ≤ 2.3 s from
//! K_P ≈ 0.63 (crate/tests/exercise_goals.rs checks the figures against the cubic's roots).
#![cfg(target_arch = "wasm32")]

#[path = "support/web.rs"]
mod web;

use js_sys::Array;
use servodyn::bindings::{
    exercise_attainability, exercise_close, exercise_evaluate, exercise_open, exercise_summary,
    exercise_unlocked_hints,
};
use wasm_bindgen::JsValue;
use wasm_bindgen_test::{wasm_bindgen_test, wasm_bindgen_test_configure};
use web::{field, js, message};

wasm_bindgen_test_configure!(run_in_browser);

const ROOT_LOCUS: &str = include_str!("../../www/public/exercises/root-locus-gain.json");

fn design(k: f64) -> JsValue {
    let doc: serde_json::Value = serde_json::from_str(ROOT_LOCUS).unwrap();
    let mut d = doc["design"].clone();
    d["controller"]["params"]["K_P"] = serde_json::json!(k);
    js(&d.to_string())
}

#[wasm_bindgen_test]
fn the_checklist_turns_green_inside_the_window_and_refuses_outside_the_range() {
    let ex = exercise_open(ROOT_LOCUS.into()).unwrap();
    let start = exercise_evaluate(ex, design(0.2)).unwrap();
    assert_eq!(field(&start, "solved").as_bool(), Some(false));
    let goals = Array::from(&field(&start, "goals"));
    assert_eq!(goals.length(), 2);
    let rise = field(&goals.get(1), "value").as_f64().unwrap();
    assert!(rise > 2.3, "K_P = 0.2 is slow: {rise}");
    let inside = exercise_evaluate(ex, design(0.66)).unwrap();
    assert_eq!(field(&inside, "solved").as_bool(), Some(true));
    assert_eq!(field(&inside, "id").as_string().unwrap(), "root-locus-gain");
    let refused = message(exercise_evaluate(ex, design(9.0)).unwrap_err());
    assert_eq!(
        refused,
        "controller.K_P = 9 is outside the allowed range [0.05, 5]"
    );
    exercise_close(ex);
}

#[wasm_bindgen_test]
fn a_tampered_document_is_refused_with_one_line() {
    let tampered = ROOT_LOCUS.replace("\"version\": 1", "\"version\": 7");
    let refused = message(exercise_open(tampered.into()).unwrap_err());
    assert_eq!(refused, "version: expected 1, got 7");
    let not_text = message(exercise_open(JsValue::from(7)).unwrap_err());
    assert_eq!(
        not_text,
        "exercise: expected the document's JSON text (a string)"
    );
}

#[wasm_bindgen_test]
fn a_closed_or_unknown_exercise_is_an_ordinary_error() {
    let ex = exercise_open(ROOT_LOCUS.into()).unwrap();
    exercise_close(ex);
    exercise_close(ex); // twice: ignored
    for handle in [ex, 0, u32::MAX] {
        let stale = "no such exercise (it was closed or never opened)";
        assert!(message(exercise_summary(handle).unwrap_err()).contains(stale));
        assert!(message(exercise_evaluate(handle, design(0.66)).unwrap_err()).contains(stale));
        assert!(message(exercise_unlocked_hints(handle, 0, 0.0).unwrap_err()).contains(stale));
        assert!(message(exercise_attainability(handle, None).unwrap_err()).contains(stale));
    }
    // Handles are not reused: a new exercise has a new one and answers.
    let again = exercise_open(ROOT_LOCUS.into()).unwrap();
    assert_ne!(again, ex);
    let inside = exercise_evaluate(again, design(0.66)).unwrap();
    assert_eq!(field(&inside, "solved").as_bool(), Some(true));
    exercise_close(again);
}

#[wasm_bindgen_test]
fn summary_hints_and_attainability_cross_as_plain_objects() {
    let ex = exercise_open(ROOT_LOCUS.into()).unwrap();
    let summary = exercise_summary(ex).unwrap();
    let params = Array::from(&field(&summary, "parameters"));
    assert_eq!(field(&params.get(0), "upper").as_f64(), Some(5.0));
    let hints = |attempts| Array::from(&exercise_unlocked_hints(ex, attempts, 0.0).unwrap());
    assert_eq!(hints(0).length(), 0);
    assert_eq!(hints(2).length(), 1);
    let report = exercise_attainability(ex, None).unwrap();
    assert_eq!(field(&report, "verdict").as_string().unwrap(), "attainable");
    exercise_close(ex);
}
