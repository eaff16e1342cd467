//! The identification API (crate/src/identify/) on noise-free records whose truth is known:
//! the measured-input path, several characteristics at once, cancellation, and bad input.

use serde_json::{json, Value};
use servodyn::identify::{identify, FitReport, FitRequest};
use servodyn::lti::time_grid::TimeGrid;
use servodyn::lti::time_response::step_response;
use servodyn::lti::TransferFunction;
use servodyn::models::input::InputSignal;
use servodyn::models::pneumatic::Lpm;
use servodyn::optimize::{Control, Termination};

/// CSV text of columns with a header, values printed to round-trip exactly.
fn csv(header: &str, columns: &[&[f64]]) -> String {
    let mut s = format!("{header}\n");
    for i in 0..columns[0].len() {
        let row: Vec<String> = columns.iter().map(|c| format!("{:?}", c[i])).collect();
        s.push_str(&row.join(","));
        s.push('\n');
    }
    s
}

/// A PT2 K/(T²s² + 2ζTs + 1), K = 2, T = 0.25, ζ = 0.35: unit-step displacement and velocity on
/// 0…4 s (201 samples), exact.
fn pt2_record() -> String {
    let grid = TimeGrid::from_end(4.0, 201).unwrap();
    let den = [0.0625, 0.175, 1.0];
    let z = step_response(
        &TransferFunction::new(&[2.0], &den, 0.0)
            .unwrap()
            .to_state_space()
            .unwrap(),
        grid,
    )
    .unwrap();
    let v = step_response(
        &TransferFunction::new(&[2.0, 0.0], &den, 0.0)
            .unwrap()
            .to_state_space()
            .unwrap(),
        grid,
    )
    .unwrap();
    csv("t [s],z [cm],v [cm/s]", &[&z.t, &z.y, &v.y])
}

fn pt2_request() -> Value {
    json!({
        "system": {"blocks": {"block": {"kind": "pt2"}}},
        "parameters": [{"key": "b0.K", "start": 1.5, "lower": 0.1, "upper": 10},
                       {"key": "b0.T", "start": 0.4, "lower": 0.01, "upper": 2},
                       {"key": "b0.zeta", "start": 0.6, "lower": 0.05, "upper": 2}],
        "data": {"csv": pt2_record()},
        "input": {"signal": {"kind": "step", "base": 0, "amplitude": 1, "t_start": 0}},
        "fit": ["displacement"]
    })
}

fn parse(request: Value) -> FitRequest {
    serde_json::from_value(request).expect("a valid request")
}

fn values(report: &FitReport) -> Vec<f64> {
    report.parameters.iter().map(|p| p.value).collect()
}

/// Noise-free data: the fit must land on the truth to the solver's tolerance (the residual at
/// the truth is ~1e-13, so 1e-6 relative is loose).
fn assert_truth(report: &FitReport, truth: &[f64]) {
    for (p, t) in report.parameters.iter().zip(truth) {
        assert!(
            (p.value - t).abs() <= 1e-6 * t.abs(),
            "{} = {} vs {t}",
            p.key,
            p.value
        );
    }
}

#[test]
fn displacement_velocity_and_both_recover_the_truth() {
    let truth = [2.0, 0.25, 0.35];
    for fit in [
        json!(["displacement"]),
        json!(["velocity"]),
        json!(["displacement", {"characteristic": "velocity", "weight": 0.5}]),
    ] {
        let mut request = pt2_request();
        request["fit"] = fit.clone();
        let report = parse(request).run().unwrap();
        assert!(report.converged, "{fit}");
        assert_truth(&report, &truth);
        assert_eq!(report.characteristics.len(), fit.as_array().unwrap().len());
        for c in &report.characteristics {
            assert!(
                c.after.fit_percent > 99.99 && c.after.passes,
                "{fit}: {:?}",
                c.after
            );
            assert!(c.before.fit_percent < c.after.fit_percent);
        }
    }
}

#[test]
fn the_measured_input_drives_the_linear_model() {
    // The pneumatic motor (F = 0: no stop is held) under a flow ramp 0 → 60 cm³/s over
    // 0.05…0.35 s, simulated by its own RK4 end-stop simulation; the fit sees only the sampled
    // flow column and simulates the linear model with a first-order hold (exact for this ramp,
    // whose kinks are samples).
    let truth = Lpm::from_values(
        &[
            ("F".to_string(), 0.0),
            ("m".to_string(), 0.3),
            ("b_m".to_string(), 1.5),
            ("A".to_string(), 65.0),
        ]
        .into_iter()
        .collect(),
    )
    .unwrap();
    let ramp = InputSignal::Ramp {
        base: 0.0,
        amplitude: 60.0,
        t_start: 0.05,
        rise_time: 0.3,
    };
    let r = truth.simulate(&ramp, 1.0, 0.002).unwrap();
    let request = json!({
        "system": {"model": "lpm", "params": {"F": 0}},
        "parameters": [{"key": "A", "start": 60, "lower": 50, "upper": 80},
                       {"key": "m", "start": 0.2, "lower": 0.1, "upper": 0.6},
                       {"key": "b_m", "start": 1.0, "lower": 0.8, "upper": 1.8}],
        "data": {"csv": csv("t [s],z [cm],Q [cm³/s]", &[&r.t, &r.displacement, &r.flow])},
        "input": {"measured": {}},
        "fit": ["displacement"]
    });
    let report = parse(request).run().unwrap();
    assert!(report.converged);
    // RK4's relative local error ≈ 3e-11 is the only model difference: 1e-5 relative.
    for (p, t) in report.parameters.iter().zip([65.0, 0.3, 1.5]) {
        assert!(
            (p.value - t).abs() <= 1e-5 * t,
            "{} = {} vs {t}",
            p.key,
            p.value
        );
    }
}

