//! A measured record: a parsed [`Table`] mapped onto time, displacement, velocity,
//! acceleration and input, shifted and trimmed in time.

use serde::{Deserialize, Serialize};

use super::header::{guess_role, seconds_per, Role};
use super::signal::{check_finite, derivative};
use super::step_figures::{peak_abs, step_figures, PeakAbs, StepFigures, StepOptions};
use super::table::{Column, Table};
use crate::error::{finite, in_range, Error, Result};

/// Where the time axis comes from.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(rename_all = "snake_case", tag = "kind", deny_unknown_fields)]
pub enum TimeSource {
    /// A column of time stamps (0-based index); its unit (s, ms, µs, ns, min, h) is converted to
    /// seconds, and a missing or unknown unit is taken as seconds (with a note).
    Column { index: usize },
    /// Equidistant samples at `hz` samples per second: `t_k = k / hz`, `k = 0, 1, …`.
    SampleRate { hz: f64 },
}

/// Which column (0-based) is which characteristic. `None` leaves a characteristic out.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(deny_unknown_fields)]
pub struct ColumnMapping {
    /// The time axis; required by [`Measurement::from_table`].
    pub time: Option<TimeSource>,
    /// Column of the displacement z.
    pub displacement: Option<usize>,
    /// Column of the velocity dz/dt.
    pub velocity: Option<usize>,
    /// Column of the acceleration d²z/dt².
    pub acceleration: Option<usize>,
    /// Column of the drive's input (current, flow, command).
    pub input: Option<usize>,
}

/// Shift and trim of the time axis: `t = t_file − offset`, then only samples with
/// `start ≤ t ≤ end` are kept (both in seconds on the shifted axis; `None` = no limit).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(default, deny_unknown_fields)]
pub struct TimeWindow {
    /// Subtracted from the file's time (s); e.g. the instant of the step.
    pub offset: f64,
    /// First kept time (s) on the shifted axis.
    pub start: Option<f64>,
    /// Last kept time (s) on the shifted axis.
    pub end: Option<f64>,
}

/// How the kept samples are spaced in time.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct Sampling {
    /// Mean sample period (s).
    pub dt_mean: f64,
    /// Smallest sample period (s).
    pub dt_min: f64,
    /// Largest sample period (s).
    pub dt_max: f64,
    /// True when `dt_max − dt_min ≤ 1 % · dt_mean` (time stamps printed with few digits jitter
    /// by their rounding; a real gap or rate change is larger).
    pub uniform: bool,
}

/// A measured record, ready to be compared with a simulation.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Measurement {
    /// Time (s), strictly increasing, on the shifted axis of the [`TimeWindow`].
    pub t: Vec<f64>,
    /// Displacement samples at `t`, in the file's unit (see [`Column::unit`]).
    pub displacement: Option<Column>,
    /// Velocity samples at `t`, in the file's unit.
    pub velocity: Option<Column>,
    /// Acceleration samples at `t`, in the file's unit.
    pub acceleration: Option<Column>,
    /// Input samples at `t`, in the file's unit.
    pub input: Option<Column>,
    /// Spacing of `t`.
    pub sampling: Sampling,
    /// Things the user should know (non-uniform sampling, an assumed time unit, trimming).
    pub notes: Vec<String>,
}

