//! Dynamic figures from samples (crate/src/data/step_figures.rs, Measurement::figures) against
//! responses with known answers: analytic where a closed form exists, else the crossing of the
//! analytic response located by bisection.

use servodyn::data::{
    parse_table, peak_abs, step_figures, AccelerationSource, ColumnMapping, Measurement,
    ParseOptions, StepOptions, TimeSource, TimeWindow,
};
use servodyn::Error;

fn grid(end: f64, dt: f64) -> Vec<f64> {
    (0..=(end / dt).round() as usize)
        .map(|k| k as f64 * dt)
        .collect()
}

/// Time in [a, b] where the continuous `f` crosses `level` (f(a), f(b) on either side).
fn bisect(f: impl Fn(f64) -> f64, level: f64, mut a: f64, mut b: f64) -> f64 {
    let below_at_a = f(a) < level;
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        if (f(m) < level) == below_at_a {
            a = m;
        } else {
            b = m;
        }
    }
    0.5 * (a + b)
}

#[test]
fn first_order_rise_settling_overshoot() {
    // y = 1 − e^{−t/T}: t10 = T ln(10/9), t90 = T ln 10, rise = T ln 9, 2 % settling = T ln 50.
    let tau = 0.2;
    let t = grid(20.0 * tau, 1e-4);
    let y: Vec<f64> = t.iter().map(|t| 1.0 - (-t / tau).exp()).collect();
    let f = step_figures(&t, &y, &StepOptions::default()).unwrap();
    // Linear interpolation of a crossing errs by ~dt²/(8T) ≈ 6e-9 s; the tail-mean steady state
    // is 1 − O(e^{−18}). 1e-6 s covers both with margin.
    let tol = 1e-6;
    assert!(
        (f.rise_time - tau * 9f64.ln()).abs() < tol,
        "{}",
        f.rise_time
    );
    assert!((f.rise_start - tau * (10.0f64 / 9.0).ln()).abs() < tol);
    assert!((f.rise_end - tau * 10f64.ln()).abs() < tol);
    let ts = f.settling_time.unwrap();
    assert!((ts - tau * 50f64.ln()).abs() < tol, "{ts}");
    assert!(f.overshoot_percent < 1e-5);
    assert!((f.steady_state - 1.0).abs() < 1e-7);
    assert_eq!(f.initial_value, 0.0);
    // A 5 % band settles at T ln 20.
    let wide = StepOptions {
        settling_band: 0.05,
        ..StepOptions::default()
    };
    let ts5 = step_figures(&t, &y, &wide).unwrap().settling_time.unwrap();
    assert!((ts5 - tau * 20f64.ln()).abs() < tol);
}

#[test]
fn step_down_from_an_offset_and_a_late_time_origin() {
    // y = 5 − 2(1 − e^{−(t−t0)/T}) on t ∈ [3, 3 + 20T]: the same times, measured from t[0] = 3.
    let tau = 0.05;
    let t: Vec<f64> = grid(20.0 * tau, 1e-5).iter().map(|t| t + 3.0).collect();
    let y: Vec<f64> = t
        .iter()
        .map(|t| 5.0 - 2.0 * (1.0 - (-(t - 3.0) / tau).exp()))
        .collect();
    let f = step_figures(&t, &y, &StepOptions::default()).unwrap();
    assert!((f.rise_time - tau * 9f64.ln()).abs() < 1e-7);
    assert!((f.settling_time.unwrap() - tau * 50f64.ln()).abs() < 1e-7);
    assert_eq!(f.initial_value, 5.0);
    assert!((f.steady_state - 3.0).abs() < 1e-7);
    assert!(
        (f.peak - 3.0).abs() < 1e-7,
        "the extreme in the step's direction is the minimum"
    );
    assert!(f.overshoot_percent < 1e-5);
}

