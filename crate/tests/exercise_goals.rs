//! Goal evaluation for every figure kind, against closed forms or an independent route:
//! - loop figures and objectives on the first-order loop K/(s + K) (plant 1/s, P controller):
//!   rise 10–90 % = ln 9/K, settling 2 % = ln 50/K, ω_b = K·√(10^0.3 − 1) (−3 dB), PM = 90°, ISE = 1/(2K),
//!   ITAE = 1/K² (horizon 40/K: the truncated tails are below 1e-15);
//! - stability on 5/(s(s + 1)(s + 5)) under K_P: s³ + 6s² + 5s + 5K is stable iff K < 6 (Routh);
//! - the precision field against the roots of that cubic by the companion matrix (nalgebra);
//! - study figures of the LPM against ω_n = √((A² + a_m·b_m)/(c·m)), ζ = (c·b_m + m·a_m)/(2√(c·m·(A² + a_m·b_m))),
//!   c = V/(χ·p), and ν_c (phase crossover of z/Q) = ω_n; t_r of a PT1 = T·ln 20;
//! - fit quality against the identification's own report (`servodyn fit` route).

use nalgebra::{Complex, DMatrix};
use serde_json::{json, Value};
use servodyn::exercise::{evaluate, Checklist, Exercise};

fn exercise(design: Value, goals: Value, extra: Value) -> Exercise {
    let mut doc = json!({
        "version": 1, "id": "t", "title": "test", "statement": "test",
        "design": design, "goals": goals,
    });
    for (k, v) in extra.as_object().unwrap() {
        doc[k] = v.clone();
    }
    Exercise::from_json(&doc.to_string()).unwrap_or_else(|e| panic!("{e}"))
}

fn check(ex: &Exercise, design: &Value) -> Checklist {
    let design = serde_json::from_value(design.clone()).unwrap();
    evaluate(ex, &design).unwrap_or_else(|e| panic!("{e}"))
}

fn value(c: &Checklist, i: usize) -> f64 {
    c.goals[i]
        .value
        .unwrap_or_else(|| panic!("goal {i}: {:?}", c.goals[i].undefined))
}

fn first_order(k: f64) -> Value {
    json!({"plant": {"blocks": {"block": {"kind": "i", "params": {"K_I": 1}}}},
           "controller": {"law": "p", "params": {"K_P": k}}})
}

#[test]
fn loop_figures_and_objectives_match_the_first_order_loop() {
    let k = 4.0;
    let goals: Vec<Value> = [
        "rise_time",
        "settling_time",
        "bandwidth",
        "phase_margin",
        "ise",
        "itae",
        "overshoot",
    ]
    .iter()
    .map(|f| json!({"figure": {"kind": "loop", "key": f}, "bound": {"min": 0}}))
    .chain([
        json!({"figure": {"kind": "objective", "objective": {"kind": "itae"}}, "bound": {"max": 1}}),
        json!({"figure": {"kind": "objective", "objective":
            {"kind": "target", "figure": "bandwidth", "value": 5}}, "bound": {"max": 1}}),
    ])
    .collect();
    let ex = exercise(
        first_order(k),
        Value::Array(goals),
        json!({"parameters": [{"key": "controller.K_P", "lower": 0.5, "upper": 10}],
               "t_end": 40.0 / k, "n": 40001}),
    );
    let c = check(&ex, &first_order(k));
    // Grid spacing 1e-4 s: python-control's step_info reads crossings at samples.
    assert!(
        (value(&c, 0) - 9f64.ln() / k).abs() < 2e-4,
        "{}",
        value(&c, 0)
    );
    assert!(
        (value(&c, 1) - 50f64.ln() / k).abs() < 1e-3,
        "{}",
        value(&c, 1)
    );
    // python-control's −3 dB: |T| = 10^(−3/20), so ω_b = K·√(10^0.3 − 1) (not exactly K).
    let wb = k * (10f64.powf(0.3) - 1.0).sqrt();
    assert!((value(&c, 2) - wb).abs() < 1e-6 * k, "{}", value(&c, 2));
    assert!((value(&c, 3) - 90.0).abs() < 1e-6, "{}", value(&c, 3));
    // Trapezoidal integrals on 40 001 samples: relative error ~ (K·dt)²/12 ≈ 1e-8.
    assert!((value(&c, 4) - 0.5 / k).abs() < 1e-6, "{}", value(&c, 4));
    assert!(
        (value(&c, 5) - 1.0 / (k * k)).abs() < 1e-6,
        "{}",
        value(&c, 5)
    );
    assert!(value(&c, 6).abs() < 1e-9);
    assert!((value(&c, 7) - 1.0 / (k * k)).abs() < 1e-6);
    assert!((value(&c, 8) - ((wb - 5.0) / 5.0).powi(2)).abs() < 1e-9);
    assert_eq!(c.goals[2].unit, "rad/s");
    assert_eq!(c.goals[3].unit, "°");
    assert!(c.solved);
}

