//! Nelder–Mead (crate/src/optimize/nelder_mead.rs) against scipy.optimize.minimize on the same
//! objectives from the same starts, plus bounds, constraints, cancellation, failures and bad input.

mod optimize_support;

use optimize_support::{bounds, fixture, floats};
use servodyn::optimize::{
    nelder_mead, nelder_mead_constrained, no_progress, Bounds, Control, Evaluation,
    NelderMeadOptions, Termination,
};
use servodyn::{Error, Result};

fn rosenbrock(x: &[f64]) -> f64 {
    x.windows(2)
        .map(|w| 100.0 * (w[1] - w[0] * w[0]).powi(2) + (1.0 - w[0]).powi(2))
        .sum()
}

fn shifted_quadratic(x: &[f64]) -> f64 {
    (x[0] - 3.0).powi(2) + (x[1] - 0.5).powi(2) + 0.5 * (x[0] - 3.0) * (x[1] - 0.5)
}

fn himmelblau(x: &[f64]) -> f64 {
    (x[0] * x[0] + x[1] - 11.0).powi(2) + (x[0] + x[1] * x[1] - 7.0).powi(2)
}

fn objective(name: &str) -> fn(&[f64]) -> f64 {
    match name {
        "rosenbrock" => rosenbrock,
        "shifted_quadratic" => shifted_quadratic,
        "himmelblau" => himmelblau,
        other => panic!("unknown objective {other} in the fixture"),
    }
}

#[test]
fn same_optimum_as_scipy() {
    let fx = fixture();
    for case in fx["nelder_mead"].as_array().unwrap() {
        let name = case["name"].as_str().unwrap();
        let x0 = floats(&case["x0"], f64::NAN);
        let b = bounds(case, x0.len());
        let limit = case["max_iterations"].as_u64().unwrap() as usize;
        let options = NelderMeadOptions {
            xatol: case["xatol"].as_f64().unwrap(),
            fatol: case["fatol"].as_f64().unwrap(),
            max_iterations: Some(limit),
            max_evaluations: Some(limit),
            starts: 0,
        };
        let f = objective(case["objective"].as_str().unwrap());
        let res = nelder_mead(|x| Ok(f(x)), &x0, &b, &options, no_progress).unwrap();
        let xs = floats(&case["x"], f64::NAN);
        let fs = case["fun"].as_f64().unwrap();
        assert_eq!(res.termination, Termination::SimplexConverged, "{name}");
        // The iteration is scipy's operation by operation (same simplex, coefficients, clipping,
        // tie rules), so the path is the same: same number of evaluations, and optima equal up to
        // the rounding of the objective (numpy sums in another order): 1e-9 absolute in x,
        // 1e-12 relative + 1e-15 absolute in f.
        assert_eq!(
            res.evaluations as u64,
            case["nfev"].as_u64().unwrap(),
            "{name}: nfev"
        );
        assert_eq!(
            res.iterations as u64 + 1,
            case["nit"].as_u64().unwrap(),
            "{name}: scipy's nit is one more"
        );
        for (a, s) in res.x.iter().zip(&xs) {
            assert!((a - s).abs() <= 1e-9, "{name}: x {a} vs scipy {s}");
        }
        assert!(
            (res.value - fs).abs() <= 1e-12 * fs.abs() + 1e-15,
            "{name}: f {} vs scipy {fs}",
            res.value
        );
        assert!(b
            .lower()
            .iter()
            .zip(b.upper())
            .zip(&res.x)
            .all(|((l, u), x)| l <= x && x <= u));
        assert_eq!(res.history.len(), res.iterations);
        assert!(
            res.history.windows(2).all(|w| w[1] <= w[0]),
            "{name}: the best value never rises"
        );
    }
}

fn tight_options() -> NelderMeadOptions {
    NelderMeadOptions {
        xatol: 1e-8,
        fatol: 1e-8,
        max_iterations: Some(5000),
        max_evaluations: Some(5000),
        starts: 0,
    }
}

