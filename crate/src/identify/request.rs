//! The pieces of a fit request: the parameters to fit, the characteristics to match, the input
//! that drove the measurement, and where the measured data come from.

use serde::Deserialize;

use crate::data::{
    guess_mapping, parse_table, ColumnMapping, Measurement, ParseOptions, Table, TimeSource,
    TimeWindow,
};
use crate::error::{finite, Error, Result};
use crate::models::input::InputSignal;

/// One parameter to fit: its key (as [`crate::analysis::parametric::with_param`] takes it:
/// `"m"`, `"b0.K"`, `"den[1]"`), the start value and the box `[lower, upper]`, in the
/// parameter's own unit.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(deny_unknown_fields)]
pub struct FitParameter {
    /// Parameter key.
    pub key: String,
    /// Start value, inside `[lower, upper]`.
    pub start: f64,
    /// Lower bound; must itself be a valid value of the parameter.
    pub lower: f64,
    /// Upper bound; must itself be a valid value of the parameter.
    pub upper: f64,
}

/// A characteristic of the drive (the study's displacement, velocity, acceleration).
pub use crate::analysis::figures::Characteristic;

/// One characteristic to match, written `"velocity"` or
/// `{"characteristic": "velocity", "weight": 2, "scale": 0.1}`.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(
    untagged,
    expecting = "a characteristic name or {\"characteristic\": …, \"weight\": …}"
)]
pub enum Target {
    /// Weight 1, scale 1.
    Name(Characteristic),
    /// With weight and scale.
    Weighted(WeightedTarget),
}

/// A characteristic with its residual weight and the factor that brings the measured column into
/// the model's units.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(deny_unknown_fields)]
pub struct WeightedTarget {
    /// Which characteristic.
    pub characteristic: Characteristic,
    /// Its residuals are multiplied by this (> 0; default 1). With several characteristics,
    /// `1/RMS` of each measured one balances them.
    #[serde(default = "one")]
    pub weight: f64,
    /// The measured values are multiplied by this before comparison (e.g. 0.1 for a column in
    /// mm fitted by a model in cm; default 1).
    #[serde(default = "one")]
    pub scale: f64,
}

fn one() -> f64 {
    1.0
}

impl Target {
    /// The characteristic, weight and scale (defaults filled in).
    pub fn weighted(&self) -> WeightedTarget {
        match *self {
            Target::Name(characteristic) => WeightedTarget {
                characteristic,
                weight: 1.0,
                scale: 1.0,
            },
            Target::Weighted(w) => w,
        }
    }
}

/// The input that drove the measured record.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum FitInput {
    /// A known test signal in the model's input unit, on the measurement's time axis (the model
    /// is at rest at t = 0; samples before t = 0 are not fitted): `{"signal": {"kind": "step",
    /// "base": 0, "amplitude": 50, "t_start": 0}}`.
    Signal(InputSignal),
    /// The measured input column, times `scale` (default 1), linearly interpolated; the model
    /// is at rest at the first sample: `{"measured": {"scale": 1}}`.
    Measured(MeasuredInput),
}

/// Options of [`FitInput::Measured`].
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(deny_unknown_fields)]
pub struct MeasuredInput {
    /// Factor to the model's input unit (default 1).
    #[serde(default = "one")]
    pub scale: f64,
}

/// Where a column is: its 0-based index or its header name (as parsed, without the unit).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(untagged, expecting = "a column index or a column name")]
pub enum ColumnRef {
    /// 0-based index.
    Index(usize),
    /// Header name.
    Name(String),
}

/// The time axis: a column, or `{"sample_rate": hz}`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(
    untagged,
    expecting = "a column index, a column name or {\"sample_rate\": hz}"
)]
pub enum TimeRef {
    /// Equidistant samples at this rate (Hz).
    Rate {
        /// Samples per second.
        sample_rate: f64,
    },
    /// A time column.
    Column(ColumnRef),
}

/// Column choices; an entry left out is guessed from the header ([`guess_mapping`]).
#[derive(Debug, Clone, Default, PartialEq, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(deny_unknown_fields)]
pub struct MappingSpec {
    /// Time column or sample rate.
    #[serde(default)]
    pub time: Option<TimeRef>,
    /// Displacement column.
    #[serde(default)]
    pub displacement: Option<ColumnRef>,
    /// Velocity column.
    #[serde(default)]
    pub velocity: Option<ColumnRef>,
    /// Acceleration column.
    #[serde(default)]
    pub acceleration: Option<ColumnRef>,
    /// Input column.
    #[serde(default)]
    pub input: Option<ColumnRef>,
}