#[test]
fn underdamped_second_order() {
    // Overshoot e^{−ζπ/√(1−ζ²)}, peak time π/ω_d exactly; rise and settling by bisection.
    let (zeta, wn) = (0.3, 10.0);
    let wd = wn * (1.0f64 - zeta * zeta).sqrt();
    let phi = zeta.acos();
    let y_of =
        |t: f64| 1.0 - (-zeta * wn * t).exp() * (wd * t + phi).sin() / (1.0 - zeta * zeta).sqrt();
    let dt = 1e-4;
    let t = grid(6.0, dt);
    let y: Vec<f64> = t.iter().map(|&t| y_of(t)).collect();
    let f = step_figures(&t, &y, &StepOptions::default()).unwrap();
    let overshoot = 100.0 * (-zeta * std::f64::consts::PI / (1.0 - zeta * zeta).sqrt()).exp();
    // The peak is the largest sample: its time is within dt/2, its value off by ~ω²(dt/2)²/2.
    assert!(
        (f.overshoot_percent - overshoot).abs() < 1e-4,
        "{}",
        f.overshoot_percent
    );
    assert!((f.peak_time - std::f64::consts::PI / wd).abs() <= dt / 2.0 + 1e-12);
    let t10 = bisect(y_of, 0.1, 0.0, 0.1);
    let t90 = bisect(y_of, 0.9, 0.05, 0.2);
    assert!(
        (f.rise_time - (t90 - t10)).abs() < 1e-6,
        "{} vs {}",
        f.rise_time,
        t90 - t10
    );
    // Settling: the last sample outside ±2 %, then the analytic crossing of that band edge.
    let k = y.iter().rposition(|v| (v - 1.0).abs() > 0.02).unwrap();
    let edge = if y[k] > 1.0 { 1.02 } else { 0.98 };
    let ts = bisect(y_of, edge, t[k], t[k + 1]);
    assert!((f.settling_time.unwrap() - ts).abs() < 1e-6);
}

#[test]
fn a_response_still_ringing_has_no_settling_time() {
    // Undamped ±10 % ripple, ending on a crest: never inside the 2 % band at the end.
    let t_end = (std::f64::consts::FRAC_PI_2 + 30.0 * std::f64::consts::PI) / 50.0;
    let t = grid(t_end, t_end / 20_000.0);
    let y: Vec<f64> = t
        .iter()
        .map(|t| 1.0 - (-t / 0.05).exp() + 0.1 * (50.0 * t).sin())
        .collect();
    let f = step_figures(&t, &y, &StepOptions::default()).unwrap();
    assert_eq!(f.settling_time, None);
    assert!(f.overshoot_percent > 5.0);
}

#[test]
fn bad_input_is_an_error() {
    let t = grid(1.0, 0.1);
    let flat = vec![2.0; t.len()];
    assert!(matches!(
        step_figures(&t, &flat, &StepOptions::default()),
        Err(Error::Invalid { .. })
    ));
    let y: Vec<f64> = t.iter().map(|t| t * t).collect();
    for bad in [
        StepOptions {
            settling_band: 0.0,
            ..StepOptions::default()
        },
        StepOptions {
            steady_state_fraction: 1.5,
            ..StepOptions::default()
        },
        StepOptions {
            rise_low: 0.9,
            rise_high: 0.1,
            ..StepOptions::default()
        },
        StepOptions {
            rise_high: f64::NAN,
            ..StepOptions::default()
        },
    ] {
        assert!(step_figures(&t, &y, &bad).is_err(), "{bad:?}");
    }
    assert!(step_figures(&t[..2], &y[..2], &StepOptions::default()).is_err());
    assert!(peak_abs(&[], &[]).is_err());
}

#[test]
fn peak_magnitude_and_its_time() {
    let p = peak_abs(&[1.0, 1.5, 2.0, 2.5], &[0.5, -3.0, 2.0, 2.5]).unwrap();
    assert_eq!((p.value, p.time), (3.0, 0.5));
}