#[test]
fn every_evaluated_point_respects_the_bounds() {
    // A box that cuts off the unconstrained optimum (1, 1); the start sits on two bounds.
    let b = Bounds::new(vec![-2.0, -1.0], vec![0.8, 1.5]).unwrap();
    let mut worst = f64::NEG_INFINITY;
    let res = nelder_mead(
        |x| {
            worst = worst
                .max(-2.0 - x[0])
                .max(x[0] - 0.8)
                .max(-1.0 - x[1])
                .max(x[1] - 1.5);
            Ok(rosenbrock(x))
        },
        &[0.8, 1.5],
        &b,
        &tight_options(),
        no_progress,
    )
    .unwrap();
    assert!(
        worst <= 0.0,
        "a point outside the box was evaluated (by {worst})"
    );
    // Optimum on the face x = 0.8: ∂f/∂y = 0 gives y = 0.64, f = 0.04 (analytic).
    assert_eq!(res.x[0], 0.8);
    assert!(
        (res.x[1] - 0.64).abs() < 1e-6 && (res.value - 0.04).abs() < 1e-10,
        "{res:?}"
    );
}

#[test]
fn cancellation_after_k_iterations_returns_the_best_so_far() {
    let mut best_seen = f64::INFINITY;
    let mut calls = 0;
    let res = nelder_mead(
        |x| {
            let f = rosenbrock(x);
            best_seen = best_seen.min(f);
            Ok(f)
        },
        &[-1.2, 1.0],
        &Bounds::unbounded(2),
        &tight_options(),
        |p| {
            calls += 1;
            assert_eq!(p.iteration, calls);
            assert!(p.size > 0.0 && p.best_value.is_finite());
            if p.iteration == 7 {
                Control::Cancel
            } else {
                Control::Continue
            }
        },
    )
    .unwrap();
    assert_eq!(res.termination, Termination::Cancelled);
    assert!(!res.termination.converged());
    assert_eq!((res.iterations, res.history.len()), (7, 7));
    assert_eq!(res.value, best_seen, "the best value evaluated is returned");
    assert_eq!(res.value, rosenbrock(&res.x));
    assert_eq!(*res.history.last().unwrap(), res.value);
}

#[test]
fn failing_objective_ranks_last_and_the_search_goes_on() {
    // "Unstable" (an Err) for x > 1.1 and a NaN for y < -0.5: the optimum (1, 1) is still found.
    let res = nelder_mead(
        |x| {
            if x[0] > 1.1 {
                Err(Error::Simulation {
                    time: 0.0,
                    reason: "diverged".into(),
                })
            } else if x[1] < -0.5 {
                Ok(f64::NAN)
            } else {
                Ok(rosenbrock(x))
            }
        },
        &[1.05, 1.0],
        &Bounds::unbounded(2),
        &tight_options(),
        no_progress,
    )
    .unwrap();
    assert!(
        res.failed_evaluations > 0,
        "the test must exercise the failure path"
    );
    assert!(res.value.is_finite());
    assert!(
        (res.x[0] - 1.0).abs() < 1e-6 && (res.x[1] - 1.0).abs() < 1e-6,
        "{:?}",
        res.x
    );
}

#[test]
fn objective_failing_everywhere_is_an_error_not_a_panic() {
    let err = nelder_mead(
        |_| -> Result<f64> {
            Err(Error::Invalid {
                what: "unstable closed loop".into(),
            })
        },
        &[1.0, 2.0],
        &Bounds::unbounded(2),
        &NelderMeadOptions::default(),
        no_progress,
    )
    .unwrap_err();
    assert!(err.to_string().contains("unstable closed loop"), "{err}");
}

