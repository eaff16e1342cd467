//! The LTI core against closed-form answers (PT1/PT2 step responses, PT2 resonance, ramps,
//! exact dead time, exact derivatives, Padé all-pass), a stiff 7-state model with known zeros,
//! and the error paths.

use std::f64::consts::PI;

use nalgebra::{DMatrix, DVector, RowDVector};
use num_complex::Complex64;
use servodyn::lti::delay::pade;
use servodyn::lti::frequency_response::{frequency_response, log_frequencies};
use servodyn::lti::margins::resonance;
use servodyn::lti::nyquist::nyquist_response;
use servodyn::lti::time_grid::TimeGrid;
use servodyn::lti::time_response::{
    forced_response, impulse_response, ramp_response, step_response, InputHold,
};
use servodyn::lti::{
    feedback, DcGain, FeedbackSign, Polynomial, StateSpace, TransferFunction, MAX_ORDER,
};
use servodyn::Error;

fn tf(num: &[f64], den: &[f64], delay: f64) -> StateSpace {
    TransferFunction::new(num, den, delay)
        .unwrap()
        .to_state_space()
        .unwrap()
}

fn assert_close(what: &str, a: f64, b: f64, tol: f64) {
    assert!(
        (a - b).abs() <= tol,
        "{what}: {a} vs {b} (tolerance {tol:e})"
    );
}

#[test]
fn polynomial_roots_and_evaluation() {
    let p = Polynomial::new("p", &[1.0, -6.0, 11.0, -6.0, 0.0]).unwrap();
    let r = p.roots().unwrap();
    for (z, exact) in r.iter().zip([0.0, 1.0, 2.0, 3.0]) {
        // Simple, well-separated roots of a balanced companion matrix: 1e-12.
        assert_close("root", z.re, exact, 1e-12);
        assert_eq!(z.im, 0.0);
    }
    let v = p.eval(Complex64::new(0.0, 1.0));
    // j⁴ − 6j³ + 11j² − 6j = 1 + 6j − 11 − 6j = −10, exact in floating point.
    assert_eq!(v, Complex64::new(-10.0, 0.0));
    let q = Polynomial::new("q", &[1.0, 1.0]).unwrap();
    assert_eq!(q.mul(&q).coeffs(), &[1.0, 2.0, 1.0]);
    assert_eq!(
        q.add(&Polynomial::new("r", &[2.0]).unwrap()).coeffs(),
        &[1.0, 3.0]
    );
}

#[test]
fn pt1_step_and_exact_fractional_dead_time() {
    // G = 2/(0.5 s + 1) e^{−0.123 s}: y = 2(1 − e^{−(t−T)/τ}) for t ≥ T, 0 before. The delay is
    // 2.46 steps of 0.05 s, so the fractional-step path is used; exact to rounding (1e-12).
    let sys = tf(&[2.0], &[0.5, 1.0], 0.123);
    let grid = TimeGrid::from_step(3.0, 0.05).unwrap();
    let r = step_response(&sys, grid).unwrap();
    for (t, y) in r.t.iter().zip(&r.y) {
        let exact = if *t < 0.123 {
            0.0
        } else {
            2.0 * (1.0 - (-(t - 0.123) / 0.5).exp())
        };
        assert_close(&format!("y({t})"), *y, exact, 1e-12);
    }
}

#[test]
fn pt2_step_formula_and_resonance() {
    let (wn, zeta) = (3.0, 0.2);
    let sys = tf(&[wn * wn], &[1.0, 2.0 * zeta * wn, wn * wn], 0.0);
    let grid = TimeGrid::from_end(10.0, 2001).unwrap();
    let r = step_response(&sys, grid).unwrap();
    let wd = wn * (1.0 - zeta * zeta).sqrt();
    let phi = zeta.acos();
    for (t, y) in r.t.iter().zip(&r.y) {
        let exact =
            1.0 - (-zeta * wn * t).exp() / (1.0 - zeta * zeta).sqrt() * (wd * t + phi).sin();
        // Exact ZOH with a constant input: rounding only (1e-12).
        assert_close(&format!("y({t})"), *y, exact, 1e-12);
    }
    let res = resonance(&sys).unwrap().expect("resonant");
    // ω_r = ω_n√(1−2ζ²), M_r = 1/(2ζ√(1−ζ²)); golden-section search to 1e-12 in ln ω: the peak
    // is flat (|G| error O(δ²)), so 1e-10 on the peak and 1e-6 on the frequency.
    assert_close(
        "resonance frequency",
        res.frequency,
        wn * (1.0 - 2.0 * zeta * zeta).sqrt(),
        1e-6,
    );
    assert_close(
        "resonance peak",
        res.peak,
        1.0 / (2.0 * zeta * (1.0 - zeta * zeta).sqrt()),
        1e-10,
    );
}

