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
