//! Electrical corrections in the loop (crate/src/control/compensators.rs, loops.rs): a prefilter,
//! a forward correction and a correction on the measurement, against python-control block
//! algebra (tests/fixtures/control.json "compensated", tests/reference/gen_control_fixtures.py),
//! plus identities that must hold exactly, field-naming errors, the CLI and an optimisation.

mod support;

use num_complex::Complex64;
use serde_json::Value;
use servodyn::control::loops::LoopSystems;
use servodyn::control::optimise::OptimiseRequest;
use servodyn::control::request::LoopRequest;
use servodyn::lti::frequency_response::frequency_response;
use servodyn::lti::margins::margins;
use servodyn::lti::time_grid::TimeGrid;
use servodyn::lti::StateSpace;
use support::{assert_loop_steps, assert_same_roots, fixture, floats, roots, servodyn};

fn request(json: &str) -> LoopRequest {
    serde_json::from_str(json).unwrap_or_else(|e| panic!("{e}: {json}"))
}

fn block(kind: &str, params: &[(&str, f64)]) -> String {
    let p: Vec<String> = params
        .iter()
        .map(|(k, v)| format!("\"{k}\": {v}"))
        .collect();
    format!(
        r#"{{"block": {{"kind": "{kind}", "params": {{{}}}}}}}"#,
        p.join(", ")
    )
}

fn pair(v: &Value) -> Vec<f64> {
    floats(v)
}

const LPM_PID: &str = r#""plant": {"model": "lpm", "params": {"p": 6}},
    "controller": {"law": "pid", "params": {"K_P": 300, "K_I": 200, "K_D": 10, "N": 10}}"#;

/// Lead forward, PT1 sensor with a PT1·lead correction on the measurement, PT1 prefilter, PID on
/// the LPM: closed-loop poles to 1e-8 relative (eigenvalues of two different realisations),
/// z/r, u/r and z/d step samples to 1e-7 of each response's peak (exact ZOH samples of the same
/// systems), margins of L to 1e-6 relative (root-finding of both sides on smooth curves).
#[test]
fn compensated_loop_matches_python_control() {
    let fx = fixture("control.json");
    for case in fx["compensated"].as_array().unwrap() {
        let name = case["name"].as_str().unwrap();
        let g = &case["gains"];
        let pre = pair(&case["prefilter"]["pt1"]);
        let fwd = pair(&case["forward"]["lead"]);
        let fb = &case["feedback"];
        let (fb_pt1, fb_lead) = (pair(&fb["pt1"]), pair(&fb["lead"]));
        let json = format!(
            r#"{{"plant": {{"model": "lpm", "params": {{"p": 6}}}},
                "controller": {{"law": "pid", "params": {{"K_P": {}, "K_I": {}, "K_D": {},
                  "N": {}}}}},
                "sensor": {{"K": 1, "T": {}}},
                "prefilter": {},
                "forward": {},
                "feedback": {{"series": [{}, {}]}}}}"#,
            g["K_P"],
            g["K_I"],
            g["K_D"],
            g["N"],
            case["sensor_T"],
            block("pt1", &[("K", pre[0]), ("T", pre[1])]),
            block("lead", &[("K", fwd[0]), ("T", fwd[1]), ("alpha", fwd[2])]),
            block("pt1", &[("K", fb_pt1[0]), ("T", fb_pt1[1])]),
            block(
                "lead",
                &[("K", fb_lead[0]), ("T", fb_lead[1]), ("alpha", fb_lead[2])]
            ),
        );
        let sys = request(&json).systems().unwrap();
        assert_same_roots(
            name,
            &sys.reference.poles().unwrap(),
            &roots(&case["poles"]),
            1e-8,
            1e-8,
        );
        assert_loop_steps(name, &sys, case, 1e-7);
        let m = margins(&sys.loop_tf).unwrap();
        let want = &case["margins"];
        for (got, key) in [
            (m.gain_margin, "gain_margin"),
            (m.phase_margin, "phase_margin"),
            (m.phase_crossover, "phase_crossover"),
            (m.gain_crossover, "gain_crossover"),
        ] {
            let (got, want) = (got.unwrap(), want[key].as_f64().unwrap());
            assert!(
                (got - want).abs() <= 1e-6 * want.abs(),
                "{name} {key}: {got} vs {want}"
            );
        }
    }
}

fn response(ss: &StateSpace, w: &[f64]) -> Vec<(f64, f64)> {
    let r = frequency_response(ss, w).unwrap();
    r.re.into_iter().zip(r.im).collect()
}

