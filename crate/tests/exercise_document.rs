//! The exercise document: validation against the catalogue, refusal of tampered documents with
//! one line naming the field, the admission of a student's design, hints, the fingerprint.

use serde_json::{json, Value};
use servodyn::control::request::LoopRequest;
use servodyn::exercise::{evaluate, Exercise};

fn base() -> Value {
    json!({
        "version": 1, "id": "lpm-t", "title": "Response time", "statement": "Make t_r ≤ 1 s.",
        "design": {"plant": {"model": "lpm", "params": {"m": 0.35}}, "structure": "open"},
        "parameters": [{"key": "plant.A", "lower": 55, "upper": 75}, {"key": "plant.m"}],
        "hidden": ["plant.stroke"],
        "goals": [{"figure": {"kind": "study", "key": "response_time"}, "bound": {"max": 1.0}}],
        "hints": [{"text": "first", "after_attempts": 2}, {"text": "second", "after_seconds": 60},
                  {"text": "always"}],
    })
}

/// A change to the base document.
type Edit = Box<dyn FnOnce(&mut Value)>;

/// The error of `doc` with `edit` applied.
fn refusal(edit: impl FnOnce(&mut Value)) -> String {
    let mut doc = base();
    edit(&mut doc);
    match Exercise::from_json(&doc.to_string()) {
        Ok(_) => panic!("accepted: {doc}"),
        Err(e) => {
            let message = e.to_string();
            assert!(!message.contains('\n'), "one line: {message}");
            message
        }
    }
}

fn design(v: Value) -> LoopRequest {
    serde_json::from_value(v).unwrap()
}

#[test]
fn a_valid_document_resolves_its_free_parameters_against_the_catalogue() {
    let ex = Exercise::from_json(&base().to_string()).unwrap();
    let free = ex.free();
    assert_eq!(free.len(), 2);
    assert_eq!(
        (free[0].lower, free[0].upper, free[0].start),
        (55.0, 75.0, 60.0)
    );
    // No range given: the catalogue's (m: 0.1 … 0.6 daN·s²/cm), start from the design.
    assert_eq!(
        (free[1].lower, free[1].upper, free[1].start),
        (0.1, 0.6, 0.35)
    );
    assert_eq!(free[1].spec.symbol, "m");
    let summary = ex.summary();
    assert_eq!(summary.hints, 3);
    assert_eq!(summary.views.len(), 6, "all views by default");
}

#[test]
fn tampered_or_wrong_documents_are_refused_naming_the_field() {
    let cases: Vec<(Edit, &str)> = vec![
        (Box::new(|d| d["version"] = json!(2)), "version: expected 1, got 2"),
        (Box::new(|d| d["id"] = json!("Bad Id")), "id: expected 1 to 64 characters"),
        (Box::new(|d| d["title"] = json!("")), "title: expected plain text of 1 to 200"),
        (Box::new(|d| d["statement"] = json!("a\u{7}b")), "statement: control character U+0007"),
        (Box::new(|d| d["solution"] = json!({"plant.A": 70})), "unknown field `solution`"),
        (
            Box::new(|d| d["parameters"][0]["lower"] = json!(40)),
            "parameters[0].lower = 40 is outside the allowed range [50, 80]",
        ),
        (
            Box::new(|d| d["parameters"][0]["upper"] = json!(55)),
            "parameters[0]: upper = 55 must exceed lower = 55",
        ),
        (
            Box::new(|d| d["parameters"][0]["lower"] = json!(65)),
            "design: plant.A (the start value of parameters[0]) = 60 is outside the allowed range [65, 75]",
        ),
        (Box::new(|d| d["parameters"][1]["key"] = json!("plant.A")), "parameters[1]: 'plant.A' is listed twice"),
        (Box::new(|d| d["parameters"][1]["key"] = json!("plant.Z")), "parameters[1].key: unknown design parameter 'plant.Z'"),
        (Box::new(|d| d["hidden"] = json!(["plant.A"])), "hidden[0]: 'plant.A' is a free parameter"),
        (Box::new(|d| d["design"]["plant"]["params"]["m"] = json!(5)), "design: lpm.m = 5 is outside the allowed range [0.1, 0.6]"),
        (Box::new(|d| d["goals"] = json!([])), "goals: expected 1 to 20 entries, got 0"),
        (Box::new(|d| d["goals"][0]["bound"] = Value::Null), "goals[0].bound: expected"),
        (Box::new(|d| d["goals"][0]["tolerance"] = json!(-1)), "goals[0].tolerance = -1 is outside"),
        (
            Box::new(|d| d["goals"][0]["bound"] = json!({"between": [2, 1]})),
            "goals[0].bound.between[1] = 1 is outside the allowed range [2,",
        ),
        (
            Box::new(|d| d["goals"][0] = json!({"figure": {"kind": "stability"}, "bound": {"max": 0}})),
            "goals[0].bound: this figure is met or not",
        ),
        (
            Box::new(|d| d["goals"][0] = json!({"figure": {"kind": "field", "field": {"zeta_min": 2}}})),
            "goals[0].figure.field.zeta_min = 2 is outside the allowed range [0, 1]",
        ),
        (Box::new(|d| d["hints"][0]["after_seconds"] = json!(1e6)), "hints[0].after_seconds = 1000000 is outside"),
        (Box::new(|d| d["controls"] = json!({"laws": ["pid"]})), "controls.laws: only with \"law\": \"free\""),
        (Box::new(|d| d["views"] = json!([])), "views must not be empty"),
        (Box::new(|d| d["views"] = json!(["spectrum"])), "unknown variant `spectrum`"),
    ];
    for (edit, expected) in cases {
        let message = refusal(edit);
        assert!(
            message.contains(expected),
            "expected «{expected}» in «{message}»"
        );
    }
    assert!(Exercise::from_json("{\"version\": 1,")
        .unwrap_err()
        .to_string()
        .starts_with("exercise: not JSON"));
}

