//! The frame request (`servodyn::frame`): one call answers what the per-analysis calls answer
//! separately — the same motion, Bode, Nyquist, poles, zeros and figures — in display units,
//! with the horizon the core chooses; and `servodyn frame` prints the same record.

mod support;

use servodyn::analysis::figure_key::FigureKey;
use servodyn::analysis::figures::{figures, FigureDefinitions};
use servodyn::analysis::motion::{commanded_motion, motion_grid};
use servodyn::control::request::LoopRequest;
use servodyn::description::Description;
use servodyn::frame::{
    nonlinear_horizon, Frame, FrameRequest, FrameView, NyquistOf, ResponseSource,
    FRAME_FREQUENCIES, NONLINEAR_EXTENSIONS,
};
use servodyn::lti::frequency_response::{
    auto_frequency_range, frequency_response, log_frequencies,
};
use servodyn::lti::margins::frequency_figures;
use servodyn::lti::nyquist::{nyquist_response, DEFAULT_INDENT_RADIUS};
use servodyn::lti::time_response::{forced_response, InputHold};
use servodyn::lti::{Stability, StateSpace};
use servodyn::models::description::{Simulation, SimulationRequest};
use servodyn::models::input::InputSignal;
use support::servodyn;

/// The same arithmetic in the same order gives the same bits; a frame must not differ from
/// the per-call analyses by more than round-off of a re-ordered sum.
const SAME: f64 = 1e-12;

const PID_LOOP: &str = r#"{"plant": {"model": "lpm"}, "structure": "closed",
    "controller": {"law": "pid", "params": {"K_P": 2, "K_I": 1, "K_D": 0.1}}}"#;
const STEP_50: &str = r#"{"kind": "step", "base": 0, "amplitude": 50, "t_start": 0.5}"#;