/// Guess a mapping from the header names and units (see [`guess_role`]): the first column of
/// each role is taken. Without a time column by name, the first column is the time if it is
/// strictly increasing and not claimed by another role; a file without a header then gets its
/// second column as displacement (a single unnamed column is the displacement, and the user
/// gives a sample rate). Columns nobody claims stay unmapped.
pub fn guess_mapping(table: &Table) -> ColumnMapping {
    let roles: Vec<Option<Role>> = table
        .columns
        .iter()
        .map(|c| guess_role(&c.name, c.unit.as_deref()))
        .collect();
    let first = |role: Role| roles.iter().position(|r| *r == Some(role));
    let mut mapping = ColumnMapping {
        time: first(Role::Time).map(|index| TimeSource::Column { index }),
        displacement: first(Role::Displacement),
        velocity: first(Role::Velocity),
        acceleration: first(Role::Acceleration),
        input: first(Role::Input),
    };
    let increasing = |c: &Column| c.values.windows(2).all(|w| w[1] > w[0]);
    if mapping.time.is_none()
        && roles.first() == Some(&None)
        && table.columns.len() >= 2
        && increasing(&table.columns[0])
    {
        mapping.time = Some(TimeSource::Column { index: 0 });
        if table.dialect.header_rows == 0 && mapping.displacement.is_none() {
            mapping.displacement = Some(1);
        }
    }
    if table.columns.len() == 1 && roles[0].is_none() {
        mapping.displacement = Some(0);
    }
    mapping
}

impl Measurement {
    /// Apply `mapping` and `window` to `table`.
    ///
    /// Errors: no time source, a column index past the table, a sample rate outside
    /// (0, 1e9] Hz, time stamps that do not strictly increase (naming the line), a window that
    /// keeps fewer than 2 samples.
    pub fn from_table(table: &Table, mapping: &ColumnMapping, window: &TimeWindow) -> Result<Self> {
        let mut notes = Vec::new();
        let offset = finite("window.offset", window.offset)?;
        let t_file = time_axis(table, mapping, &mut notes)?;
        let start = window
            .start
            .map(|s| finite("window.start", s))
            .transpose()?;
        let end = window.end.map(|e| finite("window.end", e)).transpose()?;
        let keep = |t: f64| start.map_or(true, |s| t >= s) && end.map_or(true, |e| t <= e);
        let shifted: Vec<f64> = t_file.iter().map(|t| t - offset).collect();
        let first = shifted
            .iter()
            .position(|&t| keep(t))
            .unwrap_or(shifted.len());
        let last = shifted
            .iter()
            .rposition(|&t| keep(t))
            .map_or(first, |i| i + 1);
        if last - first < 2 {
            return Err(Error::Invalid {
                what: format!(
                    "the time window keeps {} samples of {}; at least 2 are needed",
                    last.saturating_sub(first),
                    shifted.len()
                ),
            });
        }
        if last - first < shifted.len() {
            notes.push(format!(
                "trimmed to {} of {} samples",
                last - first,
                shifted.len()
            ));
        }
        let channel = |field: &str, index: Option<usize>| -> Result<Option<Column>> {
            index
                .map(|i| {
                    let c = column(table, field, i)?;
                    Ok(Column {
                        name: c.name.clone(),
                        unit: c.unit.clone(),
                        values: c.values[first..last].to_vec(),
                    })
                })
                .transpose()
        };
        let t = shifted[first..last].to_vec();
        check_finite("time", &t)?;
        let sampling = sampling(&t);
        if !sampling.uniform {
            notes.push(format!(
                "non-uniform sampling: the sample period varies from {:e} s to {:e} s",
                sampling.dt_min, sampling.dt_max
            ));
        }
        Ok(Self {
            displacement: channel("mapping.displacement", mapping.displacement)?,
            velocity: channel("mapping.velocity", mapping.velocity)?,
            acceleration: channel("mapping.acceleration", mapping.acceleration)?,
            input: channel("mapping.input", mapping.input)?,
            t,
            sampling,
            notes,
        })
    }
}

fn column<'a>(table: &'a Table, field: &str, index: usize) -> Result<&'a Column> {
    table.columns.get(index).ok_or_else(|| Error::OutOfRange {
        field: field.to_string(),
        value: index as f64,
        min: 0.0,
        max: table.columns.len().saturating_sub(1) as f64,
    })
}

