//! The JSON loop description of `servodyn loop` (and the UI), and its results.
//!
//! ```json
//! {"plant": {"model": "lpm", "params": {"p": 6}},
//!  "damper": {"kind": "kelvin_voigt", "placement": "frame", "damping": 2, "stiffness": 50},
//!  "controller": {"law": "pid", "params": {"K_P": 300, "K_I": 200, "K_D": 10}},
//!  "placement": "feedback", "structure": "closed", "sensor": {"K": 1, "T": 0.005},
//!  "t_end": 2, "n": 2001, "w_min": 0.1, "w_max": 1000, "n_w": 400,
//!  "field": {"zeta_min": 0.5}}
//! ```
//! - `plant`: a drive model ([`DriveModel`](crate::models::description::DriveModel)) or
//!   `{"blocks": <tree>}`; `damper` (optional) adds a [`Damper`] to a drive model.
//! - `controller` (optional; none = unit proportional feedback, the "no controller" loop);
//!   `placement`: `"forward"` (default: the law's own weights b, c) or `"feedback"` (the
//!   derivative terms act on the measurement only, c = 0).
//! - `structure`: `"closed"` (default) or `"open"`; `sensor`: a PT1 transducer (default unity).
//! - grids: `t_end` (s) and `n` (default 2001), else automatic; `w_min`, `w_max` (rad/s) and
//!   `n_w` (default 400), else the automatic range of L.
//! - `field` (optional): a [`PrecisionField`] the closed-loop poles are checked against.
//! - `prefilter`, `forward`, `feedback` (optional): electrical corrections as block trees (the
//!   JSON of a `{"blocks": …}` plant), e.g. `"forward": {"block": {"kind": "lead", "params":
//!   {"K": 1, "T": 0.05, "alpha": 0.2}}}`: F on the reference, K_f between the law and the
//!   plant, H_c on the measurement after the sensor (see [`crate::control::loops`]).
//!   `pade_order` (1..=10, default 4) approximates their dead times.

use serde::{Deserialize, Serialize};

use crate::analysis::precision::PrecisionField;
use crate::blocks::Node;
use crate::control::compensators::{realise_compensator, Compensators};
use crate::control::damper::Damper;
use crate::control::laws::{Controller, LawKind, TwoDof};
use crate::control::loops::{build_compensated_loop, LoopSystems, Sensor, Structure};
use crate::control::metrics::{comparison_grid, loop_metrics, LoopMetrics};
use crate::control::plant::{Plant, PlantDescription};
use crate::description::DEFAULT_PADE_ORDER;
use crate::error::{short, Error, Result};
use crate::lti::frequency_response::{
    auto_frequency_range, frequency_response, log_frequencies, FrequencyResponse,
};
use crate::lti::margins::{margins, Margins};
use crate::lti::nyquist::{nyquist_response, NyquistResponse, DEFAULT_INDENT_RADIUS};
use crate::lti::time_response::{step_response, TimeResponse};

/// Where the derivative terms of a PID/PD/PD2 act.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(rename_all = "snake_case")]
pub enum Placement {
    /// On the error (with the law's weight c).
    #[default]
    Forward,
    /// On the measurement only (c = 0): no derivative kick.
    Feedback,
}

fn closed() -> Structure {
    Structure::Closed
}

/// A loop around a plant (see the module docs).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(deny_unknown_fields)]
pub struct LoopRequest {
    /// The plant.
    pub plant: PlantDescription,
    /// Mechanical correction on the load.
    #[serde(default)]
    pub damper: Option<Damper>,
    /// The control law; `None` is unit proportional feedback.
    #[serde(default)]
    pub controller: Option<Controller>,
    /// Derivative placement.
    #[serde(default)]
    pub placement: Placement,
    /// Open or closed.
    #[serde(default = "closed")]
    pub structure: Structure,
    /// PT1 transducer in the feedback path.
    #[serde(default)]
    pub sensor: Option<Sensor>,
    /// Horizon (s).
    #[serde(default)]
    pub t_end: Option<f64>,
    /// Time samples with `t_end`.
    #[serde(default)]
    pub n: Option<usize>,
    /// Lowest frequency (rad/s).
    #[serde(default)]
    pub w_min: Option<f64>,
    /// Highest frequency (rad/s).
    #[serde(default)]
    pub w_max: Option<f64>,
    /// Number of frequencies.
    #[serde(default)]
    pub n_w: Option<usize>,
    /// Precision field for the closed-loop poles.
    #[serde(default)]
    pub field: Option<PrecisionField>,
    /// Prefilter F on the reference, before the summing point.
    #[serde(default)]
    pub prefilter: Option<Node>,
    /// Forward correction K_f between the control law and the plant.
    #[serde(default)]
    pub forward: Option<Node>,
    /// Correction H_c on the measurement, in series with the sensor.
    #[serde(default)]
    pub feedback: Option<Node>,
    /// Padé order for the compensators' dead times (1..=10; default 4).
    #[serde(default)]
    pub pade_order: Option<usize>,
}

/// Frequency views of a loop on one grid.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct FrequencyViews {
    /// Loop transfer function L.
    #[serde(rename = "loop")]
    pub loop_tf: FrequencyResponse,
    /// Sensitivity S = 1/(1 + L).
    pub sensitivity: FrequencyResponse,
    /// Complementary sensitivity T = L/(1 + L).
    pub complementary: FrequencyResponse,
    /// Reference channel z/r (equals T for unity feedback and b = c = 1).
    pub reference: FrequencyResponse,
}

