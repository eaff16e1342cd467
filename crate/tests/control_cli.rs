//! `servodyn loop | optimize | tune` end to end: JSON in on stdin, one JSON object out, or one
//! line naming the problem.

use serde_json::Value;

mod support;
use support::servodyn;

#[test]
fn loop_prints_responses_and_frequency_views() {
    let (code, out, err) = servodyn(
        &["loop"],
        r#"{"plant": {"model": "lpm", "params": {"p": 6}},
            "controller": {"law": "pid", "params": {"K_P": 300, "K_I": 200, "K_D": 10}},
            "placement": "feedback", "sensor": {"K": 1, "T": 0.005}, "n_w": 50}"#,
    );
    assert_eq!(code, 0, "{err}");
    let v: Value = serde_json::from_str(&out).unwrap();
    assert!(v["metrics"]["stable"].as_bool().unwrap());
    for key in ["loop", "sensitivity", "complementary", "reference"] {
        assert_eq!(
            v["frequency"][key]["w"].as_array().unwrap().len(),
            50,
            "{key}"
        );
    }
    assert!(v["disturbance"]["y"].is_array() && v["nyquist"]["re"].is_array());
    assert!(v["margins"]["phase_margin"].as_f64().is_some());
}

#[test]
fn optimize_and_tune_round_trip() {
    let (code, out, err) = servodyn(
        &["tune"],
        r#"{"plant": {"model": "lpm", "params": {"p": 6}}, "law": "pd2",
            "crossover": 30, "phase_margin": 45}"#,
    );
    assert_eq!(code, 0, "{err}");
    let tuned: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(tuned["law"], "pd2");
    let request = format!(
        r#"{{"design": {{"plant": {{"model": "lpm", "params": {{"p": 6}}}}, "controller": {tuned}}},
            "parameters": [{{"key": "controller.K_P", "lower": 100, "upper": 2000}}],
            "objective": {{"kind": "itae"}},
            "constraints": [{{"kind": "overshoot_max", "value": 5}}],
            "t_end": 3, "n": 1501}}"#
    );
    let (code, out, err) = servodyn(&["optimize"], &request);
    assert_eq!(code, 0, "{err}");
    let v: Value = serde_json::from_str(&out).unwrap();
    assert!(v["feasible"].as_bool().unwrap(), "{v}");
    assert!(v["history"].as_array().unwrap().len() > 1);
    assert!(v["before"]["study_figures"]["response_time"].is_object());
    assert!(v["after"]["metrics"]["itae"].as_f64() <= v["before"]["metrics"]["itae"].as_f64());
    let (code, _, err) = servodyn(&["optimize"], r#"{"design": {}}"#);
    assert_eq!(code, 1);
    assert!(
        err.starts_with("servodyn: invalid optimize request"),
        "{err}"
    );
}

#[test]
fn laws_compare_and_loss_flow() {
    let (code, out, err) = servodyn(&["laws"], "");
    assert_eq!(code, 0, "{err}");
    let laws: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(laws.as_array().unwrap().len(), 9);
    assert_eq!(laws[5]["law"], "pd2");
    let (code, out, err) = servodyn(
        &["compare"],
        r#"{"plant": {"model": "lpm", "params": {"p": 6}}, "t_end": 5, "n": 2001,
            "designs": [{"name": "P", "controller": {"law": "p", "params": {"K_P": 600}}},
                        {"name": "PD2", "controller": {"law": "pd2",
                          "params": {"K_P": 600, "K_D": 20, "K_DD": 0.2, "tau": 0.002}}}]}"#,
    );
    assert_eq!(code, 0, "{err}");
    let rows: Value = serde_json::from_str(&out).unwrap();
    assert!(rows[1]["overshoot_ratio"].as_f64().unwrap() < 0.5);
    let (code, out, err) = servodyn(
        &["loss-flow"],
        r#"{"model": {"model": "lhmpd"}, "gradient": "a_m", "field": {"zeta_min": 0.3},
            "samples": 50}"#,
    );
    assert_eq!(code, 0, "{err}");
    let v: Value = serde_json::from_str(&out).unwrap();
    assert!(!v["in_field_before"].as_bool().unwrap() && v["after"].as_f64().unwrap() > 20.0);
}
