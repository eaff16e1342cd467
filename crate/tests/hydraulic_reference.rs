//! LHMPD against the independent Python model of tests/reference/gen_hydraulic_fixtures.py
//! (scipy solve_ivp DOP853, rtol 1e-10, atol 1e-13).

mod support;

use nalgebra::DMatrix;
use serde_json::Value;
use servodyn::models::hydraulic::{
    linearise_at_current, rest_state, simulate, HydraulicParams, Lhmpd, LinearOutput,
};
use servodyn::models::input::InputSignal;
use servodyn::ode::{Method, Options};
use support::floats;

fn fixture() -> Value {
    support::fixture("hydraulic.json")
}

/// Parameters from the fixture (so the two implementations share one value set).
fn params(fx: &Value) -> HydraulicParams {
    let mut p = HydraulicParams::default();
    for (key, value) in fx["params"].as_object().expect("params") {
        p.set(key, value.as_f64().expect("number"))
            .expect("valid parameter");
    }
    p
}

/// Largest deviation from the reference relative to each state's largest magnitude over the
/// sampled trajectory (a state tolerance that treats small and large states alike).
fn worst_relative_deviation(fx: &Value, name: &str, opts: &Options) -> f64 {
    let traj = &fx["trajectories"][name];
    let input: InputSignal = serde_json::from_value(traj["input"].clone()).expect("input");
    let p = params(fx);
    let model = Lhmpd::new(p.clone(), input).expect("model");
    let o = Options {
        n_output: 101,
        ..opts.clone()
    };
    let r = simulate(&model, &rest_state(&p), 0.5, &o).expect("simulation");
    let times = floats(&traj["t"]);
    let reference: Vec<Vec<f64>> = traj["x"]
        .as_array()
        .expect("x")
        .iter()
        .map(floats)
        .collect();
    let scale: Vec<f64> = (0..7)
        .map(|k| reference.iter().map(|x| x[k].abs()).fold(1e-12, f64::max))
        .collect();
    let mut worst = 0.0_f64;
    for (t, x_ref) in times.iter().zip(&reference) {
        let idx = (t / 0.005).round() as usize;
        assert!((r.t[idx] - t).abs() < 1e-12);
        let ours = [
            r.pilot_position[idx],
            f64::NAN,
            r.spool_position[idx],
            f64::NAN,
            r.pressure[idx],
            r.displacement[idx],
            r.velocity[idx],
        ];
        for k in [0, 2, 4, 5, 6] {
            worst = worst.max((ours[k] - x_ref[k]).abs() / scale[k]);
        }
    }
    worst
}

fn options(method: Method, rtol: f64) -> Options {
    Options {
        method,
        rtol,
        atol: rtol * 1e-3,
        ..Options::default()
    }
}

#[test]
fn trajectories_match_scipy_at_tight_tolerance() {
    // Both sides at rtol 1e-10: observed worst deviation 3e-8 of each state's range; 1e-6
    // leaves room for the amplification of local errors by the lightly damped (ζ ≈ 0.06)
    // hydraulic mode while still catching any modelling difference (a wrong reading gives
    // deviations of order 1e-2 or more).
    let fx = fixture();
    for name in ["step", "pulse", "cycle"] {
        for method in [Method::Dopri5, Method::Rodas4, Method::Auto] {
            let dev = worst_relative_deviation(&fx, name, &options(method, 1e-10));
            assert!(dev < 1e-6, "{name} {method:?}: deviation {dev:e}");
        }
    }
}

#[test]
fn trajectories_match_scipy_at_default_tolerance() {
    // rtol 1e-6 (the benchmark setting): observed worst 1.1e-4 (DOPRI5, pulse); bound 1e-3.
    let fx = fixture();
    for name in ["step", "pulse", "cycle"] {
        for method in [Method::Dopri5, Method::Rodas4, Method::Auto] {
            let dev = worst_relative_deviation(&fx, name, &options(method, 1e-6));
            assert!(dev < 1e-3, "{name} {method:?}: deviation {dev:e}");
        }
    }
}