/// `a` and `b` have the same frequency response (1e-9 relative at ω = 0.1 … 1000 rad/s: the same
/// rational function from two realisations).
fn same_response(a: &StateSpace, b: &StateSpace) -> bool {
    let w = [0.1, 1.0, 7.0, 30.0, 100.0, 1000.0];
    response(a, &w)
        .iter()
        .zip(response(b, &w))
        .all(|(x, y)| (x.0 - y.0).hypot(x.1 - y.1) <= 1e-9 * y.0.hypot(y.1).max(1e-300))
}

fn every_channel_same(a: &LoopSystems, b: &LoopSystems) {
    assert!(same_response(&a.reference, &b.reference), "z/r");
    assert!(same_response(&a.command, &b.command), "u/r");
    assert!(same_response(
        a.disturbance.as_ref().unwrap(),
        b.disturbance.as_ref().unwrap()
    ));
    assert!(same_response(&a.loop_tf, &b.loop_tf), "L");
    assert!(same_response(&a.sensitivity, &b.sensitivity), "S");
    assert!(same_response(&a.complementary, &b.complementary), "T");
}

/// A forward gain K_f = k is the PID with every gain scaled by k (K_P, K_I, K_D; N unchanged
/// keeps the derivative filter): every channel, the drive command u included, is the same.
#[test]
fn forward_gain_is_scaled_law_gains() {
    let k = 2.5;
    let with_gain = request(&format!(
        r#"{{{LPM_PID}, "sensor": {{"K": 1, "T": 0.005}}, "forward": {}}}"#,
        block("p", &[("K", k)])
    ));
    let scaled = request(&format!(
        r#"{{"plant": {{"model": "lpm", "params": {{"p": 6}}}},
            "controller": {{"law": "pid", "params": {{"K_P": {}, "K_I": {}, "K_D": {}, "N": 10}}}},
            "sensor": {{"K": 1, "T": 0.005}}}}"#,
        300.0 * k,
        200.0 * k,
        10.0 * k
    ));
    every_channel_same(&with_gain.systems().unwrap(), &scaled.systems().unwrap());
}

/// A correction equal to 1 on the measurement changes nothing; a prefilter changes z/r and u/r
/// (by F) but not L, S, T or z/d.
#[test]
fn unit_feedback_block_and_prefilter_identities() {
    let base = request(&format!("{{{LPM_PID}}}")).systems().unwrap();
    let unit = request(&format!(
        r#"{{{LPM_PID}, "feedback": {}}}"#,
        block("p", &[("K", 1.0)])
    ))
    .systems()
    .unwrap();
    every_channel_same(&unit, &base);
    let pre = request(&format!(
        r#"{{{LPM_PID}, "prefilter": {}}}"#,
        block("pt1", &[("K", 1.0), ("T", 0.1)])
    ))
    .systems()
    .unwrap();
    assert!(same_response(&pre.loop_tf, &base.loop_tf));
    assert!(same_response(&pre.sensitivity, &base.sensitivity));
    assert!(same_response(&pre.complementary, &base.complementary));
    assert!(same_response(
        pre.disturbance.as_ref().unwrap(),
        base.disturbance.as_ref().unwrap()
    ));
    assert!(!same_response(&pre.reference, &base.reference));
    // z/r with the prefilter is F·(z/r) exactly: at ω = 10, F = 1/(1 + j).
    let f = Complex64::new(1.0, 1.0).inv();
    let (a, b) = (
        response(&pre.reference, &[10.0])[0],
        response(&base.reference, &[10.0])[0],
    );
    let expect = f * Complex64::new(b.0, b.1);
    assert!((Complex64::new(a.0, a.1) - expect).norm() <= 1e-12 * expect.norm());
}

/// A dead time in a compensator becomes its Padé approximation of `pade_order`: order 2 adds two
/// states to L, order 4 four (the closed loop stays realisable).
#[test]
fn dead_time_in_a_compensator_is_approximated() {
    let order = |n: usize| {
        request(&format!(
            r#"{{{LPM_PID}, "feedback": {}, "pade_order": {n}}}"#,
            block("dead_time", &[("T_t", 0.001)])
        ))
        .systems()
        .unwrap()
        .loop_tf
        .order()
    };
    assert_eq!(order(4), order(2) + 2);
}

