//! Levenberg–Marquardt (crate/src/optimize/least_squares.rs) against
//! scipy.optimize.least_squares(method='trf') on the same data from the same start, plus bounds,
//! standard errors, cancellation, failures and bad input.

mod optimize_support;

use optimize_support::{bounds, fixture, floats};
use serde_json::Value;
use servodyn::optimize::{
    least_squares, no_progress, Bounds, Control, Difference, LeastSquaresOptions, StandardErrors,
    Termination,
};
use servodyn::{Error, Result};

/// `a·e^{−t/τ} + c`, parameters `[a, τ, c]`.
fn exp_decay(p: &[f64], t: f64) -> f64 {
    p[0] * (-t / p[1]).exp() + p[2]
}

/// Unit-step response of `K ω²/(s² + 2ζω s + ω²)`, parameters `[K, ω (rad/s), ζ]`, ζ < 1.
fn pt2_step(p: &[f64], t: f64) -> f64 {
    let (k, wn, zeta) = (p[0], p[1], p[2]);
    let root = (1.0 - zeta * zeta).sqrt();
    let wd = wn * root;
    k * (1.0 - (-zeta * wn * t).exp() * ((wd * t).cos() + zeta / root * (wd * t).sin()))
}

/// The case's data, model and bounds.
struct Case {
    name: String,
    t: Vec<f64>,
    y: Vec<f64>,
    model: fn(&[f64], f64) -> f64,
    x0: Vec<f64>,
    bounds: Bounds,
}

impl Case {
    fn from(v: &Value) -> Case {
        Case {
            name: v["name"].as_str().unwrap().into(),
            t: floats(&v["t"], f64::NAN),
            y: floats(&v["y"], f64::NAN),
            model: match v["model"].as_str().unwrap() {
                "exp_decay" => exp_decay,
                "pt2_step" => pt2_step,
                other => panic!("unknown model {other}"),
            },
            x0: floats(&v["x0"], f64::NAN),
            bounds: bounds(v, v["x0"].as_array().unwrap().len()),
        }
    }

    fn residuals(&self, p: &[f64]) -> Result<Vec<f64>> {
        Ok(self
            .t
            .iter()
            .zip(&self.y)
            .map(|(&t, &y)| (self.model)(p, t) - y)
            .collect())
    }
}

fn defined(se: &StandardErrors) -> &[f64] {
    match se {
        StandardErrors::Defined { values } => values,
        StandardErrors::Undefined { reason } => panic!("standard errors undefined: {reason}"),
    }
}

#[test]
fn same_optimum_as_scipy() {
    let fx = fixture();
    for v in fx["least_squares"].as_array().unwrap() {
        let case = Case::from(v);
        let name = &case.name;
        let (m, n) = (case.t.len() as f64, case.x0.len() as f64);
        let scipy_se = floats(&v["standard_errors"], f64::NAN);
        for scheme in [Difference::Forward, Difference::Central] {
            // Default tolerances (ftol = 1e-8). Near the optimum the cost rises by
            // ½·s²·Σ(Δx_j/σ_j)², and ftol stops once a step gains less than ftol·cost =
            // ftol·(m − n)·s²/2, so either method may stop |Δx_j| ≈ √(ftol·(m − n))·σ_j short
            // of the exact optimum: the two optima agree within twice that.
            let options = LeastSquaresOptions {
                jacobian: scheme,
                ..LeastSquaresOptions::default()
            };
            let fit = least_squares(
                |p| case.residuals(p),
                &case.x0,
                &case.bounds,
                &options,
                no_progress,
            )
            .unwrap();
            assert!(fit.termination.converged(), "{name}: {:?}", fit.termination);
            let band = 2.0 * (options.ftol * (m - n)).sqrt();
            for (j, (a, s)) in fit.x.iter().zip(floats(&v["x"], f64::NAN)).enumerate() {
                assert!(
                    (a - s).abs() <= band * scipy_se[j],
                    "{name} {scheme:?}: x[{j}] {a} vs scipy {s}"
                );
            }
            let cost = v["cost"].as_f64().unwrap();
            assert!(
                (fit.cost - cost).abs() <= options.ftol * cost,
                "{name}: cost {} vs scipy {cost}",
                fit.cost
            );
            assert!((fit.residual_norm - (2.0 * fit.cost).sqrt()).abs() <= 1e-15);
            // Standard errors, defined the same way on both sides: the Jacobians are finite
            // differences at optima up to 1e-3·σ apart, which moves σ by < 1e-4 relative.
            for (j, (a, s)) in defined(&fit.standard_errors)
                .iter()
                .zip(&scipy_se)
                .enumerate()
            {
                assert!(
                    (a - s).abs() <= 1e-4 * s,
                    "{name} {scheme:?}: σ[{j}] {a} vs scipy {s}"
                );
            }
            assert_eq!(fit.history.len(), fit.iterations);
            assert!(fit.history.windows(2).all(|w| w[1] < w[0]) && fit.cost < fit.initial_cost);
            assert_eq!(*fit.history.last().unwrap(), fit.cost);

            // Fully converged on both sides (tolerances 1e-15): what is left is the rounding of
            // the finite-difference Jacobians (measured ≤ 1.5e-7·σ): 1e-6·σ.
            let tol = v["tight_tolerance"].as_f64().unwrap();
            let options = LeastSquaresOptions {
                ftol: tol,
                xtol: tol,
                gtol: tol,
                max_evaluations: Some(1000),
                ..options
            };
            let fit = least_squares(
                |p| case.residuals(p),
                &case.x0,
                &case.bounds,
                &options,
                no_progress,
            )
            .unwrap();
            for (j, (a, s)) in fit
                .x
                .iter()
                .zip(floats(&v["x_tight"], f64::NAN))
                .enumerate()
            {
                assert!(
                    (a - s).abs() <= 1e-6 * scipy_se[j],
                    "{name} {scheme:?} tight: x[{j}] {a} vs scipy {s}"
                );
            }
            let cost = v["cost_tight"].as_f64().unwrap();
            assert!(
                fit.cost <= cost * (1.0 + 1e-13),
                "{name} tight: cost {} vs scipy {cost}",
                fit.cost
            );
        }
    }
}

