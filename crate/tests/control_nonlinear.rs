//! The controller inside the nonlinear LHMPD simulation (crate/src/control/nonlinear.rs), and the
//! assisted optimisation run on it (derivative-free, with progress and cancellation).

use servodyn::control::nonlinear::{simulate_loop_unchecked, NonlinearRun, NonlinearSettings};
use servodyn::control::optimise::OptimiseRequest;
use servodyn::control::request::LoopRequest;
use servodyn::lti::time_grid::TimeGrid;
use servodyn::optimize::{Control, Termination};

fn design(controller: &str) -> LoopRequest {
    serde_json::from_str(&format!(
        r#"{{"plant": {{"model": "lhmpd"}}, "controller": {controller}}}"#
    ))
    .unwrap()
}

const SETTINGS: NonlinearSettings = NonlinearSettings {
    amplitude: 0.5,
    bias_current: 0.0,
};

/// The P loop K_P = 0.1 A/cm simulated on `grid`.
fn p_loop(grid: TimeGrid) -> NonlinearRun {
    let p = design(r#"{"law": "p", "params": {"K_P": 0.1}}"#);
    simulate_loop_unchecked(&p, &SETTINGS, grid).unwrap()
}

/// The command is the law's output at every sample: i = K_P·(r − z) for a P law (1e-12 A), the
/// load moves toward the set point without passing it, and bad plants are refused.
#[test]
fn p_law_runs_inside_the_simulation() {
    let grid = TimeGrid::from_end(1.0, 2001).unwrap();
    let run = p_loop(grid);
    for (i, z) in run.current.iter().zip(&run.displacement) {
        assert!((i - 0.1 * (0.5 - z)).abs() < 1e-12);
    }
    assert!(run.displacement.windows(2).all(|w| w[1] >= w[0] - 1e-9));
    assert!(run.displacement.iter().all(|z| *z < 0.5));
    let lpm: LoopRequest = serde_json::from_str(r#"{"plant": {"model": "lpm"}}"#).unwrap();
    assert!(simulate_loop_unchecked(&lpm, &SETTINGS, grid)
        .unwrap_err()
        .to_string()
        .contains("LHMPD"));
}

/// The orifice flow ∝ y·|y| has no small-signal gain at the centred spool and the load force acts
/// on the piston, so a P loop keeps a steady error (z(1 s) = 0.428 cm of 0.5 cm at K_P = 0.1).
/// Integral action works against it but hunts slowly (stick–slip with the dead zone): PI
/// K_P = 0.2, K_I = 5 stays within 5 % of the set point at 1, 2 and 3 s; K_I = 20 loses the
/// loop (|z| > 5 cm within 3 s), which the linearised loop cannot show.
#[test]
fn integral_action_against_the_nonlinear_steady_error() {
    let grid = TimeGrid::from_end(3.0, 3001).unwrap();
    let p = p_loop(grid);
    assert!(
        (p.displacement[1000] - 0.4279).abs() < 1e-3,
        "{}",
        p.displacement[1000]
    );
    let pi = |ki: f64| {
        simulate_loop_unchecked(
            &design(&format!(
                r#"{{"law": "pi", "params": {{"K_P": 0.2, "K_I": {ki}}}}}"#
            )),
            &SETTINGS,
            grid,
        )
        .unwrap()
        .displacement
    };
    let good = pi(5.0);
    for k in [1000, 2000, 3000] {
        assert!(
            (good[k] - 0.5).abs() < 0.025,
            "z({}) = {}",
            k / 1000,
            good[k]
        );
    }
    assert!(pi(20.0).iter().any(|z| z.abs() > 5.0));
}

/// Optimising K_P on the nonlinear model: ITAE of z/r over 1 s, overshoot ≤ 10 %: the result is
/// feasible and better than the start, the history falls, and cancelling after 2 iterations
/// returns the best point so far.
#[test]
fn optimiser_on_the_nonlinear_model() {
    let mut r: OptimiseRequest = serde_json::from_str(
        r#"{"design": {"plant": {"model": "lhmpd"},
                       "controller": {"law": "pi", "params": {"K_P": 0.05, "K_I": 0.5}}},
            "parameters": [{"key": "controller.K_P", "lower": 0.01, "upper": 0.4},
                           {"key": "controller.K_I", "lower": 0, "upper": 5}],
            "objective": {"kind": "itae"},
            "constraints": [{"kind": "overshoot_max", "value": 10}],
            "t_end": 1, "n": 1001, "nonlinear": {"amplitude": 0.5},
            "options": {"xatol": 1e-3, "fatol": 1e-5, "max_evaluations": 120}}"#,
    )
    .unwrap();
    let out = r.run().unwrap();
    assert!(out.feasible, "{:?}", out.constraints);
    assert!(
        out.after.metrics.itae < 0.5 * out.before.metrics.itae,
        "{out:?}"
    );
    assert!(out.history.windows(2).all(|w| w[1] <= w[0]));
    assert!(out.after.metrics.overshoot.unwrap_or(0.0) <= 10.0);
    let mut calls = 0;
    let cancelled = r
        .run_with_progress(|_| {
            calls += 1;
            if calls == 2 {
                Control::Cancel
            } else {
                Control::Continue
            }
        })
        .unwrap();
    assert_eq!(cancelled.termination, Termination::Cancelled);
    r.t_end = None;
    assert!(r.run().unwrap_err().to_string().contains("t_end"));
}
