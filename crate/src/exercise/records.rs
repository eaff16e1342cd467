//! The measured records bundled with the core, which fit-quality goals name: the files are
//! compiled in (one copy, the one the site serves under `examples/`), so a goal's figure is the
//! same in the CLI and in the browser and the exercise needs no upload.
//!
//! The records are SYNTHETIC (see `www/public/examples/README.md`): simulated by servodyn and
//! spoilt like a test stand's record.

use std::sync::OnceLock;

use serde::{Deserialize, Serialize};

use crate::control::plant::PlantDescription;
use crate::control::request::LoopRequest;
use crate::data::{error_figures, guess_mapping, parse_table, Measurement, ParseOptions};
use crate::description::{Description, System};
use crate::error::{Error, Result};
use crate::identify::predict::{predict, Excitation};
use crate::identify::request::Characteristic;
use crate::models::description::DriveModel;
use crate::models::input::InputSignal;
use crate::models::pneumatic::{LpmInput, LpmOutput};

/// A bundled record.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(rename_all = "snake_case")]
pub enum RecordKey {
    /// `examples/lpm_flow_step.csv`: the pneumatic motor under a flow step Q = 50 cm³/s at
    /// t = 0.1 s (m = 0.35 daN·s²/cm, b_m = 1.2 daN·s/cm, other parameters the study's;
    /// velocity transducer lag 3 ms, noise).
    LpmFlowStep,
}

impl RecordKey {
    /// The file name under the site's `examples/`.
    pub fn file_name(self) -> &'static str {
        match self {
            RecordKey::LpmFlowStep => "lpm_flow_step.csv",
        }
    }

    fn text(self) -> &'static str {
        match self {
            RecordKey::LpmFlowStep => {
                include_str!("../../../www/public/examples/lpm_flow_step.csv")
            }
        }
    }

    /// The test signal that drove the record, in the model's input unit.
    fn input(self) -> InputSignal {
        match self {
            RecordKey::LpmFlowStep => InputSignal::Step {
                base: 0.0,
                amplitude: 50.0,
                t_start: 0.1,
            },
        }
    }

    /// The record, parsed once.
    fn measurement(self) -> Result<&'static Measurement> {
        static LPM_FLOW_STEP: OnceLock<Result<Measurement>> = OnceLock::new();
        let cell = match self {
            RecordKey::LpmFlowStep => &LPM_FLOW_STEP,
        };
        cell.get_or_init(|| {
            let table = parse_table(self.text().as_bytes(), ParseOptions::default())?;
            Measurement::from_table(&table, &guess_mapping(&table), &Default::default())
        })
        .as_ref()
        .map_err(Clone::clone)
    }

    /// The drive of `design` when it is the record's model (the pneumatic motor driven by its
    /// flow, observing its displacement), else an error naming `design.plant`.
    fn model(self, design: &LoopRequest) -> Result<&DriveModel> {
        match &design.plant {
            PlantDescription::Model(
                m @ DriveModel::Lpm {
                    input: LpmInput::Flow,
                    output: LpmOutput::Displacement,
                    ..
                },
            ) => Ok(m),
            _ => Err(Error::Invalid {
                what: format!(
                    "design.plant: {} was measured on the pneumatic motor (\"model\": \"lpm\", flow input, displacement output)",
                    self.file_name()
                ),
            }),
        }
    }

    /// Check that a goal on this record fits `design`.
    pub(crate) fn check_model(self, design: &LoopRequest) -> Result<()> {
        self.model(design).map(drop)
    }

    /// NRMSE fit (%) of `characteristic` of the drive of `design` (simulated under the record's
    /// input at the record's times) against the record ([`crate::data::compare`]).
    pub fn fit_percent(self, design: &LoopRequest, characteristic: Characteristic) -> Result<f64> {
        let measured = self.measurement()?;
        let column = match characteristic {
            Characteristic::Displacement => &measured.displacement,
            Characteristic::Velocity => &measured.velocity,
            Characteristic::Acceleration => &measured.acceleration,
        }
        .as_ref()
        .ok_or_else(|| Error::Invalid {
            what: format!(
                "{} has no {} column",
                self.file_name(),
                characteristic.name()
            ),
        })?;
        let system = Description {
            system: System::Model(self.model(design)?.clone()),
            t_end: None,
            dt: None,
            n: None,
            w: None,
            w_min: None,
            w_max: None,
            n_w: None,
            pade_order: None,
        };
        let predicted = predict(
            &system,
            &Excitation::Signal(self.input()),
            &measured.t,
            &[characteristic],
        )?;
        Ok(error_figures(&column.values, &predicted[0])?.fit_percent)
    }
}
