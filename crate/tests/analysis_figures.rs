//! Dynamic figures against analytic results of PT1 and PT2 elements.

use servodyn::analysis::figures::{
    figures, Characteristic, CriticalFrequencyDef, FigureDefinitions, ResponseTimeDef,
};
use servodyn::lti::TransferFunction;

fn defs(rt: ResponseTimeDef) -> FigureDefinitions {
    FigureDefinitions {
        response_time: rt,
        ..FigureDefinitions::default()
    }
}

#[test]
fn pt1_response_times_match_logarithms() {
    // G = 1/(T s + 1), T = 0.5 s: y = 1 − e^{−t/T}.
    let t = 0.5;
    let sys = TransferFunction::new(&[1.0], &[t, 1.0], 0.0)
        .unwrap()
        .to_state_space()
        .unwrap();
    // Tolerance: linear interpolation on the dense grid (10 000 samples over ~3.5 s):
    // error ≤ dt²·|y''|/8 relative, far below 1e-4 s.
    let cases = [
        (ResponseTimeDef::Settling { band: 0.05 }, t * 20f64.ln()),
        (
            ResponseTimeDef::Rise {
                low: 0.1,
                high: 0.9,
            },
            t * 9f64.ln(),
        ),
        (ResponseTimeDef::Reach { fraction: 0.95 }, t * 20f64.ln()),
    ];
    for (rt, expected) in cases {
        let f = figures(&sys, &defs(rt)).unwrap();
        assert_eq!(f.primary, Characteristic::Displacement);
        let got = f.response_time.value().unwrap();
        assert!((got - expected).abs() < 1e-4, "{rt:?}: {got} vs {expected}");
    }
    let f = figures(&sys, &FigureDefinitions::default()).unwrap();
    assert!(
        f.resonance_frequency.value().is_none(),
        "a PT1 has no resonance"
    );
    assert!(f.stable && !f.unstable);
    // −3 dB (not −10·log10 2 dB) bandwidth of a PT1: √(10^0.3 − 1)/T (refined: 1e-6 relative).
    let bw = f.characteristics[0].bandwidth.value().unwrap();
    let expected = (10f64.powf(0.3) - 1.0).sqrt() / t;
    assert!(
        (bw - expected).abs() < 1e-6 * expected,
        "{bw} vs {expected}"
    );
}

#[test]
fn pt2_overshoot_resonance_and_dominant_poles() {
    let (wn, zeta) = (4.0f64, 0.2f64);
    let sys = TransferFunction::new(&[wn * wn], &[1.0, 2.0 * zeta * wn, wn * wn], 0.0)
        .unwrap()
        .to_state_space()
        .unwrap();
    let f = figures(&sys, &FigureDefinitions::default()).unwrap();
    let d = &f.characteristics[0];
    let wd = wn * (1.0 - zeta * zeta).sqrt();
    let overshoot = 100.0 * (-std::f64::consts::PI * zeta / (1.0 - zeta * zeta).sqrt()).exp();
    // Overshoot and peak time are sampled (dense grid): tolerance one sample's worth.
    assert!((d.overshoot.value().unwrap() - overshoot).abs() < 1e-3);
    assert!((d.peak_time.value().unwrap() - std::f64::consts::PI / wd).abs() < 2e-3);
    // Resonance ω_n·√(1 − 2ζ²), peak 1/(2ζ√(1 − ζ²)) (refined search: 1e-6 relative).
    let wr = wn * (1.0 - 2.0 * zeta * zeta).sqrt();
    let peak = 1.0 / (2.0 * zeta * (1.0 - zeta * zeta).sqrt());
    assert!((f.resonance_frequency.value().unwrap() - wr).abs() < 1e-6 * wr);
    assert!((d.resonance_peak.value().unwrap() - peak).abs() < 1e-6 * peak);
    assert!((f.damping_ratio.value().unwrap() - zeta).abs() < 1e-9);
    assert!((f.natural_frequency.value().unwrap() - wn).abs() < 1e-9);
    // A PT2 phase never reaches −180°: ν_c by phase crossover is undefined, with a reason.
    assert!(f.critical_frequency.value().is_none());
    let bw_defs = FigureDefinitions {
        critical_frequency: CriticalFrequencyDef::Bandwidth,
        ..FigureDefinitions::default()
    };
    let f = figures(&sys, &bw_defs).unwrap();
    assert!(f.critical_frequency.value().unwrap() > wn);
    // a_max of the PT2 step: max |ÿ| = y''(0) = ω_n² (the acceleration jumps at t = 0+).
    assert!((f.max_acceleration.value().unwrap() - wn * wn).abs() < 1e-6 * wn * wn);
}

#[test]
fn integrating_drive_reads_figures_from_the_velocity() {
    // IT2: z/u = 1/(s·(s² + 2ζω s + ω²)), steady velocity 1/ω² per unit input.
    let (wn, zeta) = (10.0f64, 0.3f64);
    let sys = TransferFunction::new(&[1.0], &[1.0, 2.0 * zeta * wn, wn * wn, 0.0], 0.0)
        .unwrap()
        .to_state_space()
        .unwrap();
    let defs = FigureDefinitions {
        amplitude: 50.0,
        ..FigureDefinitions::default()
    };
    let f = figures(&sys, &defs).unwrap();
    assert_eq!(f.primary, Characteristic::Velocity);
    assert!(f.characteristics[0].steady_state.value().is_none());
    let v = f.steady_state_velocity.value().unwrap();
    assert!((v - 50.0 / (wn * wn)).abs() < 1e-9 * v);
    // Phase crossover of 1/(s(s²+2ζωs+ω²)) is at ω exactly.
    assert!((f.critical_frequency.value().unwrap() - wn).abs() < 1e-6 * wn);
    assert!(!f.stable && !f.unstable, "an integrator is marginal");
}

#[test]
fn unstable_systems_have_undefined_time_figures() {
    let sys = TransferFunction::new(&[1.0], &[1.0, -1.0], 0.0)
        .unwrap()
        .to_state_space()
        .unwrap();
    let f = figures(&sys, &FigureDefinitions::default()).unwrap();
    assert!(f.unstable);
    assert!(f.response_time.value().is_none());
    assert!(f.max_acceleration.value().is_none() || f.characteristics.len() < 3);
}

#[test]
fn bad_definitions_name_the_field() {
    let sys = TransferFunction::new(&[1.0], &[1.0, 1.0], 0.0)
        .unwrap()
        .to_state_space()
        .unwrap();
    let bad = defs(ResponseTimeDef::Settling { band: 2.0 });
    let err = figures(&sys, &bad).unwrap_err().to_string();
    assert!(err.contains("response_time.band"), "{err}");
    let bad = FigureDefinitions {
        samples: 3,
        ..FigureDefinitions::default()
    };
    assert!(figures(&sys, &bad)
        .unwrap_err()
        .to_string()
        .contains("samples"));
}
