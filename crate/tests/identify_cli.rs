//! `servodyn fit` end to end (the built binary): a request with `data.path`, the JSON report,
//! and one-line errors.

mod support;

use support::servodyn;

use serde_json::Value;

const REQUEST: &str = r#"{
  "system": {"model": "lpm", "params": {"F": 0}},
  "parameters": [{"key": "A", "start": 60, "lower": 50, "upper": 80},
                 {"key": "m", "start": 0.4, "lower": 0.1, "upper": 0.6}],
  "data": {"path": "www/public/examples/lpm_velocity_1kHz.txt",
           "mapping": {"time": {"sample_rate": 1000}, "velocity": "v"}},
  "input": {"signal": {"kind": "step", "base": 0, "amplitude": 40, "t_start": 0}},
  "fit": ["velocity"]
}"#;

#[test]
fn fit_reads_the_file_and_prints_the_report() {
    let (code, out, err) = servodyn(&["fit"], REQUEST);
    assert_eq!(code, 0, "{err}");
    let v: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["parameters"][0]["key"], "A");
    let a = v["parameters"][0]["value"].as_f64().unwrap();
    let m = v["parameters"][1]["value"].as_f64().unwrap();
    // The example was generated with A = 70, m = 0.2 (see www/public/examples/README.md).
    assert!(
        (a - 70.0).abs() < 0.7 && (m - 0.2).abs() < 0.002,
        "A = {a}, m = {m}"
    );
    assert!(v["parameters"][0]["standard_error"].as_f64().unwrap() > 0.0);
    assert_eq!(v["standard_errors"]["status"], "defined");
    assert!(v["converged"].as_bool().unwrap());
    let c = &v["characteristics"][0];
    assert_eq!(c["characteristic"], "velocity");
    assert_eq!(c["t"].as_array().unwrap().len(), 801);
    assert!(c["after"]["passes"].as_bool().unwrap());
    let history = v["history"].as_array().unwrap();
    assert_eq!(
        history.len(),
        v["iterations"].as_u64().unwrap() as usize + 1
    );
}

#[test]
fn fit_errors_are_one_line_and_name_the_field() {
    let cases = [
        (
            REQUEST.replace(r#""start": 60"#, r#""start": 90"#),
            "parameters[0].start ('A')",
        ),
        (REQUEST.replace(r#""lower": 50"#, r#""lower": 40"#), "lpm.A"),
        (
            REQUEST.replace(r#""velocity": "v""#, r#""velocity": "speed""#),
            "no column named 'speed'",
        ),
        (
            REQUEST.replace("lpm_velocity_1kHz.txt", "missing.csv"),
            "data.path: cannot read",
        ),
        (
            REQUEST.replace(r#""fit": ["velocity"]"#, r#""fit": ["displacement"]"#),
            "no displacement column",
        ),
        (
            REQUEST.replace(r#""fit""#, r#""fitt""#),
            "unknown field `fitt`",
        ),
    ];
    for (request, expected) in cases {
        let (code, out, err) = servodyn(&["fit"], &request);
        assert_eq!(code, 1, "{expected}: {out}");
        assert!(err.contains(expected), "expected '{expected}' in: {err}");
        assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    }
}