fn request(design: &str, command: &str, extra: &str) -> FrameRequest {
    let text = format!(r#"{{"design": {design}, "command": {command}{extra}}}"#);
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{text}: {e}"))
}

fn frame(design: &str, command: &str, extra: &str) -> Frame {
    request(design, command, extra)
        .run()
        .expect("the frame runs")
}

fn same(got: &[f64], want: &[f64], scale: f64, what: &str) {
    assert_eq!(got.len(), want.len(), "{what}: lengths");
    for (k, (g, w)) in got.iter().zip(want).enumerate() {
        let tol = SAME * w.abs().max(1.0);
        assert!(
            (g - w * scale).abs() <= tol * scale.max(1.0),
            "{what}[{k}]: {g} vs {w}·{scale}"
        );
    }
}

/// The per-call frequencies a frame uses: the automatic range of `sys`, FRAME_FREQUENCIES points.
fn auto_frequencies(sys: &StateSpace) -> Vec<f64> {
    let (lo, hi) = auto_frequency_range(&sys.zpk().unwrap());
    log_frequencies(lo, hi, FRAME_FREQUENCIES).unwrap()
}

fn signal(text: &str) -> InputSignal {
    serde_json::from_str(text).unwrap()
}

fn lpm() -> StateSpace {
    Description::from_json(r#"{"model": "lpm"}"#)
        .unwrap()
        .state_space()
        .unwrap()
}

#[test]
fn an_open_drive_frame_equals_the_per_call_analyses() {
    let f = frame(
        r#"{"plant": {"model": "lpm"}, "structure": "open"}"#,
        STEP_50,
        "",
    );
    let sys = lpm();
    let command = signal(STEP_50);
    let grid = motion_grid(&sys, &command, None).unwrap();
    let motion = commanded_motion(&sys, &command, grid).unwrap();
    let time = f.time.as_ref().expect("time view");
    assert_eq!(time.source, ResponseSource::Linear);
    same(&time.t, &motion.t, 1.0, "t");
    same(&time.displacement, &motion.displacement, 1.0, "z");
    same(
        time.acceleration.as_ref().unwrap(),
        motion.acceleration.as_ref().unwrap(),
        1.0,
        "z̈",
    );
    // ż and z̈ from one shared state propagation equal the responses of s·G and s²·G alone.
    let v = sys.derivative().unwrap();
    let u: Vec<f64> = motion.t.iter().map(|&t| command.value(t)).collect();
    for (system, got, what) in [
        (&v, &time.velocity, "ż"),
        (&v.derivative().unwrap(), &time.acceleration, "z̈"),
    ] {
        let alone = forced_response(system, &motion.t, &u, InputHold::Linear).unwrap();
        same(got.as_ref().unwrap(), &alone.y, 1.0, what);
    }
    let bode = frequency_response(&sys, &auto_frequencies(&sys)).unwrap();
    let fb = f.bode.as_ref().unwrap();
    same(&fb.mag_db, &bode.mag_db, 1.0, "|G| dB");
    same(&fb.phase_deg, &bode.phase_deg, 1.0, "∠G");
    let nyquist = f.nyquist.as_ref().unwrap();
    assert_eq!(nyquist.of, NyquistOf::System);
    let roots = f.roots.as_ref().unwrap();
    let poles: Vec<f64> = sys
        .poles()
        .unwrap()
        .iter()
        .flat_map(|p| [p.re, p.im])
        .collect();
    let got: Vec<f64> = roots.poles.iter().flatten().copied().collect();
    same(&got, &poles, 1.0, "poles");
    // The drive's integrator makes it marginal by the one rule, as `analyze` and the figures say.
    assert_eq!(f.stability, Stability::Marginal);
    let table = f.figures.as_ref().unwrap();
    let defs = FigureDefinitions {
        amplitude: 50.0,
        ..FigureDefinitions::default()
    };
    assert_eq!(table.figures, figures(&sys, &defs).unwrap());
    assert!(!table.figures.stable && !table.figures.unstable);
    assert_eq!((f.units.length, f.units.length_factor), ("cm", 1.0));
    assert!(f.deferred.is_empty());
}

#[test]
fn a_pid_loop_frame_shows_z_over_r_and_the_nyquist_contour_of_l() {
    let f = frame(PID_LOOP, STEP_50, "");
    let systems = serde_json::from_str::<LoopRequest>(PID_LOOP)
        .unwrap()
        .systems()
        .unwrap();
    let r = &systems.reference;
    let bode = frequency_response(r, &auto_frequencies(r)).unwrap();
    same(
        &f.bode.as_ref().unwrap().mag_db,
        &bode.mag_db,
        1.0,
        "|z/r| dB",
    );
    let l = &systems.loop_tf;
    let contour = nyquist_response(l, &auto_frequencies(l), DEFAULT_INDENT_RADIUS).unwrap();
    let nyquist = f.nyquist.as_ref().unwrap();
    assert_eq!(nyquist.of, NyquistOf::Loop);
    same(&nyquist.response.re, &contour.re, 1.0, "Re L");
    same(&nyquist.response.im, &contour.im, 1.0, "Im L");
    let command = signal(STEP_50);
    let motion = commanded_motion(r, &command, motion_grid(r, &command, None).unwrap()).unwrap();
    same(
        &f.time.as_ref().unwrap().displacement,
        &motion.displacement,
        1.0,
        "z under the loop",
    );
    assert_eq!(f.stability, Stability::of_poles(&r.poles().unwrap()));
    assert_eq!(f.stability, Stability::Stable, "this PID loop is stable");
}

/// The Bode view's marks are the margins, bandwidth and resonance of z/r and of L, and the root
/// plane's modes are those of its poles, in their order.
#[test]
fn a_loop_frame_marks_the_margins_of_l_and_the_modes_of_its_poles() {
    let f = frame(PID_LOOP, STEP_50, "");
    let systems = serde_json::from_str::<LoopRequest>(PID_LOOP)
        .unwrap()
        .systems()
        .unwrap();
    let marks = f.bode_marks.as_ref().unwrap();
    assert_eq!(marks.shown, frequency_figures(&systems.reference).unwrap());
    assert_eq!(
        marks.loop_tf.as_ref().unwrap(),
        &frequency_figures(&systems.loop_tf).unwrap()
    );
    let roots = f.roots.as_ref().unwrap();
    assert_eq!(roots.modes.len(), roots.poles.len());
    for (m, p) in roots.modes.iter().zip(&roots.poles) {
        assert_eq!([m.re, m.im], *p);
    }
    let open = frame(
        r#"{"plant": {"model": "lpm"}, "structure": "open"}"#,
        STEP_50,
        "",
    );
    assert!(open.bode_marks.unwrap().loop_tf.is_none(), "no loop, no L");
}

#[test]
fn si_units_scale_lengths_and_the_figures_that_carry_them() {
    let cm = frame(
        r#"{"plant": {"model": "lpm"}, "structure": "open"}"#,
        STEP_50,
        "",
    );
    let m = frame(
        r#"{"plant": {"model": "lpm"}, "structure": "open"}"#,
        STEP_50,
        r#", "units": "si""#,
    );
    assert_eq!((m.units.length, m.units.acceleration), ("m", "m/s²"));
    let (tc, tm) = (cm.time.as_ref().unwrap(), m.time.as_ref().unwrap());
    same(&tm.displacement, &tc.displacement, 0.01, "z in m");
    same(
        tm.velocity.as_ref().unwrap(),
        tc.velocity.as_ref().unwrap(),
        0.01,
        "ż in m/s",
    );
    let row = |f: &Frame, key: FigureKey| {
        let row = f
            .figures
            .as_ref()
            .unwrap()
            .rows
            .iter()
            .find(|r| r.key == key)
            .unwrap()
            .clone();
        (row.unit, row.value.value().unwrap())
    };
    let (unit_cm, a_cm) = row(&cm, FigureKey::MaxAcceleration);
    let (unit_m, a_m) = row(&m, FigureKey::MaxAcceleration);
    assert_eq!((unit_cm, unit_m), ("cm/s²", "m/s²"));
    same(&[a_m], &[a_cm], 0.01, "a_max");
    // Frequencies do not change with the length unit.
    assert_eq!(
        row(&cm, FigureKey::CriticalFrequency),
        row(&m, FigureKey::CriticalFrequency)
    );
}

#[test]
fn the_figure_rows_state_the_definitions_in_force() {
    let f = frame(
        r#"{"plant": {"model": "lpm"}, "structure": "open"}"#,
        STEP_50,
        r#", "definitions": {"response_time": {"kind": "rise", "low": 0.1, "high": 0.9}}"#,
    );
    let rows = &f.figures.as_ref().unwrap().rows;
    let tr = rows.iter().find(|r| r.symbol == "t_r").unwrap();
    assert_eq!(tr.definition, "time from 10 % to 90 % of the steady state");
    assert!(rows
        .iter()
        .find(|r| r.symbol == "a_max")
        .unwrap()
        .definition
        .contains("step of 50"));
}

#[test]
fn an_interactive_frame_defers_the_heavy_views_to_the_same_request_in_a_worker() {
    let live = frame(PID_LOOP, STEP_50, r#", "interactive": true"#);
    assert!(live.figures.is_none() && live.time.is_some());
    assert_eq!(live.deferred, vec![FrameView::Figures]);
    let worker = frame(PID_LOOP, STEP_50, r#", "views": ["figures"]"#);
    assert!(worker.figures.is_some() && worker.time.is_none() && worker.bode.is_none());
    assert!(worker.deferred.is_empty());
}

#[test]
fn a_nonlinear_drive_is_simulated_on_the_cores_horizon() {
    let design = r#"{"plant": {"model": "lhmpd", "current": 0.06}, "structure": "open"}"#;
    let command = r#"{"kind": "pulse", "base": 0, "amplitude": 0.06, "t_start": 0.2, "width": 1}"#;
    let live = frame(
        design,
        command,
        r#", "nonlinear": true, "interactive": true"#,
    );
    assert!(live.time.is_none() && live.bode.is_some());
    assert_eq!(live.deferred, vec![FrameView::Time, FrameView::Figures]);
    let worker = frame(design, command, r#", "nonlinear": true, "views": ["time"]"#);
    let time = worker.time.unwrap();
    assert_eq!(time.source, ResponseSource::Nonlinear);
    // The linearisation's horizon past the last edge (1.2 s), doubled while the simulated
    // velocity has not settled.
    let model = serde_json::from_str(r#"{"model": "lhmpd", "current": 0.06}"#).unwrap();
    let guess = nonlinear_horizon(&model, &signal(command)).unwrap() - 1.2;
    let doublings = ((time.t_end - 1.2) / guess).log2();
    assert!(
        doublings.fract().abs() < 1e-9 && doublings <= NONLINEAR_EXTENSIONS as f64,
        "t_end {} from the guess 1.2 + {guess}",
        time.t_end
    );
    let t_end = time.t_end;
    assert_eq!(time.dt, t_end / 1000.0);
    let sim = SimulationRequest {
        model,
        signal: signal(command),
        t_end,
        dt: t_end / 1000.0,
        solver: None,
        x0: None,
    }
    .run()
    .unwrap();
    let Simulation::Lhmpd(sim) = sim else {
        panic!("an LHMPD run")
    };
    same(&time.displacement, &sim.displacement, 1.0, "z");
    same(
        time.pressure.as_ref().unwrap(),
        &sim.pressure,
        1.0,
        "pressure",
    );
}

#[test]
fn a_block_chain_output_has_no_length_unit() {
    // PT1 K/(Ts + 1) under K_P = 3, unity feedback: pole −(1 + 3K)/T = −2 for K = 1, T = 2.
    let design = r#"{"plant": {"blocks": {"block": {"kind": "pt1", "params": {"K": 1, "T": 2}}}},
        "structure": "closed", "controller": {"law": "p", "params": {"K_P": 3}}}"#;
    let f = frame(
        design,
        r#"{"kind": "step", "base": 0, "amplitude": 1, "t_start": 0}"#,
        "",
    );
    assert_eq!((f.units.length, f.units.length_factor), ("", 1.0));
    let pole = f.roots.unwrap().poles[0];
    assert!((pole[0] + 2.0).abs() < 1e-12 && pole[1] == 0.0, "{pole:?}");
    let z = f.time.unwrap().displacement;
    assert!(
        (z.last().unwrap() - 0.75).abs() < 1e-3,
        "steady state 3/4: {:?}",
        z.last()
    );
}

/// The value of a defined figure.
fn defined(v: &servodyn::analysis::influence::FigureValue) -> f64 {
    match v {
        servodyn::analysis::influence::FigureValue::Defined { value } => *value,
        other => panic!("undefined: {other:?}"),
    }
}

#[test]
fn a_typed_transfer_function_is_a_plant_of_the_frame_open_and_in_a_loop() {
    // 1/(s + 1) under a unit step: rise time 10 → 90 % = ln 9 s, steady state 1 (closed forms).
    let step = r#"{"kind": "step", "base": 0, "amplitude": 1, "t_start": 0}"#;
    let rise = r#", "definitions": {"response_time": {"kind": "rise", "low": 0.1, "high": 0.9}}"#;
    let open = frame(
        r#"{"plant": {"tf": {"num": [1], "den": [1, 1]}}, "structure": "open"}"#,
        step,
        rise,
    );
    let f = open.figures.unwrap().figures;
    let z = &f.characteristics[0];
    assert!(
        (defined(&z.response_time) - 9f64.ln()).abs() < 1e-6,
        "{:?}",
        z.response_time
    );
    assert!((defined(&z.steady_state) - 1.0).abs() < 1e-9);
    assert_eq!((open.units.length, open.units.length_factor), ("", 1.0));
    // A dead time stays exact in an open design: the response starts 0.5 s later.
    let delayed = frame(
        r#"{"plant": {"tf": {"num": [1], "den": [1, 1], "delay": 0.5}}, "structure": "open"}"#,
        step,
        rise,
    );
    let z = &delayed.figures.unwrap().figures.characteristics[0];
    assert!(
        (defined(&z.response_time) - 9f64.ln()).abs() < 1e-6,
        "rise is a difference"
    );
    // The integrating loop L = 1/(s(s+1)) under unit feedback: L's phase margin 51.83° (closed form
    // atan(1/ω_c) at ω_c² = (√5 − 1)/2), poles (−1 ± j√3)/2.
    let closed = frame(
        r#"{"plant": {"tf": {"num": [1], "den": [1, 1, 0]}}, "structure": "closed",
            "controller": {"law": "p", "params": {"K_P": 1}}}"#,
        step,
        "",
    );
    let wc = ((5f64.sqrt() - 1.0) / 2.0).sqrt();
    let pm = closed
        .bode_marks
        .unwrap()
        .loop_tf
        .unwrap()
        .margins
        .phase_margin
        .unwrap();
    assert!(
        (pm - (1.0 / wc).atan().to_degrees()).abs() < 1e-3,
        "PM {pm}"
    );
    let poles = closed.roots.unwrap().poles;
    assert!(
        poles
            .iter()
            .all(|p| (p[0] + 0.5).abs() < 1e-9 && (p[1].abs() - 3f64.sqrt() / 2.0).abs() < 1e-9),
        "{poles:?}"
    );
    // In a loop a dead time needs a Padé approximation: refused naming the plant.
    let err = request(
        r#"{"plant": {"tf": {"num": [1], "den": [1, 1], "delay": 0.5}}, "structure": "closed",
            "controller": {"law": "p", "params": {"K_P": 1}}}"#,
        step,
        "",
    )
    .run()
    .unwrap_err()
    .to_string();
    assert!(err.contains("plant") && err.contains("dead time"), "{err}");
}

#[test]
fn a_sweep_family_comes_in_the_frames_units_and_a_span_traces_the_swept_range() {
    use servodyn::analysis::requests::SweepRequest;
    use servodyn::analysis::sweep::{SweepValues, SPAN_VALUES};
    let sweep = |units: &str| {
        let text = format!(
            r#"{{"system": {{"model": "lpm"}}, "parameter": "A",
                "values": {{"kind": "list", "values": [60, 70]}}{units}}}"#
        );
        serde_json::from_str::<SweepRequest>(&text)
            .unwrap()
            .run()
            .unwrap()
    };
    let (internal, si) = (sweep(""), sweep(r#", "units": "si""#));
    let factor = request(PID_LOOP, STEP_50, r#", "units": "si""#)
        .run()
        .unwrap()
        .units
        .length_factor;
    assert!(factor != 1.0);
    for (a, b) in internal.members.iter().zip(&si.members) {
        for (ra, rb) in a.responses.iter().zip(&b.responses) {
            same(&rb.y, &ra.y, factor, "the family's response in SI");
        }
        assert_eq!(a.poles, b.poles, "poles are not lengths");
    }
    let span = SweepValues::Span {
        values: vec![70.0, 60.0, 80.0],
    }
    .values()
    .unwrap();
    assert_eq!(
        (span.len(), span[0], span[SPAN_VALUES - 1]),
        (SPAN_VALUES, 60.0, 80.0)
    );
    let err = SweepValues::Span {
        values: vec![70.0, 70.0],
    }
    .values()
    .unwrap_err()
    .to_string();
    assert!(err.contains("two different values"), "{err}");
}

#[test]
fn a_bad_frame_is_one_line_naming_the_field() {
    let ramp = r#"{"kind": "ramp", "base": 0, "amplitude": 1, "t_start": 0, "rise_time": 0}"#;
    let err = request(PID_LOOP, ramp, "").run().unwrap_err().to_string();
    assert!(err.contains("input.rise_time"), "{err}");
    let chain = r#"{"plant": {"blocks": {"block": {"kind": "pt1"}}}, "structure": "open"}"#;
    let err = request(chain, STEP_50, r#", "nonlinear": true"#)
        .run()
        .unwrap_err()
        .to_string();
    assert!(err.contains("nonlinear"), "{err}");
    let gain =
        r#"{"plant": {"model": "lpm"}, "controller": {"law": "p", "params": {"K_P": 1e300}}}"#;
    let err = request(gain, STEP_50, "").run().unwrap_err().to_string();
    assert!(err.contains("K_P") && !err.contains('\n'), "{err}");
}

#[test]
fn servodyn_frame_prints_the_frame_and_rejects_a_bad_view() {
    let text = format!(r#"{{"design": {PID_LOOP}, "command": {STEP_50}, "interactive": true}}"#);
    let (code, out, err) = servodyn(&["frame"], &text);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["deferred"][0], "figures");
    assert_eq!(v["stability"], "stable");
    let t = v["time"]["t"].as_array().unwrap();
    assert_eq!(t.len(), 1001);
    let text = format!(r#"{{"design": {PID_LOOP}, "command": {STEP_50}, "views": ["pictures"]}}"#);
    let (code, _, err) = servodyn(&["frame"], &text);
    assert_ne!(code, 0);
    assert!(
        err.contains("pictures") && err.trim().lines().count() == 1,
        "{err}"
    );
}

#[test]
fn servodyn_catalogue_is_the_browsers_catalogue_with_the_model_profiles() {
    let (code, out, err) = servodyn(&["catalogue"], "");
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let expected = serde_json::to_value(servodyn::catalogue::catalogue()).unwrap();
    assert_eq!(v, expected);
    let kinds: Vec<&str> = v["models"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| m["kind"].as_str().unwrap())
        .collect();
    assert_eq!(
        kinds,
        [
            "lpm",
            "lpm_nonlinear",
            "lhmpd",
            "lhmpd_nonlinear",
            "blocks",
            "tf"
        ]
    );
    // A profile's sliders are its drive's parameter table; its amplitude the input's default.
    assert_eq!(v["models"][0]["params"], v["lpm"]["params"]);
    assert_eq!(
        v["models"][0]["input"]["amplitude"],
        v["lpm"]["input"]["default"]
    );
    assert_eq!(v["models"][1]["params"], v["lpm"]["params"]);
    assert_eq!(v["models"][1]["nonlinear"], true);
    assert_eq!(v["models"][2]["params"], v["lhmpd"]["params"]);
    assert_eq!(v["models"][3]["params"], v["lhmpd"]["params"]);
    assert_eq!(v["models"][3]["nonlinear"], true);
}

/// The nonlinear hydraulic profile's step figures and a_max come from the simulation (not the
/// linearisation), each with its achieved accuracy; the frequency figures stay the
/// linearisation's, without one.
#[test]
fn a_simulated_hydraulic_drive_reports_its_step_figures_from_the_simulation_with_accuracy() {
    let design = r#"{"plant": {"model": "lhmpd", "current": 0.06}, "structure": "open"}"#;
    let command = r#"{"kind": "step", "base": 0, "amplitude": 0.06, "t_start": 0}"#;
    let views = r#", "views": ["figures"]"#;
    let linear = frame(design, command, views).figures.unwrap();
    let simulated = frame(design, command, &format!(r#"{views}, "nonlinear": true"#))
        .figures
        .unwrap();
    assert_eq!(linear.source, ResponseSource::Linear);
    assert!(linear.rows.iter().all(|r| r.accuracy.is_none()));
    assert_eq!(simulated.source, ResponseSource::Nonlinear);
    let row = |t: &servodyn::frame::FigureTable, key| {
        t.rows.iter().find(|r| r.key == key).unwrap().clone()
    };
    for key in [
        FigureKey::ResponseTime,
        FigureKey::SettlingTime,
        FigureKey::Overshoot,
        FigureKey::SteadyStateVelocity,
        FigureKey::MaxAcceleration,
    ] {
        let (lin, sim) = (row(&linear, key), row(&simulated, key));
        let accuracy = sim
            .accuracy
            .unwrap_or_else(|| panic!("{key:?}: no accuracy"));
        let (Some(l), Some(s)) = (lin.value.value(), sim.value.value()) else {
            panic!("{key:?}: {:?} / {:?}", lin.value, sim.value)
        };
        // Valve dead band and Coulomb friction: the simulation differs from the linearisation
        // by far more than the accuracy it states.
        assert!(
            accuracy >= 0.0 && accuracy < (s - l).abs(),
            "{key:?}: simulated {s} ± {accuracy}, linearised {l}"
        );
    }
    for key in [FigureKey::GainMargin, FigureKey::DampingRatio] {
        assert_eq!(row(&simulated, key), row(&linear, key), "{key:?}");
    }
}
