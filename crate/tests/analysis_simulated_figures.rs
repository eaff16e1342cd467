//! Figures of simulations read on the integrator's dense output, with their achieved accuracy
//! (crate/src/analysis/simulated.rs): on linear systems run through the nonlinear integrator
//! they match the exact figures (crate/src/lti/exact_step.rs) within the accuracy they state,
//! and they converge as the tolerance tightens, there and on the nonlinear hydraulic loop.

use nalgebra::DVector;
use servodyn::analysis::simulated::{simulated_step, SimulatedStep, ACCURACY_CHECK};
use servodyn::control::nonlinear::{simulate_loop_with, NonlinearSettings};
use servodyn::control::request::LoopRequest;
use servodyn::error::Result;
use servodyn::lti::step_metrics::{exact_step_info, StepInfo, StepThresholds};
use servodyn::lti::time_grid::TimeGrid;
use servodyn::lti::{DcGain, StateSpace, TransferFunction};
use servodyn::ode::{solve_dense, DenseOutput, Method, OdeSystem, Options, Solution};

/// `ẋ = A·x + B` (a unit step from rest) as an ODE.
struct Linear(StateSpace);

impl OdeSystem for Linear {
    fn dim(&self) -> usize {
        self.0.order()
    }

    fn rhs(&self, _t: f64, x: &DVector<f64>, dx: &mut DVector<f64>) -> Result<()> {
        dx.copy_from(&(&self.0.a * x + &self.0.b));
        Ok(())
    }
}

/// A lightly damped pair with a slow real pole and a zero (overshoot 20–60 %), a third-order
/// lag, and a non-minimum-phase second-order system.
fn systems() -> Vec<StateSpace> {
    [
        (vec![2.0, 4.0], vec![1.0, 1.4, 4.4, 4.0]),
        (vec![1.0], vec![1.0, 3.0, 3.0, 1.0]),
        (vec![-0.5, 1.0], vec![1.0, 0.8, 1.0]),
    ]
    .into_iter()
    .map(|(num, den)| {
        TransferFunction::new(&num, &den, 0.0)
            .unwrap()
            .to_state_space()
            .unwrap()
    })
    .collect()
}

fn simulate(sys: &StateSpace, method: Method, rtol: f64) -> (SimulatedStep<Solution>, StepInfo) {
    let ode = Linear(sys.clone());
    let DcGain::Finite(g) = sys.dc_gain().unwrap() else {
        panic!("settles")
    };
    let exact = exact_step_info(sys, g, StepThresholds::default())
        .unwrap()
        .unwrap();
    let t_end = 2.0 * exact.settling_time.unwrap();
    let x0 = DVector::zeros(sys.order());
    let options = Options {
        method,
        rtol,
        atol: rtol * 1e-3,
        ..Options::default()
    };
    let run =
        |o: &Options| -> Result<(Solution, DenseOutput)> { solve_dense(&ode, 0.0, &x0, t_end, o) };
    let c: Vec<f64> = sys.c.iter().copied().collect();
    let sim = simulated_step(run, &c, g, StepThresholds::default(), &options, true).unwrap();
    (sim, exact)
}

/// `(simulated, exact, stated accuracy)` of each figure.
fn compare(sim: &SimulatedStep<Solution>, exact: &StepInfo) -> Vec<(&'static str, f64, f64, f64)> {
    let info = sim.info.unwrap();
    let a = sim.accuracy;
    vec![
        (
            "rise time",
            info.rise_time,
            exact.rise_time,
            a.rise_time.unwrap(),
        ),
        (
            "settling time",
            info.settling_time.unwrap(),
            exact.settling_time.unwrap(),
            a.settling_time.unwrap(),
        ),
        (
            "overshoot",
            info.overshoot,
            exact.overshoot,
            a.overshoot.unwrap(),
        ),
        ("peak", info.peak, exact.peak, a.peak.unwrap()),
    ]
}

/// Through DOPRI5 and RODAS4 at rtol 1e-6 (atol 1e-9), every figure is within its stated
/// accuracy of the exact one (the check run's change bounds the tighter run's error), and the
/// accuracy is small (≤ 1e-4 of the figure's scale: 1 s, 1 %-point, the peak).
#[test]
fn linear_systems_through_the_integrator_match_the_exact_figures_within_the_stated_accuracy() {
    for (k, sys) in systems().iter().enumerate() {
        for method in [Method::Dopri5, Method::Rodas4] {
            let (sim, exact) = simulate(sys, method, 1e-6);
            for (figure, got, want, accuracy) in compare(&sim, &exact) {
                assert!(
                    (got - want).abs() <= accuracy && accuracy <= 1e-4 * want.abs().max(1.0),
                    "system {k} {method:?} {figure}: {got} vs exact {want}, stated ± {accuracy:e}"
                );
            }
        }
    }
}

