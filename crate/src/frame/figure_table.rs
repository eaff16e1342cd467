//! The figures table of a frame: each dynamic figure with its name, display unit, value in
//! display units (or the reason it does not exist) and its definition in words, as the
//! definitions in force say it.

use serde::Serialize;

use crate::analysis::figure_key::FigureKey;
use crate::analysis::figures::{CriticalFrequencyDef, FigureDefinitions, Figures, ResponseTimeDef};
use crate::analysis::influence::FigureValue;

use super::{DisplayUnits, ResponseSource};

/// The rows of the panel's table, in order.
pub const TABLE: [FigureKey; 11] = [
    FigureKey::ResponseTime,
    FigureKey::SettlingTime,
    FigureKey::Overshoot,
    FigureKey::MaxAcceleration,
    FigureKey::SteadyStateVelocity,
    FigureKey::ResonanceFrequency,
    FigureKey::CriticalFrequency,
    FigureKey::DampingRatio,
    FigureKey::NaturalFrequency,
    FigureKey::GainMargin,
    FigureKey::PhaseMargin,
];

/// One row of the figures table.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct FigureRow {
    /// Which figure.
    pub key: FigureKey,
    /// Short symbol (`t_r`, `ν_c`, …).
    pub symbol: &'static str,
    /// Name in words.
    pub name: &'static str,
    /// Display unit (empty for a ratio).
    pub unit: &'static str,
    /// Value in display units, or the reason it does not exist.
    #[cfg_attr(target_arch = "wasm32", tsify(type = "FigureValue"))]
    pub value: FigureValue,
    /// Achieved accuracy (± display units) of a figure read on a nonlinear simulation
    /// (`null` for a figure computed exactly on a linear system).
    pub accuracy: Option<f64>,
    /// What the figure is, under the definitions in force.
    pub definition: String,
}

/// The figures with their definitions (`figures` keeps the core's record in internal units).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct FigureTable {
    /// The table, in display units.
    pub rows: Vec<FigureRow>,
    /// The response the step figures are read on: the linear system's exact response, or the
    /// nonlinear simulation's dense output (each such row with its `accuracy`).
    pub source: ResponseSource,
    /// Every figure, internal units, with the definitions used.
    #[cfg_attr(target_arch = "wasm32", tsify(type = "Figures"))]
    pub figures: Figures,
}

fn percent(x: f64) -> String {
    format!("{} %", (x * 1e4).round() / 1e2)
}

/// Name of a figure in words.
fn name(key: FigureKey) -> &'static str {
    match key {
        FigureKey::ResponseTime => "response time",
        FigureKey::SettlingTime => "settling time",
        FigureKey::Overshoot => "overshoot",
        FigureKey::MaxAcceleration => "maximum acceleration",
        FigureKey::SteadyStateVelocity => "steady velocity",
        FigureKey::ResonanceFrequency => "resonance frequency",
        FigureKey::CriticalFrequency => "critical frequency",
        FigureKey::DampingRatio => "damping ratio",
        FigureKey::NaturalFrequency => "natural frequency",
        FigureKey::GainMargin => "gain margin",
        FigureKey::PhaseMargin => "phase margin",
        FigureKey::PeakTime => "peak time",
        FigureKey::Bandwidth => "bandwidth",
    }
}

/// The definition of `key` under `d`, in words.
pub fn definition(key: FigureKey, d: &FigureDefinitions) -> String {
    let amplitude = d.amplitude;
    match key {
        FigureKey::ResponseTime => match d.response_time {
            ResponseTimeDef::Settling { band } => format!(
                "time after which the primary characteristic stays within ±{} of its steady state",
                percent(band)
            ),
            ResponseTimeDef::Rise { low, high } => format!(
                "time from {} to {} of the steady state",
                percent(low),
                percent(high)
            ),
            ResponseTimeDef::Reach { fraction } => format!(
                "first time the response reaches {} of its steady state",
                percent(fraction)
            ),
        },
        FigureKey::SettlingTime => format!(
            "time after which the primary characteristic stays within ±{} band",
            percent(d.settling_band)
        ),
        FigureKey::Overshoot => {
            "peak beyond the steady state of the primary characteristic, in % of it".into()
        }
        FigureKey::MaxAcceleration => {
            format!("largest |z̈| after an input step of {amplitude} (input units)")
        }
        FigureKey::SteadyStateVelocity => format!("final ż after the step of {amplitude}"),
        FigureKey::ResonanceFrequency => {
            "frequency of the peak of |G(jω)| of the primary characteristic".into()
        }
        FigureKey::CriticalFrequency => match d.critical_frequency {
            CriticalFrequencyDef::PhaseCrossover => "phase crossover ω₁₈₀ of z (∠G = −180°)".into(),
            CriticalFrequencyDef::Bandwidth => {
                "−3 dB bandwidth of the primary characteristic".into()
            }
        },
        FigureKey::DampingRatio => {
            "−Re p/|p| of the dominant pole (nearest the imaginary axis, origin excluded)".into()
        }
        FigureKey::NaturalFrequency => "|p| of the dominant pole".into(),
        FigureKey::GainMargin => "1/|G(jω₁₈₀)| of z/input taken as a unity-feedback loop".into(),
        FigureKey::PhaseMargin => "180° + ∠G(jω_c) where |G(jω_c)| = 1".into(),
        FigureKey::PeakTime => "time of the largest |y| of the primary characteristic".into(),
        FigureKey::Bandwidth => "−3 dB bandwidth of the primary characteristic".into(),
    }
}

/// The table of `figures` in `units`: a_max and v_ss scale with the length unit; every other
/// figure is a time, a frequency, a ratio or an angle and is shown as computed. `accuracy`
/// lists the figures read on a nonlinear simulation with their achieved accuracy (internal
/// units); `source` says which response the step figures come from.
pub fn figure_table(
    figures: Figures,
    units: &DisplayUnits,
    source: ResponseSource,
    accuracy: &[(FigureKey, f64)],
) -> FigureTable {
    let rows = TABLE
        .iter()
        .map(|&key| {
            let (unit, factor) = match key {
                FigureKey::MaxAcceleration => (units.acceleration, units.length_factor),
                FigureKey::SteadyStateVelocity => (units.velocity, units.length_factor),
                _ => (key.unit(), 1.0),
            };
            let value = match key.of(&figures) {
                FigureValue::Defined { value } => FigureValue::Defined {
                    value: value * factor,
                },
                undefined => undefined,
            };
            FigureRow {
                key,
                symbol: key.symbol(),
                name: name(key),
                unit,
                value,
                accuracy: accuracy
                    .iter()
                    .find(|(k, _)| *k == key)
                    .map(|(_, a)| a * factor),
                definition: definition(key, &figures.definitions),
            }
        })
        .collect();
    FigureTable {
        rows,
        source,
        figures,
    }
}
