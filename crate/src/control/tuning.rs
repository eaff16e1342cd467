//! A one-click tuning rule: PID or PD2 gains that give the loop `L = C·P·H` a chosen gain
//! crossover ω_c and phase margin φ_m, by loop shaping at the crossover (Åström & Murray,
//! *Feedback Systems*, 2008, §11.4; Åström & Hägglund 2006, §6.6):
//!
//! ```text
//! the controller must supply the phase  θ = −180° + φ_m − ∠(P·H)(jω_c)  and the gain  1/|P·H(jω_c)|
//! PID:  T_I = α·T_D (α = 4), derivative filter T_D/N;  T_D solves ∠C(jω_c) = θ on the rising
//!       branch of ∠C(T_D) (from −90° at T_D → 0 to its maximum), then K_P scales |C| to 1/|P·H|
//! PD2:  a double zero behind the double lag, C = K_P·(T·s + 1)²/(τ·s + 1)², τ = T/N;
//!       ∠C = 2·atan(ω_c·T) − 2·atan(ω_c·T/N) = θ (0 < θ < 2·(atan√N − atan(1/√N)))
//! ```
//!
//! The closed-loop −3 dB bandwidth of such a loop lies near 1–1.6·ω_c for φ_m = 45–60°. The rule
//! gives a starting point; [`crate::control::optimise`] refines it.

use num_complex::Complex64;
use serde::{Deserialize, Serialize};

use crate::control::laws::{Controller, LawKind};
use crate::control::loops::Sensor;
use crate::control::plant::{Plant, PlantDescription};
use crate::error::{in_range, short, Error, Result};
use crate::lti::frequency_response::FrequencyEvaluator;
use crate::lti::series;

/// Ratio T_I/T_D of the PID rule.
const ALPHA: f64 = 4.0;

/// Which law to tune.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(rename_all = "snake_case")]
pub enum TunedLaw {
    /// Parallel PID with filter N.
    Pid,
    /// PD2 with its double lag.
    Pd2,
}

/// A tuning request.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(deny_unknown_fields)]
pub struct TuningRequest {
    /// The plant.
    pub plant: PlantDescription,
    /// The transducer, if any.
    #[serde(default)]
    pub sensor: Option<Sensor>,
    /// PID or PD2.
    pub law: TunedLaw,
    /// Target gain crossover ω_c (rad/s, > 0).
    pub crossover: f64,
    /// Target phase margin φ_m (degrees, 1–89).
    pub phase_margin: f64,
    /// Filter ratio N (default 10).
    #[serde(default)]
    pub n: Option<f64>,
}

/// `C(jω)` of the unit-gain shape with time `t` (PID: T_D; PD2: T).
fn shape(law: TunedLaw, t: f64, n: f64, w: f64) -> Complex64 {
    let s = Complex64::new(0.0, w);
    match law {
        TunedLaw::Pid => 1.0 + 1.0 / (ALPHA * t * s) + t * s / (1.0 + t * s / n),
        TunedLaw::Pd2 => ((t * s + 1.0) / (t * s / n + 1.0)).powi(2),
    }
}

impl TuningRequest {
    /// The tuned controller.
    pub fn run(&self) -> Result<Controller> {
        in_range("crossover", self.crossover, 1e-9, 1e9)?;
        in_range("phase_margin", self.phase_margin, 1.0, 89.0)?;
        let n = self.n.unwrap_or(10.0);
        in_range("n", n, 1.0, 1e4)?;
        if self.law == TunedLaw::Pd2 && n <= 1.0 {
            // (T·s + 1)²/(T·s/n + 1)² is 1 at n = 1: the lag cancels the lead.
            return Err(Error::Invalid {
                what: format!(
                    "n = {}: the PD2 rule needs n > 1 (its double lag T/n cancels its double \
                     lead at n = 1, leaving no phase to supply); allowed (1, 1e4]",
                    short(n)
                ),
            });
        }
        let plant = Plant::from_description(&self.plant)?.command()?;
        let ph = match &self.sensor {
            Some(s) => series(&plant, &s.state_space()?)?,
            None => plant,
        };
        let w = self.crossover;
        let g = FrequencyEvaluator::new(&ph)?
            .at(w)
            .ok_or_else(|| Error::Invalid {
                what: format!("crossover = {} rad/s is a pole of the plant", short(w)),
            })?;
        // Required controller phase, wrapped into (−180°, 180°].
        let mut theta = -180.0 + self.phase_margin - g.arg().to_degrees();
        theta -= 360.0 * ((theta + 180.0) / 360.0).floor();
        if theta > 180.0 {
            theta -= 360.0;
        }
        let phase = |t: f64| shape(self.law, t, n, w).arg().to_degrees();
        // Scan t on a log grid up to the phase maximum, then bisect the first crossing of θ.
        let grid: Vec<f64> = (0..=900)
            .map(|k| 10f64.powf(-6.0 + k as f64 / 100.0) / w)
            .collect();
        let peak = grid
            .iter()
            .copied()
            .max_by(|a, b| phase(*a).total_cmp(&phase(*b)))
            .unwrap_or(1.0 / w);
        let (lo_phase, hi_phase) = (phase(grid[0]), phase(peak));
        if theta <= lo_phase || theta >= hi_phase {
            let name = match self.law {
                TunedLaw::Pid => "PID",
                TunedLaw::Pd2 => "PD2",
            };
            // More lead needs a larger filter ratio, up to its maximum.
            let change = if theta >= hi_phase && n < 1e4 {
                format!(
                    "raise n (now {}), or change crossover or phase_margin",
                    short(n)
                )
            } else {
                "change crossover or phase_margin".to_string()
            };
            return Err(Error::Invalid {
                what: format!(
                    "the {name} rule can supply {lo_phase:.1}° … {hi_phase:.1}° of phase at \
                     ω_c = {} rad/s, the target needs {theta:.1}° ({change})",
                    short(w)
                ),
            });
        }
        let (mut a, mut b) = (grid[0], peak);
        for _ in 0..200 {
            let m = (a * b).sqrt();
            if phase(m) < theta {
                a = m;
            } else {
                b = m;
            }
            if b - a <= 1e-14 * b {
                break;
            }
        }
        let t = (a * b).sqrt();
        let kp = 1.0 / (g.norm() * shape(self.law, t, n, w).norm());
        Ok(match self.law {
            TunedLaw::Pid => Controller::new(
                LawKind::Pid,
                &[
                    ("K_P", kp),
                    ("K_I", kp / (ALPHA * t)),
                    ("K_D", kp * t),
                    ("N", n),
                ],
            ),
            TunedLaw::Pd2 => Controller::new(
                LawKind::Pd2,
                &[
                    ("K_P", kp),
                    ("K_D", 2.0 * kp * t),
                    ("K_DD", kp * t * t),
                    ("tau", t / n),
                ],
            ),
        })
    }
}
