//! The instrument's vocabulary, in one shape for the CLI (`servodyn catalogue`) and the browser
//! (`catalogue()`): the model profiles, blocks, control laws, placements, dampers, command
//! signals and figure definitions a front end may offer, each field with its range and unit.
//!
//! `servodyn catalogue` prints it and the web panel builds its controls from it and checks every
//! state it reads (links, autosave, project files) against it, so a law, a block or a field
//! added here (or to the enums and specs it lists) is the only edit a new choice needs.
//! Ranges are the ones the core itself enforces: the same [`ParamSpec`] constants are used by
//! the checks of each request.

use serde::Serialize;

use crate::analysis::figures::{
    CriticalFrequencyDef, REACH_FRACTION, RESPONSE_BAND, RISE_HIGH, RISE_LOW, SETTLING_BAND,
};
use crate::analysis::precision::ZETA_MIN;
use crate::blocks::{catalogue as block_catalogue, BlockInfo};
use crate::control::damper::{DamperKind, DamperPlacement, DAMPING, STIFFNESS};
use crate::control::laws::{law_catalogue, LawInfo};
use crate::control::loops::Structure;
use crate::control::optimise_starts::{optimise_starts, OptimiseStarts};
use crate::control::request::Placement;
use crate::frame::{model_profiles, ModelProfile};
use crate::models::hydraulic::{self, OPERATING_CURRENT_SPEC};
use crate::models::input::SignalKind;
use crate::models::pneumatic;
use crate::params::{ParamSpec, Quantity, UnitSystem};

/// One drive model's parameters as the panel reads them by model key.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct ModelInfo {
    /// The parameters.
    pub params: &'static [ParamSpec],
    /// The input amplitude's metadata (LPM flow Q); `null` where the input has no spec.
    pub input: Option<ParamSpec>,
}

/// The mechanical damper correction: its elements, placements and values.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct DamperCatalogue {
    /// The rheological elements.
    pub kinds: Vec<DamperKind>,
    /// Where an element may sit.
    pub placements: Vec<DamperPlacement>,
    /// Dashpot c and spring k (a series load mass m_L lies in (0, m), the moving mass).
    pub params: Vec<ParamSpec>,
}

/// One command signal and its time fields (levels are in the model's input unit, see
/// [`ModelEntry::input`]).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct SignalInfo {
    /// Key (`"step"`, `"ramp"`, …).
    pub kind: SignalKind,
    /// Display name.
    pub name: &'static str,
    /// The signal's time fields, with their ranges (s).
    pub params: Vec<ParamSpec>,
}

/// One definition of the response time t_r with its parameters.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct ResponseTimeInfo {
    /// Key (`"settling"`, `"rise"`, `"reach"`).
    #[cfg_attr(target_arch = "wasm32", tsify(type = "ResponseTimeDef[\"kind\"]"))]
    pub kind: &'static str,
    /// Display name.
    pub name: &'static str,
    /// Its parameters (fractions).
    pub params: Vec<ParamSpec>,
}

/// The figure definitions a front end may offer.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct FigureCatalogue {
    /// Definitions of t_r.
    pub response_time: Vec<ResponseTimeInfo>,
    /// Definitions of ν_c.
    pub critical_frequency: Vec<CriticalFrequencyDef>,
    /// The band of the settling time t_s.
    pub settling_band: ParamSpec,
}

/// Units of one quantity in both systems and the factor between them.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct UnitInfo {
    /// The quantity.
    pub quantity: Quantity,
    /// Unit in the internal daN–cm–s system.
    pub dancms: &'static str,
    /// Unit in SI.
    pub si: &'static str,
    /// `value_si = value_internal · si_factor`.
    pub si_factor: f64,
}

/// Everything a front end builds its controls from and checks its states against.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct Catalogue {
    /// The panel's model profiles (menu, sliders, input, which corrections apply).
    pub models: Vec<ModelProfile>,
    /// The elementary blocks.
    pub blocks: Vec<BlockInfo>,
    /// The control laws.
    pub laws: Vec<LawInfo>,
    /// Where a law's derivative terms may act.
    pub placements: Vec<Placement>,
    /// Open or closed loop.
    pub structures: Vec<Structure>,
    /// The damper correction.
    pub dampers: DamperCatalogue,
    /// The operating current a hydraulic design is linearised at (A).
    pub operating_current: ParamSpec,
    /// The smallest damping ratio ζ_min of a precision field (the loss-flow correction's aim).
    pub zeta_min: ParamSpec,
    /// The command signals.
    pub signals: Vec<SignalInfo>,
    /// The figure definitions.
    pub figures: FigureCatalogue,
    /// The display unit systems.
    pub unit_systems: Vec<UnitSystem>,
    /// Every quantity's unit in both systems.
    pub units: Vec<UnitInfo>,
    /// The pneumatic motor's parameters (the same list as in `models`).
    pub lpm: ModelInfo,
    /// The hydraulic motor's parameters (the same list as in `models`).
    pub lhmpd: ModelInfo,
    /// What the optimisation and tuning forms start from.
    pub optimiser: OptimiseStarts,
}

