//! Control laws and loops (crate/src/control/{laws,loops}.rs) against python-control's closed
//! loops (tests/fixtures/loops.json, tests/reference/gen_loop_fixtures.py), plus the
//! two-degree-of-freedom structure, the disturbance channel and S + T = 1.

mod support;

use num_complex::Complex64;
use serde_json::Value;
use servodyn::control::laws::{Controller, LawKind};
use servodyn::control::loops::{build_loop, Sensor, Structure};
use servodyn::control::plant::Plant;
use servodyn::lti::frequency_response::{frequency_response, FrequencyEvaluator};
use servodyn::lti::margins::{bandwidth, margins};
use servodyn::lti::step_metrics::{step_info, StepThresholds};
use servodyn::lti::time_grid::TimeGrid;
use servodyn::lti::time_response::step_response;
use servodyn::lti::TransferFunction;
use servodyn::models::description::DriveModel;
use support::{assert_loop_steps, assert_same_roots, assert_samples_close, floats, roots};

fn fixture() -> Value {
    support::fixture("loops.json")
}

fn close(got: f64, expected: f64, rel: f64, what: &str) {
    assert!(
        (got - expected).abs() <= rel * expected.abs().max(1e-300),
        "{what}: got {got}, expected {expected}"
    );
}

/// The fixture's gains under the law's keys.
fn controller(kind: &str, g: &Value) -> Controller {
    let v = |k: &str| g[k].as_f64().unwrap();
    match kind {
        "P" => Controller::new(LawKind::P, &[("K_P", v("Kp"))]),
        "PI" => Controller::new(LawKind::Pi, &[("K_P", v("Kp")), ("K_I", v("Ki"))]),
        "PD" => Controller::new(
            LawKind::Pd,
            &[("K_P", v("Kp")), ("K_D", v("Kd")), ("N", v("N"))],
        ),
        "PID" => Controller::new(
            LawKind::Pid,
            &[
                ("K_P", v("Kp")),
                ("K_I", v("Ki")),
                ("K_D", v("Kd")),
                ("N", v("N")),
            ],
        ),
        "PD2" => Controller::new(
            LawKind::Pd2,
            &[
                ("K_P", v("Kp")),
                ("K_D", v("Kd")),
                ("K_DD", v("Kdd")),
                ("tau", v("tau")),
            ],
        ),
        other => panic!("unknown controller {other}"),
    }
}

