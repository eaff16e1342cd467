//! Test inputs for time simulation: step, ramp, pulse and the movement cycle of the study.
//!
//! An input is a piecewise-linear function of time `u(t)`; its unit is the driven model's
//! (spool current in A for the hydraulic motor, flow in cm³/s for the pneumatic one). Values at
//! an edge belong to the later piece (`u` is right-continuous). Every kink is reported by
//! [`InputSignal::breakpoints`] so integrators can stop there instead of stepping across it.

use serde::{Deserialize, Serialize};

use crate::error::{in_range_with, Result};
use crate::params::{ParamSpec, Quantity};

/// Longest time (s) an input may reference.
pub const MAX_INPUT_TIME: f64 = 1e4;

/// A time field of a signal.
const fn time_spec(
    key: &'static str,
    name: &'static str,
    (default, min): (f64, f64),
    description: &'static str,
) -> ParamSpec {
    ParamSpec::functional(
        key,
        key,
        name,
        Quantity::Time,
        (default, min, MAX_INPUT_TIME),
        description,
    )
}

/// When the active part starts (s).
pub const T_START: ParamSpec = time_spec(
    "t_start",
    "start time",
    (0.0, 0.0),
    "Start of the active part.",
);
/// Ramp duration (s).
pub const RISE_TIME: ParamSpec = time_spec(
    "rise_time",
    "rise time",
    (1.0, 1e-9),
    "Duration of the ramp.",
);
/// Pulse width (s).
pub const WIDTH: ParamSpec = time_spec(
    "width",
    "pulse width",
    (1.0, 1e-9),
    "Duration of the pulse.",
);
/// Cycle out-stroke duration (s).
pub const STROKE_TIME: ParamSpec = time_spec(
    "stroke_time",
    "stroke time",
    (2.0, 1e-9),
    "Duration of the out-stroke command.",
);
/// Cycle dwell between the strokes (s; 0 = the cycle without delay).
pub const DWELL: ParamSpec = time_spec(
    "dwell",
    "dwell",
    (0.0, 0.0),
    "Rest between the out-stroke and the return stroke.",
);
/// Cycle return-stroke duration (s).
pub const RETURN_TIME: ParamSpec = time_spec(
    "return_time",
    "return time",
    (2.0, 1e-9),
    "Duration of the return-stroke command.",
);

/// The kinds of [`InputSignal`] (its serde tag).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(rename_all = "snake_case")]
pub enum SignalKind {
    /// [`InputSignal::Step`].
    Step,
    /// [`InputSignal::Ramp`].
    Ramp,
    /// [`InputSignal::Pulse`].
    Pulse,
    /// [`InputSignal::Cycle`].
    Cycle,
}

impl SignalKind {
    /// Every kind, in the order a front end lists them.
    pub const ALL: [SignalKind; 4] = [
        SignalKind::Step,
        SignalKind::Ramp,
        SignalKind::Pulse,
        SignalKind::Cycle,
    ];

    /// Display name.
    pub fn name(self) -> &'static str {
        match self {
            SignalKind::Step => "step",
            SignalKind::Ramp => "ramp",
            SignalKind::Pulse => "pulse",
            SignalKind::Cycle => "movement cycle",
        }
    }

    /// The time fields of this kind (besides the levels `base` and `amplitude`).
    pub fn params(self) -> &'static [ParamSpec] {
        match self {
            SignalKind::Step => &[T_START],
            SignalKind::Ramp => &[T_START, RISE_TIME],
            SignalKind::Pulse => &[T_START, WIDTH],
            SignalKind::Cycle => &[T_START, STROKE_TIME, DWELL, RETURN_TIME],
        }
    }
}

/// An input signal. `base` is the value outside the active part; `amplitude` is added to it.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum InputSignal {
    /// `base` before `t_start`, `base + amplitude` from `t_start` on.
    Step {
        base: f64,
        amplitude: f64,
        t_start: f64,
    },
    /// `base` before `t_start`, then a straight rise to `base + amplitude` over `rise_time` s,
    /// held afterwards.
    Ramp {
        base: f64,
        amplitude: f64,
        t_start: f64,
        rise_time: f64,
    },
    /// `base + amplitude` on `[t_start, t_start + width)`, `base` elsewhere.
    Pulse {
        base: f64,
        amplitude: f64,
        t_start: f64,
        width: f64,
    },
    /// The movement cycle: out-stroke `base + amplitude` for `stroke_time` s from `t_start`,
    /// a dwell at `base` for `dwell` s, the return stroke `base − amplitude` for `return_time` s,
    /// then `base`. `dwell = 0` is the study's cycle "without delay" (e.g. down-down without
    /// delay up-up), `dwell > 0` the cycle with delay.
    Cycle {
        base: f64,
        amplitude: f64,
        t_start: f64,
        stroke_time: f64,
        dwell: f64,
        return_time: f64,
    },
}