/// Time stamps in seconds from the file's time column or the sample rate, strictly increasing.
fn time_axis(table: &Table, mapping: &ColumnMapping, notes: &mut Vec<String>) -> Result<Vec<f64>> {
    match mapping.time {
        None => Err(Error::Invalid {
            what: "mapping.time: choose a time column or give a sample rate".to_string(),
        }),
        Some(TimeSource::SampleRate { hz }) => {
            let hz = in_range("mapping.time.hz", hz, f64::MIN_POSITIVE, 1e9)?;
            Ok((0..table.rows()).map(|k| k as f64 / hz).collect())
        }
        Some(TimeSource::Column { index }) => {
            let c = column(table, "mapping.time.index", index)?;
            let scale = match c.unit.as_deref() {
                Some(u) => seconds_per(u).unwrap_or_else(|| {
                    notes.push(format!("time unit '{u}' not recognised; taken as seconds"));
                    1.0
                }),
                None => {
                    notes.push("the time column has no unit; taken as seconds".to_string());
                    1.0
                }
            };
            let t: Vec<f64> = c.values.iter().map(|v| v * scale).collect();
            if let Some(k) = t.windows(2).position(|w| w[1] <= w[0]) {
                let line = |i: usize| table.lines.get(i).copied().unwrap_or(i + 1);
                return Err(Error::Invalid {
                    what: format!(
                        "line {}: time {} s is not after {} s on line {}; time must strictly increase",
                        line(k + 1),
                        t[k + 1],
                        t[k],
                        line(k)
                    ),
                });
            }
            Ok(t)
        }
    }
}

/// Spacing of a strictly increasing axis of at least 2 samples.
fn sampling(t: &[f64]) -> Sampling {
    let (mut dt_min, mut dt_max) = (f64::INFINITY, 0.0_f64);
    for w in t.windows(2) {
        let dt = w[1] - w[0];
        dt_min = dt_min.min(dt);
        dt_max = dt_max.max(dt);
    }
    let dt_mean = (t[t.len() - 1] - t[0]) / (t.len() - 1) as f64;
    Sampling {
        dt_mean,
        dt_min,
        dt_max,
        uniform: dt_max - dt_min <= 0.01 * dt_mean,
    }
}

/// Where a record's maximum acceleration comes from, best first.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(rename_all = "snake_case")]
pub enum AccelerationSource {
    /// The measured acceleration channel.
    Measured,
    /// The derivative of the measured velocity.
    FromVelocity,
    /// The second derivative of the measured displacement. Differentiating amplifies noise
    /// (by about 1/dt per derivative): on noisy data this over-states a_max.
    FromDisplacement,
}

/// The dynamic figures of a measured record, to set beside the simulated ones.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct MeasuredFigures {
    /// Step figures of the displacement.
    pub displacement: StepFigures,
    /// Largest |acceleration| (units of the displacement per s², when derived) and its time.
    pub max_acceleration: PeakAbs,
    /// Which channel `max_acceleration` was computed from.
    pub acceleration_source: AccelerationSource,
}

impl Measurement {
    /// Step figures of the displacement and the largest |acceleration|, taken from the
    /// acceleration channel if there is one, else from the derivative of the velocity, else
    /// from the second derivative of the displacement (see [`AccelerationSource`]).
    pub fn figures(&self, options: &StepOptions) -> Result<MeasuredFigures> {
        let z = self.displacement.as_ref().ok_or_else(|| Error::Invalid {
            what: "mapping.displacement: the figures need a displacement column".to_string(),
        })?;
        let displacement = step_figures(&self.t, &z.values, options)?;
        let (a, acceleration_source) = match (&self.acceleration, &self.velocity) {
            (Some(a), _) => (a.values.clone(), AccelerationSource::Measured),
            (None, Some(v)) => (
                derivative(&self.t, &v.values)?,
                AccelerationSource::FromVelocity,
            ),
            (None, None) => (
                derivative(&self.t, &derivative(&self.t, &z.values)?)?,
                AccelerationSource::FromDisplacement,
            ),
        };
        Ok(MeasuredFigures {
            displacement,
            max_acceleration: peak_abs(&self.t, &a)?,
            acceleration_source,
        })
    }
}