fn plant(fx: &Value, name: &str) -> Plant {
    if name == "lpm_p6" {
        // The drive model itself, not the fixture's polynomial: z/Q of the LPM at p = 6.
        let model: DriveModel =
            serde_json::from_str(r#"{"model": "lpm", "params": {"p": 6}}"#).unwrap();
        return Plant::from_model(&model).unwrap();
    }
    let p = &fx["plants"][name];
    let tf = TransferFunction::new(&floats(&p["num"]), &floats(&p["den"]), 0.0).unwrap();
    Plant::from_state_space(&tf.to_state_space().unwrap()).unwrap()
}

/// Poles to 1e-8 relative (eigenvalues of well-conditioned 3rd–6th order matrices); step samples
/// to 1e-7 of the peak (both sides exact ZOH maps of the same system, different realisations);
/// step_info times exactly equal sample times (1e-9 s); overshoot to 1e-5 %-points; margins,
/// crossovers and bandwidth to 1e-6 relative (bisection on the exact response vs python-control's
/// polynomial roots); Bode magnitudes of L, S, T to 1e-8 dB (≈ 1e-9 relative; the fixture's
/// polynomial values are exact to ~1e-15 there, checked with 40-digit arithmetic).
#[test]
fn closed_loops_match_python_control() {
    let fx = fixture();
    for l in fx["loops"].as_array().unwrap() {
        let name = l["name"].as_str().unwrap();
        let law = controller(l["controller_kind"].as_str().unwrap(), &l["gains"]);
        let c = law.transfer_function().unwrap();
        let expect_num = floats(&l["controller"]["num"]);
        let expect_den = floats(&l["controller"]["den"]);
        // Same controller up to a common factor: compare on the imaginary axis.
        let ce = TransferFunction::new(&expect_num, &expect_den, 0.0).unwrap();
        for w in [0.3, 3.0, 30.0, 300.0] {
            let s = Complex64::new(0.0, w);
            let a = c.num().eval(s) / c.den().eval(s);
            let b = ce.num().eval(s) / ce.den().eval(s);
            assert!((a - b).norm() <= 1e-10 * b.norm(), "{name}: C(j{w})");
        }
        let p = plant(&fx, l["plant"].as_str().unwrap());
        let sys = build_loop(&p, &law.two_dof().unwrap(), Structure::Closed, None).unwrap();
        assert_same_roots(
            name,
            &sys.reference.poles().unwrap(),
            &roots(&l["poles"]),
            1e-8,
            1e-8,
        );
        let t = floats(&l["step"]["t"]);
        let y_ref = floats(&l["step"]["y"]);
        let grid = TimeGrid::from_times(&t).unwrap();
        let y = step_response(&sys.reference, grid).unwrap();
        assert_samples_close(&format!("{name}: y"), &y.y, &y_ref, 1e-7);
        if let Some(info) = l["step_info"].as_object() {
            let dc = l["dcgain"].as_f64().unwrap();
            let got = step_info(&y, dc, StepThresholds::default())
                .unwrap()
                .unwrap();
            close(
                got.rise_time,
                info["RiseTime"].as_f64().unwrap(),
                1e-9,
                name,
            );
            close(
                got.settling_time.unwrap(),
                info["SettlingTime"].as_f64().unwrap(),
                1e-9,
                name,
            );
            let os = info["Overshoot"].as_f64().unwrap();
            assert!((got.overshoot - os).abs() <= 1e-5, "{name}: overshoot");
        }
        let m = margins(&sys.loop_tf).unwrap();
        let em = &l["margins"];
        for (got, key) in [
            (m.gain_margin, "gain_margin"),
            (m.phase_margin, "phase_margin"),
            (m.gain_crossover, "gain_crossover"),
            (m.phase_crossover, "phase_crossover"),
        ] {
            match em[key].as_f64() {
                Some(e) if e.is_finite() => close(got.unwrap(), e, 1e-6, &format!("{name} {key}")),
                _ => assert!(got.is_none(), "{name} {key}: {got:?}"),
            }
        }
        if let Some(bw) = l["bandwidth"].as_f64() {
            close(
                bandwidth(&sys.complementary).unwrap().unwrap(),
                bw,
                1e-6,
                name,
            );
            close(bandwidth(&sys.reference).unwrap().unwrap(), bw, 1e-6, name);
        }
        let w = floats(&l["frequency"]["w"]);
        for (key, ss) in [
            ("L", &sys.loop_tf),
            ("S", &sys.sensitivity),
            ("T", &sys.complementary),
        ] {
            let f = frequency_response(ss, &w).unwrap();
            let mag = floats(&l["frequency"][key]["mag_db"]);
            for (a, b) in f.mag_db.iter().zip(&mag) {
                assert!((a - b).abs() <= 1e-8, "{name} {key}: {a} vs {b} dB");
            }
        }
    }
}

/// With c = 0 the derivative acts on the measurement only: the command jumps by b·K_P on a unit
/// reference step (D of u/r), instead of K_P·(1 + N) with the derivative in the forward path.
/// Poles and the loop L are the same in both placements (C_y does not change).
#[test]
fn derivative_in_the_feedback_path_has_no_kick() {
    let model: DriveModel = serde_json::from_str(r#"{"model": "lpm"}"#).unwrap();
    let p = Plant::from_model(&model).unwrap();
    let gains = [("K_P", 300.0), ("K_I", 200.0), ("K_D", 10.0), ("N", 10.0)];
    let forward = Controller::new(LawKind::Pid, &gains);
    let mut on_y = forward.clone();
    on_y.params.insert("c".into(), 0.0);
    on_y.params.insert("b".into(), 0.5);
    let f = build_loop(&p, &forward.two_dof().unwrap(), Structure::Closed, None).unwrap();
    let g = build_loop(&p, &on_y.two_dof().unwrap(), Structure::Closed, None).unwrap();
    close(f.command.d, 300.0 * 11.0, 1e-12, "kick with c = 1");
    close(g.command.d, 150.0, 1e-12, "b·K_P with c = 0");
    assert_same_roots(
        "poles",
        &g.reference.poles().unwrap(),
        &f.reference.poles().unwrap(),
        1e-9,
        1e-9,
    );
    // Both reach the set point (the integrator acts on the full error).
    let grid = TimeGrid::from_end(20.0, 4001).unwrap();
    let y = step_response(&g.reference, grid).unwrap();
    assert!((y.y.last().unwrap() - 1.0).abs() < 1e-3);
}

/// The disturbance channel equals P_d/(1 + L) and the reference channel P·C/(1 + L) at every
/// frequency, with a PT1 transducer in the loop (1e-9 relative: the same rational function
/// evaluated two ways); S + T = 1 (1e-12).
#[test]
fn channels_with_sensor_match_the_block_algebra() {
    let model: DriveModel =
        serde_json::from_str(r#"{"model": "lpm", "params": {"p": 6}}"#).unwrap();
    let p = Plant::from_model(&model).unwrap();
    let law = Controller::new(LawKind::Pi, &[("K_P", 200.0), ("K_I", 50.0)]);
    let sensor = Sensor {
        gain: 1.0,
        time_constant: 0.02,
    };
    let sys = build_loop(
        &p,
        &law.two_dof().unwrap(),
        Structure::Closed,
        Some(&sensor),
    )
    .unwrap();
    let ev = |ss: &servodyn::lti::StateSpace, w: f64| {
        FrequencyEvaluator::new(ss).unwrap().at(w).unwrap()
    };
    let pu = p.command().unwrap();
    let pd = p.disturbance().unwrap().unwrap();
    let c = law.transfer_function().unwrap();
    for w in [0.1, 1.0, 10.0, 50.0, 500.0] {
        let s = Complex64::new(0.0, w);
        let cw = c.num().eval(s) / c.den().eval(s);
        let hw = 1.0 / (0.02 * s + 1.0);
        let l = cw * hw * ev(&pu, w);
        let rel = |a: Complex64, b: Complex64| (a - b).norm() / b.norm();
        assert!(rel(ev(&sys.loop_tf, w), l) < 1e-9, "L at {w}");
        assert!(
            rel(
                ev(sys.disturbance.as_ref().unwrap(), w),
                ev(&pd, w) / (1.0 + l)
            ) < 1e-9
        );
        assert!(rel(ev(&sys.reference, w), ev(&pu, w) * cw / (1.0 + l)) < 1e-9);
        let st = ev(&sys.sensitivity, w) + ev(&sys.complementary, w);
        assert!((st - 1.0).norm() < 1e-12, "S + T at {w}");
    }
    // Open loop: z/r = P·C, and the disturbance passes unchanged.
    let open = build_loop(&p, &law.two_dof().unwrap(), Structure::Open, None).unwrap();
    let s = Complex64::new(0.0, 3.0);
    let cw = c.num().eval(s) / c.den().eval(s);
    assert!((ev(&open.reference, 3.0) - cw * ev(&pu, 3.0)).norm() < 1e-9 * cw.norm());
    assert!((ev(open.disturbance.as_ref().unwrap(), 3.0) - ev(&pd, 3.0)).norm() < 1e-12);
}

/// Standard form = parallel form with K_I = K_P/T_I, K_D = K_P·T_D; lead–lag = lead · lag;
/// bad values name the parameter.
#[test]
fn forms_agree_and_errors_name_fields() {
    let std = Controller::new(
        LawKind::PidStandard,
        &[("K_P", 4.0), ("T_I", 2.0), ("T_D", 0.25), ("N", 8.0)],
    );
    let par = Controller::new(
        LawKind::Pid,
        &[("K_P", 4.0), ("K_I", 2.0), ("K_D", 1.0), ("N", 8.0)],
    );
    let (a, b) = (
        std.transfer_function().unwrap(),
        par.transfer_function().unwrap(),
    );
    assert_eq!(a, b);
    let ll = Controller::new(
        LawKind::LeadLag,
        &[
            ("K", 2.0),
            ("T1", 0.1),
            ("alpha", 0.2),
            ("T2", 1.0),
            ("beta", 5.0),
        ],
    )
    .transfer_function()
    .unwrap();
    let s = Complex64::new(0.0, 2.0);
    let expect = 2.0 * (0.1 * s + 1.0) / (0.02 * s + 1.0) * (s + 1.0) / (5.0 * s + 1.0);
    assert!((ll.num().eval(s) / ll.den().eval(s) - expect).norm() < 1e-12);
    let bad = Controller::new(LawKind::Pid, &[("N", 0.0)]);
    assert!(bad.two_dof().unwrap_err().to_string().contains("PID.N"));
    let kick = Controller::new(LawKind::Pd, &[("K_P", 0.0), ("K_D", 1.0)]);
    assert!(kick.two_dof().unwrap_err().to_string().contains("K_P = 0"));
    let unknown = Controller::new(LawKind::P, &[("K_I", 1.0)]);
    assert!(unknown
        .two_dof()
        .unwrap_err()
        .to_string()
        .contains("unknown"));
}

/// Two-degree-of-freedom laws, a PT1 transducer and the load-force input against python-control
/// block algebra on transfer functions (tests/fixtures/control.json,
/// tests/reference/gen_control_fixtures.py): step responses z/r, u/r and z/d to 1e-7 of each
/// response's peak (exact ZOH samples of the same systems, different realisations), loop poles to
/// 1e-8 relative.
#[test]
fn two_dof_sensor_and_disturbance_channels_match_python_control() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../tests/fixtures/control.json"
    );
    let fx: Value = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    for case in fx["cases"].as_array().unwrap() {
        let name = case["name"].as_str().unwrap();
        let g = &case["gains"];
        let mut law = Controller::new(
            LawKind::Pid,
            &[
                ("K_P", g["K_P"].as_f64().unwrap()),
                ("K_I", g["K_I"].as_f64().unwrap()),
                ("K_D", g["K_D"].as_f64().unwrap()),
                ("N", g["N"].as_f64().unwrap()),
            ],
        );
        law.params.insert("b".into(), case["b"].as_f64().unwrap());
        law.params.insert("c".into(), case["c"].as_f64().unwrap());
        let ts = case["sensor_T"].as_f64().unwrap();
        let sensor = (ts > 0.0).then_some(Sensor {
            gain: 1.0,
            time_constant: ts,
        });
        let model: DriveModel =
            serde_json::from_str(r#"{"model": "lpm", "params": {"p": 6}}"#).unwrap();
        let p = Plant::from_model(&model).unwrap();
        let sys = build_loop(
            &p,
            &law.two_dof().unwrap(),
            Structure::Closed,
            sensor.as_ref(),
        )
        .unwrap();
        assert_same_roots(
            name,
            &sys.reference.poles().unwrap(),
            &roots(&case["loop_poles"]),
            1e-8,
            1e-8,
        );
        assert_loop_steps(name, &sys, case, 1e-7);
    }
}
