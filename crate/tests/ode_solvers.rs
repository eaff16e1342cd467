//! Every integrator on problems with known solutions.

use nalgebra::{DMatrix, DVector};
use servodyn::error::{Error, Result};
use servodyn::ode::{solve, Method, OdeSystem, Options, Solution};

/// `x' = A x` with exact solution `exp(A t) x0` from an eigen-decomposition given by hand.
struct Linear {
    a: DMatrix<f64>,
}

impl OdeSystem for Linear {
    fn dim(&self) -> usize {
        self.a.nrows()
    }
    fn rhs(&self, _t: f64, x: &DVector<f64>, dx: &mut DVector<f64>) -> Result<()> {
        dx.copy_from(&(&self.a * x));
        Ok(())
    }
}

/// `sys` solved from `x(0) = 1` (one state) on `[0, t_end]`.
fn from_one(sys: &dyn OdeSystem, t_end: f64, o: &Options) -> Result<Solution> {
    solve(sys, 0.0, &DVector::from_element(1, 1.0), t_end, o)
}

const METHODS: [Method; 3] = [Method::Dopri5, Method::Rodas4, Method::Auto];

fn opts(method: Method, rtol: f64, atol: f64, n_output: usize) -> Options {
    Options {
        method,
        rtol,
        atol,
        n_output,
        ..Options::default()
    }
}

#[test]
fn exponential_decay() {
    // x' = −x, x(0) = 1 on [0, 5]: x = e^{−t}. At rtol 1e-8 the global error of both methods
    // stays below a few rtol·|x|; we allow 1e-7 absolute.
    let sys = Linear {
        a: DMatrix::from_element(1, 1, -1.0),
    };
    for m in METHODS {
        let sol = from_one(&sys, 5.0, &opts(m, 1e-8, 1e-12, 51)).expect("solve");
        assert_eq!(sol.t.len(), 51);
        for (t, x) in sol.t.iter().zip(&sol.x) {
            assert!((x[0] - (-t).exp()).abs() < 1e-7, "{m:?} t={t}: {}", x[0]);
        }
        assert!(sol.stats.steps_accepted > 0 && sol.stats.rhs_evaluations > 0);
    }
}

#[test]
fn harmonic_oscillator_over_ten_periods() {
    // x'' = −ω² x, ω = 2π, x(0) = 1, x'(0) = 0 on [0, 10]: x = cos ωt. rtol 1e-9; error growth
    // is linear in time for this neutral problem, so we allow 1e-6 after 10 periods.
    let w = 2.0 * std::f64::consts::PI;
    let sys = Linear {
        a: DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -w * w, 0.0]),
    };
    for m in METHODS {
        let sol = solve(
            &sys,
            0.0,
            &DVector::from_vec(vec![1.0, 0.0]),
            10.0,
            &opts(m, 1e-9, 1e-12, 401),
        )
        .expect("solve");
        for (t, x) in sol.t.iter().zip(&sol.x) {
            assert!((x[0] - (w * t).cos()).abs() < 1e-6, "{m:?} t={t}");
            assert!((x[1] + w * (w * t).sin()).abs() < 1e-6 * w, "{m:?} t={t}");
        }
    }
}

/// A = S·diag(−1, −1000, −10000)·S⁻¹ with S = [[1,1,0],[0,1,1],[0,0,1]]: stiffness ratio 1e4.
fn stiff_linear() -> (Linear, DMatrix<f64>, [f64; 3]) {
    let s = DMatrix::from_row_slice(3, 3, &[1.0, 1.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 1.0]);
    let lambda = [-1.0, -1000.0, -10000.0];
    let s_inv = s.clone().try_inverse().expect("invertible");
    let a = &s * DMatrix::from_diagonal(&DVector::from_row_slice(&lambda)) * &s_inv;
    (Linear { a }, s, lambda)
}

fn stiff_exact(s: &DMatrix<f64>, lambda: &[f64; 3], x0: &DVector<f64>, t: f64) -> DVector<f64> {
    let s_inv = s.clone().try_inverse().expect("invertible");
    let e = DMatrix::from_diagonal(&DVector::from_iterator(
        3,
        lambda.iter().map(|l| (l * t).exp()),
    ));
    s * e * s_inv * x0
}

