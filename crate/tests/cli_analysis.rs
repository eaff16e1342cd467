//! The `servodyn sweep | influence | locus` subcommands end to end (the built binary).

mod support;

use support::servodyn;

use serde_json::Value;

#[test]
fn influence_preset_prints_the_table() {
    let (code, out, _) = servodyn(&["influence"], r#"{"preset": "table1"}"#);
    assert_eq!(code, 0);
    let v: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["symbols"][3], "ν_c");
    // ν_c of z/Q is ω_n = √((A² + a_m·b_m)/(c·m)) exactly, so C(A: 60 → 80) follows in closed
    // form (a_m·b_m = 0.585); the refined crossover is accurate to ~1e-9 relative.
    let nu = |a: f64| (a * a + 0.45 * 1.3f64).sqrt();
    let expected = (1.0 - nu(80.0) / nu(60.0)) / (1.0 - 80.0 / 60.0);
    let c = v["rows"][0]["overall"][3]["c"].as_f64().unwrap();
    assert!((c - expected).abs() < 1e-7, "{c} vs {expected}");
}

#[test]
fn sweep_of_a_block_parameter_and_of_a_tf_coefficient() {
    let req = r#"{"system": {"blocks": {"block": {"kind": "pt1", "params": {"T": 1}}}},
                  "parameter": "b0.T", "values": {"kind": "log", "from": 0.1, "to": 10, "n": 3}}"#;
    let (code, out, err) = servodyn(&["sweep"], req);
    assert_eq!(code, 0, "{err}");
    let v: Value = serde_json::from_str(&out).unwrap();
    let members = v["members"].as_array().unwrap();
    assert_eq!(members.len(), 3);
    // The PT1 pole is −1/T.
    let pole = members[2]["poles"][0][0].as_f64().unwrap();
    assert!((pole + 0.1).abs() < 1e-12, "{pole}");
    let req = r#"{"system": {"tf": {"num": [1], "den": [1, 1]}}, "parameter": "den[1]",
                  "values": {"kind": "list", "values": [2, 4]}}"#;
    let (code, out, _) = servodyn(&["sweep"], req);
    assert_eq!(code, 0);
    let v: Value = serde_json::from_str(&out).unwrap();
    assert!((v["members"][1]["poles"][0][0].as_f64().unwrap() + 4.0).abs() < 1e-12);
}

#[test]
fn locus_with_precision_field() {
    let req = r#"{"system": {"tf": {"num": [4], "den": [1, 2, 4]}}, "parameter": "den[1]",
                  "values": {"kind": "linear", "from": 0.5, "to": 6, "n": 12},
                  "field": {"zeta_min": 0.5}}"#;
    let (code, out, err) = servodyn(&["locus"], req);
    assert_eq!(code, 0, "{err}");
    let v: Value = serde_json::from_str(&out).unwrap();
    // ζ = den[1]/4 ≥ 0.5 ⇔ den[1] ≥ 2 (bisection-refined).
    let from = v["intervals"][0]["from"].as_f64().unwrap();
    assert!((from - 2.0).abs() < 1e-9, "{from}");
}

#[test]
fn bad_requests_fail_with_one_line_naming_the_problem() {
    let (code, _, err) = servodyn(
        &["sweep"],
        r#"{"system": {"model": "lpm"}, "parameter": "A", "values": {"kind": "list", "values": [10]}}"#,
    );
    assert_ne!(code, 0);
    assert!(err.contains("lpm.A") && err.contains("[50, 80]"), "{err}");
    assert_eq!(err.trim().lines().count(), 1);
    let (code, _, err) = servodyn(&["influence"], r#"{"preset": "table2"}"#);
    assert_ne!(code, 0);
    assert!(err.contains("table2"), "{err}");
    let (code, _, err) = servodyn(&["locus"], "{not json");
    assert_ne!(code, 0);
    assert!(err.contains("invalid locus request"), "{err}");
}