/// Bad compensators name their field and block, e.g. `forward.b0.T`; design keys too.
#[test]
fn errors_name_the_field() {
    let err = |json: String| request(&json).systems().unwrap_err().to_string();
    let e = err(format!(
        r#"{{{LPM_PID}, "forward": {}}}"#,
        block("lead", &[("T", 0.0)])
    ));
    assert!(e.contains("forward.b0.T"), "{e}");
    let e = err(format!(
        r#"{{{LPM_PID}, "prefilter": {{"series": [{}, {}]}}}}"#,
        block("p", &[("K", 1.0)]),
        block("lead", &[("alpha", 2.0)])
    ));
    assert!(e.contains("prefilter.b1.alpha"), "{e}");
    let e = err(format!(
        r#"{{{LPM_PID}, "feedback": {}}}"#,
        block("lead", &[("X", 1.0)])
    ));
    assert!(e.contains("feedback.b0") && e.contains("X"), "{e}");
    let e = err(format!(
        r#"{{{LPM_PID}, "feedback": {}, "pade_order": 0}}"#,
        block("dead_time", &[("T_t", 0.01)])
    ));
    assert!(e.contains("feedback") && e.contains("pade_order"), "{e}");
    let design = request(&format!("{{{LPM_PID}}}"));
    let e = servodyn::control::design::with_design_param(&design, "feedback.b0.K", 1.0)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("feedback.b0.K") && e.contains("no feedback"),
        "{e}"
    );
}

/// `servodyn loop` takes the compensators in its JSON and its margins are those of the library.
#[test]
fn cli_round_trip_with_compensators() {
    let json = format!(
        r#"{{{LPM_PID}, "sensor": {{"K": 1, "T": 0.002}}, "prefilter": {}, "forward": {},
            "feedback": {}, "n_w": 40}}"#,
        block("pt1", &[("K", 1.0), ("T", 0.1)]),
        block("lead", &[("K", 1.0), ("T", 0.05), ("alpha", 0.2)]),
        block("lead", &[("K", 1.0), ("T", 0.02), ("alpha", 0.3)]),
    );
    let (code, out, err) = servodyn(&["loop"], &json);
    assert_eq!(code, 0, "{err}");
    let v: Value = serde_json::from_str(&out).unwrap();
    let lib = request(&json).run().unwrap();
    let pm = v["margins"]["phase_margin"].as_f64().unwrap();
    assert!((pm - lib.margins.phase_margin.unwrap()).abs() <= 1e-12 * pm.abs());
    assert_eq!(v["frequency"]["loop"]["w"].as_array().unwrap().len(), 40);
    let (code, _, err) = servodyn(
        &["loop"],
        &format!(
            r#"{{{LPM_PID}, "forward": {}}}"#,
            block("lead", &[("T", -1.0)])
        ),
    );
    assert_ne!(code, 0);
    assert!(err.contains("forward.b0.T"), "{err}");
}

/// An optimisation over the forward lead's T (`forward.b0.T`) starts from the lead's present T
/// (no `start` given), lowers the ITAE and reports the key; the optimum stays within the bounds.
#[test]
fn optimise_a_forward_lead() {
    let r: OptimiseRequest = serde_json::from_str(&format!(
        r#"{{"design": {{{LPM_PID}, "forward": {}}},
            "parameters": [{{"key": "forward.b0.T", "lower": 0.001, "upper": 0.5}}],
            "objective": {{"kind": "itae"}}, "t_end": 5, "n": 2001,
            "options": {{"xatol": 1e-6, "fatol": 1e-10}}}}"#,
        block("lead", &[("K", 1.0), ("T", 0.2), ("alpha", 0.2)])
    ))
    .unwrap();
    let out = r.run().unwrap();
    assert_eq!(out.keys, ["forward.b0.T"]);
    assert!((0.001..=0.5).contains(&out.x[0]), "{:?}", out.x);
    let before = out.before.metrics.itae;
    assert!(out.value < before, "{} !< {before}", out.value);
    assert!((out.before.x[0] - 0.2).abs() < 1e-15 && out.x[0] != 0.2);
    // The reported optimum is the ITAE of the design at x (the key really moved the lead).
    let at =
        servodyn::control::design::with_design_param(&r.design, "forward.b0.T", out.x[0]).unwrap();
    let grid = TimeGrid::from_end(5.0, 2001).unwrap();
    let (m, _) =
        servodyn::control::metrics::loop_metrics(&at.systems().unwrap(), grid, None).unwrap();
    assert!(
        (m.itae - out.value).abs() <= 1e-12 * out.value,
        "{} vs {}",
        m.itae,
        out.value
    );
}

/// The nonlinear LHMPD simulation refuses compensators instead of ignoring them.
#[test]
fn nonlinear_simulation_refuses_compensators() {
    let design = request(&format!(
        r#"{{"plant": {{"model": "lhmpd"}}, "forward": {}}}"#,
        block("p", &[("K", 2.0)])
    ));
    let e = servodyn::control::nonlinear::simulate_loop(
        &design,
        &Default::default(),
        TimeGrid::from_end(0.1, 11).unwrap(),
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("compensators"), "{e}");
}