/// The measured record: the file's text, the mapping and the time window
/// (`t = t_file − offset`, kept on `[start, end]`).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(deny_unknown_fields)]
#[serde(
    expecting = "an object with the record: {\"csv\": …} (or {\"path\": …} on the command line)"
)]
pub struct DataSpec {
    /// CSV/TSV text as acquisition software writes it (see [`crate::data::table`]).
    pub csv: String,
    /// Column choices (default: all guessed).
    #[serde(default)]
    pub mapping: MappingSpec,
    /// Subtracted from the file's time (s).
    #[serde(default)]
    pub offset: f64,
    /// First kept time (s, shifted axis).
    #[serde(default)]
    pub start: Option<f64>,
    /// Last kept time (s, shifted axis).
    #[serde(default)]
    pub end: Option<f64>,
}

impl DataSpec {
    /// Parse the text and build the measurement.
    pub fn measurement(&self) -> Result<Measurement> {
        let table = parse_table(self.csv.as_bytes(), ParseOptions::default())?;
        let mapping = self.mapping.resolve(&table)?;
        let window = TimeWindow {
            offset: finite("data.offset", self.offset)?,
            start: self.start,
            end: self.end,
        };
        Measurement::from_table(&table, &mapping, &window)
    }
}

impl MappingSpec {
    /// The guessed mapping of `table` with the given entries put in.
    pub fn resolve(&self, table: &Table) -> Result<ColumnMapping> {
        let mut mapping = guess_mapping(table);
        let index = |field: &str, c: &ColumnRef| -> Result<usize> {
            match c {
                ColumnRef::Index(i) => Ok(*i),
                ColumnRef::Name(name) => table
                    .columns
                    .iter()
                    .position(|col| &col.name == name)
                    .ok_or_else(|| Error::Invalid {
                        what: format!(
                            "data.mapping.{field}: no column named '{name}' (columns: {})",
                            table
                                .columns
                                .iter()
                                .map(|c| c.name.as_str())
                                .collect::<Vec<_>>()
                                .join(", ")
                        ),
                    }),
            }
        };
        if let Some(t) = &self.time {
            mapping.time = Some(match t {
                TimeRef::Rate { sample_rate } => TimeSource::SampleRate { hz: *sample_rate },
                TimeRef::Column(c) => TimeSource::Column {
                    index: index("time", c)?,
                },
            });
        }
        let slots = [
            (
                "displacement",
                &self.displacement,
                &mut mapping.displacement,
            ),
            ("velocity", &self.velocity, &mut mapping.velocity),
            (
                "acceleration",
                &self.acceleration,
                &mut mapping.acceleration,
            ),
            ("input", &self.input, &mut mapping.input),
        ];
        for (field, given, slot) in slots {
            if let Some(c) = given {
                *slot = Some(index(field, c)?);
            }
        }
        Ok(mapping)
    }
}

/// A whole fit as JSON (the `servodyn fit` request; see the module docs of
/// [`crate::identify`]).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(deny_unknown_fields)]
pub struct FitRequest {
    /// The model with the values of the parameters that are not fitted.
    pub system: crate::description::Description,
    /// The fitted parameters.
    pub parameters: Vec<FitParameter>,
    /// The measured record.
    pub data: DataSpec,
    /// What drove it.
    pub input: FitInput,
    /// The characteristics to match.
    pub fit: Vec<Target>,
    /// Least-squares settings (default scipy's).
    #[serde(default)]
    pub options: crate::optimize::LeastSquaresOptions,
}

impl FitRequest {
    /// The problem and the parsed measurement.
    pub fn parts(&self) -> Result<(super::FitProblem, Measurement)> {
        let problem = super::FitProblem {
            system: self.system.clone(),
            parameters: self.parameters.clone(),
            input: self.input.clone(),
            fit: self.fit.clone(),
            options: self.options.clone(),
        };
        Ok((problem, self.data.measurement()?))
    }

    /// Run the fit to the end.
    pub fn run(&self) -> Result<super::FitReport> {
        let (problem, measurement) = self.parts()?;
        super::identify(&problem, &measurement, crate::optimize::no_progress)
    }
}