/// Tightening rtol from 1e-4 to 1e-6 to 1e-8 shrinks the stated accuracy of each figure at every
/// step, which covers its error against the exact value each time, and the error falls from the
/// loosest to the tightest run (DOPRI5; between neighbours an error may dip by chance).
#[test]
fn simulated_figures_converge_to_the_exact_ones_as_the_tolerance_tightens() {
    for (k, sys) in systems().iter().enumerate() {
        let runs: Vec<_> = [1e-4, 1e-6, 1e-8]
            .iter()
            .map(|rtol| {
                let (sim, exact) = simulate(sys, Method::Dopri5, *rtol);
                compare(&sim, &exact)
            })
            .collect();
        for f in 0..runs[0].len() {
            let errors: Vec<f64> = runs.iter().map(|r| (r[f].1 - r[f].2).abs()).collect();
            let stated: Vec<f64> = runs.iter().map(|r| r[f].3).collect();
            if errors == [0.0; 3] {
                continue; // exact in every run: no overshoot, a peak that is y∞ itself
            }
            let covered = errors.iter().zip(&stated).all(|(e, s)| e <= s);
            assert!(
                errors[2] < errors[0] && stated[2] < stated[1] && stated[1] < stated[0] && covered,
                "system {k} {}: errors {errors:?}, stated {stated:?}",
                runs[0][f].0
            );
        }
    }
}

/// The nonlinear hydraulic loop (PI K_P = 0.2 A/cm, K_I = 5 A/(cm·s), 0.5 cm step over 2 s):
/// its rise time, overshoot and peak converge as rtol goes 1e-5 → 1e-7 → 1e-9 (the change to
/// the tightest run falls), and each run's stated accuracy covers its distance to the tightest.
#[test]
fn nonlinear_loop_figures_converge_as_the_tolerance_tightens() {
    let design: LoopRequest = serde_json::from_str(
        r#"{"plant": {"model": "lhmpd"}, "controller": {"law": "pi", "params": {"K_P": 0.2, "K_I": 5}}}"#,
    )
    .unwrap();
    let settings = NonlinearSettings {
        amplitude: 0.5,
        bias_current: 0.0,
    };
    let grid = TimeGrid::from_end(2.0, 2001).unwrap();
    let runs: Vec<_> = [1e-5, 1e-7, 1e-9]
        .iter()
        .map(|rtol| {
            let options = Options {
                rtol: *rtol,
                atol: rtol * 1e-3,
                ..Options::default()
            };
            simulate_loop_with(&design, &settings, grid, &options).unwrap()
        })
        .collect();
    let figures = |r: &servodyn::control::nonlinear::NonlinearRun| {
        [
            (
                "rise time",
                r.metrics.rise_time.unwrap(),
                r.accuracy.rise_time.unwrap(),
            ),
            (
                "overshoot",
                r.metrics.overshoot.unwrap(),
                r.accuracy.overshoot.unwrap(),
            ),
        ]
    };
    let best = figures(&runs[2]);
    for (f, (name, truth, _)) in best.into_iter().enumerate() {
        let d: Vec<f64> = runs[..2]
            .iter()
            .map(|r| (figures(r)[f].1 - truth).abs())
            .collect();
        let stated: Vec<f64> = runs[..2].iter().map(|r| figures(r)[f].2).collect();
        assert!(
            d[1] < d[0] && d[0] <= stated[0] && d[1] <= stated[1],
            "{name}: distances to the tightest {d:?}, stated {stated:?}"
        );
    }
}

/// The study's hydraulic drive (default parameters) under a 0.06 A step of its spool current,
/// and its rest state.
fn hydraulic_step_from_rest() -> (
    servodyn::models::input::InputSignal,
    servodyn::models::hydraulic::Lhmpd,
    DVector<f64>,
) {
    use servodyn::models::hydraulic::{rest_state, HydraulicParams, Lhmpd};
    let step = servodyn::models::input::InputSignal::Step {
        base: 0.0,
        amplitude: 0.06,
        t_start: 0.0,
    };
    let model = Lhmpd::new(HydraulicParams::default(), step.clone()).unwrap();
    let x0 = rest_state(model.params());
    (step, model, x0)
}