/// The whole vocabulary.
pub fn catalogue() -> Catalogue {
    Catalogue {
        models: model_profiles(),
        blocks: block_catalogue(),
        laws: law_catalogue(),
        placements: vec![Placement::Forward, Placement::Feedback],
        structures: vec![Structure::Open, Structure::Closed],
        dampers: DamperCatalogue {
            kinds: vec![
                DamperKind::Viscous,
                DamperKind::KelvinVoigt,
                DamperKind::Maxwell,
            ],
            placements: vec![DamperPlacement::Frame, DamperPlacement::Series],
            params: vec![DAMPING, STIFFNESS],
        },
        operating_current: OPERATING_CURRENT_SPEC,
        zeta_min: ZETA_MIN,
        signals: SignalKind::ALL
            .iter()
            .map(|&kind| SignalInfo {
                kind,
                name: kind.name(),
                params: kind.params().to_vec(),
            })
            .collect(),
        figures: FigureCatalogue {
            response_time: vec![
                ResponseTimeInfo {
                    kind: "settling",
                    name: "settling into a band",
                    params: vec![RESPONSE_BAND],
                },
                ResponseTimeInfo {
                    kind: "rise",
                    name: "rise between two levels",
                    params: vec![RISE_LOW, RISE_HIGH],
                },
                ResponseTimeInfo {
                    kind: "reach",
                    name: "first reach of a level",
                    params: vec![REACH_FRACTION],
                },
            ],
            critical_frequency: vec![
                CriticalFrequencyDef::PhaseCrossover,
                CriticalFrequencyDef::Bandwidth,
            ],
            settling_band: SETTLING_BAND,
        },
        unit_systems: vec![UnitSystem::Dancms, UnitSystem::Si],
        units: Quantity::ALL
            .iter()
            .map(|&quantity| UnitInfo {
                quantity,
                dancms: quantity.unit_dancms(),
                si: quantity.unit_si(),
                si_factor: quantity.si_factor(),
            })
            .collect(),
        lpm: ModelInfo {
            params: &pneumatic::PARAMS,
            input: Some(pneumatic::FLOW_INPUT),
        },
        lhmpd: ModelInfo {
            params: hydraulic::SPECS,
            input: None,
        },
        optimiser: optimise_starts(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::input::InputSignal;

    /// Each signal kind's time fields are exactly the fields of the `InputSignal` variant that
    /// carries its tag, besides the levels, so a state checked against the catalogue is a
    /// signal the core reads.
    #[test]
    fn signal_fields_are_the_input_signal_variants_fields() {
        for info in catalogue().signals {
            let kind = serde_json::to_value(info.kind).unwrap();
            let mut signal = serde_json::json!({"kind": kind, "base": 0.0, "amplitude": 1.0});
            for spec in &info.params {
                signal[spec.key] = spec.default.into();
            }
            let parsed: InputSignal =
                serde_json::from_value(signal.clone()).unwrap_or_else(|e| panic!("{signal}: {e}"));
            assert_eq!(parsed.kind(), info.kind);
            assert_eq!(serde_json::to_value(&parsed).unwrap(), signal);
            parsed.validate(1.0).unwrap();
        }
    }

    /// Every default lies in its range, so a fresh state passes its own check.
    #[test]
    fn every_listed_default_is_inside_its_range() {
        let c = catalogue();
        let specs = c
            .models
            .iter()
            .flat_map(|m| m.params.iter())
            .chain(std::iter::once(&c.operating_current))
            .chain(c.laws.iter().flat_map(|l| l.params))
            .chain(&c.dampers.params)
            .chain(std::iter::once(&c.zeta_min))
            .chain(c.signals.iter().flat_map(|s| &s.params))
            .chain(c.figures.response_time.iter().flat_map(|r| &r.params))
            .chain(std::iter::once(&c.figures.settling_band));
        for spec in specs {
            assert!(
                spec.min <= spec.default && spec.default <= spec.max,
                "{spec:?}"
            );
        }
    }
}
