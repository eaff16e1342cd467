//! Drive models described by data, for the CLI, the UI and saved files.
//!
//! ```json
//! {"model": "lpm", "params": {"A": 70}, "input": "flow", "output": "velocity"}
//! {"model": "lhmpd", "params": {"M": 0.05}, "current": 0.06, "output": "displacement"}
//! ```
//! Missing parameters take their defaults; an unknown parameter key is an error that lists the
//! allowed keys. The LPM defaults to the displacement per flow (z/Q); the LHMPD is linearised at
//! the quasi-steady motion for the spool current `current` (A, default 0.06) and defaults to the
//! load displacement. Parameter values are in the internal daN–cm–s units.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use crate::error::Result;
use crate::lti::StateSpace;
use crate::models::hydraulic::{linearise_at_current, HydraulicParams, LinearOutput};
use crate::models::pneumatic::{Lpm, LpmInput, LpmOutput};

/// A drive model and the channel to analyse.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "model", rename_all = "lowercase")]
pub enum DriveModel {
    /// The linear pneumatic motor.
    Lpm {
        /// Values by key (see [`crate::models::pneumatic::PARAMS`]).
        #[serde(default)]
        params: BTreeMap<String, f64>,
        /// Driving signal (default the flow Q).
        #[serde(default = "flow")]
        input: LpmInput,
        /// Observed signal (default the displacement z).
        #[serde(default = "displacement")]
        output: LpmOutput,
    },
    /// The hydraulic motor with proportional distribution, linearised.
    Lhmpd {
        /// Values by key (see [`crate::models::hydraulic::SPECS`]).
        #[serde(default)]
        params: BTreeMap<String, f64>,
        /// Spool current of the operating point (A).
        #[serde(default = "operating_current")]
        current: f64,
        /// Observed signal of the linear model (default the load displacement).
        #[serde(default = "load_displacement")]
        output: LinearOutput,
    },
}

fn flow() -> LpmInput {
    LpmInput::Flow
}

fn displacement() -> LpmOutput {
    LpmOutput::Displacement
}

/// The operating current the seed notes linearise at (A).
fn operating_current() -> f64 {
    0.06
}

fn load_displacement() -> LinearOutput {
    LinearOutput::Displacement
}

impl DriveModel {
    /// The model's linear state-space system for the chosen channel (LPM: the physical states
    /// `[z, ż, Δp]`; LHMPD: the linearisation's seven deviation states).
    pub fn to_state_space(&self) -> Result<StateSpace> {
        match self {
            DriveModel::Lpm {
                params,
                input,
                output,
            } => Lpm::from_values(params)?.state_space(*input, *output),
            DriveModel::Lhmpd {
                params,
                current,
                output,
            } => {
                let mut p = HydraulicParams::default();
                for (key, value) in params {
                    p.set(key, *value)?;
                }
                p.validate()?;
                Ok(linearise_at_current(&p, *current, *output)?.1)
            }
        }
    }
}
