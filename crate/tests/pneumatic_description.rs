//! Model descriptions (`{"model": "lpm", …}`, `{"model": "lhmpd", …}`, `{"blocks": …}`) read by
//! `servodyn analyze` beside raw `tf`/`ss`.

use servodyn::description::Description;
use servodyn::models::pneumatic::{Lpm, LpmInput, LpmOutput};

fn parse(text: &str) -> servodyn::Result<Description> {
    Description::from_json(text)
}

#[test]
fn lpm_description_takes_defaults_and_overrides() {
    let d = parse(r#"{"model": "lpm", "params": {"A": 70}, "t_end": 2}"#).unwrap();
    let want = Lpm {
        area: 70.0,
        ..Lpm::default()
    }
    .state_space(LpmInput::Flow, LpmOutput::Displacement)
    .unwrap();
    assert_eq!(d.state_space().unwrap(), want);
    assert_eq!(d.t_end, Some(2.0));
    let v = parse(r#"{"model": "lpm", "input": "force", "output": "acceleration"}"#).unwrap();
    let want = Lpm::default()
        .state_space(LpmInput::Force, LpmOutput::Acceleration)
        .unwrap();
    assert_eq!(v.state_space().unwrap(), want);
    assert_eq!(
        parse(r#"{"model": "lpm"}"#)
            .unwrap()
            .state_space()
            .unwrap()
            .order(),
        3
    );
}

#[test]
fn lpm_description_errors_name_the_key() {
    let err = parse(r#"{"model": "lpm", "params": {"Area": 70}}"#)
        .unwrap()
        .state_space()
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("\"Area\"") && err.contains("allowed: A, V, m"),
        "{err}"
    );
    let err = parse(r#"{"model": "lpm", "params": {"m": 0}}"#)
        .unwrap()
        .state_space()
        .unwrap_err()
        .to_string();
    assert!(err.contains("lpm.m") && err.contains("[0.1, 0.6]"), "{err}");
    let err = parse(r#"{"model": "lpm", "output": "jerk"}"#)
        .unwrap_err()
        .to_string();
    assert!(!err.is_empty());
    let err = parse(r#"{"model": "rocket"}"#).unwrap_err().to_string();
    assert!(!err.is_empty());
    let err = parse(r#"{"t_end": 1}"#).unwrap_err().to_string();
    assert!(
        err.contains("\"tf\"") && err.contains("\"blocks\""),
        "{err}"
    );
}

#[test]
fn lhmpd_description_linearises_at_the_operating_current() {
    let d = parse(r#"{"model": "lhmpd", "current": 0.06, "output": "velocity"}"#).unwrap();
    let ss = d.state_space().unwrap();
    assert_eq!(ss.order(), 7);
    let err = parse(r#"{"model": "lhmpd", "params": {"nope": 1}}"#)
        .unwrap()
        .state_space()
        .unwrap_err()
        .to_string();
    assert!(err.contains("nope") && err.contains("k_m"), "{err}");
}

#[test]
fn block_description_uses_the_requested_pade_order() {
    let text = r#"{"blocks": {"feedback": {
        "forward": {"series": [{"block": {"kind": "pt1"}}, {"block": {"kind": "dead_time"}}]},
        "feedback": {"block": {"kind": "p"}}}}, "pade_order": 3}"#;
    let d = parse(text).unwrap();
    let eval = d.evaluate().unwrap();
    assert_eq!(eval.approximated_delays, vec![0.1]);
    assert_eq!(eval.system.order(), 1 + 3);
    // Without pade_order the default is used.
    let d = parse(&text.replace(r#", "pade_order": 3"#, "")).unwrap();
    assert_eq!(
        d.evaluate().unwrap().pade_order,
        servodyn::description::DEFAULT_PADE_ORDER
    );
    // Raw tf still works next to the new kinds.
    let tf = parse(r#"{"tf": {"num": [1], "den": [1, 1]}}"#).unwrap();
    assert_eq!(tf.state_space().unwrap().order(), 1);
}

#[test]
fn parse_errors_stay_specific() {
    let cases = [
        (r#"{"model": "rocket"}"#, "rocket"),
        (r#"{"model": "lpm", "output": "jerk"}"#, "jerk"),
        (r#"{"tf": {"num": [1]}}"#, "den"),
        (r#"{"blocks": {"block": {"kind": "pid"}}}"#, "pid"),
        (r#"{"t_end": 1}"#, "\"model\""),
    ];
    for (text, needle) in cases {
        let err = parse(text).unwrap_err().to_string();
        assert!(err.contains(needle), "{text}: {err}");
    }
}

#[test]
fn simulation_requests_run_both_drives() {
    use servodyn::models::description::{Simulation, SimulationRequest};
    let text = r#"{"model": "lpm", "params": {"F": 20},
        "signal": {"kind": "cycle", "base": 0, "amplitude": 100, "t_start": 0,
                   "stroke_time": 25, "dwell": 2, "return_time": 25},
        "t_end": 60, "dt": 0.05}"#;
    let request: SimulationRequest = serde_json::from_str(text).unwrap();
    let Simulation::Lpm(r) = request.run().unwrap() else {
        panic!("expected an LPM run")
    };
    assert_eq!(r.t.len(), 1201);
    assert!(r.displacement.iter().all(|z| (0.0..=30.0).contains(z)));
    assert_eq!(r.stops.len(), 2);
    let text = r#"{"model": "lhmpd", "signal": {"kind": "step", "base": 0, "amplitude": 0.06,
        "t_start": 0}, "t_end": 0.2, "dt": 0.01}"#;
    let request: SimulationRequest = serde_json::from_str(text).unwrap();
    let Simulation::Lhmpd(r) = request.run().unwrap() else {
        panic!("expected an LHMPD run")
    };
    assert_eq!(r.t.len(), 21);
    assert!(r.displacement.last().unwrap() > &0.0);
    // Bad flow amplitude: named with its range.
    let bad = text.replace("\"lhmpd\"", "\"lpm\"").replace("0.06", "500");
    let request: SimulationRequest = serde_json::from_str(&bad).unwrap();
    let err = request.run().unwrap_err().to_string();
    assert!(
        err.contains("input.amplitude") && err.contains("100"),
        "{err}"
    );
}

/// The LHMPD's integrator settings and start state reach the solver: the request gives what a
/// direct call with the same options gives; misplaced or misspelt settings are named.
#[test]
fn simulation_requests_take_solver_settings_and_a_start_state() {
    use servodyn::models::description::{Simulation, SimulationRequest};
    use servodyn::models::hydraulic::{simulate, HydraulicParams, Lhmpd};
    use servodyn::models::input::InputSignal;
    use servodyn::ode::{Method, Options};
    let text = r#"{"model": "lhmpd", "signal": {"kind": "step", "base": 0, "amplitude": 0.06,
        "t_start": 0}, "t_end": 0.1, "dt": 0.01, "x0": [0, 0, 0, 0, 0.99, 0, 0],
        "solver": {"method": "dopri5", "rtol": 1e-5, "state_atol": [1e-8, 1e-5, 1e-8, 1e-5, 1e-5, 1e-6, 1e-5]}}"#;
    let request: SimulationRequest = serde_json::from_str(text).unwrap();
    let Simulation::Lhmpd(r) = request.run().unwrap() else {
        panic!("expected an LHMPD run")
    };
    let step = InputSignal::Step {
        base: 0.0,
        amplitude: 0.06,
        t_start: 0.0,
    };
    let model = Lhmpd::new(HydraulicParams::default(), step).unwrap();
    let mut x0 = nalgebra::DVector::zeros(7);
    x0[4] = 0.99;
    let options = Options {
        method: Method::Dopri5,
        rtol: 1e-5,
        state_atol: vec![1e-8, 1e-5, 1e-8, 1e-5, 1e-5, 1e-6, 1e-5],
        n_output: 11,
        ..Options::default()
    };
    let direct = simulate(&model, &x0, 0.1, &options).unwrap();
    assert_eq!(r.displacement, direct.displacement);
    assert_eq!(r.stats, direct.stats);
    assert_eq!(r.pressure[0], 0.99);
    let lpm = text.replace("\"lhmpd\"", "\"lpm\"").replace("0.06", "50");
    let err = serde_json::from_str::<SimulationRequest>(&lpm)
        .unwrap()
        .run()
        .unwrap_err()
        .to_string();
    assert!(err.contains("solver and x0"), "{err}");
    let misspelt = text.replace("\"rtol\"", "\"rtoll\"");
    let err = serde_json::from_str::<SimulationRequest>(&misspelt)
        .unwrap_err()
        .to_string();
    assert!(err.contains("rtoll"), "{err}");
    let short = text.replace("0.99, 0, 0]", "0.99]");
    let err = serde_json::from_str::<SimulationRequest>(&short)
        .unwrap()
        .run()
        .unwrap_err()
        .to_string();
    assert!(err.contains("x0"), "{err}");
}

#[test]
fn the_catalogue_lists_every_block_with_metadata() {
    let all = servodyn::blocks::catalogue();
    assert_eq!(all.len(), servodyn::blocks::BlockKind::ALL.len());
    let json = serde_json::to_value(&all).unwrap();
    let pt2 = json
        .as_array()
        .unwrap()
        .iter()
        .find(|b| b["kind"] == "pt2")
        .unwrap();
    assert_eq!(pt2["form"], "K/(T²·s² + 2ζT·s + 1)");
    assert_eq!(pt2["params"][2]["symbol"], "ζ");
    assert_eq!(pt2["params"][1]["quantity"], "time");
}

#[test]
fn the_analyze_report_states_the_pade_error_over_its_band() {
    let text = r#"{"blocks": {"feedback": {
        "forward": {"series": [{"block": {"kind": "pt1"}},
                               {"block": {"kind": "dead_time", "params": {"T_t": 0.5}}}]},
        "feedback": {"block": {"kind": "p"}}}}, "pade_order": 3, "w_min": 0.1, "w_max": 10}"#;
    let report = servodyn::report::analyze(&parse(text).unwrap()).unwrap();
    let want = servodyn::blocks::pade_error(0.5, 3, 0.1, 10.0).unwrap();
    assert_eq!(report.pade.len(), 1);
    assert!((report.pade[0].max_phase_error_deg - want.max_phase_error_deg).abs() < 1e-9);
    // An exact series dead time needs no approximation, so nothing is reported.
    let exact = r#"{"blocks": {"series": [{"block": {"kind": "pt1"}},
                                          {"block": {"kind": "dead_time"}}]}}"#;
    assert!(servodyn::report::analyze(&parse(exact).unwrap())
        .unwrap()
        .pade
        .is_empty());
}
