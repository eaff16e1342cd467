//! Everything a front end builds its controls from, in one shape for the CLI (`servodyn
//! catalogue`) and the browser (`catalogue()`): the model profiles, the elementary blocks, the
//! control laws, both drive models' parameter metadata and every quantity's units.

use serde::Serialize;

use crate::blocks::{catalogue as blocks, BlockInfo};
use crate::control::laws::{law_catalogue, LawInfo};
use crate::frame::{model_profiles, ModelProfile};
use crate::models::{hydraulic, pneumatic};
use crate::params::{ParamSpec, Quantity};

/// Units of one quantity in both systems and the factor between them.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct UnitInfo {
    /// The quantity.
    pub quantity: Quantity,
    /// Its unit in daN–cm–s.
    pub dancms: &'static str,
    /// Its unit in SI.
    pub si: &'static str,
    /// `value_si = value_internal · si_factor`.
    pub si_factor: f64,
}

/// One drive model's metadata.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct ModelInfo {
    /// Parameter specs (internal units, study defaults, ranges).
    pub params: &'static [ParamSpec],
    /// The input amplitude's metadata (LPM flow Q); `null` where the input has no spec.
    pub input: Option<ParamSpec>,
}

/// Everything a front end builds its controls from.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct Catalogue {
    /// The panel's model profiles (menu, sliders, input, which corrections apply).
    pub models: Vec<ModelProfile>,
    /// The elementary blocks (kind, name, form, parameter specs).
    pub blocks: Vec<BlockInfo>,
    /// The control laws (law, name, form, parameter specs).
    pub laws: Vec<LawInfo>,
    /// The pneumatic motor's parameters.
    pub lpm: ModelInfo,
    /// The hydraulic motor's parameters.
    pub lhmpd: ModelInfo,
    /// Every quantity's unit in both systems with the SI factor.
    pub units: Vec<UnitInfo>,
}

/// The catalogue.
pub fn catalogue() -> Catalogue {
    Catalogue {
        models: model_profiles(),
        blocks: blocks(),
        laws: law_catalogue(),
        lpm: ModelInfo {
            params: &pneumatic::PARAMS,
            input: Some(pneumatic::FLOW_INPUT),
        },
        lhmpd: ModelInfo {
            params: hydraulic::SPECS,
            input: None,
        },
        units: Quantity::ALL
            .iter()
            .map(|&quantity| UnitInfo {
                quantity,
                dancms: quantity.unit_dancms(),
                si: quantity.unit_si(),
                si_factor: quantity.si_factor(),
            })
            .collect(),
    }
}