/// The reader of [`InputSignal`]: its variants and fields as serde's externally tagged derive
/// (the compiler checks them against the enum's), which [`crate::parse::internally_tagged`]
/// drives from the `kind` — without the object's buffering that the derive of an internally
/// tagged enum compiles for every field type.
#[derive(Deserialize)]
#[serde(remote = "InputSignal", rename_all = "snake_case")]
enum InputSignalByKind {
    Step {
        base: f64,
        amplitude: f64,
        t_start: f64,
    },
    Ramp {
        base: f64,
        amplitude: f64,
        t_start: f64,
        rise_time: f64,
    },
    Pulse {
        base: f64,
        amplitude: f64,
        t_start: f64,
        width: f64,
    },
    Cycle {
        base: f64,
        amplitude: f64,
        t_start: f64,
        stroke_time: f64,
        dwell: f64,
        return_time: f64,
    },
}

impl<'de> Deserialize<'de> for InputSignal {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        crate::parse::internally_tagged(
            serde_json::Value::deserialize(d)?,
            "kind",
            "internally tagged enum InputSignal",
            InputSignalByKind::deserialize,
        )
    }
}

impl InputSignal {
    /// Check that every field is finite, `|base|` and `|amplitude|` are at most `max_value`
    /// (the model's limit, in its unit) and the times lie in `[0, MAX_INPUT_TIME]` (durations
    /// that must be positive: `rise_time`, `width`, `stroke_time`, `return_time`). Errors name
    /// the field as `input.<field>`.
    pub fn validate(&self, max_value: f64) -> Result<()> {
        let value =
            |f: &str, v: f64| in_range_with(|| format!("input.{f}"), v, -max_value, max_value);
        let (base, amplitude, _) = self.levels();
        value("base", base)?;
        value("amplitude", amplitude)?;
        for (spec, v) in self.kind().params().iter().zip(self.times()) {
            in_range_with(|| format!("input.{}", spec.key), v, spec.min, spec.max)?;
        }
        Ok(())
    }

    /// The kind of this signal.
    pub fn kind(&self) -> SignalKind {
        match self {
            InputSignal::Step { .. } => SignalKind::Step,
            InputSignal::Ramp { .. } => SignalKind::Ramp,
            InputSignal::Pulse { .. } => SignalKind::Pulse,
            InputSignal::Cycle { .. } => SignalKind::Cycle,
        }
    }

    /// The time fields, in the order of [`SignalKind::params`].
    fn times(&self) -> Vec<f64> {
        match *self {
            InputSignal::Step { t_start, .. } => vec![t_start],
            InputSignal::Ramp {
                t_start, rise_time, ..
            } => vec![t_start, rise_time],
            InputSignal::Pulse { t_start, width, .. } => vec![t_start, width],
            InputSignal::Cycle {
                t_start,
                stroke_time,
                dwell,
                return_time,
                ..
            } => vec![t_start, stroke_time, dwell, return_time],
        }
    }

    /// The amplitude added to `base` (the model's input unit).
    pub fn amplitude(&self) -> f64 {
        self.levels().1
    }

    fn levels(&self) -> (f64, f64, f64) {
        match *self {
            InputSignal::Step {
                base,
                amplitude,
                t_start,
            }
            | InputSignal::Ramp {
                base,
                amplitude,
                t_start,
                ..
            }
            | InputSignal::Pulse {
                base,
                amplitude,
                t_start,
                ..
            }
            | InputSignal::Cycle {
                base,
                amplitude,
                t_start,
                ..
            } => (base, amplitude, t_start),
        }
    }

    /// Value `u(t)` in the model's input unit.
    pub fn value(&self, t: f64) -> f64 {
        let (base, amplitude, t0) = self.levels();
        match *self {
            InputSignal::Step { .. } if t >= t0 => base + amplitude,
            InputSignal::Ramp { rise_time, .. } if t >= t0 => {
                base + amplitude * ((t - t0) / rise_time).min(1.0)
            }
            InputSignal::Pulse { width, .. } if t >= t0 && t < t0 + width => base + amplitude,
            InputSignal::Cycle {
                stroke_time,
                dwell,
                return_time,
                ..
            } => {
                let back = t0 + stroke_time + dwell;
                if t >= t0 && t < t0 + stroke_time {
                    base + amplitude
                } else if t >= back && t < back + return_time {
                    base - amplitude
                } else {
                    base
                }
            }
            _ => base,
        }
    }

    /// Right derivative `du/dt` at `t` (non-zero only on a ramp's rise), unit per second.
    pub fn slope(&self, t: f64) -> f64 {
        match *self {
            InputSignal::Ramp {
                amplitude,
                t_start,
                rise_time,
                ..
            } if t >= t_start && t < t_start + rise_time => amplitude / rise_time,
            _ => 0.0,
        }
    }

    /// Times (s) at which `u` jumps or changes slope, in increasing order.
    pub fn breakpoints(&self) -> Vec<f64> {
        let (_, _, t0) = self.levels();
        match *self {
            InputSignal::Step { .. } => vec![t0],
            InputSignal::Ramp { rise_time, .. } => vec![t0, t0 + rise_time],
            InputSignal::Pulse { width, .. } => vec![t0, t0 + width],
            InputSignal::Cycle {
                stroke_time,
                dwell,
                return_time,
                ..
            } => {
                let back = t0 + stroke_time + dwell;
                let mut v = vec![t0, t0 + stroke_time, back, back + return_time];
                v.dedup();
                v
            }
        }
    }
}