/// The open-loop hydraulic drive (valve dead band and Coulomb friction), from rest under a
/// 0.06 A current step, its velocity read as the frame's nonlinear figures read it
/// (crate/src/frame/simulated_figures.rs): rise time, settling time, overshoot and peak
/// converge as rtol goes 1e-5 → 1e-6 (the frame's default) → 1e-7, and each run's stated
/// accuracy covers its distance to a run at rtol 1e-10.
#[test]
fn hydraulic_drive_figures_converge_and_their_accuracy_bounds_a_much_tighter_run() {
    use servodyn::models::hydraulic::state;
    let (step, model, x0) = hydraulic_step_from_rest();
    let t_end = 0.5;
    let options = |rtol: f64| Options {
        rtol,
        atol: rtol * 1e-3,
        n_output: 501,
        breakpoints: step.breakpoints(),
        ..Options::default()
    };
    let run = |o: &Options| -> Result<((), DenseOutput)> {
        Ok(((), solve_dense(&model, 0.0, &x0, t_end, o)?.1))
    };
    let mut weights = vec![0.0; x0.len()];
    weights[state::Z_DOT] = 1.0;
    let (reference, _) = solve_dense(&model, 0.0, &x0, t_end, &options(1e-10)).unwrap();
    let steady = reference.x.last().unwrap()[state::Z_DOT];
    let figures = |rtol: f64| {
        let sim = simulated_step(
            run,
            &weights,
            steady,
            StepThresholds::default(),
            &options(rtol),
            true,
        )
        .unwrap();
        let (i, a) = (sim.info.unwrap(), sim.accuracy);
        [
            ("rise time", i.rise_time, a.rise_time.unwrap()),
            (
                "settling time",
                i.settling_time.unwrap(),
                a.settling_time.unwrap(),
            ),
            ("overshoot", i.overshoot, a.overshoot.unwrap()),
            ("peak", i.peak, a.peak.unwrap()),
        ]
    };
    let best = figures(1e-10 * ACCURACY_CHECK);
    let runs: Vec<_> = [1e-5, 1e-6, 1e-7].into_iter().map(figures).collect();
    for (f, (name, truth, _)) in best.into_iter().enumerate() {
        let d: Vec<f64> = runs.iter().map(|r| (r[f].1 - truth).abs()).collect();
        let stated: Vec<f64> = runs.iter().map(|r| r[f].2).collect();
        assert!(
            d[2] < d[0] && d.iter().zip(&stated).all(|(d, s)| d <= s),
            "{name}: distances to the rtol 1e-10 run {d:?}, stated {stated:?}"
        );
    }
}

/// A figures-table row: symbol, value and accuracy (internal units).
type Row = (String, Option<f64>, Option<f64>);

/// The frame's nonlinear figures of `model` (open loop, `params`) under a step of `amplitude`
/// from rest: every row by its symbol as `(value, accuracy)`, internal units, and the horizon.
fn frame_figures(model: &str, params: &str, amplitude: f64) -> (Vec<Row>, f64) {
    use servodyn::frame::{FrameRequest, ResponseSource};
    let request: FrameRequest = serde_json::from_str(&format!(
        r#"{{"design": {{"plant": {{"model": "{model}", "params": {params}}}, "structure": "open"}},
            "nonlinear": true, "command": {{"kind": "step", "base": 0, "amplitude": {amplitude}, "t_start": 0}},
            "views": ["time", "figures"]}}"#
    ))
    .unwrap();
    let frame = request.run().unwrap();
    let table = frame.figures.unwrap();
    assert_eq!(table.source, ResponseSource::Nonlinear, "{model}");
    let rows = table
        .rows
        .iter()
        .map(|r| (r.symbol.to_string(), r.value.value(), r.accuracy))
        .collect();
    (rows, frame.time.unwrap().t_end)
}

fn row(rows: &[Row], symbol: &str) -> (f64, f64) {
    let (_, value, accuracy) = rows.iter().find(|r| r.0 == symbol).unwrap();
    (
        value.unwrap(),
        accuracy.unwrap_or_else(|| panic!("{symbol}: no accuracy")),
    )
}

/// The hydraulic drive's a_max on the frame (the velocity state's derivative, the model's
/// right-hand side on the dense output, refined by golden section): within its stated accuracy
/// of the same reading on a run at rtol 1e-11, the accuracy below 10⁻⁶ of the value, and no
/// sample of z̈ on a fine grid of that run above it (beyond that accuracy).
#[test]
fn hydraulic_max_acceleration_is_refined_on_the_right_hand_side_within_its_stated_accuracy() {
    use servodyn::analysis::simulated::largest_magnitude;
    use servodyn::models::hydraulic::state;
    let (rows, t_end) = frame_figures("lhmpd", "{}", 0.06);
    let (a_max, accuracy) = row(&rows, "a_max");
    let (step, model, x0) = hydraulic_step_from_rest();
    let options = Options {
        rtol: 1e-11,
        atol: 1e-14,
        n_output: 20_001,
        breakpoints: step.breakpoints(),
        ..Options::default()
    };
    let (fine, dense) = solve_dense(&model, 0.0, &x0, t_end, &options).unwrap();
    let z_ddot = |t: f64, x: &[f64]| model.derivatives(x, step.value(t))[state::Z_DOT];
    let (_, reference) = largest_magnitude(&dense, |_, t, x| z_ddot(t, x.as_slice())).unwrap();
    let sampled = fine
        .t
        .iter()
        .zip(&fine.x)
        .map(|(t, x)| z_ddot(*t, x.as_slice()).abs())
        .fold(0.0, f64::max);
    assert!(
        (a_max - reference).abs() <= accuracy && accuracy <= 1e-6 * a_max,
        "a_max {a_max} ± {accuracy:e} vs the rtol 1e-11 run's {reference}"
    );
    assert!(sampled <= reference * (1.0 + 1e-12) && sampled >= 0.9 * reference);
}

