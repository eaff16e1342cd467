//! The SYNTHETIC example data sets under www/public/examples/ (written by
//! crate/examples/gen_examples.rs): each imports with the expected mapping, and fitting the
//! pneumatic motor to its examples recovers the generating parameters.

mod support;

use servodyn::data::{
    guess_mapping, parse_table, ColumnMapping, Measurement, ParseOptions, TimeSource,
};
use servodyn::identify::FitRequest;
use support::{example, near};

fn import(name: &str) -> (servodyn::data::Table, ColumnMapping) {
    let text = example(name);
    assert!(
        text.lines().next().unwrap().starts_with("# SYNTHETIC"),
        "{name}: the first line labels the data as synthetic"
    );
    let table = parse_table(text.as_bytes(), ParseOptions::default()).expect(name);
    let mapping = guess_mapping(&table);
    (table, mapping)
}

/// A mapping with time in column 0 and no acceleration: the displacement, velocity and input
/// columns given.
fn timed(
    displacement: Option<usize>,
    velocity: Option<usize>,
    input: Option<usize>,
) -> ColumnMapping {
    ColumnMapping {
        time: Some(TimeSource::Column { index: 0 }),
        displacement,
        velocity,
        acceleration: None,
        input,
    }
}

#[test]
fn examples_import_with_the_expected_mapping() {
    let (table, mapping) = import("lpm_flow_step.csv");
    assert_eq!(table.dialect.delimiter, ',');
    assert_eq!(table.rows(), 751);
    assert_eq!(table.columns[2].unit.as_deref(), Some("cm/s"));
    assert_eq!(mapping, timed(Some(1), Some(2), Some(3)));

    let (table, mapping) = import("lpm_cycle_semicolon.csv");
    assert_eq!(table.dialect.delimiter, ';');
    assert!(table.dialect.decimal_comma);
    assert_eq!(table.rows(), 1001);
    assert_eq!(table.columns[0].values[3], 0.15, "decimal comma read");
    assert_eq!(mapping, timed(Some(1), None, Some(2)));

    let (table, mapping) = import("lhmpd_current_step.tsv");
    assert_eq!(table.dialect.delimiter, '\t');
    assert_eq!(table.rows(), 251);
    assert_eq!(table.columns[2].unit.as_deref(), Some("cm/s"));
    assert_eq!(mapping, timed(Some(1), Some(2), Some(3)));

    // One velocity column: no time axis until the user gives the sample rate (README: 1 kHz).
    let (table, mut mapping) = import("lpm_velocity_1kHz.txt");
    assert_eq!(table.columns.len(), 1);
    assert_eq!(table.rows(), 801);
    assert_eq!(mapping.time, None);
    assert_eq!(mapping.velocity, Some(0));
    mapping.time = Some(TimeSource::SampleRate { hz: 1000.0 });
    let m = Measurement::from_table(&table, &mapping, &Default::default()).unwrap();
    assert!((m.t[800] - 0.8).abs() < 1e-12 && m.sampling.uniform);
}

fn fit(request: serde_json::Value) -> servodyn::identify::FitReport {
    let request: FitRequest = serde_json::from_value(request).expect("a valid request");
    request.run().expect("the fit runs")
}

#[test]
fn fitting_the_lpm_step_example_recovers_mass_and_damping() {
    let report = fit(serde_json::json!({
        "system": {"model": "lpm"},
        "parameters": [{"key": "m", "start": 0.2, "lower": 0.1, "upper": 0.6},
                       {"key": "b_m", "start": 1.6, "lower": 0.8, "upper": 1.8}],
        "data": {"csv": example("lpm_flow_step.csv")},
        "input": {"signal": {"kind": "step", "base": 0, "amplitude": 50, "t_start": 0.1}},
        "fit": ["velocity"]
    }));
    assert!(report.converged);
    // Generated with m = 0.35, b_m = 1.2 and a 3 ms velocity-sensor lag the model lacks: the
    // lag biases both by about 1 % (seen: 0.3529, 1.2100), far beyond their standard errors
    // (≈ 1.5e-4, 1.9e-3), which only measure the noise. 3 % bounds that bias.
    near(&report, "m", 0.35, 0.03);
    near(&report, "b_m", 1.2, 0.03);
    let c = &report.characteristics[0];
    assert!(
        !c.before.passes && c.after.passes,
        "{:?} → {:?}",
        c.before,
        c.after
    );
}

#[test]
fn fitting_the_sample_rate_example_recovers_area_and_mass() {
    let report = fit(serde_json::json!({
        "system": {"model": "lpm", "params": {"F": 0}},
        "parameters": [{"key": "A", "start": 60, "lower": 50, "upper": 80},
                       {"key": "m", "start": 0.4, "lower": 0.1, "upper": 0.6}],
        "data": {"csv": example("lpm_velocity_1kHz.txt"), "mapping": {"time": {"sample_rate": 1000}}},
        "input": {"signal": {"kind": "step", "base": 0, "amplitude": 40, "t_start": 0}},
        "fit": ["velocity"]
    }));
    assert!(report.converged);
    // Generated with A = 70, m = 0.2; the 0.01 cm/s quantisation is unbiased noise here, so
    // 1 % is ample.
    near(&report, "A", 70.0, 0.01);
    near(&report, "m", 0.2, 0.01);
}

#[test]
fn fitting_the_cycle_example_shows_the_transducer_gain_error_in_the_area() {
    let report = fit(serde_json::json!({
        "system": {"model": "lpm"},
        "parameters": [{"key": "A", "start": 70, "lower": 50, "upper": 80}],
        "data": {"csv": example("lpm_cycle_semicolon.csv")},
        "input": {"signal": {"kind": "cycle", "base": 0, "amplitude": 100, "t_start": 1,
                             "stroke_time": 22, "dwell": 3, "return_time": 22}},
        "fit": ["displacement"]
    }));
    assert!(report.converged);
    // The stroke speed is ≈ Q/A, so a transducer reading 2 % high makes the fitted A about 2 %
    // smaller than the generating 60 (the end stops at 30 cm, read as 30.6, pull the other way
    // a little); the result must lie between.
    let a = report.parameters[0].value;
    assert!(a > 60.0 / 1.03 && a < 60.0 * 0.995, "A = {a}");
}

#[test]
fn an_it1_structure_fitted_to_the_hydraulic_example_gives_its_velocity_gain() {
    let report = fit(serde_json::json!({
        "system": {"blocks": {"block": {"kind": "it1"}}},
        "parameters": [{"key": "b0.K_I", "start": 50, "lower": 1, "upper": 1000},
                       {"key": "b0.T", "start": 0.05, "lower": 0.001, "upper": 1}],
        "data": {"csv": example("lhmpd_current_step.tsv")},
        "input": {"measured": {}},
        "fit": ["displacement", {"characteristic": "velocity", "weight": 0.1}]
    }));
    assert!(report.converged);
    // The nonlinear model settles at ż = 6.2473 cm/s for i = 0.06 A (printed by
    // `servodyn simulate`), so the integrator gain is ≈ 104.1 cm/(s·A); the IT1 cannot follow
    // the hydraulic transient exactly, hence 2 %.
    near(&report, "b0.K_I", 6.2473 / 0.06, 0.02);
    let z = &report.characteristics[0];
    assert!(
        z.after.passes && z.after.fit_percent > 95.0,
        "{:?}",
        z.after
    );
}