#[test]
fn bounds_with_tolerance_decide_met() {
    let k = 2.0;
    let rise = 9f64.ln() / k; // 1.0986 s
    let goal = |bound: Value, tol: f64| json!({"figure": {"kind": "loop", "key": "rise_time"}, "bound": bound, "tolerance": tol});
    let ex = exercise(
        first_order(k),
        json!([
            goal(json!({"max": 1.09}), 0.0),
            goal(json!({"max": 1.09}), 0.01),
            goal(json!({"min": 1.2}), 0.0),
            goal(json!({"min": 1.2}), 0.11),
            goal(json!({"between": [1.0, 1.05]}), 0.0),
            goal(json!({"between": [1.0, 1.2]}), 0.0),
        ]),
        json!({"t_end": 20, "n": 20001}),
    );
    let c = check(&ex, &first_order(k));
    let met: Vec<bool> = c.goals.iter().map(|g| g.met).collect();
    // python-control's step_info reads the crossings at grid samples (dt = 1 ms).
    assert!((value(&c, 0) - rise).abs() < 2e-3);
    assert_eq!(met, [false, true, false, true, false, true]);
    assert!(!c.solved);
}

/// 5/(s(s + 1)(s + 5)) as a block chain: 1/(s(s + 1)) · 1/(0.2s + 1).
fn cubic_loop(k: f64) -> Value {
    json!({"plant": {"blocks": {"series": [
              {"block": {"kind": "it1", "params": {"K_I": 1, "T": 1}}},
              {"block": {"kind": "pt1", "params": {"K": 1, "T": 0.2}}}]}},
           "controller": {"law": "p", "params": {"K_P": k}}})
}

/// Roots of s³ + 6s² + 5s + 5K by the companion matrix.
fn cubic_roots(k: f64) -> Vec<Complex<f64>> {
    let m = DMatrix::from_row_slice(3, 3, &[-6.0, -5.0, -5.0 * k, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0]);
    m.complex_eigenvalues().iter().copied().collect()
}

#[test]
fn stability_and_field_follow_the_closed_loop_roots() {
    let goals = json!([
        {"figure": {"kind": "stability"}},
        {"figure": {"kind": "field", "field": {"zeta_min": 0.5}}},
    ]);
    let ex = exercise(
        cubic_loop(0.2),
        goals,
        json!({"parameters": [{"key": "controller.K_P", "lower": 0.05, "upper": 10}]}),
    );
    for k in [0.2, 0.5, 0.69, 0.75, 3.0, 5.9, 6.1, 8.0] {
        let c = check(&ex, &cubic_loop(k));
        let roots = cubic_roots(k);
        let max_re = roots.iter().map(|r| r.re).fold(f64::NEG_INFINITY, f64::max);
        assert_eq!(
            c.goals[0].met,
            k < 6.0,
            "K = {k}: Routh says stable iff K < 6"
        );
        assert!((value(&c, 0) - max_re).abs() < 1e-8, "K = {k}");
        assert_eq!(c.goals[0].unit, "1/s");
        let outside = roots.iter().filter(|r| -r.re / r.norm() < 0.5).count();
        assert_eq!(value(&c, 1), outside as f64, "K = {k}");
        assert_eq!(c.goals[1].met, outside == 0, "K = {k}");
        assert!(c.goals[1].bound.is_none());
    }
}