#[test]
fn constrained_optimum_matches_slsqp() {
    // min (x-3)² + (y-2)² s.t. x + y ≤ 4 in [0, 5]²: optimum (2.5, 1.5) on the constraint.
    let fx = fixture();
    let case = &fx["constrained"][0];
    let x0 = floats(&case["x0"], f64::NAN);
    let res = nelder_mead_constrained(
        |x| {
            Ok(Evaluation {
                value: (x[0] - 3.0).powi(2) + (x[1] - 2.0).powi(2),
                constraints: vec![x[0] + x[1] - 4.0],
            })
        },
        &x0,
        &bounds(case, 2),
        &tight_options(),
        no_progress,
    )
    .unwrap();
    assert!(
        res.feasible && res.constraints[0].holds,
        "{:?}",
        res.constraints
    );
    assert!(
        res.constraints[0].value > -1e-6,
        "the constraint is active at the optimum"
    );
    // SLSQP is accurate to ~1e-9 here; the feasibility-first simplex collapses onto the
    // constraint line and slides along it to the optimum within a few xatol = 1e-8 (measured
    // 1e-8): 1e-7 in x and f.
    let xs = floats(&case["x"], f64::NAN);
    for (a, s) in res.x.iter().zip(&xs) {
        assert!((a - s).abs() < 1e-7, "x {a} vs SLSQP {s}: {res:?}");
    }
    assert!((res.value - case["fun"].as_f64().unwrap()).abs() < 1e-7);
}

#[test]
fn infeasible_problem_returns_the_least_violating_point() {
    // x ≥ 3 (g = 3 − x) cannot hold in [0, 2]: the best point is x = 2, marked infeasible.
    let res = nelder_mead_constrained(
        |x| {
            Ok(Evaluation {
                value: x[0] * x[0],
                constraints: vec![3.0 - x[0]],
            })
        },
        &[0.5],
        &Bounds::new(vec![0.0], vec![2.0]).unwrap(),
        &NelderMeadOptions::default(),
        no_progress,
    )
    .unwrap();
    assert!(!res.feasible && !res.constraints[0].holds);
    assert_eq!(res.x, vec![2.0]);
    assert_eq!(res.constraints[0].value, 1.0);
}

#[test]
fn multistart_escapes_a_local_minimum_deterministically() {
    // Double well: global minimum near x = -1.04 (f ≈ -0.31), a local one near x = 0.96 (f ≈ 0.29).
    let f = |x: &[f64]| Ok((x[0] * x[0] - 1.0).powi(2) + 0.3 * x[0] + x[1] * x[1]);
    let b = Bounds::new(vec![-2.0, -2.0], vec![2.0, 2.0]).unwrap();
    let single = nelder_mead(
        f,
        &[1.0, 0.5],
        &b,
        &NelderMeadOptions::default(),
        no_progress,
    )
    .unwrap();
    assert!(
        single.x[0] > 0.0,
        "a single start stays in its basin: {:?}",
        single.x
    );
    let options = NelderMeadOptions {
        starts: 4,
        ..NelderMeadOptions::default()
    };
    let multi = nelder_mead(f, &[1.0, 0.5], &b, &options, no_progress).unwrap();
    assert!(multi.x[0] < -1.0 && multi.value < -0.3, "{multi:?}");
    assert!(multi.best_start > 0);
    assert!(multi.evaluations > single.evaluations);
    let again = nelder_mead(f, &[1.0, 0.5], &b, &options, no_progress).unwrap();
    assert_eq!(multi, again, "bit-identical on a rerun");
}

fn range_error(err: Error) -> (String, f64, f64) {
    match err {
        Error::OutOfRange {
            field, min, max, ..
        } => (field, min, max),
        other => panic!("expected OutOfRange, got {other:?}"),
    }
}

