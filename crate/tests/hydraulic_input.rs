//! Input signals (crate/src/models/input.rs): values, slopes, edges, validation.

use servodyn::error::Error;
use servodyn::models::input::InputSignal;

#[test]
fn step_ramp_pulse_values() {
    let step = InputSignal::Step {
        base: 0.01,
        amplitude: 0.05,
        t_start: 0.1,
    };
    assert_eq!(step.value(0.0999), 0.01);
    assert_eq!(step.value(0.1), 0.01 + 0.05); // right-continuous
    assert_eq!(step.breakpoints(), vec![0.1]);

    let ramp = InputSignal::Ramp {
        base: 0.0,
        amplitude: 0.06,
        t_start: 0.1,
        rise_time: 0.2,
    };
    assert_eq!(ramp.value(0.05), 0.0);
    assert!((ramp.value(0.2) - 0.03).abs() < 1e-15);
    assert_eq!(ramp.value(0.5), 0.06);
    assert!((ramp.slope(0.2) - 0.3).abs() < 1e-15);
    assert_eq!(ramp.slope(0.35), 0.0);
    assert_eq!(ramp.breakpoints(), vec![0.1, 0.30000000000000004]);

    let pulse = InputSignal::Pulse {
        base: 0.0,
        amplitude: 0.08,
        t_start: 0.02,
        width: 0.1,
    };
    assert_eq!(pulse.value(0.05), 0.08);
    assert_eq!(pulse.value(0.13), 0.0);
}

#[test]
fn movement_cycle_with_and_without_delay() {
    let with_delay = InputSignal::Cycle {
        base: 0.0,
        amplitude: 0.05,
        t_start: 0.01,
        stroke_time: 0.15,
        dwell: 0.05,
        return_time: 0.15,
    };
    assert_eq!(with_delay.value(0.1), 0.05); // out-stroke
    assert_eq!(with_delay.value(0.18), 0.0); // dwell
    assert_eq!(with_delay.value(0.3), -0.05); // return
    assert_eq!(with_delay.value(0.4), 0.0);
    assert_eq!(with_delay.breakpoints().len(), 4);
    let without_delay = InputSignal::Cycle {
        base: 0.0,
        amplitude: 0.05,
        t_start: 0.0,
        stroke_time: 0.2,
        dwell: 0.0,
        return_time: 0.2,
    };
    assert_eq!(without_delay.value(0.1999), 0.05);
    assert_eq!(without_delay.value(0.2), -0.05);
    assert_eq!(without_delay.breakpoints(), vec![0.0, 0.2, 0.4]);
}

#[test]
fn validation_names_the_field() {
    let field_of = |s: InputSignal| match s.validate(1.0) {
        Err(Error::OutOfRange { field, .. }) | Err(Error::NotFinite { field, .. }) => field,
        other => panic!("{other:?}"),
    };
    let bad_amplitude = InputSignal::Step {
        base: 0.0,
        amplitude: 2.0,
        t_start: 0.0,
    };
    assert_eq!(field_of(bad_amplitude), "input.amplitude");
    let bad_width = InputSignal::Pulse {
        base: 0.0,
        amplitude: 0.1,
        t_start: 0.0,
        width: 0.0,
    };
    assert_eq!(field_of(bad_width), "input.width");
    let bad_dwell = InputSignal::Cycle {
        base: 0.0,
        amplitude: 0.1,
        t_start: 0.0,
        stroke_time: 0.1,
        dwell: f64::NAN,
        return_time: 0.1,
    };
    assert_eq!(field_of(bad_dwell), "input.dwell");
    let bad_start = InputSignal::Ramp {
        base: 0.0,
        amplitude: 0.1,
        t_start: -1.0,
        rise_time: 0.1,
    };
    assert_eq!(field_of(bad_start), "input.t_start");
}

#[test]
fn serde_form_is_tagged_by_kind() {
    let s: InputSignal = serde_json::from_str(
        r#"{"kind": "pulse", "base": 0, "amplitude": 0.08, "t_start": 0.02, "width": 0.1}"#,
    )
    .expect("parse");
    assert_eq!(
        s,
        InputSignal::Pulse {
            base: 0.0,
            amplitude: 0.08,
            t_start: 0.02,
            width: 0.1
        }
    );
}
