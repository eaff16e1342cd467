//! Goals: a figure the core computes, a bound and a tolerance.
//!
//! ```json
//! {"figure": {"kind": "study", "key": "response_time"}, "bound": {"max": 0.12}, "tolerance": 0.001}
//! {"figure": {"kind": "loop", "key": "phase_margin"}, "bound": {"min": 45}}
//! {"figure": {"kind": "stability"}}
//! {"figure": {"kind": "field", "field": {"zeta_min": 0.5}}}
//! {"figure": {"kind": "fit", "record": "lpm_flow_step", "characteristic": "velocity"}, "bound": {"min": 97}}
//! {"figure": {"kind": "objective", "objective": {"kind": "itae"}}, "bound": {"max": 0.002}}
//! ```
//! Figures (all of the design's reference channel z/r, internal daN–cm–s units):
//! - `study`: a dynamic figure of [`crate::analysis::figures`] by its [`FigureKey`]
//!   (`response_time`, `max_acceleration`, `resonance_frequency`, `critical_frequency`,
//!   `overshoot`, `settling_time`, `peak_time`, `steady_state_velocity`, `damping_ratio`,
//!   `natural_frequency`, `gain_margin`, `phase_margin`, `bandwidth`) under the exercise's
//!   `definitions`.
//! - `loop`: a figure of the loop ([`LoopMetrics`] on the exercise's fixed grid): `rise_time`
//!   (10–90 %), `settling_time` (2 %), `overshoot`, `decay_ratio`, `bandwidth`, `phase_margin`,
//!   `gain_margin` (of L), `ise`, `itae`.
//! - `stability`: every closed-loop pole has Re p < 0 (the core's one rule,
//!   [`is_stable`]); the value shown is the largest Re p (1/s). No bound.
//! - `field`: every pole in the [`PrecisionField`] (a region: ζ ≥ ζ_min, Re p ≤ −σ_min,
//!   ω_min ≤ |p| ≤ ω_max); the value shown is the number of poles outside. No bound.
//! - `fit`: the NRMSE fit (%) of the drive (the plant alone, as measured) against a bundled
//!   record ([`super::records`]) for one characteristic.
//! - `objective`: the value of an optimisation objective ([`Objective`]: `ise`, `itae`,
//!   `rise_time`, `settling_time`, `target`) on the exercise's grid.
//!
//! Bounds: `{"max": b}` (value ≤ b), `{"min": b}` (≥ b), `{"between": [a, b]}`; the goal is
//! met when the value satisfies the bound widened by `tolerance` (≥ 0, the figure's unit;
//! default 0). A figure that does not exist for the design (no overshoot, no crossover, an
//! unstable loop) leaves its goal unmet, with the reason.

use std::cell::OnceCell;

use num_complex::Complex64;
use serde::{Deserialize, Serialize};

use super::records::RecordKey;
use crate::analysis::figure_key::FigureKey;
use crate::analysis::figures::{figures, FigureDefinitions, Figures};
use crate::analysis::influence::FigureValue;
use crate::analysis::precision::{is_stable, PrecisionField};
use crate::control::loops::LoopSystems;
use crate::control::metrics::{loop_metrics, LoopMetrics};
use crate::control::optimise::{field_violation, Figure, Objective};
use crate::control::request::LoopRequest;
use crate::error::{finite, in_range, Error, Result};
use crate::identify::request::Characteristic;
use crate::lti::time_grid::TimeGrid;

/// A bound on a figure.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(rename_all = "snake_case")]
pub enum Bound {
    /// value ≤ b.
    Max(f64),
    /// value ≥ b.
    Min(f64),
    /// a ≤ value ≤ b.
    Between([f64; 2]),
}

impl Bound {
    fn check(&self) -> Result<()> {
        match *self {
            Bound::Max(b) => finite("bound.max", b).map(drop),
            Bound::Min(b) => finite("bound.min", b).map(drop),
            Bound::Between([a, b]) => {
                finite("bound.between[0]", a)?;
                in_range("bound.between[1]", b, a, f64::MAX).map(drop)
            }
        }
    }

    /// How far `value` is outside the bound widened by `tolerance`, relative to the bound's
    /// size (≤ 0: met).
    fn violation(&self, value: f64, tolerance: f64) -> f64 {
        let (excess, size) = match *self {
            Bound::Max(b) => (value - b - tolerance, b.abs()),
            Bound::Min(b) => (b - tolerance - value, b.abs()),
            Bound::Between([a, b]) => (
                (value - b - tolerance).max(a - tolerance - value),
                a.abs().max(b.abs()),
            ),
        };
        let scale = size.max(tolerance);
        excess / if scale > 0.0 { scale } else { 1.0 }
    }
}