#[test]
fn the_progress_callback_cancels() {
    let (problem, measurement) = parse(pt2_request()).parts().unwrap();
    let mut calls = 0;
    let report = identify(&problem, &measurement, |p| {
        calls += 1;
        assert_eq!(p.iteration, calls);
        Control::Cancel
    })
    .unwrap();
    assert_eq!(report.termination, Termination::Cancelled);
    assert!(!report.converged);
    assert_eq!((calls, report.iterations, report.history.len()), (1, 1, 2));
    assert!(report.cost < report.initial_cost);
    let full = parse(pt2_request()).run().unwrap();
    assert!(full.iterations > 1 && full.cost < report.cost);
    assert_truth(&full, &[2.0, 0.25, 0.35]);
    assert!(values(&full) != values(&report));
    // Applying the result: the system with the fitted values reproduces the fitted curve.
    let applied = problem.system_with(&values(&full)).unwrap();
    let dc = applied.state_space().unwrap().dc_gain().unwrap();
    assert!(
        matches!(dc, servodyn::lti::DcGain::Finite(k) if (k - 2.0).abs() < 1e-6),
        "{dc:?}"
    );
    assert!(problem.system_with(&[1.0]).is_err());
}

#[test]
fn samples_before_the_step_are_left_out_with_a_note() {
    let mut request = pt2_request();
    request["data"]["offset"] = json!(0.5);
    request["input"]["signal"]["t_start"] = json!(0.0);
    let report = parse(request).run().unwrap();
    assert_eq!(report.samples, 201 - 25);
    assert!(
        report
            .notes
            .iter()
            .any(|n| n.contains("25 samples before t = 0")),
        "{:?}",
        report.notes
    );
}

#[test]
fn bad_requests_name_the_field() {
    let with = |path: &[&str], value: Value| {
        let mut r = pt2_request();
        let mut slot = &mut r;
        for key in path {
            slot = if let Ok(i) = key.parse::<usize>() {
                &mut slot[i]
            } else {
                &mut slot[*key]
            };
        }
        *slot = value;
        r
    };
    let cases = [
        (
            with(&["parameters"], json!([])),
            "parameters must not be empty",
        ),
        (
            with(&["parameters", "1", "key"], json!("b0.K")),
            "parameters[1]: 'b0.K' is listed twice",
        ),
        (
            with(&["parameters", "0", "start"], json!(20)),
            "parameters[0].start ('b0.K') = 20 is outside the allowed range [0.1, 10]",
        ),
        (
            with(&["parameters", "0", "lower"], json!(20)),
            "parameters[0].lower ('b0.K') = 20",
        ),
        (
            with(&["parameters", "2", "upper"], json!(200)),
            "parameters[2].upper ('b0.zeta'): PT2.zeta = 200",
        ),
        (
            with(&["parameters", "0", "key"], json!("b3.K")),
            "parameters[0].start ('b3.K'): unknown parameter 'b3.K'",
        ),
        (
            with(&["data", "offset"], json!(10)),
            "0 measured samples at t ≥ 0",
        ),
        (with(&["fit"], json!([])), "fit must not be empty"),
        (
            with(&["fit"], json!(["acceleration"])),
            "no acceleration column",
        ),
        (
            with(&["fit"], json!(["velocity", "velocity"])),
            "fit[1]: velocity is listed twice",
        ),
        (
            with(
                &["fit"],
                json!([{"characteristic": "velocity", "weight": 0}]),
            ),
            "fit[0].weight = 0",
        ),
        (
            with(&["input"], json!({"measured": {}})),
            "input.measured: the measurement has no input column",
        ),
        (
            with(&["system"], json!({"tf": {"num": [1, 1], "den": [1, 1]}})),
            "parameters[0].start ('b0.K'): unknown parameter",
        ),
    ];
    for (request, expected) in cases {
        let err = parse(request).run().expect_err(expected).to_string();
        assert!(err.contains(expected), "expected '{expected}' in: {err}");
    }
    // A derivative that is not a function, and a drive model observed at its velocity.
    let mut request = pt2_request();
    request["system"] = json!({"tf": {"num": [1, 1], "den": [1, 1]}});
    request["parameters"] = json!([{"key": "den[1]", "start": 1, "lower": 0.1, "upper": 10}]);
    request["fit"] = json!(["velocity"]);
    let err = parse(request).run().unwrap_err().to_string();
    assert!(err.contains("direct feed-through D ≠ 0"), "{err}");
    let mut request = pt2_request();
    request["system"] = json!({"model": "lpm", "output": "velocity"});
    request["parameters"] = json!([{"key": "m", "start": 0.2, "lower": 0.1, "upper": 0.6}]);
    let err = parse(request).run().unwrap_err().to_string();
    assert!(err.contains("set \"output\": \"displacement\""), "{err}");
}