#[test]
fn active_bound_is_held_exactly_and_never_crossed() {
    let fx = fixture();
    let v = &fx["least_squares"][2];
    assert_eq!(v["name"], "pt2_step_damping_bound");
    assert_eq!(v["active_mask"][2], -1, "scipy holds ζ on its lower bound");
    let case = Case::from(v);
    let mut outside = 0;
    let fit = least_squares(
        |p| {
            let inside = p
                .iter()
                .zip(case.bounds.lower())
                .zip(case.bounds.upper())
                .all(|((x, l), u)| l <= x && x <= u);
            outside += usize::from(!inside);
            case.residuals(p)
        },
        &case.x0,
        &case.bounds,
        &LeastSquaresOptions::default(),
        no_progress,
    )
    .unwrap();
    assert_eq!(outside, 0, "residuals were evaluated outside the box");
    assert_eq!(
        fit.x[2], 0.35,
        "the true damping 0.3 lies below the bound 0.35"
    );
}

#[test]
fn cancellation_after_k_iterations_returns_the_current_best() {
    let fx = fixture();
    let case = Case::from(&fx["least_squares"][1]);
    let mut costs = Vec::new();
    let fit = least_squares(
        |p| case.residuals(p),
        &case.x0,
        &case.bounds,
        &LeastSquaresOptions::default(),
        |p| {
            costs.push(p.best_value);
            if p.iteration == 2 {
                Control::Cancel
            } else {
                Control::Continue
            }
        },
    )
    .unwrap();
    assert_eq!(fit.termination, Termination::Cancelled);
    assert_eq!((fit.iterations, fit.history.len()), (2, 2));
    assert_eq!(fit.history, costs);
    assert!(fit.cost < fit.initial_cost);
    let at_x: f64 = 0.5
        * case
            .residuals(&fit.x)
            .unwrap()
            .iter()
            .map(|r| r * r)
            .sum::<f64>();
    assert_eq!(
        fit.cost, at_x,
        "the returned cost belongs to the returned x"
    );
    assert!(
        fit.cost > fx["least_squares"][1]["cost"].as_f64().unwrap(),
        "stopped before the optimum"
    );
}

#[test]
fn failing_residuals_reject_the_step_and_the_fit_goes_on() {
    // The first step from x0 goes to τ ≈ 0.94 and c ≈ 0.39: make τ > 0.9 an Err ("diverged")
    // and c > 0.38 a NaN. The optimum (τ = 0.809, c = 0.300) is outside both regions.
    let fx = fixture();
    let v = &fx["least_squares"][0];
    let case = Case::from(v);
    let mut failures = 0;
    let fit = least_squares(
        |p| {
            if p[1] > 0.9 {
                failures += 1;
                return Err(Error::Simulation {
                    time: 1.0,
                    reason: "diverged".into(),
                });
            }
            let mut r = case.residuals(p)?;
            if p[2] > 0.38 {
                failures += 1;
                r[3] = f64::NAN;
            }
            Ok(r)
        },
        &case.x0,
        &case.bounds,
        &LeastSquaresOptions::default(),
        no_progress,
    )
    .unwrap();
    assert!(failures > 0, "the test must exercise the failure path");
    let se = floats(&v["standard_errors"], f64::NAN);
    for (j, (a, s)) in fit.x.iter().zip(floats(&v["x"], f64::NAN)).enumerate() {
        assert!((a - s).abs() <= 1e-3 * se[j], "x[{j}] {a} vs scipy {s}");
    }
    let err = least_squares(
        |p| case.residuals(p).map(|_| vec![f64::NAN]),
        &case.x0,
        &case.bounds,
        &LeastSquaresOptions::default(),
        no_progress,
    )
    .unwrap_err();
    assert!(
        matches!(err, Error::NotFinite { ref field, .. } if field == "residuals[0]"),
        "{err:?}"
    );
}

