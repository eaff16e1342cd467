//! What a front end's optimisation and tuning forms start from: the objectives and constraints
//! of an [`OptimiseRequest`](crate::control::optimise::OptimiseRequest) with an example limit
//! each, the iteration budget, the range each gain is searched over, and the tuning rule's
//! example targets. Sent with the catalogue, so a form never writes a number of its own; every
//! value is a start the user edits, and the core checks what comes back.

use serde::Serialize;

use crate::analysis::precision::ZETA_MIN;
use crate::control::laws::LawKind;
use crate::params::ParamSpec;

/// One constraint kind with the limit a form starts with.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct ConstraintStart {
    /// The constraint's `kind` in a request (`overshoot_max`, …, `field`).
    pub kind: &'static str,
    /// The field of the loop metrics it bounds (`overshoot`, …, `in_field`).
    pub figure: &'static str,
    /// Unit of the limit as shown (`%`, `°`, `rad/s`; empty for a ratio).
    pub unit: &'static str,
    /// The example limit (for `field`: the precision field's ζ_min, the study's 0.5).
    pub limit: f64,
}

/// The range a law's gain is searched over.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct GainRange {
    /// The law.
    pub law: LawKind,
    /// The gain's key (`K_P`, …).
    pub key: &'static str,
    /// Lower bound: 0 for a gain whose typical value is ≥ 0 but whose range allows negative
    /// values (a negative gain there turns the loop's feedback positive), else the range's.
    pub lower: f64,
    /// Upper bound: the range's.
    pub upper: f64,
}

/// The optimisation and tuning forms' starting values.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct OptimiseStarts {
    /// The objectives a form offers (`kind`s of an objective without a target).
    pub objectives: Vec<&'static str>,
    /// Every constraint kind with an example limit.
    pub constraints: Vec<ConstraintStart>,
    /// Nelder–Mead iterations a run starts with.
    pub max_iterations: usize,
    /// Every law's gains with their search ranges (a plant parameter's is its own range).
    pub gains: Vec<GainRange>,
    /// The tuning rule's example gain crossover ω_c (rad/s).
    pub tuning_crossover: f64,
    /// The tuning rule's example phase margin φ_m (°, within 1–89).
    pub tuning_phase_margin: f64,
}

/// The search range of a gain (see [`GainRange::lower`]).
fn gain_range(law: LawKind, spec: &ParamSpec) -> GainRange {
    GainRange {
        law,
        key: spec.key,
        lower: if spec.min < 0.0 && spec.default >= 0.0 {
            0.0
        } else {
            spec.min
        },
        upper: spec.max,
    }
}

/// The forms' starting values.
pub fn optimise_starts() -> OptimiseStarts {
    let constraint = |kind, figure, unit, limit| ConstraintStart {
        kind,
        figure,
        unit,
        limit,
    };
    OptimiseStarts {
        objectives: vec!["itae", "ise", "rise_time", "settling_time"],
        constraints: vec![
            constraint("overshoot_max", "overshoot", "%", 10.0),
            constraint("phase_margin_min", "phase_margin", "°", 45.0),
            constraint("gain_margin_min", "gain_margin", "", 2.0),
            constraint("bandwidth_min", "bandwidth", "rad/s", 10.0),
            constraint("field", "in_field", "", ZETA_MIN.default),
        ],
        max_iterations: 100,
        gains: LawKind::ALL
            .iter()
            .flat_map(|&law| law.params().iter().map(move |spec| gain_range(law, spec)))
            .collect(),
        tuning_crossover: 20.0,
        tuning_phase_margin: 50.0,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::control::optimise::{Constraint, Objective};

    /// Every listed objective and constraint is one the optimiser reads, with its limit.
    #[test]
    fn every_start_is_a_request_the_optimiser_reads() {
        let starts = optimise_starts();
        for kind in &starts.objectives {
            let o: Objective = serde_json::from_value(serde_json::json!({ "kind": kind }))
                .unwrap_or_else(|e| panic!("{kind}: {e}"));
            assert_eq!(serde_json::to_value(o).unwrap()["kind"], *kind);
        }
        for c in &starts.constraints {
            let json = if c.kind == "field" {
                serde_json::json!({"kind": "field", "field": {"zeta_min": c.limit}})
            } else {
                serde_json::json!({"kind": c.kind, "value": c.limit})
            };
            let parsed: Constraint =
                serde_json::from_value(json.clone()).unwrap_or_else(|e| panic!("{json}: {e}"));
            assert_eq!(serde_json::to_value(parsed).unwrap()["kind"], c.kind);
        }
    }

    /// Each gain range lies inside the law's own range and holds the gain's default, so a
    /// search started at the default is inside its bounds.
    #[test]
    fn gain_ranges_hold_their_defaults() {
        let starts = optimise_starts();
        for r in &starts.gains {
            let spec = r.law.params().iter().find(|s| s.key == r.key).unwrap();
            assert!(
                spec.min <= r.lower && r.lower <= spec.default && spec.default <= r.upper,
                "{r:?}"
            );
        }
    }
}
