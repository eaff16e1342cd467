//! The loss-flow-gradient correction: the study's move of the drive's roots into the stability
//! (precision) field by changing the loss gradients — a_m of the LHMPD (leakage flow per chamber
//! pressure), a_m and b_m of the LPM (leakage flow per pressure difference, loss force per
//! velocity). Physically a calibrated bypass orifice (a_m) or a viscous brake (b_m): both add
//! damping to the drive's pressure–mass oscillation at the cost of stiffness against the load.
//!
//! The correction sweeps the gradient over its whole allowed range, finds the intervals in which
//! every pole of the drive (open loop; the integrator at the origin left out as the precision
//! field does by default) lies in the field ([`field_intervals`]), and proposes the value of
//! those intervals nearest the present one.

use serde::{Deserialize, Serialize};

use crate::analysis::precision::{field_intervals, Interval, PrecisionField};
use crate::error::{in_range, Error, Result};
use crate::lti::ComplexPair;
use crate::models::description::DriveModel;
use crate::models::hydraulic::SPECS;
use crate::models::pneumatic::PARAMS;

/// Which loss gradient to correct.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub enum LossGradient {
    /// a_m: leakage (loss) flow per unit pressure.
    #[serde(rename = "a_m")]
    Flow,
    /// b_m: loss force per unit velocity.
    #[serde(rename = "b_m")]
    Force,
}

impl LossGradient {
    fn key(self) -> &'static str {
        match self {
            LossGradient::Flow => "a_m",
            LossGradient::Force => "b_m",
        }
    }
}

/// A correction request: the drive, the gradient, the field and the sweep density.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(deny_unknown_fields)]
pub struct LossFlowRequest {
    /// The drive (its params give the present value of the gradient).
    pub model: DriveModel,
    /// Which gradient.
    pub gradient: LossGradient,
    /// The target field.
    pub field: PrecisionField,
    /// Sweep values over the allowed range (default 200, in [3, 10 000]).
    #[serde(default)]
    pub samples: Option<usize>,
}

/// The poles before and after, and where the field is reached.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct LossFlowCorrection {
    /// Gradient key.
    pub key: &'static str,
    /// Present value.
    pub before: f64,
    /// Poles at the present value `[re, im]`.
    pub poles_before: Vec<ComplexPair>,
    /// Whether they lie in the field.
    pub in_field_before: bool,
    /// Ranges of the gradient with every pole in the field.
    pub intervals: Vec<Interval>,
    /// The in-field value nearest the present one (`None`: the field is out of reach).
    pub after: Option<f64>,
    /// Poles at `after`.
    pub poles_after: Option<Vec<ComplexPair>>,
}

fn poles_at(model: &DriveModel, key: &str, value: f64) -> Result<Vec<num_complex::Complex64>> {
    let mut m = model.clone();
    m.params_mut().insert(key.to_string(), value);
    m.to_state_space()?.poles()
}

fn pairs(p: &[num_complex::Complex64]) -> Vec<[f64; 2]> {
    p.iter().map(|z| [z.re, z.im]).collect()
}

impl LossFlowRequest {
    /// Compute the correction.
    pub fn run(&self) -> Result<LossFlowCorrection> {
        let key = self.gradient.key();
        let samples = self.samples.unwrap_or(200);
        in_range("samples", samples as f64, 3.0, 10_000.0)?;
        let (spec, before) = match &self.model {
            DriveModel::Lpm { params, .. } => {
                let spec = PARAMS.iter().find(|s| s.key == key);
                (spec, params.get(key).copied())
            }
            DriveModel::Lhmpd { params, .. } => {
                if self.gradient == LossGradient::Force {
                    return Err(Error::Invalid {
                        what: "loss_flow: the LHMPD correction acts on a_m (its b_m moves the \
                               operating point; sweep it with `servodyn locus` instead)"
                            .into(),
                    });
                }
                (
                    SPECS.iter().find(|s| s.key == key),
                    params.get(key).copied(),
                )
            }
        };
        let spec = spec.ok_or_else(|| Error::Invalid {
            what: format!("no parameter {key}"),
        })?;
        let before = before.unwrap_or(spec.default);
        let values: Vec<f64> = (0..samples)
            .map(|i| spec.min + (spec.max - spec.min) * i as f64 / (samples - 1) as f64)
            .collect();
        let poles_before = poles_at(&self.model, key, before)?;
        let intervals = field_intervals(&values, &self.field, &|v| {
            let mut m = self.model.clone();
            m.params_mut().insert(key.to_string(), v);
            m.to_state_space()
        })?;
        let after = intervals
            .iter()
            .map(|i| before.clamp(i.from, i.to))
            .min_by(|a, b| (a - before).abs().total_cmp(&(b - before).abs()));
        let poles_after = after
            .map(|v| poles_at(&self.model, key, v).map(|p| pairs(&p)))
            .transpose()?;
        Ok(LossFlowCorrection {
            key,
            before,
            in_field_before: self.field.contains_all(&poles_before),
            poles_before: pairs(&poles_before),
            intervals,
            after,
            poles_after,
        })
    }
}