#[test]
fn stiff_linear_system() {
    // On [0, 10] the slow mode e^{−t} decides the accuracy. rtol 1e-6, atol 1e-10: error bound
    // 1e-5 absolute (x is O(1)). RODAS4 must do it in far fewer steps than DOPRI5, whose step is
    // stability-limited to about 3.3/10⁴ s (≈ 3e4 steps); Auto must detect the stiffness.
    let (sys, s, lambda) = stiff_linear();
    let x0 = DVector::from_vec(vec![1.0, 2.0, 3.0]);
    let mut steps = Vec::new();
    for m in METHODS {
        let sol = solve(&sys, 0.0, &x0, 10.0, &opts(m, 1e-6, 1e-10, 101)).expect("solve");
        for (t, x) in sol.t.iter().zip(&sol.x) {
            let err = (x - stiff_exact(&s, &lambda, &x0, *t)).amax();
            assert!(err < 1e-5, "{m:?} t={t}: error {err:e}");
        }
        steps.push(sol.stats.steps_accepted);
        if m == Method::Auto {
            let at = sol.stats.switched_to_stiff_at.expect("stiffness detected");
            assert!(at < 0.1, "switched late, at {at}");
            assert_eq!(sol.stats.method_used, Method::Auto);
            assert!(sol.stats.jacobian_evaluations > 0);
        }
    }
    assert!(steps[0] > 10_000, "DOPRI5 steps {}", steps[0]);
    assert!(steps[1] < 300, "RODAS4 steps {}", steps[1]);
    assert!(steps[2] < 1_000, "Auto steps {}", steps[2]);
}

#[test]
fn auto_stays_explicit_on_a_non_stiff_problem() {
    let sys = Linear {
        a: DMatrix::from_element(1, 1, -1.0),
    };
    let sol = from_one(&sys, 5.0, &opts(Method::Auto, 1e-6, 1e-9, 11)).expect("solve");
    assert_eq!(sol.stats.method_used, Method::Dopri5);
    assert_eq!(sol.stats.switched_to_stiff_at, None);
    assert_eq!(sol.stats.jacobian_evaluations, 0);
}

#[test]
fn dense_output_between_steps() {
    // 1001 output points but far fewer steps: the grid values come from the continuous
    // extensions (order 4 for DOPRI5, 3 for RODAS4), accurate to about the step tolerance.
    let sys = Linear {
        a: DMatrix::from_element(1, 1, -1.0),
    };
    for m in [Method::Dopri5, Method::Rodas4] {
        let sol = from_one(&sys, 5.0, &opts(m, 1e-6, 1e-9, 1001)).expect("solve");
        assert!(
            sol.stats.steps_accepted < 200,
            "{m:?}: {} steps",
            sol.stats.steps_accepted
        );
        let worst = sol
            .t
            .iter()
            .zip(&sol.x)
            .map(|(t, x)| (x[0] - (-t).exp()).abs())
            .fold(0.0, f64::max);
        assert!(worst < 2e-5, "{m:?}: dense error {worst:e}");
        let dt = sol.t[1] - sol.t[0];
        assert!(sol.t.windows(2).all(|w| ((w[1] - w[0]) - dt).abs() < 1e-12));
        assert_eq!(*sol.t.last().expect("last"), 5.0);
    }
}

/// x' = u(t) with u a unit step at t = 0.5: x = max(0, t − 0.5).
struct StepDriven;

impl OdeSystem for StepDriven {
    fn dim(&self) -> usize {
        1
    }
    fn rhs(&self, t: f64, _x: &DVector<f64>, dx: &mut DVector<f64>) -> Result<()> {
        dx[0] = if t >= 0.5 { 1.0 } else { 0.0 };
        Ok(())
    }
}

#[test]
fn breakpoints_make_a_jump_exact() {
    // With the jump declared, each piece is a polynomial the methods integrate exactly
    // (to round-off, 1e-12), with no rejected steps at the edge.
    for m in METHODS {
        let o = Options {
            breakpoints: vec![0.5],
            ..opts(m, 1e-6, 1e-9, 21)
        };
        let sol = solve(&StepDriven, 0.0, &DVector::zeros(1), 1.0, &o).expect("solve");
        for (t, x) in sol.t.iter().zip(&sol.x) {
            assert!(
                (x[0] - (t - 0.5).max(0.0)).abs() < 1e-12,
                "{m:?} t={t}: {}",
                x[0]
            );
        }
        assert_eq!(sol.stats.steps_rejected, 0, "{m:?}");
    }
}

/// x' = x², x(0) = 1: x = 1/(1 − t) blows up at t = 1.
struct BlowUp;

