//! Assisted optimisation (crate/src/control/optimise.rs) against scipy.optimize on the same
//! objective from the same start (tests/fixtures/optim.json, tests/reference/gen_optim_fixtures.py),
//! plus constraints, cancellation and the JSON request.

mod support;

use serde_json::Value;
use servodyn::control::optimise::OptimiseRequest;
use servodyn::optimize::{Control, Termination};

fn fixture() -> Value {
    support::fixture("optim.json")
}

/// The fixture's case as a request: PI on the PT2 block 1/(s² + s + 1) (T = 1, ζ = 0.5), unity
/// feedback or the PT1 transducer T = 0.1 s, ISE on t = 0 … 20 s in steps of 0.01 s.
fn request(case: &Value) -> OptimiseRequest {
    let sensor = if case["name"].as_str().unwrap().ends_with("sensor") {
        r#", "sensor": {"K": 1, "T": 0.1}"#
    } else {
        ""
    };
    let (lo, hi) = (&case["lower"], &case["upper"]);
    let x0 = &case["x0"];
    serde_json::from_str(&format!(
        r#"{{"design": {{"plant": {{"blocks": {{"block": {{"kind": "pt2",
              "params": {{"K": 1, "T": 1, "zeta": 0.5}}}}}}}},
              "controller": {{"law": "pi", "params": {{"K_P": 1, "K_I": 1}}}}{sensor}}},
            "parameters": [{{"key": "controller.K_P", "lower": {}, "upper": {}, "start": {}}},
                           {{"key": "controller.K_I", "lower": {}, "upper": {}, "start": {}}}],
            "objective": {{"kind": "ise"}}, "t_end": 20, "n": 2001,
            "options": {{"xatol": 1e-10, "fatol": 1e-12, "max_iterations": 5000,
                         "max_evaluations": 10000}}}}"#,
        lo[0], hi[0], x0[0], lo[1], hi[1], x0[1]
    ))
    .unwrap()
}

/// The objective alone at scipy's sample points: the same trapezoidal ISE to 1e-9 relative (both
/// exact ZOH step samples of the same loop); unstable points are infeasible here, 1e6 there.
#[test]
fn ise_objective_matches_scipy_samples() {
    let fx = fixture();
    for case in fx["ise"].as_array().unwrap() {
        let r = request(case);
        let grid = servodyn::lti::time_grid::TimeGrid::from_end(20.0, 2001).unwrap();
        for s in case["objective_samples"].as_array().unwrap() {
            let x = [s["Kp"].as_f64().unwrap(), s["Ki"].as_f64().unwrap()];
            let got = r.evaluate(&x, grid);
            if s["stable"].as_bool().unwrap() {
                let e = s["ise"].as_f64().unwrap();
                let v = got.unwrap().value;
                assert!((v - e).abs() <= 1e-9 * e, "{x:?}: {v} vs {e}");
            } else {
                assert!(got.is_err(), "{x:?} is unstable");
            }
        }
    }
}

/// Same optimum as scipy's Nelder–Mead from the same start: x to 1e-4 relative (the two simplex
/// paths differ — scipy clips inside the objective, ours clips the vertices — and the ISE is flat
/// near its minimum: 1e-4 in x changes it by ~1e-9), the value to 1e-8 relative; the bounded case
/// ends on its active bound K_P = 10 exactly. Before/after figures and the history come along.
#[test]
fn same_optimum_as_scipy() {
    let fx = fixture();
    for case in fx["ise"].as_array().unwrap() {
        let name = case["name"].as_str().unwrap();
        let out = request(case).run().unwrap();
        let x: Vec<f64> = case["x"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_f64().unwrap())
            .collect();
        for (a, b) in out.x.iter().zip(&x) {
            assert!(
                (a - b).abs() <= 1e-4 * b.abs(),
                "{name}: {:?} vs {x:?}",
                out.x
            );
        }
        let f = case["fun"].as_f64().unwrap();
        assert!(
            (out.value - f).abs() <= 1e-8 * f,
            "{name}: {} vs {f}",
            out.value
        );
        assert_eq!(out.termination, Termination::SimplexConverged, "{name}");
        assert!(
            out.history.windows(2).all(|w| w[1] <= w[0]),
            "{name}: history"
        );
        assert!(out.after.metrics.ise < out.before.metrics.ise);
        if name.ends_with("bounded") {
            assert_eq!(out.x[0], 10.0);
        }
    }
}

/// Constraints hold at the result (overshoot ≤ 5 %, phase margin ≥ 60°), the constrained ISE is
/// no better than the unconstrained one, and a cancelled run returns its best point so far.
#[test]
fn constraints_and_cancellation() {
    let fx = fixture();
    let case = &fx["ise"][1];
    let mut r = request(case);
    r.options.xatol = 1e-6;
    r.options.fatol = 1e-8;
    r.constraints = serde_json::from_str(
        r#"[{"kind": "overshoot_max", "value": 5}, {"kind": "phase_margin_min", "value": 60}]"#,
    )
    .unwrap();
    let out = r.run().unwrap();
    assert!(
        out.feasible && out.constraints.iter().all(|c| c.holds),
        "{:?}",
        out.constraints
    );
    assert!(out.after.metrics.overshoot.unwrap() <= 5.0 + 1e-9);
    assert!(out.after.metrics.phase_margin.unwrap() >= 60.0 - 1e-9);
    assert!(out.value >= case["fun"].as_f64().unwrap() - 1e-12);
    let mut calls = 0;
    let cancelled = r
        .run_with_progress(|_| {
            calls += 1;
            if calls >= 3 {
                Control::Cancel
            } else {
                Control::Continue
            }
        })
        .unwrap();
    assert_eq!(cancelled.termination, Termination::Cancelled);
    assert_eq!(cancelled.iterations, 3);
}

/// Bad requests name the field: an unknown key, an empty parameter list.
#[test]
fn bad_requests() {
    let fx = fixture();
    let mut r = request(&fx["ise"][0]);
    r.parameters[0].key = "controller.K_X".into();
    assert!(r.run().unwrap_err().to_string().contains("controller.K_X"));
    r.parameters.clear();
    assert!(r.run().unwrap_err().to_string().contains("parameters"));
}