/// What a goal measures (see the module docs).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum GoalFigure {
    /// A dynamic figure of the study.
    Study {
        /// Which one.
        key: FigureKey,
    },
    /// A figure of the loop.
    Loop {
        /// Which one.
        key: Figure,
    },
    /// Closed-loop stability.
    Stability,
    /// Every pole in a region of the root plane.
    Field {
        /// The region.
        field: PrecisionField,
    },
    /// Fit quality against a bundled record.
    Fit {
        /// Which record.
        record: RecordKey,
        /// Which characteristic.
        characteristic: Characteristic,
    },
    /// The value of an optimisation objective.
    Objective {
        /// Which objective.
        objective: Objective,
    },
}

/// One goal.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(deny_unknown_fields)]
pub struct Goal {
    /// The figure.
    pub figure: GoalFigure,
    /// Its bound (none for `stability` and `field`).
    pub bound: Option<Bound>,
    /// Widening of the bound, in the figure's unit (≥ 0).
    #[serde(default)]
    pub tolerance: f64,
    /// The teacher's name for the goal (default: the figure's).
    pub label: Option<String>,
}

/// A goal's figure on one design: the value shown and how far it is from the bound.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Reading {
    /// The value shown beside the bound.
    pub value: f64,
    /// Violation, relative to the bound's size; ≤ 0 when met (what the attainability check
    /// drives down).
    pub violation: f64,
    /// Whether the goal is met.
    pub met: bool,
}

impl Goal {
    /// Check the goal against the exercise's design; errors name the field (`bound.max`, …).
    pub fn check(&self, design: &LoopRequest) -> Result<()> {
        let needs_bound = !matches!(
            self.figure,
            GoalFigure::Stability | GoalFigure::Field { .. }
        );
        match (&self.bound, needs_bound) {
            (None, true) => {
                return Err(Error::Invalid {
                    what: "bound: expected {\"max\": b}, {\"min\": b} or {\"between\": [a, b]}"
                        .into(),
                })
            }
            (Some(_), false) => {
                return Err(Error::Invalid {
                    what: "bound: this figure is met or not, it takes no bound".into(),
                })
            }
            (Some(b), true) => b.check()?,
            (None, false) => {}
        }
        in_range("tolerance", self.tolerance, 0.0, f64::MAX)?;
        if let Some(l) = &self.label {
            if l.trim().is_empty() || l.chars().count() > 200 {
                return Err(Error::Invalid {
                    what: "label: expected 1 to 200 characters".into(),
                });
            }
        }
        match &self.figure {
            GoalFigure::Field { field } => field.check().map_err(|e| Error::Invalid {
                what: format!("figure.field.{e}"),
            }),
            GoalFigure::Fit { record, .. } => record.check_model(design),
            GoalFigure::Objective {
                objective: Objective::Target { value, .. },
            } => {
                finite("figure.objective.value", *value)?;
                if *value == 0.0 {
                    return Err(Error::Invalid {
                        what: "figure.objective.value: a target must not be zero".into(),
                    });
                }
                Ok(())
            }
            _ => Ok(()),
        }
    }

    /// Symbol and unit of the figure (internal units).
    pub fn symbol_and_unit(&self) -> (String, &'static str) {
        match &self.figure {
            GoalFigure::Study { key } => (key.symbol().to_string(), key.unit()),
            GoalFigure::Loop { key } => loop_symbol(*key),
            GoalFigure::Stability => ("max Re p".into(), "1/s"),
            GoalFigure::Field { .. } => ("poles outside the field".into(), ""),
            GoalFigure::Fit { characteristic, .. } => {
                (format!("fit ({})", characteristic.name()), "%")
            }
            GoalFigure::Objective { objective } => match objective {
                Objective::Ise => ("ISE".into(), "s"),
                Objective::Itae => ("ITAE".into(), "s²"),
                Objective::RiseTime => loop_symbol(Figure::RiseTime),
                Objective::SettlingTime => loop_symbol(Figure::SettlingTime),
                Objective::Target { figure, .. } => {
                    (format!("((f − v)/v)², f = {}", loop_symbol(*figure).0), "")
                }
            },
        }
    }

    /// The teacher's label, else a description of the figure.
    pub fn label(&self) -> String {
        if let Some(l) = &self.label {
            return l.clone();
        }
        match &self.figure {
            GoalFigure::Stability => "closed loop stable".into(),
            GoalFigure::Field { .. } => "every pole in the precision field".into(),
            GoalFigure::Fit {
                record,
                characteristic,
            } => format!(
                "fit of the {} to {}",
                characteristic.name(),
                record.file_name()
            ),
            _ => self.symbol_and_unit().0,
        }
    }

