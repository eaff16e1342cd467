//! Parameter metadata shared by every block, model and controller, and the two unit systems.
//!
//! Values are held internally in the study's daN–cm–s system (force daN, length cm, time s,
//! mass daN·s²/cm, pressure daN/cm², flow cm³/s). SI is the alternative display system; each
//! [`Quantity`] knows the exact factor from the internal unit to SI
//! (`value_si = value_internal · si_factor`).

use serde::Serialize;

use crate::error::{in_range, Result};

/// Whether a parameter belongs to the construction of the drive or to how it is operated.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum ParamKind {
    /// Geometry, masses, volumes: fixed when the drive is built.
    Constructive,
    /// Pressures, flows, loads, gains: chosen when the drive is operated or tuned.
    Functional,
}

/// Physical quantity of a parameter, which fixes its units in both systems.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Quantity {
    Dimensionless,
    Time,
    Length,
    Area,
    Volume,
    Velocity,
    Acceleration,
    Mass,
    Force,
    Pressure,
    Flow,
    /// Viscous damping, force per velocity.
    Damping,
    /// Spring stiffness, force per length.
    Stiffness,
    /// Loss-flow gradient, flow per pressure (the study's a_m).
    FlowPerPressure,
    /// Density.
    Density,
    Current,
    /// Force per current (a solenoid's gain k_m).
    ForcePerCurrent,
    Angle,
    /// A gain whose unit depends on the loop it sits in; never converted.
    Gain,
}

impl Quantity {
    /// Unit symbol in the internal daN–cm–s system.
    pub fn unit_dancms(self) -> &'static str {
        match self {
            Quantity::Dimensionless | Quantity::Gain => "",
            Quantity::Time => "s",
            Quantity::Length => "cm",
            Quantity::Area => "cm²",
            Quantity::Volume => "cm³",
            Quantity::Velocity => "cm/s",
            Quantity::Acceleration => "cm/s²",
            Quantity::Mass => "daN·s²/cm",
            Quantity::Force => "daN",
            Quantity::Pressure => "daN/cm²",
            Quantity::Flow => "cm³/s",
            Quantity::Damping => "daN·s/cm",
            Quantity::Stiffness => "daN/cm",
            Quantity::FlowPerPressure => "cm⁵/(daN·s)",
            Quantity::Density => "daN·s²/cm⁴",
            Quantity::Current => "A",
            Quantity::ForcePerCurrent => "daN/A",
            Quantity::Angle => "°",
        }
    }

    /// Unit symbol in SI.
    pub fn unit_si(self) -> &'static str {
        match self {
            Quantity::Dimensionless | Quantity::Gain => "",
            Quantity::Time => "s",
            Quantity::Length => "m",
            Quantity::Area => "m²",
            Quantity::Volume => "m³",
            Quantity::Velocity => "m/s",
            Quantity::Acceleration => "m/s²",
            Quantity::Mass => "kg",
            Quantity::Force => "N",
            Quantity::Pressure => "Pa",
            Quantity::Flow => "m³/s",
            Quantity::Damping => "N·s/m",
            Quantity::Stiffness => "N/m",
            Quantity::FlowPerPressure => "m⁵/(N·s)",
            Quantity::Density => "kg/m³",
            Quantity::Current => "A",
            Quantity::ForcePerCurrent => "N/A",
            Quantity::Angle => "°",
        }
    }

    /// Exact factor from the internal unit to SI: 1 daN = 10 N, 1 cm = 0.01 m, hence
    /// 1 daN·s²/cm = 1000 kg, 1 daN/cm² = 1e5 Pa, 1 cm⁵/(daN·s) = 1e-11 m⁵/(N·s).
    pub fn si_factor(self) -> f64 {
        const DAN: f64 = 10.0;
        const CM: f64 = 0.01;
        match self {
            Quantity::Dimensionless
            | Quantity::Gain
            | Quantity::Time
            | Quantity::Current
            | Quantity::Angle => 1.0,
            Quantity::Length | Quantity::Velocity | Quantity::Acceleration => CM,
            Quantity::Area => CM * CM,
            Quantity::Volume | Quantity::Flow => CM * CM * CM,
            Quantity::Mass => DAN / CM,
            Quantity::Force | Quantity::ForcePerCurrent => DAN,
            Quantity::Pressure => DAN / (CM * CM),
            Quantity::Damping | Quantity::Stiffness => DAN / CM,
            Quantity::FlowPerPressure => CM.powi(5) / DAN,
            Quantity::Density => DAN / CM.powi(4),
        }
    }
}

/// The two display unit systems.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum UnitSystem {
    /// The study's daN–cm–s system (internal and display default).
    Dancms,
    /// SI: N, m, s, kg, Pa.
    Si,
}

impl UnitSystem {
    /// Convert an internal value of `quantity` into this system.
    pub fn from_internal(self, quantity: Quantity, value: f64) -> f64 {
        match self {
            UnitSystem::Dancms => value,
            UnitSystem::Si => value * quantity.si_factor(),
        }
    }

    /// Convert a value of `quantity` given in this system into the internal system.
    pub fn to_internal(self, quantity: Quantity, value: f64) -> f64 {
        match self {
            UnitSystem::Dancms => value,
            UnitSystem::Si => value / quantity.si_factor(),
        }
    }

    /// Unit symbol of `quantity` in this system.
    pub fn unit(self, quantity: Quantity) -> &'static str {
        match self {
            UnitSystem::Dancms => quantity.unit_dancms(),
            UnitSystem::Si => quantity.unit_si(),
        }
    }
}

/// Everything the UI needs to build a slider for one parameter, in internal units.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ParamSpec {
    /// Stable key used in descriptions, URLs and saved files (e.g. `"A"`, `"b_m"`).
    pub key: &'static str,
    /// Typeset symbol (e.g. `"b_m"`, `"χ"`).
    pub symbol: &'static str,
    /// Human name.
    pub name: &'static str,
    /// Physical quantity (fixes the unit in both systems).
    pub quantity: Quantity,
    /// Default value: the study's stand value where it gives one.
    pub default: f64,
    /// Smallest allowed value.
    pub min: f64,
    /// Largest allowed value.
    pub max: f64,
    /// One-line description.
    pub description: &'static str,
    /// Constructive or functional.
    pub kind: ParamKind,
    /// True when the study omits the value and servodyn assumed a plausible one.
    pub assumed: bool,
}

impl ParamSpec {
    /// Validate `value` against this parameter's range; the error names the key and range.
    pub fn check(&self, value: f64) -> Result<f64> {
        in_range(self.key, value, self.min, self.max)
    }
}