#[test]
fn study_figures_match_the_pneumatic_closed_forms() {
    let keys = ["natural_frequency", "damping_ratio", "critical_frequency"];
    let goals: Vec<Value> = keys
        .iter()
        .map(|k| json!({"figure": {"kind": "study", "key": k}, "bound": {"min": 0}}))
        .collect();
    let design = |a: f64, m: f64| json!({"plant": {"model": "lpm", "params": {"A": a, "m": m}}, "structure": "open"});
    let ex = exercise(
        design(60.0, 0.1),
        Value::Array(goals),
        json!({"parameters": [{"key": "plant.A"}, {"key": "plant.m"}]}),
    );
    let (v, chi, p, b_m, a_m) = (500.0, 1.4, 6.0, 1.3, 0.45);
    let c_cap = v / (chi * p);
    for (a, m) in [(60.0, 0.1), (75.0, 0.1), (60.0, 0.4)] {
        let c = check(&ex, &design(a, m));
        let k: f64 = a * a + a_m * b_m;
        let wn = (k / (c_cap * m)).sqrt();
        let zeta = (c_cap * b_m + m * a_m) / (2.0 * (c_cap * m * k).sqrt());
        assert!((value(&c, 0) - wn).abs() < 1e-9 * wn, "A = {a}, m = {m}");
        assert!((value(&c, 1) - zeta).abs() < 1e-9, "A = {a}, m = {m}");
        // ∠ z/Q = −90° − ∠(c·m·s² + … ) reaches −180° where the quadratic is real: ω = ω_n.
        assert!((value(&c, 2) - wn).abs() < 1e-6 * wn, "A = {a}, m = {m}");
        assert_eq!(c.goals[0].unit, "rad/s");
    }
}

#[test]
fn study_response_time_of_a_first_order_lag_is_t_ln_20() {
    let design = |t: f64| {
        json!({"plant": {"blocks": {"block": {"kind": "pt1", "params": {"K": 2, "T": t}}}},
               "structure": "open"})
    };
    let ex = exercise(
        design(0.5),
        json!([{"figure": {"kind": "study", "key": "response_time"}, "bound": {"max": 1.0}}]),
        json!({"parameters": [{"key": "plant.b0.T", "lower": 0.01, "upper": 2}]}),
    );
    for t in [0.1, 0.5, 1.0] {
        let c = check(&ex, &design(t));
        // Dense grid of 10 000 samples over the automatic horizon: interpolation error ≪ 1e-3·T.
        assert!((value(&c, 0) - t * 20f64.ln()).abs() < 1e-3 * t, "T = {t}");
        assert_eq!(c.goals[0].met, t * 20f64.ln() <= 1.0);
    }
}

#[test]
fn fit_quality_agrees_with_the_identification_report() {
    let csv = std::fs::read_to_string(format!(
        "{}/../www/public/examples/lpm_flow_step.csv",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap();
    let request: servodyn::identify::FitRequest = serde_json::from_value(json!({
        "system": {"model": "lpm"},
        "parameters": [{"key": "m", "start": 0.2, "lower": 0.1, "upper": 0.6},
                       {"key": "b_m", "start": 1.6, "lower": 0.8, "upper": 1.8}],
        "data": {"csv": csv},
        "input": {"signal": {"kind": "step", "base": 0, "amplitude": 50, "t_start": 0.1}},
        "fit": ["velocity", "displacement"],
    }))
    .unwrap();
    let report = request.run().unwrap();
    let (m, b_m) = (report.parameters[0].value, report.parameters[1].value);
    let design = |m: f64, b_m: f64| json!({"plant": {"model": "lpm", "params": {"m": m, "b_m": b_m}}, "structure": "open"});
    let ex = exercise(
        design(0.2, 1.6),
        json!([
            {"figure": {"kind": "fit", "record": "lpm_flow_step", "characteristic": "velocity"},
             "bound": {"min": 95}},
            {"figure": {"kind": "fit", "record": "lpm_flow_step", "characteristic": "displacement"},
             "bound": {"min": 99}},
        ]),
        json!({"parameters": [{"key": "plant.m"}, {"key": "plant.b_m"}]}),
    );
    let before = check(&ex, &design(0.2, 1.6));
    let after = check(&ex, &design(m, b_m));
    for (i, ch) in report.characteristics.iter().enumerate() {
        assert!((value(&before, i) - ch.before.fit_percent).abs() < 1e-9);
        assert!((value(&after, i) - ch.after.fit_percent).abs() < 1e-9);
    }
    assert!(
        !before.solved && after.solved,
        "the identified design meets both fits"
    );
    assert_eq!(after.goals[0].unit, "%");
}

#[test]
fn undefined_figures_leave_the_goal_unmet_with_the_reason() {
    let ex = exercise(
        cubic_loop(0.2),
        json!([{"figure": {"kind": "loop", "key": "overshoot"}, "bound": {"max": 10}}]),
        json!({"parameters": [{"key": "controller.K_P", "lower": 0.05, "upper": 10}]}),
    );
    let c = check(&ex, &cubic_loop(8.0));
    assert!(!c.goals[0].met && c.goals[0].value.is_none());
    assert!(c.goals[0]
        .undefined
        .as_deref()
        .unwrap()
        .contains("not defined"));
}
