//! The instrument's design against a measured record (`servodyn::frame::measured`): the
//! comparison's figures and overlay, and the fit of the design's own keys — the pneumatic motor
//! simulated with its end stops (the shipped SYNTHETIC example, generated with known
//! parameters; its linear model cannot follow it) and a closed loop (a record the core
//! generates with a known plant parameter, fitted from another start).

mod support;

use serde_json::json;
use servodyn::data::Measurement;
use servodyn::frame::measured::OVERLAY_POINTS;
use servodyn::frame::{compare_design, fit_design, DesignFitProblem, FrameRequest};
use servodyn::identify::{DataSpec, MappingSpec};
use support::{example, near};

fn measurement(csv: String) -> Measurement {
    DataSpec {
        csv,
        mapping: MappingSpec::default(),
        offset: 0.0,
        start: None,
        end: None,
    }
    .measurement()
    .expect("the record imports")
}

fn frame_request(v: serde_json::Value) -> FrameRequest {
    serde_json::from_value(v).expect("a valid frame request")
}

/// The LPM example's own set-up: the flow step of its header, the default drive.
const STEP: &str = r#"{"kind": "step", "base": 0, "amplitude": 50, "t_start": 0.1}"#;

fn step() -> serde_json::Value {
    serde_json::from_str(STEP).unwrap()
}

#[test]
fn the_lpm_example_against_the_default_drive_and_against_its_own_parameters() {
    let m = measurement(example("lpm_flow_step.csv"));
    let request = |params: serde_json::Value, units: &str| {
        frame_request(
            json!({"design": {"plant": {"model": "lpm", "params": params}, "structure": "open"},
                             "command": step(), "units": units, "nonlinear": true}),
        )
    };
    let default = compare_design(&request(json!({}), "dancms"), &m).unwrap();
    let own = compare_design(&request(json!({"m": 0.35, "b_m": 1.2}), "dancms"), &m).unwrap();
    let velocity = |c: &servodyn::frame::DesignComparison| {
        c.channels
            .iter()
            .find(|ch| ch.unit.as_deref() == Some("cm/s"))
            .and_then(|ch| ch.figures)
            .unwrap()
    };
    // Generated with m = 0.35, b_m = 1.2 plus noise and a 3 ms sensor lag: its own parameters
    // pass the study's 10 % criterion, and fit better than the defaults.
    assert!(velocity(&own).passes, "{:?}", velocity(&own));
    assert!(velocity(&own).fit_percent > velocity(&default).fit_percent);
    // The linear motor (the `lpm` profile's time view) lacks the resisting force and the stops.
    let linear = frame_request(
        json!({"design": {"plant": {"model": "lpm", "params": {"m": 0.35, "b_m": 1.2}}, "structure": "open"},
                                      "command": step()}),
    );
    let linear = compare_design(&linear, &m).unwrap();
    assert!(
        velocity(&linear).fit_percent < velocity(&own).fit_percent,
        "{:?}",
        velocity(&linear)
    );
    assert_eq!(own.samples, m.t.len(), "every sample lies at t ≥ 0");
    assert_eq!(own.channels.len(), 2, "z and ż are in the file");
    assert!(own.measured.figures.is_some() && own.simulated.figures.is_some());
    // The overlay: the record at most 2·OVERLAY_POINTS long, in display units (SI: metres).
    let si = compare_design(&request(json!({}), "si"), &m).unwrap();
    let (z_cm, z_m) = (
        own.overlay.displacement.unwrap(),
        si.overlay.displacement.unwrap(),
    );
    assert!(z_cm.len() <= 2 * OVERLAY_POINTS);
    let k = z_m.len() - 1;
    assert!(
        (z_m[k] - z_cm[k] * si.units.length_factor).abs() < 1e-12 && si.units.length_factor != 1.0
    );
    assert!((own.t_end - m.t[m.t.len() - 1]).abs() < 1e-12);
}

#[test]
fn fitting_the_drive_design_recovers_the_example_parameters() {
    let m = measurement(example("lpm_flow_step.csv"));
    let problem: DesignFitProblem = serde_json::from_value(json!({
        "design": {"plant": {"model": "lpm"}, "structure": "open"},
        "command": step(), "nonlinear": true,
        "parameters": [{"key": "plant.m", "start": 0.2, "lower": 0.1, "upper": 0.6},
                       {"key": "plant.b_m", "start": 1.6, "lower": 0.8, "upper": 1.8}],
        "fit": ["velocity"]
    }))
    .unwrap();
    let report = fit_design(&problem, &m, servodyn::optimize::no_progress).unwrap();
    assert!(report.converged);
    // The same bias bound as crate/tests/identify_examples.rs (the sensor lag the model lacks).
    near(&report, "plant.m", 0.35, 0.03);
    near(&report, "plant.b_m", 1.2, 0.03);
}

#[test]
fn fitting_a_closed_loop_design_recovers_its_plant_parameter() {
    // A PI loop around the pneumatic motor; the record is the loop's own linear response with
    // b_m = 1.5, written by the frame on a 2 ms grid; the fit starts at b_m = 1.0.
    let design = |b_m: f64| {
        json!({"plant": {"model": "lpm", "params": {"b_m": b_m}}, "structure": "closed",
               "controller": {"law": "pi", "params": {"K_P": 2, "K_I": 1}}})
    };
    let command = json!({"kind": "step", "base": 0, "amplitude": 5, "t_start": 0});
    let frame = frame_request(
        json!({"design": design(1.5), "command": command, "units": "dancms",
                                     "views": ["time"], "t_end": 2.0}),
    )
    .run()
    .unwrap();
    let time = frame.time.unwrap();
    let mut csv = String::from("t [s],z [cm]\n");
    for (t, z) in time.t.iter().zip(&time.displacement) {
        csv.push_str(&format!("{t},{z}\n"));
    }
    let m = measurement(csv);
    let problem: DesignFitProblem = serde_json::from_value(json!({
        "design": design(1.0), "command": command,
        "parameters": [{"key": "plant.b_m", "start": 1.0, "lower": 0.8, "upper": 1.8}],
        "fit": ["displacement"]
    }))
    .unwrap();
    let report = fit_design(&problem, &m, servodyn::optimize::no_progress).unwrap();
    assert!(report.converged, "{:?}", report.termination);
    // The record is printed with Rust's shortest round-trip digits and interpolated by the
    // same exact discretisation: only the frame's and the fit's grids differ (both 2 ms).
    near(&report, "plant.b_m", 1.5, 1e-4);
    assert!(report.characteristics[0].after.fit_percent > 99.9);
}

#[test]
fn a_design_that_cannot_be_built_or_a_record_before_the_command_is_refused_naming_the_field() {
    let m = measurement("t,z\n-2,0\n-1,0\n".into());
    let request = frame_request(
        json!({"design": {"plant": {"model": "lpm"}, "structure": "open"}, "command": step()}),
    );
    let err = compare_design(&request, &m).unwrap_err().to_string();
    assert!(!err.contains('\n') && err.contains("sample"), "{err}");
    let bad = frame_request(
        json!({"design": {"plant": {"model": "lpm", "params": {"m": -1}}, "structure": "open"},
                                   "command": step()}),
    );
    let err = compare_design(&bad, &measurement(example("lpm_flow_step.csv")))
        .unwrap_err()
        .to_string();
    assert!(err.contains("m"), "{err}");
}
