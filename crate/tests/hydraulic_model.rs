//! LHMPD behaviour: parameters, friction regularisation, the pilot stop, linear vs nonlinear.

use nalgebra::{DMatrix, DVector};
use servodyn::error::{Error, Result};
use servodyn::models::hydraulic::{
    linearise_at_current, rest_state, simulate, state, HydraulicParams, Lhmpd, LinearOutput, SPECS,
};
use servodyn::models::input::InputSignal;
use servodyn::ode::{solve, Method, OdeSystem, Options};
use servodyn::params::Quantity;

#[test]
fn metadata_defaults_units_and_assumed_flags() {
    let p = HydraulicParams::default();
    assert_eq!(SPECS.len(), p.values().len());
    for (spec, v) in SPECS.iter().zip(p.values()) {
        assert_eq!(spec.default, v, "{}", spec.key);
        assert!(
            spec.min <= v && v <= spec.max,
            "{} default out of range",
            spec.key
        );
    }
    let spec = |k: &str| SPECS.iter().find(|s| s.key == k).expect(k);
    // The study's millimetre values held in cm.
    assert_eq!(
        (spec("d").default, spec("d").quantity),
        (1.0, Quantity::Length)
    );
    assert_eq!(spec("x0").default, 0.07);
    assert_eq!(spec("D").default, 1.6);
    assert_eq!(spec("D_m").default, 6.3);
    assert_eq!(spec("d_rod").default, 3.6);
    assert_eq!(spec("phi").quantity, Quantity::Angle);
    for k in [
        "E", "c_d", "k", "h_s", "c_fu", "rho", "F", "d_rod", "p_r", "p_tank", "v_eps",
    ] {
        assert!(spec(k).assumed, "{k} must be marked assumed");
    }
    for k in [
        "k_m", "d", "k_e", "x0", "m", "h", "m_s", "p0", "D", "phi", "D_m", "a_m", "b_m", "V", "M",
    ] {
        assert!(!spec(k).assumed, "{k} is a stand value");
    }
    // Masses, volumes and areas must be positive.
    for k in ["m", "m_s", "M", "V", "D", "D_m", "d", "x0"] {
        assert!(spec(k).min > 0.0, "{k}");
    }
    assert!(
        (p.area_rod_side() - 20.99).abs() < 0.01,
        "A2 = {}",
        p.area_rod_side()
    );
}

#[test]
fn bad_parameters_name_the_field_and_range() {
    let mut p = HydraulicParams::default();
    match p.set("M", 0.0) {
        Err(Error::OutOfRange { field, min, .. }) => assert_eq!((field.as_str(), min), ("M", 1e-5)),
        other => panic!("{other:?}"),
    }
    assert!(
        matches!(p.set("V", f64::NAN), Err(Error::NotFinite { ref field, .. }) if field == "V")
    );
    assert!(matches!(p.set("nope", 1.0), Err(Error::Invalid { ref what }) if what.contains("b_m")));
    p.d_rod = 7.0; // wider than the 63 mm bore
    assert!(matches!(p.validate(), Err(Error::Invalid { ref what })
        if what.starts_with("d_rod = 7 and D_m = 6.3 conflict") && what.contains("d_rod ≤ 0.99·D_m")));
    let input = InputSignal::Step {
        base: 0.0,
        amplitude: 0.06,
        t_start: 0.0,
    };
    assert!(Lhmpd::new(p, input).is_err());
    let too_strong = InputSignal::Step {
        base: 0.0,
        amplitude: 5.0,
        t_start: 0.0,
    };
    assert!(matches!(
        Lhmpd::new(HydraulicParams::default(), too_strong),
        Err(Error::OutOfRange { ref field, .. }) if field == "input.amplitude"
    ));
}

fn cycle() -> InputSignal {
    InputSignal::Cycle {
        base: 0.0,
        amplitude: 0.05,
        t_start: 0.01,
        stroke_time: 0.15,
        dwell: 0.05,
        return_time: 0.15,
    }
}

