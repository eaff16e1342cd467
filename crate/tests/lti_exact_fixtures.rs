//! Exact step figures of 240 seeded random systems (orders 1–12, ζ down to 0.01, time-scale
//! spreads up to 10⁶, large overshoot and undershoot, non-minimum phase, strictly proper and
//! biproper) against scipy references (tests/reference/gen_exact_step_fixtures.py: matrix
//! exponential at each instant, brentq to 4 ε).
//!
//! Tolerance of every figure: 1e-9 relative to the exact value (issue 12), [`TOL`]. What the
//! core's error is made of, per figure (docs/analysis.md, "Accuracy"):
//! - instants (rise, settling, peak time): the error of y at the crossing over |ẏ| there; y is
//!   exact to ~10⁻¹³ of |y∞| after up to 2·10⁵ propagation steps (ẋ propagated, not formed);
//! - values at extrema (peak, settling min/max): second order in the instant, first order in
//!   y's rounding;
//! - overshoot and undershoot (%): relative to max(value, 1 %) — a tiny overshoot is a
//!   difference of two nearly equal numbers, so its error is absolute (in units of |y∞|);
//! - a_max: the acceleration read on the propagated ẋ (`c·A·ẋ`) and refined on z⃛ = 0.
//!
//! Every system's 10–90 % / ±2 % metrics are checked; the 5–95 % / ±5 % metrics and the dynamic
//! figures (t_r, t_s, a_max through `figures`, with the core's own DC gain) on every system in
//! an optimised build (`cargo test --release`) and on every sixth one in a debug build (time
//! budget of `npm test`).
//!
//! Figures the generator marks ill-posed (an extremum within 1e-9 of the level or band edge that
//! decides them, or two peaks equal within 1e-9) are skipped and counted.

mod support;

use serde_json::Value;
use servodyn::analysis::figures::{figures, FigureDefinitions, ResponseTimeDef};
use servodyn::lti::step_metrics::{exact_step_info, StepThresholds};
use servodyn::lti::DcGain;
use support::{fixture, state_space, FigureCheck};

/// Tolerance of every figure (relative, see the module docs).
const TOL: f64 = 1e-9;

const CASES: [(&str, StepThresholds); 2] = [
    (
        "default",
        StepThresholds {
            settling: 0.02,
            rise_low: 0.1,
            rise_high: 0.9,
        },
    ),
    (
        "wide",
        StepThresholds {
            settling: 0.05,
            rise_low: 0.05,
            rise_high: 0.95,
        },
    ),
];

#[test]
fn exact_figures_agree_with_scipy() {
    let data = fixture("exact_step.json");
    let mut check = FigureCheck::new(TOL);
    let systems = data["systems"].as_array().unwrap();
    assert!(systems.len() >= 200);
    let stride = if cfg!(debug_assertions) { 6 } else { 1 };
    for (k, s) in systems.iter().enumerate() {
        let name = s["name"].as_str().unwrap();
        let all = k % stride == 0;
        let exact = &s["exact"];
        let sys = state_space(s, 1.0);
        // The metrics take the steady state as given (the reference's D − C·A⁻¹·B, checked
        // against the core's own in `dc_gain_of_every_system`); `figures` derives it itself.
        let g = exact["y_inf"].as_f64().unwrap();
        let none = Value::Null;
        for (case, th) in CASES.iter().take(if all { 2 } else { 1 }).copied() {
            let e = &exact[case];
            let i = exact_step_info(&sys, g, th).unwrap().expect("metrics");
            let ill = |f: &str| &e[format!("{f}_ill_posed")];
            let name = format!("{name} {case}");
            let mut close = |figure, got, scale, ill| {
                check.close(figure, &name, got, e[figure].as_f64(), scale, ill)
            };
            close("rise_time", Some(i.rise_time), 0.0, ill("rise_time"));
            close("settling_time", i.settling_time, 0.0, ill("settling_time"));
            close("peak", Some(i.peak), 0.0, &none);
            close("peak_time", i.peak_time, 0.0, ill("peak_time"));
            close("overshoot", Some(i.overshoot), 1.0, &none);
            close("undershoot", Some(i.undershoot), 1.0, &none);
            close("settling_min", Some(i.settling_min), g.abs(), &none);
            close("settling_max", Some(i.settling_max), g.abs(), &none);
        }
        if !all {
            continue;
        }
        // The same instants through the dynamic figures (t_r as 10–90 % rise, a_max).
        let defs = FigureDefinitions {
            response_time: ResponseTimeDef::Rise {
                low: 0.1,
                high: 0.9,
            },
            ..FigureDefinitions::default()
        };
        let f = figures(&sys, &defs).unwrap();
        let e = &exact["default"];
        let ch = &f.characteristics[0];
        let mut close = |figure, got, key: &str| {
            let ill = &e[format!("{key}_ill_posed")];
            check.close(figure, name, got, e[key].as_f64(), 0.0, ill);
        };
        close("figures t_r", ch.response_time.value(), "rise_time");
        close("figures t_s", ch.settling_time.value(), "settling_time");
        if let Some(a) = exact.get("a_max") {
            check.figure("a_max", name, f.max_acceleration.value(), a, "value", 0.0);
        }
    }
    check.finish("figures");
}

/// The DC gain of every system, the 20 with time-scale spreads of 10⁵–10⁶ (zeros below
/// `ORIGIN_TOL` of the fastest pole) included, against scipy's `D − C·A⁻¹·B`: 1e-9 relative
/// (the LU solve with the balanced A loses ~n·ε·κ, κ = max|p|/min|p| ≤ 10⁷ here). The
/// velocity `s·G` of each (a zero at the origin) has DC gain exactly 0.
#[test]
fn dc_gain_of_every_system() {
    let data = fixture("exact_step.json");
    let mut off = Vec::new();
    for s in data["systems"].as_array().unwrap() {
        let name = s["name"].as_str().unwrap();
        let sys = state_space(s, 1.0);
        let y_inf = s["exact"]["y_inf"].as_f64().unwrap();
        match sys.dc_gain().unwrap() {
            DcGain::Finite(g) if (g - y_inf).abs() <= 1e-9 * y_inf.abs() => {}
            g => off.push(format!(
                "{name} (spread {:.1e}): {g:?} vs {y_inf}",
                s["spread"].as_f64().unwrap()
            )),
        }
        if let Ok(v) = sys.derivative() {
            if v.dc_gain().unwrap() != DcGain::Finite(0.0) {
                off.push(format!("{name} velocity: {:?}", v.dc_gain().unwrap()));
            }
        }
    }
    assert!(off.is_empty(), "{}", off.join("\n"));
}