/// Eigenvalues sorted by (real, imaginary) part, as the fixture stores them.
fn sorted_poles(a: &DMatrix<f64>) -> Vec<(f64, f64)> {
    let mut poles: Vec<(f64, f64)> = a
        .complex_eigenvalues()
        .iter()
        .map(|z| (z.re, z.im))
        .collect();
    poles.sort_by(|p, q| p.0.total_cmp(&q.0).then(p.1.total_cmp(&q.1)));
    poles
}

#[test]
fn linearisation_matches_python_jacobian_and_poles() {
    let fx = fixture();
    let lin = &fx["linearisation"];
    let p = params(&fx);
    let (op, ss) = linearise_at_current(&p, 0.06, LinearOutput::Velocity).expect("linearise");
    // Operating point: both sides solve the same 4 equations to ~1e-14; 1e-9 relative.
    for (ours, theirs) in op.state.iter().zip(floats(&lin["x_op"])) {
        assert!(
            (ours - theirs).abs() <= 1e-9 * theirs.abs().max(1e-3),
            "{ours} vs {theirs}"
        );
    }
    // A: two central-difference Jacobians with different step rules (error ~δ² ≈ 1e-11 of
    // the curvature); entries compared relative to the largest entry of their row: observed
    // 1.3e-10, bound 1e-6.
    let a_ref: Vec<Vec<f64>> = lin["a"].as_array().expect("a").iter().map(floats).collect();
    for (i, row) in a_ref.iter().enumerate() {
        let row_scale = row.iter().fold(1e-300_f64, |m, v| m.max(v.abs()));
        for (j, v) in row.iter().enumerate() {
            let d = (ss.a[(i, j)] - v).abs() / row_scale;
            assert!(d < 1e-6, "A[{i}][{j}] = {} vs {v}", ss.a[(i, j)]);
        }
    }
    // Poles: observed 2.6e-6 s⁻¹ apart (4e-10 of the largest, 6237 s⁻¹); bound 1e-7 · 6237.
    let re = floats(&lin["poles_re"]);
    let im = floats(&lin["poles_im"]);
    for ((ours_re, ours_im), (r, i)) in sorted_poles(&ss.a).into_iter().zip(re.into_iter().zip(im))
    {
        let d = ((ours_re - r).powi(2) + (ours_im - i).powi(2)).sqrt();
        assert!(d < 1e-7 * 6237.0, "pole {ours_re}+{ours_im}j vs {r}+{i}j");
    }
}

#[test]
fn poles_are_those_of_the_seed_notes() {
    // SEED-NOTES: −6237, −430, −500 ± 401j, −35.5 ± 593j and 0, quoted to 3–4 digits; we ask
    // for agreement within half a unit of the last quoted digit (±0.5, ±0.05 for −35.5).
    let (_, ss) = linearise_at_current(&HydraulicParams::default(), 0.06, LinearOutput::Velocity)
        .expect("linearise");
    // The integrator pole must be 0 to round-off (1e-9 s⁻¹).
    let expected = [
        (-6237.0, 0.5, 0.0, 0.5),
        (-500.0, 0.5, -401.0, 0.5),
        (-500.0, 0.5, 401.0, 0.5),
        (-430.0, 0.5, 0.0, 0.5),
        (-35.5, 0.05, -593.0, 0.5),
        (-35.5, 0.05, 593.0, 0.5),
        (0.0, 1e-9, 0.0, 1e-9),
    ];
    for ((re, im), (er, tol_re, ei, tol_im)) in sorted_poles(&ss.a).into_iter().zip(expected) {
        assert!(
            (re - er).abs() <= tol_re && (im - ei).abs() <= tol_im,
            "{re}+{im}j vs {er}+{ei}j"
        );
    }
}