#[test]
fn friction_regularisation_does_not_chatter_at_reversals() {
    // The cycle reverses the load, and while the valve is closed the lightly damped oil
    // spring swings ż through zero every half period (≈ 5 ms). Each crossing passes the
    // friction band |ż| < v_ε in ~20 µs, which the step control must resolve. Chattering would
    // show as a step-size collapse at the crossings and as a velocity whose increments
    // disagree with the acceleration the model reports. Bounds: at most 12 rejected steps per
    // zero crossing of ż (observed 5.2 for DOPRI5, 7.9 for RODAS4), and on a 0.1 ms grid every velocity increment matches
    // the trapezoidal integral of z̈ to 2 % of the largest increment.
    let p = HydraulicParams::default();
    let model = Lhmpd::new(p.clone(), cycle()).expect("model");
    for method in [Method::Dopri5, Method::Rodas4, Method::Auto] {
        let o = Options {
            method,
            n_output: 5001,
            ..Options::default()
        };
        let r = simulate(&model, &rest_state(&p), 0.5, &o).expect("simulation");
        let s = &r.stats;
        let crossings = r.velocity.windows(2).filter(|w| w[0] * w[1] < 0.0).count();
        assert!(crossings >= 2, "the cycle must reverse the load");
        assert!(
            s.steps_rejected <= 12 * crossings,
            "{method:?}: {crossings} crossings, {s:?}"
        );
        let dt = r.t[1] - r.t[0];
        let increments: Vec<f64> = r.velocity.windows(2).map(|w| w[1] - w[0]).collect();
        let largest = increments.iter().fold(0.0_f64, |m, d| m.max(d.abs()));
        for (k, dv) in increments.iter().enumerate() {
            let trapezoid = 0.5 * dt * (r.acceleration[k] + r.acceleration[k + 1]);
            assert!(
                (dv - trapezoid).abs() < 0.02 * largest,
                "{method:?} t={}",
                r.t[k]
            );
        }
    }
}

#[test]
fn a_sharper_friction_is_still_integrable() {
    // v_ε = 1e-4 cm/s (100× sharper): the stiff method still finishes without chattering.
    let mut p = HydraulicParams::default();
    p.set("v_eps", 1e-4).expect("valid");
    let model = Lhmpd::new(p.clone(), cycle()).expect("model");
    let o = Options {
        method: Method::Rodas4,
        ..Options::default()
    };
    let r = simulate(&model, &rest_state(&p), 0.5, &o).expect("simulation");
    assert!(r.stats.steps_accepted < 5000, "{:?}", r.stats);
}

#[test]
fn pilot_stop_saturates_the_pressure_split() {
    // Above the fold (~0.11 A) the pilot passes x₀, r clips to 1, Δp = p₀ and p₀ − p₁ = 0, so
    // the distributor settles where k·y = p₀·πD²/4: y = 20·π·1.6²/4 / 50 = 0.80425 cm.
    let p = HydraulicParams::default();
    let step = InputSignal::Step {
        base: 0.0,
        amplitude: 0.3,
        t_start: 0.0,
    };
    let model = Lhmpd::new(p.clone(), step).expect("model");
    let r = simulate(&model, &rest_state(&p), 0.2, &Options::default()).expect("simulation");
    let y_end = *r.spool_position.last().expect("end");
    let expected = p.p0 * std::f64::consts::PI * p.dd * p.dd / 4.0 / p.k;
    assert!(
        (y_end - expected).abs() < 1e-6,
        "y = {y_end}, expected {expected}"
    );
    assert!(*r.pilot_position.last().expect("end") > p.x0);
}

#[test]
fn acceleration_output_is_the_model_rhs() {
    let p = HydraulicParams::default();
    let model = Lhmpd::new(p.clone(), cycle()).expect("model");
    let r = simulate(&model, &rest_state(&p), 0.3, &Options::default()).expect("simulation");
    let k = 120;
    let x = [
        r.pilot_position[k],
        0.0,
        r.spool_position[k],
        0.0,
        r.pressure[k],
        r.displacement[k],
        r.velocity[k],
    ];
    // z̈ depends only on p_s and ż, so the other (unreported) states do not matter here.
    let expected = model.derivatives(&x, r.current[k])[state::Z_DOT];
    assert_eq!(r.acceleration[k], expected);
    assert!(r
        .acceleration
        .iter()
        .chain(&r.velocity)
        .all(|v| v.is_finite()));
}

