//! The attainability check on a loop whose answer is known in closed form:
//! 5/(s(s + 1)(s + 5)) under K_P is stable iff K_P < 6 (Routh: 6·5 > 5·K_P), and
//! its complex pair keeps ζ ≥ 0.5 only for K_P up to about 0.7 (roots of s³ + 6s² + 5s + 5K_P).

use serde_json::{json, Value};
use servodyn::control::request::LoopRequest;
use servodyn::exercise::{attainability, evaluate, Exercise, Verdict};

fn exercise(k_start: f64, range: [f64; 2], goals: Value) -> Exercise {
    Exercise::from_json(
        &json!({
            "version": 1, "id": "locus", "title": "gain", "statement": "choose K_P",
            "design": {"plant": {"blocks": {"series": [
                          {"block": {"kind": "it1", "params": {"K_I": 1, "T": 1}}},
                          {"block": {"kind": "pt1", "params": {"K": 1, "T": 0.2}}}]}},
                       "controller": {"law": "p", "params": {"K_P": k_start}}},
            "parameters": [{"key": "controller.K_P", "lower": range[0], "upper": range[1]}],
            "t_end": 30, "n": 3001,
            "goals": goals,
        })
        .to_string(),
    )
    .unwrap_or_else(|e| panic!("{e}"))
}

fn stable() -> Value {
    json!([{"figure": {"kind": "stability"}}])
}

#[test]
fn an_unstable_start_is_attainable_below_the_routh_limit() {
    let ex = exercise(8.0, [0.1, 10.0], stable());
    let report = attainability(&ex).unwrap();
    assert_eq!(report.verdict, Verdict::Attainable);
    assert!(!report.start.solved, "K_P = 8 > 6 is unstable");
    let best = report.best.unwrap();
    assert_eq!(best.keys, ["controller.K_P"]);
    assert!(best.x[0] < 6.0 && best.checklist.solved, "{:?}", best.x);
    // The design found is admitted and meets the goals when the student enters it.
    let found: LoopRequest = serde_json::from_value(json!({
        "plant": {"blocks": {"series": [
            {"block": {"kind": "it1", "params": {"K_I": 1, "T": 1}}},
            {"block": {"kind": "pt1", "params": {"K": 1, "T": 0.2}}}]}},
        "controller": {"law": "p", "params": {"K_P": best.x[0]}}}))
    .unwrap();
    assert!(evaluate(&ex, &found).unwrap().solved);
}

#[test]
fn a_range_above_the_limit_is_not_attainable_and_says_how_close_it_came() {
    let ex = exercise(8.0, [6.5, 10.0], stable());
    let report = attainability(&ex).unwrap();
    assert_eq!(report.verdict, Verdict::NotAttainable);
    let best = report.best.unwrap();
    // The least unstable gain is the range's lower end; its largest Re p is still > 0.
    assert!((best.x[0] - 6.5).abs() < 1e-3, "{:?}", best.x);
    assert!(best.checklist.goals[0].value.unwrap() > 0.0);
    assert!(best.violation > 0.0);
}

#[test]
fn a_start_that_meets_the_goals_is_reported_as_already_met() {
    let ex = exercise(0.3, [0.1, 10.0], stable());
    let report = attainability(&ex).unwrap();
    assert_eq!(report.verdict, Verdict::AlreadyMet);
    assert!(report.start.solved && report.attempts.is_empty());
}

#[test]
fn a_window_between_two_goals_is_found() {
    // ζ ≥ 0.5 needs a small gain, a 10–90 % rise time ≤ 2.3 s a large one: only a narrow
    // window of K_P meets both.
    let goals = json!([
        {"figure": {"kind": "field", "field": {"zeta_min": 0.5}}},
        {"figure": {"kind": "loop", "key": "rise_time"}, "bound": {"max": 2.3}},
    ]);
    let report = attainability(&exercise(0.2, [0.05, 5.0], goals.clone())).unwrap();
    assert_eq!(report.verdict, Verdict::Attainable);
    let k = report.best.unwrap().x[0];
    assert!(k > 0.5 && k < 0.75, "K_P = {k}");
    // Narrow the range to gains past the window: not attainable.
    let report = attainability(&exercise(1.0, [0.8, 5.0], goals)).unwrap();
    assert_eq!(report.verdict, Verdict::NotAttainable);
}
