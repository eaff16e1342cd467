//! JSON requests of the analysis engine, shared by the CLI (`servodyn sweep | influence |
//! locus`) and the WebAssembly bindings, so both front doors accept the same documents.
//!
//! ```json
//! {"system": {"model": "lpm", "params": {"p": 6}}, "parameter": "A",
//!  "values": {"kind": "list", "values": [60, 70, 80]}, "definitions": {"amplitude": 50}}
//! {"preset": "table1"}
//! {"system": {...}, "sweeps": [{"key": "A", "base": 60, "values": [60, 70, 80]}],
//!  "figures": ["response_time", "critical_frequency"]}
//! {"system": {...}, "gains": {"kind": "log", "from": 0.01, "to": 100, "n": 200}}
//! {"system": {...}, "parameter": "A", "values": {...}, "field": {"zeta_min": 0.5}}
//! ```

use serde::{Deserialize, Serialize};

use crate::analysis::figure_key::FigureKey;
use crate::analysis::figures::FigureDefinitions;
use crate::analysis::influence_table::{influence_table, InfluenceTable, ParameterSweep};
use crate::analysis::locus::{gain_locus, parameter_locus, Locus};
use crate::analysis::parametric::with_param;
use crate::analysis::precision::{field_intervals, Interval, PrecisionField};
use crate::analysis::study::table1;
use crate::analysis::sweep::{sweep, SweepOptions, SweepResult, SweepValues};
use crate::description::Description;
use crate::error::{Error, Result};

/// A one-parameter sweep of any description.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(deny_unknown_fields)]
pub struct SweepRequest {
    /// The system (input → displacement).
    pub system: Description,
    /// The parameter key (see [`crate::analysis::parametric`]).
    pub parameter: String,
    /// Its values.
    pub values: SweepValues,
    /// Figure definitions (default: [`FigureDefinitions::default`]).
    #[serde(default)]
    pub definitions: FigureDefinitions,
    /// Samples of the shared time grid (default 1000).
    #[serde(default)]
    pub time_samples: Option<usize>,
    /// Frequencies of the shared grid (default 400).
    #[serde(default)]
    pub frequency_samples: Option<usize>,
    /// Display units of the time responses (default the study's daN–cm–s): a drive's
    /// displacement is scaled as a frame's ([`crate::frame::DisplayUnits`]); poles, frequency
    /// responses and figures stay as computed.
    #[serde(default)]
    pub units: Option<crate::params::UnitSystem>,
}

impl SweepRequest {
    /// Run the sweep.
    pub fn run(&self) -> Result<SweepResult> {
        let defaults = SweepOptions::default();
        let options = SweepOptions {
            definitions: self.definitions,
            time_samples: self.time_samples.unwrap_or(defaults.time_samples),
            frequency_samples: self.frequency_samples.unwrap_or(defaults.frequency_samples),
        };
        let build = |v: f64| with_param(&self.system, &self.parameter, v)?.state_space();
        let mut result = sweep(&self.parameter, &self.values.values()?, &build, &options)?;
        if let Some(units) = self.units {
            let factor =
                crate::frame::DisplayUnits::of_description(units, &self.system).length_factor;
            if factor != 1.0 {
                for r in result
                    .members
                    .iter_mut()
                    .flat_map(|m| m.responses.iter_mut())
                {
                    r.y.iter_mut().for_each(|y| *y *= factor);
                }
            }
        }
        Ok(result)
    }
}

/// An influence table of any description, or the study's Table 1 preset.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(deny_unknown_fields)]
pub struct InfluenceRequest {
    /// `"table1"`: the study's pneumatic-motor set-up ([`crate::analysis::study`]); then
    /// `system` and `sweeps` must be absent.
    #[serde(default)]
    pub preset: Option<String>,
    /// The system (input → displacement).
    #[serde(default)]
    pub system: Option<Description>,
    /// The parameters to vary, one at a time.
    #[serde(default)]
    pub sweeps: Vec<ParameterSweep>,
    /// The figures (default: the study's t_r, a_max, ν_r, ν_c).
    #[serde(default)]
    pub figures: Option<Vec<FigureKey>>,
    /// Figure definitions.
    #[serde(default)]
    pub definitions: FigureDefinitions,
}

impl InfluenceRequest {
    /// Build the table.
    pub fn run(&self) -> Result<InfluenceTable> {
        match (self.preset.as_deref(), &self.system) {
            (Some("table1"), None) if self.sweeps.is_empty() => table1(&self.definitions),
            (Some("table1"), _) => Err(Error::Invalid {
                what: "preset 'table1' fixes the system and the sweeps: leave both out".into(),
            }),
            (Some(other), _) => Err(Error::Invalid {
                what: format!("unknown preset '{other}' (allowed: table1)"),
            }),
            (None, None) => Err(Error::Invalid {
                what: "give a system (or the preset 'table1')".into(),
            }),
            (None, Some(system)) => {
                let keys = self
                    .figures
                    .clone()
                    .unwrap_or_else(|| FigureKey::STUDY.to_vec());
                let build = |assignment: &[(String, f64)]| {
                    let mut d = system.clone();
                    for (key, v) in assignment {
                        d = with_param(&d, key, *v)?;
                    }
                    d.state_space()
                };
                influence_table(&self.sweeps, &keys, &self.definitions, &build)
            }
        }
    }
}

/// A root locus against the loop gain (`gains`) or a parameter (`parameter` + `values`), with
/// the precision-field intervals of a parametric locus when `field` is given.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(deny_unknown_fields)]
pub struct LocusRequest {
    /// The open loop (gain locus: poles of 1 + k·L) or the design (parametric locus).
    pub system: Description,
    /// Loop gains k.
    #[serde(default)]
    pub gains: Option<SweepValues>,
    /// Parameter key of a parametric locus.
    #[serde(default)]
    pub parameter: Option<String>,
    /// Its values (ascending for intervals).
    #[serde(default)]
    pub values: Option<SweepValues>,
    /// Precision field whose parameter intervals to report.
    #[serde(default)]
    pub field: Option<PrecisionField>,
}

/// A traced locus and, for a parametric locus with a field, the intervals inside it.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct LocusResult {
    /// The branches.
    pub locus: Locus,
    /// Parameter intervals with every pole in the precision field (when requested).
    pub intervals: Option<Vec<Interval>>,
}

impl LocusRequest {
    /// Trace the locus.
    pub fn run(&self) -> Result<LocusResult> {
        match (&self.gains, &self.parameter, &self.values) {
            (Some(gains), None, None) => Ok(LocusResult {
                locus: gain_locus(&self.system.state_space()?, &gains.values()?)?,
                intervals: None,
            }),
            (None, Some(parameter), Some(values)) => {
                let values = values.values()?;
                let build = |v: f64| with_param(&self.system, parameter, v)?.state_space();
                let intervals = match &self.field {
                    Some(field) => Some(field_intervals(&values, field, &build)?),
                    None => None,
                };
                Ok(LocusResult {
                    locus: parameter_locus(parameter, &values, &build)?,
                    intervals,
                })
            }
            _ => Err(Error::Invalid {
                what: "give either gains, or parameter and values".into(),
            }),
        }
    }
}