#[test]
fn standard_errors_undefined_with_a_reason() {
    // Three residuals for three parameters: s² = ‖r‖²/(m − n) is undefined.
    let fit = least_squares(
        |p| Ok(vec![p[0] - 1.0, p[1] - 2.0, p[0] * p[2] - 3.0]),
        &[0.5, 0.5, 0.5],
        &Bounds::unbounded(3),
        &LeastSquaresOptions::default(),
        no_progress,
    )
    .unwrap();
    assert!(
        matches!(&fit.standard_errors, StandardErrors::Undefined { reason } if reason.contains("m > n"))
    );
    // The residuals do not depend on p[1]: JᵀJ is singular.
    let fit = least_squares(
        |p| Ok(vec![p[0] - 1.0, 2.0 * p[0] - 1.0, p[0] + 3.0]),
        &[0.5, 0.5],
        &Bounds::unbounded(2),
        &LeastSquaresOptions::default(),
        no_progress,
    )
    .unwrap();
    assert!(
        matches!(&fit.standard_errors, StandardErrors::Undefined { reason } if reason.contains("singular"))
    );
    assert!(fit.x.iter().all(|x| x.is_finite()));
}

#[test]
fn bad_input_names_the_field_and_the_allowed_range() {
    let r = |p: &[f64]| -> Result<Vec<f64>> { Ok(vec![p[0] - 1.0, p[1] + 1.0, p[0] * p[1]]) };
    let free = Bounds::unbounded(2);
    let run =
        |x0: &[f64], b: &Bounds, o: &LeastSquaresOptions| least_squares(r, x0, b, o, no_progress);
    let defaults = LeastSquaresOptions::default();
    let bad = LeastSquaresOptions {
        ftol: -1e-8,
        ..defaults.clone()
    };
    assert!(matches!(run(&[0.0, 0.0], &free, &bad),
        Err(Error::OutOfRange { field, min, max, .. }) if field == "ftol" && min == 0.0 && max == f64::INFINITY));
    let bad = LeastSquaresOptions {
        gtol: f64::NAN,
        ..defaults.clone()
    };
    assert!(
        matches!(run(&[0.0, 0.0], &free, &bad), Err(Error::NotFinite { field, .. }) if field == "gtol")
    );
    let bad = LeastSquaresOptions {
        max_evaluations: Some(0),
        ..defaults.clone()
    };
    assert!(
        matches!(run(&[0.0, 0.0], &free, &bad), Err(Error::OutOfRange { field, min, .. }) if field == "max_evaluations" && min == 1.0)
    );
    let boxed = Bounds::new(vec![-1.0, -1.0], vec![1.0, 1.0]).unwrap();
    assert!(matches!(run(&[-2.0, 0.0], &boxed, &defaults),
        Err(Error::OutOfRange { field, min, max, .. }) if field == "x0[0]" && min == -1.0 && max == 1.0));
    assert!(
        matches!(run(&[f64::INFINITY, 0.0], &free, &defaults), Err(Error::NotFinite { field, .. }) if field == "x0[0]")
    );
    let mut calls = 0;
    let changing = least_squares(
        |p| {
            calls += 1;
            Ok(vec![p[0]; 2 + calls % 2])
        },
        &[1.0],
        &Bounds::unbounded(1),
        &defaults,
        no_progress,
    );
    assert!(
        matches!(changing, Err(Error::Dimension { ref field, .. }) if field == "residuals"),
        "{changing:?}"
    );
}

#[test]
fn random_failures_never_panic_nor_leak_a_nan() {
    // Residuals that fail (an Err or a NaN) at a pseudo-random quarter of the evaluations after
    // the start and its first Jacobian (trial points and difference stencils alike), from a
    // fixed-seed generator: every fit still ends with finite outputs, the steps into failing
    // points being rejected.
    let fx = fixture();
    let v = &fx["least_squares"][1];
    let case = Case::from(v);
    let start_calls = 1 + case.x0.len();
    for seed in 1..=20_u64 {
        let (mut state, mut calls) = (seed, 0);
        let mut fails = |p: &[f64]| -> Result<Vec<f64>> {
            calls += 1;
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            match (calls > start_calls, state >> 61) {
                (true, 0) => Err(Error::Simulation {
                    time: 0.5,
                    reason: "diverged".into(),
                }),
                (true, 1) => Ok(vec![f64::NAN; case.t.len()]),
                _ => case.residuals(p),
            }
        };
        let fit = least_squares(
            &mut fails,
            &case.x0,
            &case.bounds,
            &LeastSquaresOptions::default(),
            no_progress,
        )
        .unwrap();
        assert!(fit
            .x
            .iter()
            .chain(&fit.history)
            .chain(&fit.residuals)
            .all(|v| v.is_finite()));
        assert!(fit.cost.is_finite() && fit.jacobian.iter().all(|v| v.is_finite()));
        assert!(defined(&fit.standard_errors)
            .iter()
            .all(|v| v.is_finite() && *v > 0.0));
        assert!(
            fit.cost < fit.initial_cost,
            "seed {seed}: {:?}",
            fit.termination
        );
    }
}
