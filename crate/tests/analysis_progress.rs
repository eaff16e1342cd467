//! The analysis requests (sweep, influence table, locus) report `(done, total)` once per swept
//! value, `done` running 1..=`total`, for the web worker's progress bar.

use servodyn::analysis::requests::{InfluenceRequest, LocusRequest, SweepRequest};

/// The calls a request's `run_with_progress` made.
fn counted<T>(run: impl FnOnce(&mut dyn FnMut(usize, usize)) -> T) -> (T, Vec<(usize, usize)>) {
    let mut calls = Vec::new();
    let out = run(&mut |done, total| calls.push((done, total)));
    (out, calls)
}

/// `(1, n), (2, n), …, (n, n)`.
fn one_to(n: usize) -> Vec<(usize, usize)> {
    (1..=n).map(|done| (done, n)).collect()
}

#[test]
fn a_sweep_of_n_values_reports_1_to_n() {
    let request: SweepRequest = serde_json::from_str(
        r#"{"system": {"model": "lpm"}, "parameter": "A",
            "values": {"kind": "list", "values": [60, 65, 70, 75, 80]}}"#,
    )
    .unwrap();
    let (result, calls) = counted(|p| request.run_with_progress(p));
    assert_eq!(result.unwrap().members.len(), 5);
    assert_eq!(calls, one_to(5));
}

#[test]
fn an_influence_table_reports_every_value_of_every_sweep() {
    let request: InfluenceRequest = serde_json::from_str(
        r#"{"system": {"model": "lpm"}, "sweeps": [
            {"key": "A", "base": 60, "values": [60, 70, 80]},
            {"key": "m", "base": 0.1, "values": [0.1, 0.35]}]}"#,
    )
    .unwrap();
    let (result, calls) = counted(|p| request.run_with_progress(p));
    assert_eq!(result.unwrap().rows.len(), 2);
    assert_eq!(calls, one_to(5));
    let preset: InfluenceRequest = serde_json::from_str(r#"{"preset": "table1"}"#).unwrap();
    let (result, calls) = counted(|p| preset.run_with_progress(p));
    assert!(result.is_ok());
    assert_eq!(calls, one_to(9));
}

#[test]
fn gain_and_parameter_loci_report_each_given_value() {
    let gain: LocusRequest = serde_json::from_str(
        r#"{"system": {"tf": {"num": [1], "den": [1, 2, 1]}},
            "gains": {"kind": "log", "from": 0.01, "to": 100, "n": 40}}"#,
    )
    .unwrap();
    let (result, calls) = counted(|p| gain.run_with_progress(p));
    assert!(result.is_ok());
    assert_eq!(calls, one_to(40));
    let parametric: LocusRequest = serde_json::from_str(
        r#"{"system": {"model": "lpm"}, "parameter": "A",
            "values": {"kind": "linear", "from": 60, "to": 80, "n": 7}}"#,
    )
    .unwrap();
    let (result, calls) = counted(|p| parametric.run_with_progress(p));
    assert!(result.is_ok());
    assert_eq!(calls, one_to(7));
}

#[test]
fn a_sweep_with_a_bad_value_fails_before_reporting() {
    // The sweep builds every member before computing any, so a bad value reports nothing.
    let request: SweepRequest = serde_json::from_str(
        r#"{"system": {"model": "lpm"}, "parameter": "A",
            "values": {"kind": "list", "values": [60, -1]}}"#,
    )
    .unwrap();
    let (result, calls) = counted(|p| request.run_with_progress(p));
    assert!(result.is_err());
    assert!(calls.is_empty());
}