#[test]
fn bad_input_names_the_field_and_the_allowed_range() {
    let run = |x0: &[f64], b: &Bounds, o: &NelderMeadOptions| {
        nelder_mead(|x| Ok(rosenbrock(x)), x0, b, o, no_progress)
    };
    let free = Bounds::unbounded(2);
    let defaults = NelderMeadOptions::default();
    let bad = NelderMeadOptions {
        xatol: -1e-4,
        ..defaults.clone()
    };
    assert_eq!(
        range_error(run(&[0.0, 0.0], &free, &bad).unwrap_err()),
        ("xatol".into(), 0.0, f64::INFINITY)
    );
    let bad = NelderMeadOptions {
        fatol: f64::NAN,
        ..defaults.clone()
    };
    assert!(
        matches!(run(&[0.0, 0.0], &free, &bad), Err(Error::NotFinite { field, .. }) if field == "fatol")
    );
    let bad = NelderMeadOptions {
        max_evaluations: Some(2),
        ..defaults.clone()
    };
    assert_eq!(
        range_error(run(&[0.0, 0.0], &free, &bad).unwrap_err()),
        ("max_evaluations".into(), 3.0, f64::INFINITY)
    );
    let bad = NelderMeadOptions {
        starts: 3,
        ..defaults.clone()
    };
    assert!(
        matches!(run(&[0.0, 0.0], &free, &bad), Err(Error::Invalid { what }) if what.contains("finite bounds"))
    );
    let boxed = Bounds::new(vec![0.0, 0.0], vec![1.0, 1.0]).unwrap();
    assert_eq!(
        range_error(run(&[0.5, 1.5], &boxed, &defaults).unwrap_err()),
        ("x0[1]".into(), 0.0, 1.0)
    );
    assert!(
        matches!(run(&[0.5, f64::NAN], &boxed, &defaults), Err(Error::NotFinite { field, .. }) if field == "x0[1]")
    );
    assert!(
        matches!(run(&[0.5], &boxed, &defaults), Err(Error::Dimension { field, .. }) if field == "x0")
    );
    let lower_above_upper = Bounds::new(vec![0.0, 2.0], vec![1.0, 1.0]).unwrap_err();
    assert_eq!(
        range_error(lower_above_upper),
        ("bounds.lower[1]".into(), f64::NEG_INFINITY, 1.0)
    );
    assert!(
        matches!(Bounds::new(vec![f64::NAN], vec![1.0]), Err(Error::NotFinite { field, .. }) if field == "bounds.lower[0]")
    );
}

/// min |x − (3, 2, 1)|² s.t. s·(x + y + z − 3) ≤ 0 (active) and x − y − 5 ≤ 0 (inactive) in
/// [−5, 5]³. Analytic optimum: the projection of (3, 2, 1) on the plane, (2, 1, 0), f = 3.
fn plane_problem(scale: f64) -> impl FnMut(&[f64]) -> Result<Evaluation> {
    move |x: &[f64]| {
        Ok(Evaluation {
            value: (x[0] - 3.0).powi(2) + (x[1] - 2.0).powi(2) + (x[2] - 1.0).powi(2),
            constraints: vec![scale * (x[0] + x[1] + x[2] - 3.0), x[0] - x[1] - 5.0],
        })
    }
}

#[test]
fn constraint_units_do_not_matter() {
    // One penalty weight per constraint, estimated from the initial simplex, so a constraint
    // written in other units (scale 1e-4 … 1e4) gives the same path and the same optimum.
    let b = Bounds::new(vec![-5.0; 3], vec![5.0; 3]).unwrap();
    let o = NelderMeadOptions::default();
    let reference =
        nelder_mead_constrained(plane_problem(1.0), &[0.5, 0.5, 0.5], &b, &o, no_progress).unwrap();
    for scale in [1e-4, 1e-2, 1e2, 1e4] {
        let res =
            nelder_mead_constrained(plane_problem(scale), &[0.5, 0.5, 0.5], &b, &o, no_progress)
                .unwrap();
        for (a, r) in res.x.iter().zip(&reference.x) {
            assert!(
                (a - r).abs() <= 1e-12,
                "scale {scale}: {:?} vs {:?}",
                res.x,
                reference.x
            );
        }
    }
    // Default tolerances stop on the simplex size (xatol = 1e-4), not on the distance to the
    // optimum; measured 4e-5 from (2, 1, 0): 5e-4 here.
    assert!(reference.feasible && reference.constraints[0].holds && reference.constraints[1].holds);
    assert!(
        reference.constraints[1].value < -1.0,
        "the second constraint is inactive"
    );
    for (a, e) in reference.x.iter().zip([2.0, 1.0, 0.0]) {
        assert!((a - e).abs() < 5e-4, "{:?}", reference.x);
    }
    assert!((reference.value - 3.0).abs() < 1e-6);
}

