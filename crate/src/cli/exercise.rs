//! `servodyn exercise check | evaluate | attain [FILE]`: exercises for course pages (formats in
//! `servodyn::exercise` and docs/exercises.md).
//!
//! - `check`: the exercise document → its summary (free parameters with ranges, goals, views,
//!   fingerprint), or the one line saying what is wrong with it.
//! - `evaluate`: `{"exercise": <document>, "design": <loop request>}` → the checklist (the
//!   exercise's own design when `design` is absent).
//! - `attain`: the exercise document → attainable / not attainable / already met, with the
//!   design the optimiser found (a solution: for the author, not the student).

use servodyn::exercise::{attainability, EvaluationRequest, Exercise};

/// Usage of the subcommand.
const USAGE: &str = "exercise takes check, evaluate or attain, then an optional FILE";

/// Dispatch `servodyn exercise <action> [FILE]`.
pub fn run(args: &[String]) -> Result<String, String> {
    let rest = args.get(1..).unwrap_or_default();
    match args.first().map(String::as_str) {
        Some("check") => super::json_command::run("exercise", rest, |e: &Exercise| Ok(e.summary())),
        Some("evaluate") => {
            super::json_command::run("exercise evaluate", rest, EvaluationRequest::run)
        }
        Some("attain") => super::json_command::run("exercise", rest, attainability),
        _ => Err(USAGE.into()),
    }
}
