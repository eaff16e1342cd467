//! `servodyn analyze` end to end: the binary reads a description from stdin or a file and prints
//! one JSON report, or fails with one line naming the problem.

mod support;

use support::servodyn;

#[test]
fn analyze_prints_one_report() {
    let (code, out, _) = servodyn(
        &["analyze"],
        r#"{"tf": {"num": [1], "den": [1, 2, 1], "delay": 0.0}, "t_end": 10, "n": 101, "w": [0.1, 1, 10]}"#,
    );
    assert_eq!(code, 0);
    let r: serde_json::Value = serde_json::from_str(&out).unwrap();
    // 1/(s+1)²: double pole at −1 (1e-7: a double root is determined to ~√ε), DC gain 1, no
    // gain crossover (|G| ≤ 1), |G(j1)| = 1/2 → −6.0206 dB, phase −90°.
    for p in r["poles"].as_array().unwrap() {
        assert!((p[0].as_f64().unwrap() + 1.0).abs() < 1e-7 && p[1].as_f64().unwrap().abs() < 1e-7);
    }
    assert_eq!(r["zeros"].as_array().unwrap().len(), 0);
    assert_eq!(r["dcgain"].as_f64().unwrap(), 1.0);
    assert!(r["margins"]["phase_margin"].is_null());
    assert!(r["margins"]["gain_margin"].is_null());
    assert_eq!(r["step"]["t"].as_array().unwrap().len(), 101);
    let mag = r["bode"]["mag_db"][1].as_f64().unwrap();
    assert!((mag + 20.0 * 2f64.log10()).abs() < 1e-12);
    assert!((r["bode"]["phase_deg"][1].as_f64().unwrap() + 90.0).abs() < 1e-12);
    // Step of 1/(s+1)²: 1 − (1 + t)e^{−t} at t = 10 (the last sample).
    let y_end = r["step"]["y"][100].as_f64().unwrap();
    assert!((y_end - (1.0 - 11.0 * (-10f64).exp())).abs() < 1e-12);
    assert!(r["step_info"]["rise_time"].as_f64().unwrap() > 0.0);
}

#[test]
fn analyze_reads_a_file_and_reports_infinite_dc_gain() {
    let path = std::env::temp_dir().join(format!("servodyn-cli-{}.json", std::process::id()));
    std::fs::write(
        &path,
        r#"{"ss": {"a": [[0, 1], [0, -2]], "b": [0, 1], "c": [[1, 0]], "d": 0}}"#,
    )
    .unwrap();
    let (code, out, err) = servodyn(&["analyze", path.to_str().unwrap()], "");
    std::fs::remove_file(&path).ok();
    assert_eq!(code, 0, "{err}");
    let r: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert!(r["dcgain"].is_null());
    assert_eq!(r["dcgain_infinite"], true);
    assert!(r["step_info"].is_null());
    // 1/(s(s+2)): |G(jω)| = 1 where ω²(ω² + 4) = 1, so ω = √(√5 − 2); PM = 90° − atan(ω/2).
    let wc = (5f64.sqrt() - 2.0).sqrt();
    assert!((r["margins"]["gain_crossover"].as_f64().unwrap() - wc).abs() < 1e-10);
    let pm = 90.0 - (wc / 2.0).atan().to_degrees();
    assert!((r["margins"]["phase_margin"].as_f64().unwrap() - pm).abs() < 1e-8);
}

#[test]
fn bad_input_fails_with_one_line() {
    for (input, needle) in [
        (r#"{"tf": {"num": [1], "den": "x"}}"#, "line 1 column"),
        (r#"{"tf": {"num": [1], "den": [1, 1]"#, "EOF"),
        (r#"{"tf": {"num": [1, 2, 3], "den": [1, 1]}}"#, "improper"),
        (r#"{"tf": {"num": [1], "den": [0, 1]}}"#, "den[0]"),
        (r#"{"zpk": {}}"#, r#"unknown key "zpk""#),
        (r#"{"t_end": 1}"#, r#""tf", "ss", "blocks" or "model""#),
        (
            r#"{"ss": {"a": [[0, 1], [-2, -3]], "b": [0, 1], "c": [1, 0, 3]}}"#,
            "C",
        ),
        (
            r#"{"tf": {"num": [1], "den": [1, 1]}, "t_end": -1}"#,
            "t_end",
        ),
        (
            r#"{"tf": {"num": [1], "den": [1, 1]}, "t_ned": 5}"#,
            "unknown key \"t_ned\"",
        ),
    ] {
        let (code, out, err) = servodyn(&["analyze"], input);
        assert_ne!(code, 0, "{input}");
        assert!(out.is_empty());
        assert_eq!(err.trim_end().lines().count(), 1, "{err}");
        assert!(err.contains(needle), "{input}: {err}");
    }
    let (code, _, err) = servodyn(&["frobnicate"], "");
    assert_ne!(code, 0);
    assert!(err.contains("unknown command"));
}