#[test]
fn integrator_ramp_impulse_and_derivatives() {
    let grid = TimeGrid::from_end(4.0, 81).unwrap();
    let integrator = tf(&[1.0], &[1.0, 0.0], 0.0);
    let ramp = ramp_response(&integrator, grid).unwrap();
    for (t, y) in ramp.t.iter().zip(&ramp.y) {
        assert_close("ramp of 1/s = t²/2", *y, t * t / 2.0, 1e-12);
    }
    // s·G step = G impulse, exactly (same states, C·A and C·B).
    let g = tf(&[1.0], &[1.0, 0.6, 4.0, 0.0], 0.0);
    let velocity = g.derivative().unwrap();
    let acceleration = velocity.derivative().unwrap();
    let v_step = step_response(&velocity, grid).unwrap();
    let g_imp = impulse_response(&g, grid).unwrap();
    for (a, b) in v_step.y.iter().zip(&g_imp.y) {
        assert_close("step(sG) = impulse(G)", *a, *b, 1e-12);
    }
    // s²G = s/(s² + 0.6 s + 4): its DC gain is 0 and the acceleration of a step starts at 0.
    assert_eq!(acceleration.dc_gain().unwrap(), DcGain::Finite(0.0));
    // s³G = s²/(s² + 0.6 s + 4) has D = 1, so s⁴G is improper: an error.
    let jerk = acceleration.derivative().unwrap();
    assert_eq!(jerk.d, 1.0);
    assert!(matches!(jerk.derivative(), Err(Error::Invalid { .. })));
    assert_eq!(g.dc_gain().unwrap(), DcGain::Infinite);
}

#[test]
fn first_order_hold_is_exact_for_a_ramp_input() {
    let sys = tf(&[1.0], &[1.0, 1.0], 0.0);
    let t: Vec<f64> = (0..51).map(|k| k as f64 * 0.1).collect();
    let r = forced_response(&sys, &t, &t, InputHold::Linear).unwrap();
    for (tk, y) in t.iter().zip(&r.y) {
        // 1/(s+1) driven by u = t: y = t − 1 + e^{−t}.
        assert_close("ramp through FOH", *y, tk - 1.0 + (-tk).exp(), 1e-12);
    }
}