/// Everything `servodyn loop` returns.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct LoopResult {
    /// Step figures, oscillation, error integrals, bandwidth, margins, poles.
    pub metrics: LoopMetrics,
    /// Response z(t) to a unit reference step.
    pub reference: TimeResponse,
    /// Response z(t) to a unit load-force step (drive models).
    pub disturbance: Option<TimeResponse>,
    /// Command u(t) for the unit reference step.
    pub command: TimeResponse,
    /// Margins of L with every crossing.
    pub margins: Margins,
    /// Bode data of L, S, T and z/r.
    pub frequency: FrequencyViews,
    /// Nyquist data of L.
    pub nyquist: NyquistResponse,
}

impl LoopRequest {
    /// The plant with its corrections.
    pub fn plant(&self) -> Result<Plant> {
        let plant = Plant::from_description(&self.plant)?;
        match &self.damper {
            Some(d) => plant.with_damper(d),
            None => Ok(plant),
        }
    }

    /// The law's two paths after the placement.
    pub fn law(&self) -> Result<TwoDof> {
        let mut c = self
            .controller
            .clone()
            .unwrap_or_else(|| Controller::new(LawKind::P, &[("K_P", 1.0)]));
        if self.placement == Placement::Feedback && c.law.params().iter().any(|s| s.key == "c") {
            c.params.insert("c".into(), 0.0);
        }
        c.two_dof()
    }

    /// The compensators realised without dead time (errors name e.g. `forward.b0.T`).
    pub fn compensators(&self) -> Result<Compensators> {
        let order = self.pade_order.unwrap_or(DEFAULT_PADE_ORDER);
        let realise = |field: &str, node: &Option<Node>| {
            node.as_ref()
                .map(|n| realise_compensator(field, n, order))
                .transpose()
        };
        Ok(Compensators {
            prefilter: realise("prefilter", &self.prefilter)?,
            forward: realise("forward", &self.forward)?,
            feedback: realise("feedback", &self.feedback)?,
        })
    }

    /// The realised loop.
    pub fn systems(&self) -> Result<LoopSystems> {
        build_compensated_loop(
            &self.plant()?,
            &self.law()?,
            self.structure,
            self.sensor.as_ref(),
            &self.compensators()?,
        )
    }

    /// Run the request. A loop whose response overflows on the automatic horizon because it
    /// is unstable (in-range gains can make it fast-unstable: lead K = −1e6, K_D = 1e6) is
    /// refused as unstable, with its right-half-plane poles.
    pub fn run(&self) -> Result<LoopResult> {
        self.run_on_grid().map_err(|e| self.unstable_or(e))
    }

    /// `e`, or "the loop is unstable" with its poles when that is why the analysis failed.
    fn unstable_or(&self, e: Error) -> Error {
        if self.t_end.is_some() {
            return e;
        }
        let Ok(poles) = self.systems().and_then(|sys| sys.reference.poles()) else {
            return e;
        };
        let unstable: Vec<String> = poles
            .iter()
            .filter(|p| p.re > 0.0 && p.im >= 0.0)
            .map(|p| match p.im {
                0.0 => short(p.re),
                im => format!("{} ± {}j", short(p.re), short(im)),
            })
            .collect();
        if unstable.is_empty() {
            return e;
        }
        Error::Invalid {
            what: format!(
                "the loop is unstable (poles with positive real part: {}): its response \
                 overflows before the automatic horizon ends; give t_end to see its start",
                unstable.join(", ")
            ),
        }
    }

    fn run_on_grid(&self) -> Result<LoopResult> {
        let sys = self.systems()?;
        let grid = comparison_grid(&sys, self.t_end, self.n)?;
        let (metrics, reference) = loop_metrics(&sys, grid, self.field.as_ref())?;
        let disturbance = sys
            .disturbance
            .as_ref()
            .map(|d| step_response(d, grid))
            .transpose()?;
        let command = step_response(&sys.command, grid)?;
        let w = match (self.w_min, self.w_max) {
            (Some(lo), Some(hi)) => log_frequencies(lo, hi, self.n_w.unwrap_or(400))?,
            (None, None) => {
                let (lo, hi) = auto_frequency_range(&sys.loop_tf.zpk()?);
                log_frequencies(lo, hi, self.n_w.unwrap_or(400))?
            }
            // As a system description's grid (description.rs): one end alone is refused.
            _ => return Err(Error::Invalid {
                what: "w_min and w_max go together (give both, or neither for the automatic range)"
                    .into(),
            }),
        };
        Ok(LoopResult {
            metrics,
            reference,
            disturbance,
            command,
            margins: margins(&sys.loop_tf)?,
            frequency: FrequencyViews {
                loop_tf: frequency_response(&sys.loop_tf, &w)?,
                sensitivity: frequency_response(&sys.sensitivity, &w)?,
                complementary: frequency_response(&sys.complementary, &w)?,
                reference: frequency_response(&sys.reference, &w)?,
            },
            nyquist: nyquist_response(&sys.loop_tf, &w, DEFAULT_INDENT_RADIUS)?,
        })
    }
}