#[test]
fn a_fit_goal_needs_the_record_s_drive() {
    let message = refusal(|d| {
        d["design"] = json!({"plant": {"model": "lhmpd"}, "structure": "open"});
        d["parameters"] = json!([]);
        d["hidden"] = json!([]);
        d["goals"] = json!([{"figure": {"kind": "fit", "record": "lpm_flow_step",
                                        "characteristic": "velocity"}, "bound": {"min": 90}}]);
    });
    assert!(
        message.contains(
            "goals[0].design.plant: lpm_flow_step.csv was measured on the pneumatic motor"
        ),
        "{message}"
    );
}

#[test]
fn the_student_s_design_is_admitted_only_within_the_exercise() {
    let ex = Exercise::from_json(&base().to_string()).unwrap();
    let lpm = |params: Value| {
        design(json!({"plant": {"model": "lpm", "params": params}, "structure": "open"}))
    };
    // Free values inside their ranges, locked ones given explicitly at their start value.
    assert!(evaluate(&ex, &lpm(json!({"A": 70, "m": 0.2, "V": 500}))).is_ok());
    let refuse = |d: LoopRequest, expected: &str| {
        let message = evaluate(&ex, &d).unwrap_err().to_string();
        assert!(
            message.contains(expected),
            "expected «{expected}» in «{message}»"
        );
    };
    refuse(
        lpm(json!({"A": 78, "m": 0.35})),
        "plant.A = 78 is outside the allowed range [55, 75]",
    );
    refuse(
        lpm(json!({"V": 700, "m": 0.35})),
        "plant.V: locked by the exercise at 500 (the design has 700)",
    );
    refuse(
        lpm(json!({"stroke": 35, "m": 0.35})),
        "plant.stroke: locked by the exercise at 30",
    );
    refuse(
        design(json!({"plant": {"model": "lpm", "params": {"m": 0.35}}, "structure": "closed"})),
        "structure: locked by the exercise",
    );
    refuse(
        design(
            json!({"plant": {"model": "lpm", "params": {"m": 0.35}}, "structure": "open",
                      "controller": {"law": "p", "params": {"K_P": 2}}}),
        ),
        "controller.law: the exercise locks the law at none",
    );
    refuse(
        design(
            json!({"plant": {"model": "lpm", "params": {"m": 0.35}, "output": "velocity"},
                      "structure": "open"}),
        ),
        "plant: cannot be changed in this exercise",
    );
    refuse(
        design(json!({"plant": {"model": "lhmpd"}, "structure": "open"})),
        "plant: the exercise's drive, block chain and corrections cannot be changed",
    );
    refuse(
        design(
            json!({"plant": {"model": "lpm", "params": {"m": 0.35}}, "structure": "open",
                      "damper": {"kind": "viscous", "placement": "frame", "damping": 1}}),
        ),
        "damper: locked by the exercise",
    );
}

