//! Parameter identification (crate/src/identify/) against scipy.optimize.least_squares
//! (method='trf', '2-point' Jacobian, default tolerances) on the same data, the same residual
//! definition, the same start and bounds (tests/fixtures/identify.json, written by
//! tests/reference/gen_identify_fixtures.py, which reproduces each model independently from its
//! closed-form transfer function).

mod support;

use support::floats;

use serde_json::Value;
use servodyn::identify::{FitReport, FitRequest};
use servodyn::optimize::{StandardErrors, Termination};

fn fixture() -> Value {
    support::fixture("identify.json")
}

fn run(request: &Value) -> FitReport {
    let request: FitRequest = serde_json::from_value(request.clone()).expect("a valid request");
    request.run().expect("the fit runs")
}

/// The cost ½‖r‖² the core computes at `x` (a run that stops after its first evaluation reports
/// it as the initial cost).
fn cost_at(request: &Value, x: &[f64]) -> f64 {
    let mut request = request.clone();
    for (p, v) in request["parameters"]
        .as_array_mut()
        .unwrap()
        .iter_mut()
        .zip(x)
    {
        p["start"] = (*v).into();
    }
    request["options"] = serde_json::json!({"max_evaluations": 1});
    run(&request).initial_cost
}

#[test]
fn fits_match_scipy_least_squares() {
    let fixture = fixture();
    for case in fixture["cases"].as_array().unwrap() {
        let name = case["name"].as_str().unwrap();
        let request = &case["request"];
        let report = run(request);
        let x_ref = floats(&case["x"]);
        let se_ref = floats(&case["standard_errors"]);
        let cost_ref = case["cost"].as_f64().unwrap();
        // The pneumatic motor is simulated by RK4 between end stops (relative local error
        // ≈ 3e-11), the blocks by exact discretisation (≈ 1e-13); scipy's model is the exact
        // matrix exponential at each sample.
        let model_tol = if name.starts_with("lpm") { 1e-7 } else { 1e-10 };
        let cost_here = cost_at(request, &x_ref);
        assert!(
            (cost_here - cost_ref).abs() <= model_tol * cost_ref,
            "{name}: the core's cost at scipy's optimum {cost_here} vs scipy's {cost_ref}"
        );
        assert!(report.converged, "{name}: {:?}", report.termination);
        assert!(report.termination != Termination::Cancelled);
        let StandardErrors::Defined { values: se } = &report.standard_errors else {
            panic!(
                "{name}: standard errors undefined: {:?}",
                report.standard_errors
            );
        };
        for (j, p) in report.parameters.iter().enumerate() {
            // Both stop by ftol = 1e-8 on the relative cost reduction: near the optimum
            // Δcost/cost ≈ k²/m for a distance of k standard errors, so with m ≤ 301 samples the
            // stopping points may differ by up to √(301·1e-8) ≈ 0.002 σ; 0.02 σ leaves room for
            // the finite-difference Jacobians (relative error ≈ 1e-7).
            assert!(
                (p.value - x_ref[j]).abs() <= 0.02 * se_ref[j],
                "{name}: {} = {} vs scipy {} (σ = {})",
                p.key,
                p.value,
                x_ref[j],
                se_ref[j]
            );
            // Standard errors from forward-difference Jacobians at (almost) the same point:
            // 1e-4 relative covers the Jacobians' O(√ε) ≈ 1e-8 relative error amplified by the
            // conditioning of JᵀJ, and the shift of the point (seen: ≤ 4e-7 relative).
            assert!(
                (se[j] - se_ref[j]).abs() <= 1e-4 * se_ref[j],
                "{name}: σ({}) = {} vs scipy {}",
                p.key,
                se[j],
                se_ref[j]
            );
            assert_eq!(p.standard_error, Some(se[j]));
        }
        assert!(
            report.cost <= cost_ref * (1.0 + 1e-6),
            "{name}: cost {} vs {cost_ref}",
            report.cost
        );
        // The fit improves every figure, and with 1–2 % noise the modelling error passes.
        let c = &report.characteristics[0];
        assert!(c.after.fit_percent > c.before.fit_percent, "{name}");
        assert!(
            c.after.passes && c.after.relative_error_percent < 5.0,
            "{name}: {:?}",
            c.after
        );
        assert_eq!(report.history.len(), report.iterations + 1);
        assert_eq!(report.history[0], report.initial_cost);
        assert!(
            report.history.windows(2).all(|w| w[1] < w[0]),
            "{name}: cost must fall"
        );
    }
}
