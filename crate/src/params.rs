//! Parameter metadata shared by every block, model and controller, and the two unit systems.
//!
//! Values are held internally in the study's daN–cm–s system (force daN, length cm, time s,
//! mass daN·s²/cm, pressure daN/cm², flow cm³/s). SI is the alternative display system; each
//! [`Quantity`] knows the exact factor from the internal unit to SI
//! (`value_si = value_internal · si_factor`).

use std::collections::BTreeMap;

use serde::Serialize;

use crate::error::{in_range, in_range_with, Error, Result};

/// Whether a parameter belongs to the construction of the drive or to how it is operated.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub enum ParamKind {
    /// Geometry, masses, volumes: fixed when the drive is built.
    Constructive,
    /// Pressures, flows, loads, gains: chosen when the drive is operated or tuned.
    Functional,
}

/// Physical quantity of a parameter, which fixes its units in both systems.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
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

    /// Factor from the internal unit to SI: 1 daN = 10 N, 1 cm = 0.01 m, hence
    /// 1 daN·s²/cm = 1000 kg, 1 daN/cm² = 1e5 Pa, 1 cm⁵/(daN·s) = 1e-11 m⁵/(N·s).
    /// Each factor is written as its exact decimal value, so the `f64` is the correctly rounded
    /// factor (exact for the factors ≥ 1); a conversion is one multiplication, exact to ½ ulp.
    pub fn si_factor(self) -> f64 {
        match self {
            Quantity::Dimensionless
            | Quantity::Gain
            | Quantity::Time
            | Quantity::Current
            | Quantity::Angle => 1.0,
            Quantity::Length | Quantity::Velocity | Quantity::Acceleration => 1e-2,
            Quantity::Area => 1e-4,
            Quantity::Volume | Quantity::Flow => 1e-6,
            Quantity::Mass | Quantity::Damping | Quantity::Stiffness => 1e3,
            Quantity::Force | Quantity::ForcePerCurrent => 10.0,
            Quantity::Pressure => 1e5,
            Quantity::FlowPerPressure => 1e-11,
            Quantity::Density => 1e9,
        }
    }

    /// Every quantity, for building unit tables and for tests.
    pub const ALL: [Quantity; 19] = [
        Quantity::Dimensionless,
        Quantity::Time,
        Quantity::Length,
        Quantity::Area,
        Quantity::Volume,
        Quantity::Velocity,
        Quantity::Acceleration,
        Quantity::Mass,
        Quantity::Force,
        Quantity::Pressure,
        Quantity::Flow,
        Quantity::Damping,
        Quantity::Stiffness,
        Quantity::FlowPerPressure,
        Quantity::Density,
        Quantity::Current,
        Quantity::ForcePerCurrent,
        Quantity::Angle,
        Quantity::Gain,
    ];
}

/// The two display unit systems.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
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
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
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
    /// A parameter the study gives (`assumed: false`); `(default, min, max)` in internal units.
    pub const fn new(
        key: &'static str,
        symbol: &'static str,
        name: &'static str,
        quantity: Quantity,
        (default, min, max): (f64, f64, f64),
        description: &'static str,
        kind: ParamKind,
    ) -> Self {
        Self {
            key,
            symbol,
            name,
            quantity,
            default,
            min,
            max,
            description,
            kind,
            assumed: false,
        }
    }

    /// A functional parameter (chosen when the drive is operated or tuned: gains, time constants
    /// of a law, shapes of an input): [`ParamSpec::new`] with [`ParamKind::Functional`]. The one
    /// builder of the block catalogue, the control laws, the inputs and the figures' definitions.
    pub const fn functional(
        key: &'static str,
        symbol: &'static str,
        name: &'static str,
        quantity: Quantity,
        range: (f64, f64, f64),
        description: &'static str,
    ) -> Self {
        Self::new(
            key,
            symbol,
            name,
            quantity,
            range,
            description,
            ParamKind::Functional,
        )
    }

    /// The same parameter with another default (internal units); a default outside
    /// `[min, max]` fails the build where the spec is a constant.
    pub const fn with_default(mut self, default: f64) -> Self {
        assert!(self.min <= default && default <= self.max);
        self.default = default;
        self
    }

    /// The same parameter with another one-line description (its meaning where it is used).
    pub const fn described(mut self, description: &'static str) -> Self {
        self.description = description;
        self
    }

    /// Validate `value` against this parameter's range; the error names the key and range.
    pub fn check(&self, value: f64) -> Result<f64> {
        in_range(self.key, value, self.min, self.max)
    }
}

/// A map of parameter values built by inserting each pair in turn (a repeated key keeps its last
/// value, as with `collect`). `collect` and `BTreeMap::from` sort their pairs first, which
/// compiles a stable sort and a bulk builder for every key type into the module; inserting reuses
/// the map's `insert`, which reading a request's parameters compiles anyway (README, "Weight and
/// load time").
pub fn values_map<K: Ord>(pairs: impl IntoIterator<Item = (K, f64)>) -> BTreeMap<K, f64> {
    let mut map = BTreeMap::new();
    for (key, value) in pairs {
        map.insert(key, value);
    }
    map
}

/// Validated parameter values of one block or model, held by key in internal units.
///
/// Built from the owner's [`ParamSpec`] list: every key of the list has a value (the default where
/// none was given), every value lies inside its spec's range, and no unknown key is accepted.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct ParamSet {
    values: BTreeMap<&'static str, f64>,
}

impl ParamSet {
    /// Every parameter at its default value.
    pub fn defaults(specs: &[ParamSpec]) -> Self {
        Self {
            values: values_map(specs.iter().map(|s| (s.key, s.default))),
        }
    }

    /// Take `given` values (internal units) over the defaults. `owner` names the block or model in
    /// errors: an out-of-range or non-finite value gives `owner.key = value is outside [min, max]`;
    /// an unknown key gives an error listing the allowed keys.
    pub fn from_values(
        owner: &str,
        specs: &[ParamSpec],
        given: &BTreeMap<String, f64>,
    ) -> Result<Self> {
        let mut set = Self::defaults(specs);
        for (key, value) in given {
            let spec = specs.iter().find(|s| s.key == key).ok_or_else(|| {
                let allowed: Vec<&str> = specs.iter().map(|s| s.key).collect();
                Error::Invalid {
                    what: format!(
                        "{owner}: unknown parameter \"{key}\"; allowed: {}",
                        allowed.join(", ")
                    ),
                }
            })?;
            in_range_with(|| format!("{owner}.{key}"), *value, spec.min, spec.max)?;
            set.values.insert(spec.key, *value);
        }
        Ok(set)
    }

    /// Value of `key` in internal units; an error for a key the owner does not have.
    pub fn get(&self, key: &str) -> Result<f64> {
        self.values.get(key).copied().ok_or_else(|| Error::Invalid {
            what: format!("no parameter \"{key}\" in this set"),
        })
    }

    /// All values by key.
    pub fn values(&self) -> &BTreeMap<&'static str, f64> {
        &self.values
    }
}