/// Cycloidal motion z = t − sin(2πt)/(2π) on [0, 1], then at rest at 1 until t = 2:
/// z'' = 2π sin(2πt), so |a|max = 2π (at t = 0.25 s and 0.75 s).
fn cycloid_csv(with_velocity: bool, with_acceleration: bool) -> Vec<u8> {
    let tau = std::f64::consts::TAU;
    let mut s = String::from("t [s],z [cm]");
    s += if with_velocity { ",v [cm/s]" } else { "" };
    s += if with_acceleration {
        ",a [cm/s^2]\n"
    } else {
        "\n"
    };
    for t in grid(2.0, 1e-3) {
        let u = t.min(1.0);
        s += &format!("{t},{}", u - (tau * u).sin() / tau);
        if with_velocity {
            s += &format!(",{}", if t < 1.0 { 1.0 - (tau * t).cos() } else { 0.0 });
        }
        if with_acceleration {
            s += &format!(",{}", if t < 1.0 { tau * (tau * t).sin() } else { 0.0 });
        }
        s += "\n";
    }
    s.into_bytes()
}

#[test]
fn measured_figures_take_acceleration_from_the_best_channel() {
    let tau = std::f64::consts::TAU;
    for (v, a, source, tol) in [
        (true, true, AccelerationSource::Measured, 1e-9),
        // One derivative of v: O(dt²) = ~4e-5 error of the three-point formula (·(2π)³/6).
        (true, false, AccelerationSource::FromVelocity, 1e-3),
        // Two derivatives of z: still O(dt²) inside the smooth arc.
        (false, false, AccelerationSource::FromDisplacement, 1e-3),
    ] {
        let table = parse_table(&cycloid_csv(v, a), ParseOptions::default()).unwrap();
        let mapping = servodyn::data::guess_mapping(&table);
        let m = Measurement::from_table(&table, &mapping, &TimeWindow::default()).unwrap();
        let f = m.figures(&StepOptions::default()).unwrap();
        assert_eq!(f.acceleration_source, source);
        assert!(
            (f.max_acceleration.value - tau).abs() < tol,
            "{source:?}: {}",
            f.max_acceleration.value
        );
        // ±2π at 0.25 s and 0.75 s: rounding picks one of the two equal extremes.
        let at = f.max_acceleration.time;
        assert!(
            (at - 0.25).abs() < 1.5e-3 || (at - 0.75).abs() < 1.5e-3,
            "{source:?}: {at}"
        );
        assert!(f.displacement.rise_time > 0.0 && f.displacement.rise_time < 1.0);
    }
    // No displacement channel: the figures say what is missing.
    let table = parse_table(&cycloid_csv(true, false), ParseOptions::default()).unwrap();
    let mapping = ColumnMapping {
        time: Some(TimeSource::Column { index: 0 }),
        velocity: Some(2),
        ..ColumnMapping::default()
    };
    let m = Measurement::from_table(&table, &mapping, &TimeWindow::default()).unwrap();
    assert!(matches!(
        m.figures(&StepOptions::default()),
        Err(Error::Invalid { .. })
    ));
}

#[test]
fn a_simulated_trajectory_has_the_measured_definitions_figures() {
    // z = 1 − e^(−t), z̈ = −e^(−t): rise 10 → 90 % in ln 9 s within one sample (crossings
    // interpolated, the steady state read from the record's tail), |z̈| largest (1) at t = 0.
    let dt = 1e-3;
    let t = grid(12.0, dt);
    let z: Vec<f64> = t.iter().map(|t| 1.0 - (-t).exp()).collect();
    let a: Vec<f64> = t.iter().map(|t| -(-t).exp()).collect();
    let f = servodyn::data::measurement::trajectory_figures(&t, &z, &a, &StepOptions::default())
        .unwrap();
    assert!(
        (f.displacement.rise_time - 9f64.ln()).abs() < dt,
        "{}",
        f.displacement.rise_time
    );
    assert_eq!(
        (f.max_acceleration.value, f.max_acceleration.time),
        (1.0, 0.0)
    );
    assert_eq!(f.acceleration_source, AccelerationSource::Simulated);
}
