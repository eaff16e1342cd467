//! The six exercises shipped in www/public/exercises/: each is valid, not met by its starting
//! design, and attainable within its free ranges (the attainability check finds a design that
//! meets every goal); the document holds no solution. The PD2 exercise's point is checked too:
//! the search finds the goals with PD2 and not with the PID.

use servodyn::control::laws::LawKind::{Pd2, Pid};
use servodyn::exercise::{attainability, Exercise, Verdict};

const EXERCISES: [&str; 6] = [
    "lpm-response-time",
    "lpm-influence-resonance",
    "lhmpd-pd2-versus-pid",
    "lhmpd-loss-flow-field",
    "lpm-identify-record",
    "root-locus-gain",
];

fn load(id: &str) -> (String, Exercise) {
    let path = format!(
        "{}/../www/public/exercises/{id}.json",
        env!("CARGO_MANIFEST_DIR")
    );
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let ex = Exercise::from_json(&text).unwrap_or_else(|e| panic!("{id}: {e}"));
    (text, ex)
}

#[test]
fn every_shipped_exercise_is_valid_unmet_at_the_start_and_attainable() {
    for id in EXERCISES {
        let (text, ex) = load(id);
        assert_eq!(ex.id(), id, "the file is named after its id");
        assert!(
            !text.contains("solution"),
            "{id}: no solution in the document"
        );
        let report = attainability(&ex).unwrap_or_else(|e| panic!("{id}: {e}"));
        assert!(
            !report.start.solved,
            "{id}: the starting design must not meet the goals"
        );
        assert_eq!(
            report.verdict,
            Verdict::Attainable,
            "{id}: {:?}",
            report.best
        );
        if id == "lhmpd-pd2-versus-pid" {
            // The point of the exercise: the PD2 reaches what the PID search does not. With
            // overshoot ≤ 5 % and t_s ≤ 40 ms the PID's gain margin stays near 5 (its search
            // ends at GM 5.7 with t_s 44 ms); PD2's K_DD·s² puts its zeros at the hydraulic
            // mode (≈ 590 rad/s) and reaches GM 7 and more, so its K_DD is not 0.
            let laws: Vec<_> = report
                .attempts
                .iter()
                .map(|a| (a.law, a.checklist.solved))
                .collect();
            assert_eq!(laws, [(Some(Pid), false), (Some(Pd2), true)]);
            let k_dd = report.best.as_ref().and_then(|b| {
                let k = b.keys.iter().position(|k| k == "controller.K_DD")?;
                Some(b.x[k])
            });
            assert!(k_dd.is_some_and(|k| k > 0.0), "K_DD = {k_dd:?}");
        }
        let best = report.best.unwrap();
        for (key, x) in best.keys.iter().zip(&best.x) {
            let free = ex.free().iter().find(|f| &f.key == key).unwrap();
            assert!((free.lower..=free.upper).contains(x), "{id}: {key} = {x}");
        }
    }
}