#[test]
fn stiff_seven_state_model_keeps_its_zeros() {
    // Poles from 0 to 6237 rad/s and zeros from 0.68 to 3508 rad/s (the hydraulic drive's
    // spread). The modal realisation is scrambled by a dense similarity — an orthogonal mixing
    // of the modes, then state units over six decades — so that nothing is read off a
    // canonical form.
    let c = |re: f64, im: f64| Complex64::new(re, im);
    let zeros = vec![
        c(-3507.6, 0.0),
        c(-473.7, -208.6),
        c(-473.7, 208.6),
        c(-153.7, -443.7),
        c(-153.7, 443.7),
        c(-0.68, 0.0),
    ];
    let poles: Vec<Complex64> = vec![
        c(-6237.0, 0.0),
        c(-500.0, -401.0),
        c(-500.0, 401.0),
        c(-430.0, 0.0),
        c(-35.5, -593.0),
        c(-35.5, 593.0),
        c(0.0, 0.0),
    ];
    // Modal realisation from the residues r_i = k·∏(p_i − z)/∏_{j≠i}(p_i − p_j): a real pole is
    // (a, b, c) = (p, 1, r); a pair σ ± jω with residue α + jβ is [[σ, ω], [−ω, σ]], b = [0, 1],
    // c = [−2β, 2α].
    let gain = 3.0e4;
    let residue = |i: usize| {
        let p = poles[i];
        let num: Complex64 = zeros.iter().map(|z| p - z).product();
        let den: Complex64 = poles
            .iter()
            .enumerate()
            .filter(|(j, _)| *j != i)
            .map(|(_, q)| p - q)
            .product();
        num / den * gain
    };
    let n = 7;
    let mut a = DMatrix::zeros(n, n);
    let mut b = DVector::zeros(n);
    let mut cm = RowDVector::zeros(n);
    let mut k = 0;
    for (i, p) in poles.iter().enumerate() {
        if p.im < 0.0 {
            continue;
        }
        let r = residue(i);
        if p.im == 0.0 {
            a[(k, k)] = p.re;
            b[k] = 1.0;
            cm[k] = r.re;
            k += 1;
        } else {
            a[(k, k)] = p.re;
            a[(k, k + 1)] = p.im;
            a[(k + 1, k)] = -p.im;
            a[(k + 1, k + 1)] = p.re;
            b[k + 1] = 1.0;
            cm[k] = -2.0 * r.im;
            cm[k + 1] = 2.0 * r.re;
            k += 2;
        }
    }
    let base = StateSpace::new(a, b, cm, 0.0, 0.0).unwrap();
    let mixing = DMatrix::from_fn(n, n, |i, j| {
        ((i * 7 + j * 3) % 5) as f64 / 5.0 - 0.4 + if i == j { 1.0 } else { 0.0 }
    });
    let q = mixing.qr().q();
    let units = DMatrix::from_diagonal(&DVector::from_fn(n, |i, _| 10f64.powi(i as i32 - 3)));
    let t = &q * &units;
    let ti = t.clone().try_inverse().unwrap();
    let sys = StateSpace::new(&ti * &base.a * &t, &ti * &base.b, &base.c * &t, 0.0, 0.0).unwrap();
    let mut found = sys.zeros().unwrap();
    assert_eq!(found.len(), 6, "{found:?}");
    for z in &zeros {
        let (i, d) = found
            .iter()
            .enumerate()
            .map(|(i, f)| (i, (f - z).norm()))
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .unwrap();
        // Relative 1e-7: the zero computation is backward stable on the balanced model.
        assert!(
            d <= 1e-7 * z.norm(),
            "zero {z}: nearest {} off by {d:e}",
            found[i]
        );
        found.remove(i);
    }
    // The gain round-trips too: high-frequency gain 3e4 (relative 1e-9).
    assert_close("gain", sys.zpk().unwrap().gain / 3.0e4, 1.0, 1e-9);
}

#[test]
fn pade_is_all_pass_and_matches_the_delay_at_low_frequency() {
    let p = pade(0.1, 3).unwrap().to_state_space().unwrap();
    let w = log_frequencies(0.01, 5.0, 50).unwrap();
    let fr = frequency_response(&p, &w).unwrap();
    for (k, wi) in w.iter().enumerate() {
        assert_close("|Padé|", fr.mag[k], 1.0, 1e-12);
        // [n/n] Padé phase error ≈ (n!)²/((2n)!(2n+1)!)·(ωT)^{2n+1} rad (leading term of the
        // remainder); allow 10 % above it, plus rounding.
        let x = wi * 0.1;
        let bound = 1.1 * 36.0 / (720.0 * 5040.0) * x.powi(7);
        assert_close(
            "Padé phase",
            fr.phase_deg[k],
            -x.to_degrees(),
            bound.to_degrees() + 1e-12,
        );
    }
}

