//! Names of the scalar dynamic figures that sweeps and influence tables tabulate.

use serde::{Deserialize, Serialize};

use crate::analysis::figures::{CharacteristicFigures, Figures};
use crate::analysis::influence::FigureValue;

/// One scalar figure of [`Figures`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(rename_all = "snake_case")]
pub enum FigureKey {
    /// t_r (s).
    ResponseTime,
    /// a_max (output units/s²).
    MaxAcceleration,
    /// ν_r (rad/s).
    ResonanceFrequency,
    /// ν_c (rad/s).
    CriticalFrequency,
    /// Overshoot (%) of the primary characteristic.
    Overshoot,
    /// Settling time t_s (s) of the primary characteristic.
    SettlingTime,
    /// Peak time (s) of the primary characteristic.
    PeakTime,
    /// Steady-state velocity (output units/s).
    SteadyStateVelocity,
    /// Damping ratio ζ of the dominant pole.
    DampingRatio,
    /// Natural frequency ω_n (rad/s) of the dominant pole.
    NaturalFrequency,
    /// Gain margin (ratio).
    GainMargin,
    /// Phase margin (°).
    PhaseMargin,
    /// −3 dB bandwidth (rad/s) of the primary characteristic.
    Bandwidth,
}

impl FigureKey {
    /// The study's four figures of Table 1.
    pub const STUDY: [FigureKey; 4] = [
        FigureKey::ResponseTime,
        FigureKey::MaxAcceleration,
        FigureKey::ResonanceFrequency,
        FigureKey::CriticalFrequency,
    ];

    /// Short symbol for tables ("t_r", "a_max", "ν_r", "ν_c", …).
    pub fn symbol(self) -> &'static str {
        match self {
            FigureKey::ResponseTime => "t_r",
            FigureKey::MaxAcceleration => "a_max",
            FigureKey::ResonanceFrequency => "ν_r",
            FigureKey::CriticalFrequency => "ν_c",
            FigureKey::Overshoot => "overshoot",
            FigureKey::SettlingTime => "t_s",
            FigureKey::PeakTime => "t_p",
            FigureKey::SteadyStateVelocity => "v_ss",
            FigureKey::DampingRatio => "ζ",
            FigureKey::NaturalFrequency => "ω_n",
            FigureKey::GainMargin => "GM",
            FigureKey::PhaseMargin => "PM",
            FigureKey::Bandwidth => "bandwidth",
        }
    }

    /// Unit of the figure.
    pub fn unit(self) -> &'static str {
        match self {
            FigureKey::ResponseTime | FigureKey::SettlingTime | FigureKey::PeakTime => "s",
            FigureKey::MaxAcceleration => "cm/s²",
            FigureKey::SteadyStateVelocity => "cm/s",
            FigureKey::ResonanceFrequency
            | FigureKey::CriticalFrequency
            | FigureKey::NaturalFrequency
            | FigureKey::Bandwidth => "rad/s",
            FigureKey::Overshoot => "%",
            FigureKey::PhaseMargin => "°",
            FigureKey::DampingRatio | FigureKey::GainMargin => "",
        }
    }

    /// The figure's value in `f`.
    pub fn of(self, f: &Figures) -> FigureValue {
        let primary = f
            .characteristics
            .iter()
            .find(|c| c.characteristic == f.primary);
        let of_primary = |pick: fn(&CharacteristicFigures) -> &FigureValue| {
            primary.map_or_else(
                || FigureValue::Undefined {
                    reason: "no primary characteristic".into(),
                },
                |c| pick(c).clone(),
            )
        };
        match self {
            FigureKey::ResponseTime => f.response_time.clone(),
            FigureKey::MaxAcceleration => f.max_acceleration.clone(),
            FigureKey::ResonanceFrequency => f.resonance_frequency.clone(),
            FigureKey::CriticalFrequency => f.critical_frequency.clone(),
            FigureKey::Overshoot => of_primary(|c| &c.overshoot),
            FigureKey::SettlingTime => of_primary(|c| &c.settling_time),
            FigureKey::PeakTime => of_primary(|c| &c.peak_time),
            FigureKey::SteadyStateVelocity => f.steady_state_velocity.clone(),
            FigureKey::DampingRatio => f.damping_ratio.clone(),
            FigureKey::NaturalFrequency => f.natural_frequency.clone(),
            FigureKey::GainMargin => f.gain_margin.clone(),
            FigureKey::PhaseMargin => f.phase_margin.clone(),
            FigureKey::Bandwidth => of_primary(|c| &c.bandwidth),
        }
    }
}