#[test]
fn failures_report_when() {
    let p = HydraulicParams::default();
    let model = Lhmpd::new(p.clone(), cycle()).expect("model");
    let o = Options {
        max_steps: 20,
        ..Options::default()
    };
    match simulate(&model, &rest_state(&p), 0.5, &o) {
        Err(Error::Simulation { time, reason }) => {
            assert!(
                time > 0.0 && time < 0.5 && reason.contains("max_steps"),
                "{time} {reason}"
            )
        }
        other => panic!("{other:?}"),
    }
    assert!(simulate(&model, &rest_state(&p), -1.0, &o).is_err());
}

/// The linear model δẋ = A δx + B δi for a constant δi.
struct LinearModel {
    a: DMatrix<f64>,
    b: DVector<f64>,
    di: f64,
}

impl OdeSystem for LinearModel {
    fn dim(&self) -> usize {
        self.b.len()
    }
    fn rhs(&self, _t: f64, x: &DVector<f64>, dx: &mut DVector<f64>) -> Result<()> {
        dx.copy_from(&(&self.a * x + &self.b * self.di));
        Ok(())
    }
    fn jacobian(&self, _t: f64, _x: &DVector<f64>, j: &mut DMatrix<f64>) -> Result<()> {
        j.copy_from(&self.a);
        Ok(())
    }
}

/// Largest |δż_nonlinear − δż_linear| over 0.3 s, relative to the largest |δż_linear|, for a
/// current step of `di` A on top of the quasi-steady motion at 0.06 A.
fn linear_vs_nonlinear(di: f64) -> f64 {
    let p = HydraulicParams::default();
    let (op, ss) = linearise_at_current(&p, 0.06, LinearOutput::Velocity).expect("linearise");
    let tight = Options {
        method: Method::Rodas4,
        rtol: 1e-10,
        atol: 1e-13,
        n_output: 301,
        ..Options::default()
    };
    let step = InputSignal::Step {
        base: 0.06,
        amplitude: di,
        t_start: 0.0,
    };
    let model = Lhmpd::new(p, step).expect("model");
    let nl = simulate(&model, &op.state, 0.3, &tight).expect("nonlinear");
    let lin_sys = LinearModel {
        a: ss.a.clone(),
        b: ss.b.clone(),
        di,
    };
    let lin = solve(&lin_sys, 0.0, &DVector::zeros(7), 0.3, &tight).expect("linear");
    let v_op = op.state[state::Z_DOT];
    let dv_lin: Vec<f64> = lin.x.iter().map(|x| (ss.c.clone() * x)[0]).collect();
    let scale = dv_lin.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    nl.velocity
        .iter()
        .zip(&dv_lin)
        .map(|(v, dl)| ((v - v_op) - dl).abs() / scale)
        .fold(0.0, f64::max)
}

#[test]
fn linear_and_nonlinear_agree_for_a_small_step() {
    // δi = 0.5 mA (0.8 % of i₀) on the quasi-steady motion at 0.06 A; velocity deviations over
    // 0.3 s. The linearisation error is second order in δi, so relative to the response it
    // grows like δi: observed 0.86 % at 0.5 mA, 3.5 % at 2 mA. Bound 1.5 % for the small step,
    // and the 4× larger step must deviate at least 3× more (so the comparison can fail).
    let small = linear_vs_nonlinear(0.0005);
    let large = linear_vs_nonlinear(0.002);
    assert!(small < 0.015, "relative deviation {small:e}");
    assert!(large > 3.0 * small, "{large:e} vs {small:e}");
}

