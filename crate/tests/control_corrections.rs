//! Corrections (crate/src/control/{damper,loss_flow}.rs): each damper variant against its
//! closed-form compliance z/F, the viscous damper against the model with a larger b_m, and the
//! loss-flow-gradient correction moving the drive's roots into a precision field.

use num_complex::Complex64;
use servodyn::analysis::precision::PrecisionField;
use servodyn::control::damper::{Damper, DamperKind, DamperPlacement};
use servodyn::control::loss_flow::{LossFlowCorrection, LossFlowRequest, LossGradient};
use servodyn::control::plant::Plant;
use servodyn::lti::frequency_response::FrequencyEvaluator;
use servodyn::models::description::DriveModel;

fn lpm(json: &str) -> DriveModel {
    serde_json::from_str(json).unwrap()
}

fn damper(kind: DamperKind, placement: DamperPlacement) -> Damper {
    Damper {
        kind,
        placement,
        damping: 2.0,
        stiffness: 40.0,
        load_mass: 0.04,
    }
}

/// LPM at p = 6 (A = 60, c_p = V/(χp), m = 0.1, b = 1.3, a_m = 0.45) with Q = 0:
/// P(s) = m_p·s² + b·s + A²·s/(c_p·s + a_m) is the drive's force per displacement, Z(s) the
/// element's (c·s; k + c·s; k·c·s/(c·s + k)). Frame: z/F = −1/(P + Z) with m_p = m;
/// series: z_L/F = −1/(m_L·s² + Z·P/(P + Z)) with m_p = m − m_L. Agreement 1e-9 relative (the
/// same rational function, state space vs complex arithmetic).
#[test]
fn damper_compliances_match_closed_forms() {
    let model = lpm(r#"{"model": "lpm", "params": {"p": 6}}"#);
    let base = Plant::from_model(&model).unwrap();
    let cp = 500.0 / (1.4 * 6.0);
    for kind in [
        DamperKind::Viscous,
        DamperKind::KelvinVoigt,
        DamperKind::Maxwell,
    ] {
        for placement in [DamperPlacement::Frame, DamperPlacement::Series] {
            let d = damper(kind, placement);
            let plant = base.with_damper(&d).unwrap();
            let added = match (kind, placement) {
                (DamperKind::Maxwell, DamperPlacement::Frame) => 1,
                (DamperKind::Maxwell, DamperPlacement::Series) => 3,
                (_, DamperPlacement::Series) => 2,
                _ => 0,
            };
            assert_eq!(plant.order(), 3 + added, "{kind:?} {placement:?} states");
            let zf = plant.disturbance().unwrap().unwrap();
            let ev = FrequencyEvaluator::new(&zf).unwrap();
            for w in [0.5, 5.0, 25.0, 200.0] {
                let s = Complex64::new(0.0, w);
                let z = match kind {
                    DamperKind::Viscous => d.damping * s,
                    DamperKind::KelvinVoigt => d.stiffness + d.damping * s,
                    DamperKind::Maxwell => {
                        d.stiffness * d.damping * s / (d.damping * s + d.stiffness)
                    }
                };
                let drive = |mp: f64| mp * s * s + 1.3 * s + 3600.0 * s / (cp * s + 0.45);
                let expect = match placement {
                    DamperPlacement::Frame => -1.0 / (drive(0.1) + z),
                    DamperPlacement::Series => {
                        let p = drive(0.1 - d.load_mass);
                        -1.0 / (d.load_mass * s * s + z * p / (p + z))
                    }
                };
                let got = ev.at(w).unwrap();
                assert!(
                    (got - expect).norm() <= 1e-9 * expect.norm(),
                    "{kind:?} {placement:?} at {w}: {got} vs {expect}"
                );
            }
        }
    }
}

/// A viscous damper c between load and frame is the model with b_m + c (poles 1e-10 relative).
#[test]
fn viscous_frame_damper_is_extra_b_m() {
    let base = Plant::from_model(&lpm(r#"{"model": "lpm", "params": {"b_m": 1.0}}"#)).unwrap();
    let mut d = damper(DamperKind::Viscous, DamperPlacement::Frame);
    d.damping = 0.7;
    let damped = base
        .with_damper(&d)
        .unwrap()
        .command()
        .unwrap()
        .poles()
        .unwrap();
    let direct = Plant::from_model(&lpm(r#"{"model": "lpm", "params": {"b_m": 1.7}}"#))
        .unwrap()
        .command()
        .unwrap()
        .poles()
        .unwrap();
    for (a, b) in damped.iter().zip(&direct) {
        assert!((a - b).norm() <= 1e-10 * b.norm().max(1.0), "{a} vs {b}");
    }
}

/// The LHMPD takes a damper on its load equation too; bad values name the field.
#[test]
fn lhmpd_damper_and_errors() {
    let model = lpm(r#"{"model": "lhmpd"}"#);
    let base = Plant::from_model(&model).unwrap();
    let plant = base
        .with_damper(&Damper {
            load_mass: 0.01,
            ..damper(DamperKind::Maxwell, DamperPlacement::Series)
        })
        .unwrap();
    assert_eq!(plant.order(), 10);
    let bad = Damper {
        load_mass: 0.5,
        ..damper(DamperKind::KelvinVoigt, DamperPlacement::Series)
    };
    assert!(base
        .with_damper(&bad)
        .unwrap_err()
        .to_string()
        .contains("damper.load_mass"));
    let bad = Damper {
        stiffness: -1.0,
        ..damper(DamperKind::KelvinVoigt, DamperPlacement::Frame)
    };
    assert!(base
        .with_damper(&bad)
        .unwrap_err()
        .to_string()
        .contains("damper.stiffness"));
}

fn correction(json: &str, gradient: LossGradient, zeta_min: f64) -> LossFlowCorrection {
    LossFlowRequest {
        model: lpm(json),
        gradient,
        field: PrecisionField {
            zeta_min,
            ..Default::default()
        },
        samples: Some(100),
    }
    .run()
    .unwrap()
}

fn zeta_min_of(poles: &[[f64; 2]]) -> f64 {
    poles
        .iter()
        .filter(|p| p[0].hypot(p[1]) > 1e-6)
        .map(|p| -p[0] / p[0].hypot(p[1]))
        .fold(f64::INFINITY, f64::min)
}

/// The study's figures 11–12 in the root plane: the LHMPD's hydraulic pair −35.5 ± 593j
/// (ζ ≈ 0.06) lies outside the field ζ ≥ 0.3; raising the loss-flow gradient a_m from 0.3 to
/// ≈ 25.9 cm⁵/(daN·s) moves it to ζ = 0.3 (the interval's end, refined by bisection: the
/// boundary pole has ζ = 0.3 to 1e-6), every other pole staying inside. On the LPM the same
/// move with a_m is out of reach inside a_m's range (0.2–0.7), while b_m ≥ 1.4749 does it,
/// the closed form ζ = (c·b_m + m·a_m)/(2√(c·m·(A² + a_m·b_m))) = 0.3 solved for b_m.
#[test]
fn loss_flow_correction_moves_roots_into_the_field() {
    let h = correction(r#"{"model": "lhmpd"}"#, LossGradient::Flow, 0.3);
    assert!(!h.in_field_before);
    assert!(
        (zeta_min_of(&h.poles_before) - 0.0598).abs() < 1e-3,
        "{h:?}"
    );
    let after = h.after.unwrap();
    assert!(after > 20.0 && after < 30.0, "{after}");
    assert_eq!(h.intervals.len(), 1);
    assert_eq!(h.intervals[0].to, 100.0);
    let poles = h.poles_after.unwrap();
    assert!((zeta_min_of(&poles) - 0.3).abs() < 1e-6, "{poles:?}");
    let field = PrecisionField {
        zeta_min: 0.3 - 1e-6,
        ..Default::default()
    };
    let c: Vec<Complex64> = poles.iter().map(|p| Complex64::new(p[0], p[1])).collect();
    assert!(field.contains_all(&c));

    let p = correction(
        r#"{"model": "lpm", "params": {"p": 6}}"#,
        LossGradient::Flow,
        0.3,
    );
    assert!(p.intervals.is_empty() && p.after.is_none());
    let b = correction(
        r#"{"model": "lpm", "params": {"p": 6}}"#,
        LossGradient::Force,
        0.3,
    );
    let (cp, m, a, area) = (500.0 / (1.4 * 6.0), 0.1, 0.45, 60.0);
    let zeta = |bm: f64| (cp * bm + m * a) / (2.0 * (cp * m * (area * area + a * bm)).sqrt());
    let (mut lo, mut hi) = (0.8, 1.8);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if zeta(mid) < 0.3 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    assert!(
        (b.after.unwrap() - hi).abs() < 1e-9,
        "{} vs {hi}",
        b.after.unwrap()
    );
    assert!(b.in_field_before == (zeta(1.3) >= 0.3));
}