#[test]
fn a_free_law_may_switch_among_the_allowed_laws() {
    let mut doc = base();
    doc["design"] = json!({"plant": {"model": "lpm"},
                           "controller": {"law": "pid", "params": {"K_P": 300, "K_I": 100, "K_D": 5}}});
    doc["parameters"] = json!([{"key": "controller.K_P", "lower": 100, "upper": 1000},
                               {"key": "controller.K_DD", "lower": 0, "upper": 1}]);
    doc["hidden"] = json!([]);
    doc["controls"] = json!({"law": "free", "laws": ["pid", "pd2"]});
    let ex = Exercise::from_json(&doc.to_string()).unwrap();
    let with = |c: Value| design(json!({"plant": {"model": "lpm"}, "controller": c}));
    // PID: K_I and K_D are locked (not listed), K_P free in [100, 1000].
    assert!(evaluate(
        &ex,
        &with(json!({"law": "pid", "params": {"K_P": 500, "K_I": 100, "K_D": 5}}))
    )
    .is_ok());
    let locked = evaluate(
        &ex,
        &with(json!({"law": "pid", "params": {"K_P": 500, "K_I": 50, "K_D": 5}})),
    );
    assert!(locked
        .unwrap_err()
        .to_string()
        .contains("controller.K_I: locked by the exercise at 100"));
    // PD2: every parameter free within the catalogue, except those listed.
    assert!(evaluate(
        &ex,
        &with(json!({"law": "pd2", "params": {"K_P": 500, "K_D": 20, "K_DD": 0.2}}))
    )
    .is_ok());
    let narrowed = evaluate(
        &ex,
        &with(json!({"law": "pd2", "params": {"K_P": 500, "K_DD": 2}})),
    );
    assert!(narrowed
        .unwrap_err()
        .to_string()
        .contains("controller.K_DD = 2 is outside the allowed range [0, 1]"));
    let other = evaluate(&ex, &with(json!({"law": "lead", "params": {"K": 1}})));
    assert!(other
        .unwrap_err()
        .to_string()
        .contains("controller.law: lead is not allowed by the exercise; allowed: PID, PD2"));
    // The start's law must be among the allowed ones.
    doc["controls"] = json!({"law": "free", "laws": ["pd2"]});
    let message = Exercise::from_json(&doc.to_string())
        .unwrap_err()
        .to_string();
    assert!(
        message.contains("controls.laws: must contain the starting design's law (PID)"),
        "{message}"
    );
}

#[test]
fn hints_unlock_after_attempts_or_time() {
    let ex = Exercise::from_json(&base().to_string()).unwrap();
    let texts = |a, s| -> Vec<String> {
        ex.unlocked_hints(a, s)
            .into_iter()
            .map(|h| h.text)
            .collect()
    };
    assert_eq!(texts(0, 0.0), ["always"]);
    assert_eq!(texts(2, 0.0), ["first", "always"]);
    assert_eq!(texts(1, 60.0), ["second", "always"]);
    assert_eq!(texts(5, 100.0), ["first", "second", "always"]);
}

#[test]
fn the_fingerprint_follows_the_meaning_not_the_layout() {
    let doc = base();
    let a = Exercise::from_json(&doc.to_string()).unwrap();
    let b = Exercise::from_json(&serde_json::to_string_pretty(&doc).unwrap()).unwrap();
    assert_eq!(
        a.fingerprint(),
        b.fingerprint(),
        "whitespace and key order do not count"
    );
    let mut loosened = doc.clone();
    loosened["goals"][0]["bound"]["max"] = json!(1.5);
    let c = Exercise::from_json(&loosened.to_string()).unwrap();
    assert_ne!(
        a.fingerprint(),
        c.fingerprint(),
        "a loosened bound changes the fingerprint"
    );
    assert_eq!(a.fingerprint().len(), 16);
}
