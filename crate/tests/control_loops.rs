//! The loop request (crate/src/control/request.rs) and its metrics: a unity loop that is an exact
//! PT2, JSON in and out through `servodyn loop`, and clear errors.

use servodyn::control::request::LoopRequest;

fn request(json: &str) -> LoopRequest {
    serde_json::from_str(json).unwrap()
}

/// K/(s(T·s + 1)) under unity feedback is the PT2 with ω_n = √(K/T), ζ = 1/(2√(K·T)); K = 4,
/// T = 1: ζ = 0.25. Overshoot e^{−πζ/√(1−ζ²)} = 44.43 %, decay ratio its square 19.74 %
/// (sampled peaks, 20 001 samples over 30 s: 1e-4), phase margin atan(2ζ/√(√(1+4ζ⁴) − 2ζ²))
/// = 28.03° (1e-6), ISE of the step error ∫e² = (1 + 4ζ²)/(4ζω_n) = 1.25 (trapezoid, 1e-5).
#[test]
fn unity_loop_is_the_exact_pt2() {
    let r = request(
        r#"{"plant": {"blocks": {"block": {"kind": "it1", "params": {"K_I": 4, "T": 1}}}},
            "t_end": 30, "n": 20001}"#,
    );
    let out = r.run().unwrap();
    let m = &out.metrics;
    let zeta: f64 = 0.25;
    let wn: f64 = 2.0;
    let os = (-std::f64::consts::PI * zeta / (1.0 - zeta * zeta).sqrt()).exp();
    assert!((m.overshoot.unwrap() / 100.0 - os).abs() < 1e-4, "{m:?}");
    assert!((m.decay_ratio.unwrap() - os * os).abs() < 1e-4, "{m:?}");
    let pm = (2.0 * zeta / ((1.0 + 4.0 * zeta.powi(4)).sqrt() - 2.0 * zeta * zeta).sqrt())
        .atan()
        .to_degrees();
    assert!((m.phase_margin.unwrap() - pm).abs() < 1e-6);
    let ise = (1.0 + 4.0 * zeta * zeta) / (4.0 * zeta * wn);
    assert!((m.ise - ise).abs() < 1e-5, "{} vs {ise}", m.ise);
    assert!(m.stable && m.in_field && out.disturbance.is_none());
    assert_eq!(out.nyquist.re.len(), out.nyquist.im.len());
}

/// A drive model with a disturbance: the PI loop rejects a constant load force completely
/// (z(∞) → 0 within 1e-4 of the peak deflection), a P loop leaves the static deflection
/// −(1/K_P)·(z/F)/(z/Q) at s → 0 = −a_m/(A·K_P) (1e-6 relative).
#[test]
fn load_force_disturbance() {
    let pi = request(
        r#"{"plant": {"model": "lpm", "params": {"p": 6}},
            "controller": {"law": "pi", "params": {"K_P": 300, "K_I": 300}},
            "t_end": 30, "n": 6001}"#,
    )
    .run()
    .unwrap();
    let d = pi.disturbance.unwrap();
    let peak = d.y.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    assert!(d.y.last().unwrap().abs() < 1e-4 * peak);
    let p = request(
        r#"{"plant": {"model": "lpm", "params": {"p": 6}},
            "controller": {"law": "p", "params": {"K_P": 300}}, "t_end": 30, "n": 6001}"#,
    )
    .run()
    .unwrap();
    let last = *p.disturbance.unwrap().y.last().unwrap();
    let expect = -0.45 / (60.0 * 300.0);
    assert!(
        (last - expect).abs() < 1e-6 * expect.abs(),
        "{last} vs {expect}"
    );
}

/// Bad requests: unknown keys and out-of-range values name the field.
#[test]
fn bad_requests_name_the_field() {
    let e = serde_json::from_str::<LoopRequest>(r#"{"plant": {"model": "lpm"}, "gain": 2}"#)
        .unwrap_err()
        .to_string();
    assert!(e.contains("gain"), "{e}");
    let r = request(r#"{"plant": {"model": "lpm"}, "sensor": {"K": 1, "T": -1}}"#);
    assert!(r.run().unwrap_err().to_string().contains("sensor.T"));
    let r =
        request(r#"{"plant": {"model": "lpm"}, "controller": {"law": "pid", "params": {"b": 2}}}"#);
    assert!(r.run().unwrap_err().to_string().contains("PID.b"));
}
