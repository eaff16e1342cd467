//! Issue 11, "time horizons that show the transient": with no `t_end`, every model × loop ×
//! command signal of the catalogue opens on a horizon that contains the settling after the
//! command's last edge; under a step the transient fills a reasonable part (≥ 10 %) of the view,
//! and under the other signals the view runs past the last edge at most ten times that step
//! transient or the transient after the edge (a slow ramp leaves almost none). The nonlinear
//! hydraulic drive once opened on the last edge + 5 s for a transient of 0.07 s.
//!
//! Settling is read on the time view's samples: the last time after the last edge at which the
//! settling quantity is more than 2 % (the plot band) away from its steady state — the
//! displacement where it settles (steady state: DC gain × the command's final level; 2 % of
//! that, or of the largest |z| when the command returns to 0), else (an integrating drive open
//! loop, or any nonlinear simulation: the core's rule) the velocity, about its final value, 2 %
//! of its largest magnitude.

use serde_json::{json, Value};
use servodyn::catalogue::catalogue;
use servodyn::frame::{FrameRequest, ResponseSource};
use servodyn::lti::DcGain;

/// Shortest transient, as a fraction of the time after the last edge.
const MIN_FRACTION: f64 = 0.1;

/// The settling instant of `q` after `from` into 2 % about `center` (`None`: its final value),
/// per the module docs.
fn settling(t: &[f64], q: &[f64], from: f64, center: Option<f64>) -> f64 {
    let largest = q.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    let (center, scale) = match center {
        Some(c) if c != 0.0 => (c, c.abs()),
        Some(c) => (c, largest),
        None => (*q.last().unwrap(), largest),
    };
    t.iter()
        .zip(q)
        .filter(|(ti, qi)| **ti > from && (*qi - center).abs() > 0.02 * scale)
        .map(|(ti, _)| *ti)
        .fold(from, f64::max)
}

/// Every command signal of the catalogue with its default times, at `amplitude`.
fn signals(cat: &Value, amplitude: f64) -> Vec<Value> {
    cat["signals"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| {
            let mut signal = json!({"kind": s["kind"], "base": 0.0, "amplitude": amplitude});
            for p in s["params"].as_array().unwrap() {
                signal[p["key"].as_str().unwrap()] = p["default"].clone();
            }
            signal
        })
        .collect()
}

#[test]
fn every_default_horizon_contains_the_settling_and_shows_the_transient() {
    let cat = serde_json::to_value(catalogue()).unwrap();
    let mut loops = vec![None];
    for law in cat["laws"].as_array().unwrap() {
        let params: serde_json::Map<String, Value> = law["params"]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| (p["key"].as_str().unwrap().to_string(), p["default"].clone()))
            .collect();
        loops.push(Some(json!({"law": law["law"], "params": params})));
    }
    let plants = [
        (
            json!({"model": "lpm"}),
            false,
            cat["models"][0]["input"]["amplitude"].clone(),
        ),
        (json!({"model": "lhmpd"}), false, json!(0.01)),
        (json!({"model": "lhmpd"}), true, json!(0.06)),
        (
            json!({"blocks": {"block": {"kind": "it2", "params": {"K_I": 2, "T": 0.05}}}}),
            false,
            json!(1.0),
        ),
    ];
    let (mut checked, mut skipped, mut failures) = (0, 0, Vec::new());
    for (plant, nonlinear, amplitude) in &plants {
        for controller in &loops {
            if *nonlinear && controller.is_some() {
                continue; // the nonlinear time view simulates the drive open loop
            }
            let mut design = json!({"plant": plant, "structure": "open"});
            if let Some(c) = controller {
                design["controller"] = c.clone();
                design["structure"] = json!("closed");
            }
            let request: FrameRequest = serde_json::from_value(json!({
                "design": design, "command": {"kind": "step", "base": 0, "amplitude": 1,
                "t_start": 0}, "views": ["time"], "nonlinear": nonlinear}))
            .unwrap();
            let systems = request.design.systems().unwrap();
            let poles = systems.reference.poles().unwrap();
            if poles.iter().any(|p| p.re > 0.0) {
                skipped += 1; // an unstable loop has no settling to contain
                continue;
            }
            let dc = match systems.reference.dc_gain().unwrap() {
                DcGain::Finite(g) if g != 0.0 && !*nonlinear => Some(g),
                _ => None,
            };
            let mut step_transient = None;
            for signal in signals(&cat, amplitude.as_f64().unwrap()) {
                let mut request = request.clone();
                request.command = serde_json::from_value(signal.clone()).unwrap();
                let time = request.run().unwrap().time.unwrap();
                assert_eq!(time.source == ResponseSource::Nonlinear, *nonlinear);
                let from = request
                    .command
                    .breakpoints()
                    .into_iter()
                    .fold(0.0, f64::max);
                let t_s = match dc {
                    Some(g) => {
                        let level = request.command.value(time.t_end);
                        settling(&time.t, &time.displacement, from, Some(g * level))
                    }
                    None => settling(&time.t, time.velocity.as_ref().unwrap(), from, None),
                };
                let span = time.t_end - from;
                let what = format!(
                    "{design} under {signal}: settles at {t_s} s, horizon {} s",
                    time.t_end
                );
                // The catalogue lists the step first.
                let transient = *step_transient.get_or_insert(t_s - from);
                let shown = (t_s - from).max(transient);
                if t_s >= time.t_end || shown < MIN_FRACTION * span {
                    failures.push(what);
                }
                checked += 1;
            }
        }
    }
    println!("{checked} horizons checked, {skipped} unstable loops skipped");
    assert!(checked >= 4 * 20, "{checked} horizons checked");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// A command whose last edge lies near the end of what the hydraulic model simulates (100 s):
/// the horizon stops there instead of refusing the frame.
#[test]
fn a_nonlinear_horizon_stays_within_the_models_longest_simulation() {
    let request: FrameRequest = serde_json::from_value(json!({
        "design": {"plant": {"model": "lhmpd"}, "structure": "open"},
        "command": {"kind": "step", "base": 0, "amplitude": 0.06, "t_start": 99.95},
        "views": ["time"], "nonlinear": true}))
    .unwrap();
    let time = request.run().expect("the frame runs").time.unwrap();
    assert!(time.t_end > 99.95 && time.t_end <= servodyn::models::hydraulic::MAX_SIM_TIME);
}
