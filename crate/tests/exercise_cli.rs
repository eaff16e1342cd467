//! `servodyn exercise check | evaluate | attain` end to end: JSON in, one JSON object out, or one
//! line naming the problem.

use serde_json::{json, Value};

mod support;
use support::servodyn as run;

fn file(id: &str) -> String {
    format!(
        "{}/../www/public/exercises/{id}.json",
        env!("CARGO_MANIFEST_DIR")
    )
}

#[test]
fn check_prints_the_summary_of_a_shipped_exercise() {
    let (code, out, err) = run(&["exercise", "check", &file("root-locus-gain")], "");
    assert_eq!(code, 0, "{err}");
    let v: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["id"], "root-locus-gain");
    assert_eq!(v["parameters"][0]["key"], "controller.K_P");
    assert_eq!(v["parameters"][0]["spec"]["symbol"], "K_P");
    assert_eq!(v["t_end"], 30.0);
    assert!(v.get("design").is_none(), "the summary carries no design");
}

#[test]
fn evaluate_scores_a_design_and_refuses_one_outside_the_exercise() {
    let exercise: Value =
        serde_json::from_str(&std::fs::read_to_string(file("root-locus-gain")).unwrap()).unwrap();
    let with_gain = |k: f64| {
        let mut d = exercise["design"].clone();
        d["controller"]["params"]["K_P"] = json!(k);
        json!({"exercise": exercise, "design": d}).to_string()
    };
    let (code, out, err) = run(&["exercise", "evaluate"], &with_gain(0.65));
    assert_eq!(code, 0, "{err}");
    let v: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["solved"], true, "{out}");
    let (code, _, err) = run(&["exercise", "evaluate"], &with_gain(9.0));
    assert_eq!(code, 1);
    assert_eq!(
        err.trim(),
        "servodyn: controller.K_P = 9 is outside the allowed range [0.05, 5]"
    );
    // Without a design: the exercise's own, which does not meet the goals.
    let (_, out, _) = run(
        &["exercise", "evaluate"],
        &json!({"exercise": exercise}).to_string(),
    );
    assert_eq!(
        serde_json::from_str::<Value>(&out).unwrap()["solved"],
        false
    );
}

#[test]
fn attain_reports_the_verdict_and_a_tampered_document_is_one_line() {
    let (code, out, err) = run(&["exercise", "attain", &file("root-locus-gain")], "");
    assert_eq!(code, 0, "{err}");
    let v: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["verdict"], "attainable");
    let mut tampered: Value =
        serde_json::from_str(&std::fs::read_to_string(file("root-locus-gain")).unwrap()).unwrap();
    tampered["parameters"][0]["upper"] = json!(1e9);
    let (code, _, err) = run(&["exercise", "check"], &tampered.to_string());
    assert_eq!(code, 1);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.contains("parameters[0].upper = 1e9 is outside the allowed range"),
        "{err}"
    );
    let (code, _, err) = run(&["exercise", "grade"], "");
    assert_eq!(code, 1);
    assert!(err.contains("check, evaluate or attain"));
}
