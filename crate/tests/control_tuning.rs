//! The loop-shaping tuning rule (crate/src/control/tuning.rs): the tuned loop has the requested
//! gain crossover and phase margin, checked with the independent margin search of
//! crate/src/lti/margins.rs on the realised loop.

use servodyn::control::loops::{build_loop, Structure};
use servodyn::control::plant::Plant;
use servodyn::control::tuning::TuningRequest;
use servodyn::lti::margins::margins;

/// ω_c to 1e-8 relative and φ_m to 1e-6° (bisection to 1e-14 in the shape time, margins refined
/// to 1e-13), on the LPM (p = 6), the linearised LHMPD and a PT1 transducer in the loop; the loops
/// are stable.
#[test]
fn tuned_loops_have_the_requested_crossover_and_margin() {
    for (plant, sensor, law, wc, pm) in [
        (
            r#"{"model": "lpm", "params": {"p": 6}}"#,
            "null",
            "pid",
            20.0,
            50.0,
        ),
        (
            r#"{"model": "lpm", "params": {"p": 6}}"#,
            "null",
            "pd2",
            30.0,
            45.0,
        ),
        (
            r#"{"model": "lpm", "params": {"p": 6}}"#,
            r#"{"K": 1, "T": 0.005}"#,
            "pd2",
            30.0,
            40.0,
        ),
        (r#"{"model": "lhmpd"}"#, "null", "pd2", 150.0, 55.0),
        (r#"{"model": "lhmpd"}"#, "null", "pid", 60.0, 60.0),
    ] {
        let req: TuningRequest = serde_json::from_str(&format!(
            r#"{{"plant": {plant}, "sensor": {sensor}, "law": "{law}",
                 "crossover": {wc}, "phase_margin": {pm}}}"#
        ))
        .unwrap();
        let c = req.run().unwrap();
        let mut p = Plant::from_description(&req.plant).unwrap();
        p.port = None;
        let sys = build_loop(
            &p,
            &c.two_dof().unwrap(),
            Structure::Closed,
            req.sensor.as_ref(),
        )
        .unwrap();
        let m = margins(&sys.loop_tf).unwrap();
        let what = format!("{plant} {law} {wc} {pm}: {m:?}");
        let crossing = m
            .gain_crossings
            .iter()
            .find(|c| (c.frequency - wc).abs() <= 1e-8 * wc)
            .expect(&what);
        assert!((crossing.margin - pm).abs() < 1e-6, "{what}");
        let poles = sys.reference.poles().unwrap();
        assert!(poles.iter().all(|p| p.re < 0.0), "{what}: {poles:?}");
    }
}

/// A phase the rule cannot supply is an error that says which range it can.
#[test]
fn unreachable_targets_are_explained() {
    let req: TuningRequest = serde_json::from_str(
        r#"{"plant": {"model": "lpm", "params": {"p": 6}}, "law": "pd2",
            "crossover": 1000, "phase_margin": 80}"#,
    )
    .unwrap();
    let e = req.run().unwrap_err().to_string();
    assert!(e.contains("can supply"), "{e}");
    let bad: TuningRequest = serde_json::from_str(
        r#"{"plant": {"model": "lpm"}, "law": "pid", "crossover": 10, "phase_margin": 95}"#,
    )
    .unwrap();
    assert!(bad.run().unwrap_err().to_string().contains("phase_margin"));
}