#[test]
fn analytic_jacobian_matches_central_differences() {
    // At states along a cycle (valve open both ways, load moving and near rest): every entry
    // within 1e-6 of the largest entry of its row (central differences, step 6e-6 relative,
    // are accurate to ~1e-9 here; the analytic form must agree to well within that bound).
    use servodyn::ode::central_difference_jacobian;
    let p = HydraulicParams::default();
    let model = Lhmpd::new(p.clone(), cycle()).expect("model");
    let o = Options {
        n_output: 51,
        ..Options::default()
    };
    let r = simulate(&model, &rest_state(&p), 0.5, &o).expect("simulation");
    let scale = DVector::from_vec(vec![0.1, 10.0, 0.1, 10.0, p.p0, 1.0, 10.0]);
    let mut checked = 0;
    for k in (3..50).step_by(4) {
        let x = DVector::from_vec(vec![
            r.pilot_position[k],
            0.01,
            r.spool_position[k],
            0.5,
            r.pressure[k],
            r.displacement[k],
            r.velocity[k],
        ]);
        if x[state::Y].abs() < 1e-4 || x[state::Z_DOT].abs() < 0.05 {
            continue; // stay clear of the kinks at y = 0 and of the friction band
        }
        let mut exact = DMatrix::zeros(7, 7);
        model.jacobian(0.0, &x, &mut exact).expect("jacobian");
        let mut fd = DMatrix::zeros(7, 7);
        central_difference_jacobian(&model, 0.0, &x, &scale, 6e-6, &mut fd).expect("fd");
        for i in 0..7 {
            let row = fd.row(i).amax().max(1e-300);
            for c in 0..7 {
                let d = (exact[(i, c)] - fd[(i, c)]).abs() / row;
                assert!(
                    d < 1e-6,
                    "t={} J[{i}][{c}]: {} vs {}",
                    r.t[k],
                    exact[(i, c)],
                    fd[(i, c)]
                );
            }
        }
        checked += 1;
    }
    assert!(checked >= 5, "only {checked} states checked");
}

#[test]
fn past_the_pilot_fold_the_motion_is_the_one_beyond_the_stop() {
    // Below the fold (~0.11 A) the near equilibrium; at 0.2 A the pilot has snapped past its
    // stop, where only its spring holds it (x₁ = k_m·i/k_e) and the spool sees the full supply
    // pressure. The state is the end of a long simulation at that current (pilot time constant
    // h/k_e ≈ 0.9 s, so 20 s), and the linear model from the current is G ≡ 0 (r = ±1 there).
    let p = HydraulicParams::default();
    let below = servodyn::models::hydraulic::operating_point(&p, 0.1).expect("below the fold");
    assert!(below.state[state::Z_DOT] > 6.25, "faster than at 0.06 A");
    assert!(below.state[state::X1] < p.x0);
    let op = servodyn::models::hydraulic::operating_point(&p, 0.2).expect("past the stop");
    assert_eq!(op.state[state::X1], p.k_m * 0.2 / p.k_e);
    let hold = InputSignal::Step {
        base: 0.2,
        amplitude: 0.0,
        t_start: 0.0,
    };
    let model = Lhmpd::new(p.clone(), hold).expect("model");
    let o = Options {
        method: Method::Rodas4,
        rtol: 1e-10,
        atol: 1e-12,
        n_output: 2,
        ..Options::default()
    };
    // In legs of 1.5 s with z set back to 0 (the load covers 1000 cm, the model's bound, in 2 s;
    // nothing depends on z); pilot and spool velocities restart at 0 (they relax in m/h, ms).
    let last = |v: &[f64]| *v.last().unwrap();
    let mut x = rest_state(&p);
    let mut end = simulate(&model, &x, 1.5, &o).expect("simulation");
    for _ in 0..13 {
        x = DVector::from_vec(vec![
            last(&end.pilot_position),
            0.0,
            last(&end.spool_position),
            0.0,
            last(&end.pressure),
            0.0,
            last(&end.velocity),
        ]);
        end = simulate(&model, &x, 1.5, &o).expect("simulation");
    }
    for (k, sim, tol) in [
        (state::X1, last(&end.pilot_position), 1e-6),
        (state::Y, last(&end.spool_position), 1e-9),
        (state::P_S, last(&end.pressure), 1e-9),
        (state::Z_DOT, last(&end.velocity), 1e-9),
    ] {
        let rel = (op.state[k] - sim).abs() / sim.abs();
        assert!(rel < tol, "state {k}: {} vs simulated {sim}", op.state[k]);
    }
    let (_, ss) = linearise_at_current(&p, 0.2, LinearOutput::Velocity).expect("linearise");
    assert_eq!(ss.zpk().expect("zpk").gain, 0.0);
    assert!(matches!(
        servodyn::models::hydraulic::operating_point(&p, 2.0),
        Err(Error::OutOfRange { ref field, .. }) if field == "current"
    ));
}