#[test]
fn feedback_cancellation_and_nyquist_indentation() {
    let integrator = tf(&[1.0], &[1.0, 0.0], 0.0);
    let unity = tf(&[1.0], &[1.0], 0.0);
    let closed = feedback(&integrator, &unity, FeedbackSign::Negative).unwrap();
    assert_close(
        "closed-loop pole",
        closed.poles().unwrap()[0].re,
        -1.0,
        1e-14,
    );
    let near = tf(&[1.0, 1.0000001], &[1.0, 3.0, 2.0], 0.0).zpk().unwrap();
    let reduced = near.cancel_common(1e-6).unwrap();
    assert_eq!(reduced.zeros.len(), 0);
    assert_eq!(reduced.poles.len(), 1);
    assert_close("remaining pole", reduced.poles[0].re, -2.0, 1e-12);
    assert_eq!(near.cancel_common(1e-9).unwrap().poles.len(), 2);
    let minimal = tf(&[1.0, 1.0000001], &[1.0, 3.0, 2.0], 0.0)
        .minreal(1e-6)
        .unwrap();
    assert_eq!(minimal.order(), 1);
    assert_close(
        "minreal DC gain",
        minimal.dc_gain().unwrap().value().unwrap(),
        0.5,
        1e-12,
    );
    // Nyquist of 1/(s(s+1)) starts on the quarter circle s = R·e^{jθ}, R = 1e-3.
    let sys = tf(&[1.0], &[1.0, 1.0, 0.0], 0.0);
    let ny = nyquist_response(&sys, &log_frequencies(0.1, 10.0, 20).unwrap(), 1e-3).unwrap();
    assert_close("|s| on arc", ny.s_re[0].hypot(ny.s_im[0]), 1e-3, 1e-15);
    assert_eq!(ny.s_im[0], 0.0);
    assert_close("G(R) ≈ 1/R", ny.re[0], 1.0 / (1e-3 * 1.001), 1e-6);
    assert!(ny.re.iter().chain(&ny.im).all(|v| v.is_finite()));
}

/// Nyquist's criterion Z = N + P on loops whose closed-loop poles are known: N (the count)
/// must be Z − P.
#[test]
fn nyquist_encirclements_follow_the_criterion() {
    let w = log_frequencies(1e-3, 1e3, 600).unwrap();
    let count = |num: &[f64], den: &[f64]| {
        nyquist_response(&tf(num, den, 0.0), &w, 1e-4)
            .unwrap()
            .encirclements()
    };
    // 1 + 10/(s+1)³: s³ + 3s² + 3s + 11 has two right-half-plane roots (the GM of 1/(s+1)³ is 8).
    assert_eq!(count(&[10.0], &[1.0, 3.0, 3.0, 1.0]), 2);
    assert_eq!(count(&[4.0], &[1.0, 3.0, 3.0, 1.0]), 0);
    // 2/(s − 1): P = 1, closed loop s + 1 stable, so one counter-clockwise encirclement.
    assert_eq!(count(&[2.0], &[1.0, -1.0]), -1);
    // 1/(s(s+1)) with the indentation at the origin: stable closed loop, no encirclement.
    assert_eq!(count(&[1.0], &[1.0, 1.0, 0.0]), 0);
}

#[test]
fn bad_input_gives_errors_not_panics() {
    assert!(matches!(
        TransferFunction::new(&[], &[1.0], 0.0),
        Err(Error::Empty { .. })
    ));
    assert!(matches!(
        TransferFunction::new(&[1.0], &[0.0], 0.0),
        Err(Error::ZeroDenominator { .. })
    ));
    assert!(matches!(
        TransferFunction::new(&[1.0], &[0.0, 1.0], 0.0),
        Err(Error::Invalid { .. })
    ));
    assert!(matches!(
        TransferFunction::new(&[1.0, 0.0, 0.0], &[1.0, 1.0], 0.0),
        Err(Error::Improper { .. })
    ));
    assert!(matches!(
        TransferFunction::new(&[f64::NAN], &[1.0, 1.0], 0.0),
        Err(Error::NotFinite { .. })
    ));
    assert!(matches!(
        TransferFunction::new(&[1.0], &[1.0, 1.0], -0.1),
        Err(Error::OutOfRange { .. })
    ));
    let long = vec![1.0; MAX_ORDER + 2];
    assert!(matches!(
        TransferFunction::new(&[1.0], &long, 0.0),
        Err(Error::OrderTooHigh { .. })
    ));
    let bad_a = StateSpace::new(
        DMatrix::zeros(2, 3),
        DVector::zeros(2),
        RowDVector::zeros(2),
        0.0,
        0.0,
    );
    assert!(matches!(bad_a, Err(Error::Dimension { .. })));
    assert!(TimeGrid::from_end(0.0, 10).is_err());
    assert!(TimeGrid::from_end(1.0, 1).is_err());
    let sys = tf(&[1.0], &[1.0, 0.0, 1.0], 0.0);
    assert!(
        frequency_response(&sys, &[2.0, 1.0]).is_err(),
        "non-ascending w"
    );
    // ω = 1 is the undamped pole of 1/(s² + 1): an error, not an infinite magnitude.
    assert!(frequency_response(&sys, &[0.5, 1.0]).is_err());
    let t = [0.0, 0.1, 0.25];
    assert!(
        forced_response(&sys, &t, &[0.0; 3], InputHold::Zero).is_err(),
        "non-uniform t"
    );
    assert!(pade(0.1, 0).is_err());
}