    /// The figure on `design` (an error says why it does not exist there).
    pub(crate) fn read(&self, s: &Scoring) -> Result<Reading> {
        let bounded = |value: f64| {
            let violation = self
                .bound
                .map_or(0.0, |b| b.violation(value, self.tolerance));
            Reading {
                value,
                violation,
                met: violation <= 0.0,
            }
        };
        match &self.figure {
            GoalFigure::Study { key } => match key.of(s.figures()?) {
                FigureValue::Defined { value } => Ok(bounded(value)),
                FigureValue::Undefined { reason } => Err(Error::Invalid { what: reason }),
            },
            GoalFigure::Loop { key } => Ok(bounded(key.of(s.metrics()?)?)),
            GoalFigure::Objective { objective } => {
                let m = s.metrics()?;
                if !m.stable {
                    return Err(Error::Invalid {
                        what: "unstable closed loop".into(),
                    });
                }
                Ok(bounded(objective.value(m)?))
            }
            GoalFigure::Fit {
                record,
                characteristic,
            } => Ok(bounded(record.fit_percent(s.design, *characteristic)?)),
            GoalFigure::Stability => {
                let poles = s.poles()?;
                let scale = poles.iter().map(|p| p.norm()).fold(1.0, f64::max);
                let max_re = poles.iter().map(|p| p.re).fold(f64::NEG_INFINITY, f64::max);
                let met = is_stable(poles);
                Ok(Reading {
                    value: max_re,
                    violation: if met { -1.0 } else { max_re / scale + 1e-9 },
                    met,
                })
            }
            GoalFigure::Field { field } => {
                let poles = s.poles()?;
                let scale = poles.iter().map(|p| p.norm()).fold(1.0, f64::max);
                let outside = poles.iter().filter(|p| !field.contains(**p, scale)).count();
                let pairs: Vec<[f64; 2]> = poles.iter().map(|p| [p.re, p.im]).collect();
                let g = field_violation(field, &pairs);
                Ok(Reading {
                    value: outside as f64,
                    violation: if outside == 0 {
                        g.min(0.0)
                    } else {
                        g.max(1e-12)
                    },
                    met: outside == 0,
                })
            }
        }
    }
}

/// Symbol and unit of a loop figure.
fn loop_symbol(f: Figure) -> (String, &'static str) {
    let (symbol, unit) = match f {
        Figure::RiseTime => ("t_rise (10–90 %)", "s"),
        Figure::SettlingTime => ("t_s (2 %)", "s"),
        Figure::Overshoot => ("overshoot", "%"),
        Figure::DecayRatio => ("decay ratio", ""),
        Figure::Bandwidth => ("ω_b (−3 dB)", "rad/s"),
        Figure::PhaseMargin => ("PM", "°"),
        Figure::GainMargin => ("GM", ""),
        Figure::Ise => ("ISE", "s"),
        Figure::Itae => ("ITAE", "s²"),
    };
    (symbol.to_string(), unit)
}

/// One design being scored: what the goals need, each computed at most once.
pub(crate) struct Scoring<'a> {
    design: &'a LoopRequest,
    grid: TimeGrid,
    definitions: &'a FigureDefinitions,
    systems: OnceCell<Result<LoopSystems>>,
    poles: OnceCell<Result<Vec<Complex64>>>,
    metrics: OnceCell<Result<LoopMetrics>>,
    figures: OnceCell<Result<Figures>>,
}

fn cached<T>(cell: &OnceCell<Result<T>>, f: impl FnOnce() -> Result<T>) -> Result<&T> {
    cell.get_or_init(f).as_ref().map_err(Clone::clone)
}

impl<'a> Scoring<'a> {
    /// Score `design` on `grid` with the study figures under `definitions`.
    pub(crate) fn new(
        design: &'a LoopRequest,
        grid: TimeGrid,
        definitions: &'a FigureDefinitions,
    ) -> Self {
        Self {
            design,
            grid,
            definitions,
            systems: OnceCell::new(),
            poles: OnceCell::new(),
            metrics: OnceCell::new(),
            figures: OnceCell::new(),
        }
    }

    fn systems(&self) -> Result<&LoopSystems> {
        cached(&self.systems, || self.design.systems())
    }

    fn poles(&self) -> Result<&Vec<Complex64>> {
        cached(&self.poles, || self.systems()?.reference.poles())
    }

    fn metrics(&self) -> Result<&LoopMetrics> {
        cached(&self.metrics, || {
            Ok(loop_metrics(self.systems()?, self.grid, None)?.0)
        })
    }

    fn figures(&self) -> Result<&Figures> {
        cached(&self.figures, || {
            figures(&self.systems()?.reference, self.definitions)
        })
    }
}