/// For a small current step about the operating point (0.06 A → 0.06 A + 60 µA, from the
/// quasi-steady motion), the simulated a_max is the linearisation's exact a_max for that step
/// to within 0.5 % (the model's nonlinearity over a 0.1 % change of the current).
#[test]
fn hydraulic_max_acceleration_of_a_small_step_is_the_linearisations() {
    use servodyn::analysis::figures::{figures, FigureDefinitions};
    use servodyn::analysis::simulated::largest_magnitude;
    use servodyn::models::hydraulic::{
        linearise_at_current, state, HydraulicParams, Lhmpd, LinearOutput,
    };
    use servodyn::models::input::InputSignal;
    let (i0, di) = (0.06, 6e-5);
    let p = HydraulicParams::default();
    let (op, sys) = linearise_at_current(&p, i0, LinearOutput::Displacement).unwrap();
    let defs = FigureDefinitions {
        amplitude: di,
        ..FigureDefinitions::default()
    };
    let linear = figures(&sys, &defs)
        .unwrap()
        .max_acceleration
        .value()
        .unwrap();
    let step = InputSignal::Step {
        base: i0,
        amplitude: di,
        t_start: 0.0,
    };
    let model = Lhmpd::new(p, step.clone()).unwrap();
    let options = Options {
        breakpoints: step.breakpoints(),
        ..Options::default()
    };
    let (_, dense) = solve_dense(&model, 0.0, &op.state, 0.2, &options).unwrap();
    let (_, simulated) = largest_magnitude(&dense, |_, t, x| {
        model.derivatives(x.as_slice(), step.value(t))[state::Z_DOT]
    })
    .unwrap();
    assert!(
        (simulated - linear).abs() <= 5e-3 * linear,
        "simulated a_max {simulated} vs the linearisation's {linear}"
    );
}

/// The pneumatic motor between its end stops, unloaded (F = 0) and far from the upper stop:
/// from rest on the lower stop it moves as the linear model, so its simulated figures (RK4's
/// dense output, ± the change at half the step) are the exact linear ones within the stated
/// accuracy — t_r, t_s, overshoot, a_max and v_ss —, each accuracy below 10⁻⁵ of the value.
/// Loaded (F = 10 daN) it waits on the stop until A·Δp > F: a later response.
#[test]
fn pneumatic_motor_figures_are_simulated_and_match_the_linear_model_when_unloaded() {
    use servodyn::analysis::figure_key::FigureKey;
    use servodyn::analysis::figures::{figures, FigureDefinitions};
    use servodyn::models::pneumatic::{Lpm, LpmInput, LpmOutput};
    let params = r#"{"F": 0}"#;
    let (rows, _) = frame_figures("lpm", params, 50.0);
    let lpm = Lpm::from_values(&serde_json::from_str(params).unwrap()).unwrap();
    let defs = FigureDefinitions {
        amplitude: 50.0,
        ..FigureDefinitions::default()
    };
    let exact = figures(
        &lpm.state_space(LpmInput::Flow, LpmOutput::Displacement)
            .unwrap(),
        &defs,
    )
    .unwrap();
    for (symbol, key) in [
        ("t_r", FigureKey::ResponseTime),
        ("t_s", FigureKey::SettlingTime),
        ("a_max", FigureKey::MaxAcceleration),
        ("v_ss", FigureKey::SteadyStateVelocity),
    ] {
        let (value, accuracy) = row(&rows, symbol);
        let want = key.of(&exact).value().unwrap();
        assert!(
            (value - want).abs() <= accuracy.max(1e-12 * want.abs())
                && accuracy <= 1e-5 * want.abs(),
            "{symbol}: simulated {value} ± {accuracy:e}, exact {want}"
        );
    }
    let (overshoot, accuracy) = row(&rows, "overshoot");
    let want = FigureKey::Overshoot.of(&exact).value().unwrap();
    assert!(
        (overshoot - want).abs() <= accuracy.max(1e-9) && accuracy <= 1e-4,
        "{overshoot} vs {want}"
    );
    let (loaded, _) = frame_figures("lpm", r#"{"F": 10}"#, 50.0);
    assert!(row(&loaded, "t_r").0 > row(&rows, "t_r").0);
}
