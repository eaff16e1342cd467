//! The study's claim for the PD2 law — "the oscillation was reduced by 50 % and the frequency
//! domain was increased by 100 %, for the same constructive and functional parameters" (section
//! 4, figure 13) — as a reproducible comparison of control laws in closed loop on one drive.
//!
//! Every design is the unity-feedback position loop of the same drive model (same parameters),
//! or with `"structure": "open"` the law in series with the drive's command (observed e.g. on
//! the velocity), scored on the same time grid. Oscillation is read as the overshoot (and the decay ratio),
//! the frequency domain as the −3 dB bandwidth of z/r. Ratios are relative to the baseline design
//! (`baseline`, default the first): `overshoot_ratio = OS/OS₀`, `bandwidth_ratio = ω_b/ω_b0`; the claim reads as
//! `overshoot_ratio ≤ 0.5` and `bandwidth_ratio ≥ 2`. See docs/control.md for the outcome.

use serde::{Deserialize, Serialize};

use crate::control::laws::Controller;
use crate::control::loops::Structure;
use crate::control::metrics::{loop_metrics, LoopMetrics};
use crate::control::plant::PlantDescription;
use crate::control::request::LoopRequest;
use crate::error::{Error, Result};
use crate::lti::time_grid::TimeGrid;

/// One design of a comparison.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(deny_unknown_fields)]
pub struct Design {
    /// Label ("no controller", "PID", "PD2", …).
    pub name: String,
    /// The law (`None`: unit proportional feedback).
    pub controller: Option<Controller>,
}

/// A comparison request: a plant, designs, the baseline's index, a horizon.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(deny_unknown_fields)]
pub struct ComparisonRequest {
    /// The drive.
    pub plant: PlantDescription,
    /// The designs.
    pub designs: Vec<Design>,
    /// Horizon (s).
    pub t_end: f64,
    /// Samples (default 20 001).
    #[serde(default)]
    pub n: Option<usize>,
    /// Index of the baseline design for the ratios (default 0).
    #[serde(default)]
    pub baseline: usize,
    /// `"closed"` (default, unity feedback) or `"open"` (the law in series with the drive's
    /// command, the study's "PD2 on the command block").
    #[serde(default = "closed")]
    pub structure: Structure,
}

fn closed() -> Structure {
    Structure::Closed
}

/// One row of the comparison.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct ComparisonRow {
    /// Label.
    pub name: String,
    /// Figures.
    pub metrics: LoopMetrics,
    /// Overshoot over the baseline's (`None` if either is undefined or the baseline's is 0).
    pub overshoot_ratio: Option<f64>,
    /// Bandwidth over the baseline's.
    pub bandwidth_ratio: Option<f64>,
}

fn ratio(a: Option<f64>, b: Option<f64>) -> Option<f64> {
    match (a, b) {
        (Some(a), Some(b)) if b != 0.0 => Some(a / b),
        _ => None,
    }
}

impl ComparisonRequest {
    /// Score every design.
    pub fn run(&self) -> Result<Vec<ComparisonRow>> {
        if self.designs.is_empty() {
            return Err(Error::Empty {
                field: "designs".into(),
            });
        }
        crate::error::in_range(
            "baseline",
            self.baseline as f64,
            0.0,
            (self.designs.len() - 1) as f64,
        )?;
        let grid = TimeGrid::from_end(self.t_end, self.n.unwrap_or(20_001))?;
        let mut scored = Vec::with_capacity(self.designs.len());
        for d in &self.designs {
            let request = LoopRequest {
                plant: self.plant.clone(),
                damper: None,
                controller: d.controller.clone(),
                placement: Default::default(),
                structure: self.structure,
                sensor: None,
                t_end: None,
                n: None,
                w_min: None,
                w_max: None,
                n_w: None,
                field: None,
                prefilter: None,
                forward: None,
                feedback: None,
                pade_order: None,
            };
            scored.push((
                d.name.clone(),
                loop_metrics(&request.systems()?, grid, None)?.0,
            ));
        }
        let (os0, bw0) = (
            scored[self.baseline].1.overshoot,
            scored[self.baseline].1.bandwidth,
        );
        Ok(scored
            .into_iter()
            .map(|(name, metrics)| ComparisonRow {
                name,
                overshoot_ratio: ratio(metrics.overshoot, os0),
                bandwidth_ratio: ratio(metrics.bandwidth, bw0),
                metrics,
            })
            .collect())
    }
}