#[test]
fn undamped_and_unstable_systems_stay_finite() {
    // 10 periods of an undamped oscillator, and the overflow of an unstable system reported.
    let osc = tf(&[1.0], &[1.0, 0.0, 4.0], 0.0);
    let grid = TimeGrid::auto(&osc).unwrap();
    assert_close(
        "horizon = 10 periods",
        grid.dt * (grid.n - 1) as f64,
        10.0 * 2.0 * PI / 2.0,
        1e-9,
    );
    let unstable = tf(&[1.0], &[1.0, -50.0], 0.0);
    assert!(step_response(&unstable, TimeGrid::from_end(100.0, 101).unwrap()).is_err());
}

#[test]
fn static_gains_and_pure_delays_are_analysed() {
    use servodyn::description::Description;
    use servodyn::report::analyze;
    for (text, dc) in [
        (r#"{"tf": {"num": [2], "den": [1]}}"#, 2.0),
        (r#"{"tf": {"num": [1], "den": [1], "delay": 0.5}}"#, 1.0),
        (r#"{"ss": {"a": [], "b": [], "c": [], "d": -3}}"#, -3.0),
    ] {
        let report = analyze(&Description::from_json(text).unwrap()).unwrap();
        assert_eq!(report.dcgain, Some(dc), "{text}");
        assert!(report.poles.is_empty() && report.zeros.is_empty());
        assert!(report.step.y.iter().all(|y| *y == 0.0 || *y == dc));
    }
    // e^{−0.5 s}: the phase reaches −180° at ω = π/T.
    let delay = analyze(
        &Description::from_json(r#"{"tf": {"num": [1], "den": [1], "delay": 0.5}}"#).unwrap(),
    )
    .unwrap();
    assert_close(
        "phase crossover",
        delay.margins.margins.phase_crossover.unwrap(),
        2.0 * PI,
        1e-9,
    );
    // G ≡ 0 cannot be drawn in dB: no Bode point, and the note naming the cause.
    let zero = analyze(&Description::from_json(r#"{"tf": {"num": [0], "den": [1, 1]}}"#).unwrap())
        .unwrap();
    assert!(zero.bode.w.is_empty() && zero.notes[0].starts_with("G ≡ 0"));
}

/// The modes of 1/(s² + 2ζω s + ω²) with ζ = 0.3, ω = 5 rad/s: both poles have that ζ and ω_n
/// and τ = 1/(ζω); an unstable pole has no time constant and a negative ζ (MATLAB's `damp`).
#[test]
fn pole_modes_are_damping_natural_frequency_and_time_constant() {
    use servodyn::lti::modes::PoleMode;
    let (zeta, wn) = (0.3, 5.0);
    let sys = tf(&[1.0], &[1.0, 2.0 * zeta * wn, wn * wn], 0.0);
    for p in sys.poles().unwrap() {
        let m = PoleMode::of(p);
        assert_close("ζ", m.damping_ratio, zeta, 1e-12);
        assert_close("ω_n", m.natural_frequency, wn, 1e-12);
        assert_close("τ", m.time_constant.unwrap(), 1.0 / (zeta * wn), 1e-12);
    }
    let unstable = PoleMode::of(num_complex::Complex64::new(2.0, 0.0));
    assert_eq!(
        (unstable.damping_ratio, unstable.time_constant),
        (-1.0, None)
    );
}
