//! Exact step metrics on textbook systems whose figures the sampled grid got wrong (issue 12).

use servodyn::lti::step_metrics::{exact_step_info, StepThresholds};
use servodyn::lti::time_grid::TimeGrid;
use servodyn::lti::{StateSpace, TransferFunction};

fn tf(num: &[f64], den: &[f64], delay: f64) -> StateSpace {
    TransferFunction::new(num, den, delay)
        .unwrap()
        .to_state_space()
        .unwrap()
}

fn info(sys: &StateSpace) -> servodyn::lti::step_metrics::StepInfo {
    exact_step_info(sys, 1.0, StepThresholds::default())
        .unwrap()
        .unwrap()
}

#[test]
fn first_order_rise_is_ln9_and_settling_ln50() {
    let i = info(&tf(&[1.0], &[1.0, 1.0], 0.0));
    assert!((i.rise_time - 9f64.ln()).abs() < 1e-13, "{}", i.rise_time);
    assert!((i.settling_time.unwrap() - 50f64.ln()).abs() < 1e-13);
    assert_eq!(i.peak_time, None, "a first order only tends to its peak");
    assert_eq!(i.peak, 1.0);
    assert_eq!(i.overshoot, 0.0);
}

#[test]
fn repeated_poles_settle_inside_the_horizon() {
    // Exact values quoted by issue 12 (matrix exponential and root bracketing).
    let i = info(&tf(&[1.0], &[1.0, 3.0, 3.0, 1.0], 0.0));
    assert!((i.settling_time.unwrap() - 7.5166).abs() < 1e-4, "{i:?}");
    let i = info(&tf(&[1.0], &[1.0, 5.0, 10.0, 10.0, 5.0, 1.0], 0.0));
    assert!((i.rise_time - 5.5610).abs() < 1e-4, "{i:?}");
    assert!((i.settling_time.unwrap() - 10.5804).abs() < 1e-4, "{i:?}");
    let g = TimeGrid::auto(&tf(&[1.0], &[1.0, 5.0, 10.0, 10.0, 5.0, 1.0], 0.0)).unwrap();
    assert!(
        g.dt * (g.n - 1) as f64 > 10.5804,
        "the plot horizon shows the settling"
    );
}

#[test]
fn lightly_damped_pair_rise_time() {
    let i = info(&tf(&[1.0], &[1.0, 0.02, 1.0], 0.0));
    assert!((i.rise_time - 1.0275).abs() < 1e-4, "{i:?}");
    // Peak at the first maximum: t = π/ω_d, overshoot e^{−ζπ/√(1−ζ²)}.
    let (z, wd) = (0.01f64, (1.0f64 - 1e-4).sqrt());
    let os = (-z * std::f64::consts::PI / (1.0 - z * z).sqrt()).exp();
    assert!((i.peak_time.unwrap() - std::f64::consts::PI / wd).abs() < 1e-12);
    assert!((i.overshoot - 100.0 * os).abs() < 1e-10, "{}", i.overshoot);
}

#[test]
fn dead_time_shifts_every_instant() {
    let a = info(&tf(&[1.0], &[1.0, 0.4, 1.0], 0.0));
    let b = info(&tf(&[1.0], &[1.0, 0.4, 1.0], 0.37));
    assert!((b.rise_time - a.rise_time).abs() < 1e-12);
    assert!((b.settling_time.unwrap() - a.settling_time.unwrap() - 0.37).abs() < 1e-12);
    assert!((b.peak_time.unwrap() - a.peak_time.unwrap() - 0.37).abs() < 1e-12);
}

#[test]
fn frequency_figures_to_1e_10() {
    use servodyn::lti::margins::frequency_figures;
    // PT2: resonance at ω_n·√(1 − 2ζ²), peak 1/(2ζ√(1 − ζ²)).
    for (wn, z) in [(4.0f64, 0.2f64), (1.0, 0.01), (3e3, 0.5)] {
        let f = frequency_figures(&tf(&[wn * wn], &[1.0, 2.0 * z * wn, wn * wn], 0.0)).unwrap();
        let r = f.resonance.unwrap();
        let wr = wn * (1.0 - 2.0 * z * z).sqrt();
        assert!(
            (r.frequency - wr).abs() <= 1e-10 * wr,
            "{} vs {wr}",
            r.frequency
        );
        let peak = 1.0 / (2.0 * z * (1.0 - z * z).sqrt());
        assert!((r.peak - peak).abs() <= 1e-12 * peak);
    }
    // 1/(s(s+1)): |G(jω)| = 1 at ω_c² = (√5 − 1)/2; PM = 180° − 90° − atan(ω_c).
    let f = frequency_figures(&tf(&[1.0], &[1.0, 1.0, 0.0], 0.0)).unwrap();
    let wc = ((5f64.sqrt() - 1.0) / 2.0).sqrt();
    let m = f.margins;
    assert!((m.gain_crossover.unwrap() - wc).abs() <= 1e-10 * wc);
    let pm = 90.0 - wc.atan().to_degrees();
    assert!((m.phase_margin.unwrap() - pm).abs() <= 1e-10 * pm);
    // PT1 with dead time: −3 dB at √(10^0.3 − 1)/T; 1/(s+1)³: phase crossover at √3, GM 8.
    let t = 0.5;
    let f = frequency_figures(&tf(&[1.0], &[t, 1.0], 0.2)).unwrap();
    let bw = (10f64.powf(0.3) - 1.0).sqrt() / t;
    assert!((f.bandwidth.unwrap() - bw).abs() <= 1e-10 * bw);
    let f = frequency_figures(&tf(&[1.0], &[1.0, 3.0, 3.0, 1.0], 0.0)).unwrap();
    assert!((f.margins.phase_crossover.unwrap() - 3f64.sqrt()).abs() <= 1e-10 * 3f64.sqrt());
    assert!((f.margins.gain_margin.unwrap() - 8.0).abs() <= 1e-10 * 8.0);
}