#[test]
fn penalty_weight_too_small_at_the_start_is_raised() {
    // Started next to the unconstrained optimum, where f barely varies: the estimated weight is
    // far below the multiplier (2), the first search ends infeasible, and the weight is raised
    // tenfold until the result is feasible. Measured 7e-5 from (2, 1, 0): 5e-4 here.
    let b = Bounds::new(vec![-5.0; 3], vec![5.0; 3]).unwrap();
    let res = nelder_mead_constrained(
        plane_problem(1.0),
        &[2.99, 1.99, 0.99],
        &b,
        &NelderMeadOptions::default(),
        no_progress,
    )
    .unwrap();
    assert!(res.feasible, "{res:?}");
    for (a, e) in res.x.iter().zip([2.0, 1.0, 0.0]) {
        assert!((a - e).abs() < 5e-4, "{:?}", res.x);
    }
}

#[test]
fn random_failures_never_panic_nor_leak_a_nan() {
    // An objective that fails (an Err, a NaN or an infinity) at a pseudo-random 3/8 of the
    // points, from a fixed-seed generator, with a constraint: every output stays finite.
    let b = Bounds::new(vec![-2.0, -2.0], vec![2.0, 2.0]).unwrap();
    let mut succeeded = 0;
    for seed in 1..=20_u64 {
        let mut state = seed;
        let problem = |x: &[f64]| -> Result<Evaluation> {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let value = match state >> 61 {
                0 => {
                    return Err(Error::Simulation {
                        time: 0.5,
                        reason: "diverged".into(),
                    })
                }
                1 => f64::NAN,
                2 => f64::INFINITY,
                _ => rosenbrock(x),
            };
            Ok(Evaluation {
                value,
                constraints: vec![x[0] + x[1] - 1.5],
            })
        };
        let options = NelderMeadOptions {
            starts: 2,
            ..NelderMeadOptions::default()
        };
        match nelder_mead_constrained(problem, &[-1.0, 1.0], &b, &options, no_progress) {
            Ok(m) => {
                succeeded += 1;
                assert!(m.x.iter().chain(&m.history).all(|v| v.is_finite()) && m.value.is_finite());
                assert!(m.constraints.iter().all(|c| c.value.is_finite()));
                assert!(m.failed_evaluations > 0 && m.failed_evaluations < m.evaluations);
            }
            Err(e) => assert!(e.to_string().contains("failed at every vertex"), "{e}"),
        }
    }
    assert!(succeeded >= 10, "only {succeeded} of 20 runs succeeded");
}

#[test]
fn options_read_from_json_with_defaults() {
    // For the CLI and the WebAssembly API: missing fields take the documented defaults.
    let o: NelderMeadOptions = serde_json::from_str(r#"{"xatol": 1e-6, "starts": 3}"#).unwrap();
    assert_eq!(
        o,
        NelderMeadOptions {
            xatol: 1e-6,
            starts: 3,
            ..NelderMeadOptions::default()
        }
    );
    let l: servodyn::optimize::LeastSquaresOptions =
        serde_json::from_str(r#"{"jacobian": "central"}"#).unwrap();
    assert_eq!(l.jacobian, servodyn::optimize::Difference::Central);
    assert_eq!(
        (l.ftol, l.xtol, l.gtol, l.max_evaluations),
        (1e-8, 1e-8, 1e-8, None)
    );
}