impl OdeSystem for BlowUp {
    fn dim(&self) -> usize {
        1
    }
    fn rhs(&self, _t: f64, x: &DVector<f64>, dx: &mut DVector<f64>) -> Result<()> {
        dx[0] = x[0] * x[0];
        Ok(())
    }
    fn state_name(&self, _i: usize) -> String {
        "u".into()
    }
}

#[test]
fn divergence_is_reported_with_time_and_state() {
    for m in METHODS {
        let err = from_one(&BlowUp, 2.0, &opts(m, 1e-6, 1e-9, 11)).expect_err("must diverge");
        match err {
            Error::Simulation { time, reason } => {
                assert!((time - 1.0).abs() < 1e-3, "{m:?}: stopped at {time}");
                assert!(reason.contains("`u`"), "{m:?}: {reason}");
            }
            other => panic!("{m:?}: unexpected {other:?}"),
        }
    }
}

#[test]
fn max_steps_is_enforced() {
    let (sys, _, _) = stiff_linear();
    let o = Options {
        max_steps: 50,
        ..opts(Method::Dopri5, 1e-6, 1e-10, 11)
    };
    let err =
        solve(&sys, 0.0, &DVector::from_element(3, 1.0), 10.0, &o).expect_err("too many steps");
    assert!(matches!(err, Error::Simulation { ref reason, .. } if reason.contains("max_steps")));
}

#[test]
fn bad_options_name_the_field() {
    let sys = Linear {
        a: DMatrix::from_element(1, 1, -1.0),
    };
    let x0 = DVector::from_element(1, 1.0);
    let cases: [(Options, &str); 4] = [
        (
            Options {
                rtol: 0.0,
                ..Options::default()
            },
            "rtol",
        ),
        (
            Options {
                atol: f64::NAN,
                ..Options::default()
            },
            "atol",
        ),
        (
            Options {
                n_output: 1,
                ..Options::default()
            },
            "n_output",
        ),
        (
            Options {
                h_max: 0.0,
                ..Options::default()
            },
            "h_max",
        ),
    ];
    for (o, field) in cases {
        match solve(&sys, 0.0, &x0, 1.0, &o).expect_err(field) {
            Error::OutOfRange { field: f, .. } | Error::NotFinite { field: f, .. } => {
                assert_eq!(f, field)
            }
            other => panic!("{field}: {other:?}"),
        }
    }
    assert!(matches!(
        solve(&sys, 0.0, &DVector::zeros(2), 1.0, &Options::default()),
        Err(Error::Dimension { .. })
    ));
    assert!(matches!(
        solve(&sys, 1.0, &x0, 1.0, &Options::default()),
        Err(Error::OutOfRange { ref field, .. }) if field == "t_end"
    ));
}

/// Per-state absolute tolerances: equal entries reproduce the scalar `atol` exactly, a looser
/// tolerance on a state lets the solver take fewer steps, and a list of the wrong length or with
/// a bad entry is an error naming `state_atol`.
#[test]
fn per_state_absolute_tolerances() {
    let w = 2.0 * std::f64::consts::PI;
    let sys = Linear {
        a: DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -w * w, 0.0]),
    };
    let x0 = DVector::from_vec(vec![1.0, 0.0]);
    for m in METHODS {
        let scalar = solve(&sys, 0.0, &x0, 2.0, &opts(m, 1e-3, 1e-9, 41)).expect("scalar");
        let same = Options {
            state_atol: vec![1e-9, 1e-9],
            ..opts(m, 1e-3, 1.0, 41)
        };
        let listed = solve(&sys, 0.0, &x0, 2.0, &same).expect("listed");
        assert_eq!(scalar.x, listed.x, "{m:?}");
        let loose = Options {
            state_atol: vec![1e-9, 1e3],
            ..same.clone()
        };
        let loose = solve(&sys, 0.0, &x0, 2.0, &loose).expect("loose");
        assert!(
            loose.stats.steps_accepted < listed.stats.steps_accepted,
            "{m:?}: {} vs {}",
            loose.stats.steps_accepted,
            listed.stats.steps_accepted
        );
    }
    for bad in [vec![1e-9], vec![1e-9, 0.0]] {
        let o = Options {
            state_atol: bad,
            ..Options::default()
        };
        let message = solve(&sys, 0.0, &x0, 1.0, &o).expect_err("bad").to_string();
        assert!(message.contains("state_atol"), "{message}");
    }
}
