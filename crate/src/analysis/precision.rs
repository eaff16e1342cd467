//! The stability field (Re s < 0) and the user's precision field in the root plane, and the
//! parameter intervals in which every pole stays inside the precision field.

use num_complex::Complex64;
use serde::{Deserialize, Serialize};

use crate::error::{in_range, Result};
use crate::lti::StateSpace;
use crate::params::{ParamKind, ParamSpec, Quantity};

/// Bisection steps that refine each interval end (2⁻⁴⁰ of the sweep step).
const BOUNDARY_BISECTIONS: u32 = 40;

/// The smallest damping ratio ζ_min of a field (the study's precision field takes 0.5).
pub const ZETA_MIN: ParamSpec = ParamSpec::new(
    "zeta_min",
    "ζ_min",
    "smallest damping ratio",
    Quantity::Dimensionless,
    (0.5, 0.0, 1.0),
    "Every pole p must have a damping ratio −Re p/|p| of at least ζ_min.",
    ParamKind::Functional,
);

/// A region of the root plane that poles should lie in.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(default, deny_unknown_fields)]
pub struct PrecisionField {
    /// Smallest damping ratio ζ = −Re p/|p| (0 … 1).
    pub zeta_min: f64,
    /// Smallest decay rate: Re p ≤ −sigma_min (1/s, ≥ 0).
    pub sigma_min: f64,
    /// Smallest natural frequency |p| (rad/s, ≥ 0).
    pub omega_min: f64,
    /// Largest natural frequency |p| (rad/s); `f64::INFINITY` for no bound.
    pub omega_max: f64,
    /// Whether poles at the origin (integrators, e.g. the displacement of a drive) must also lie
    /// inside; by default they are left out, since no parameter can move them.
    pub include_origin: bool,
}

impl Default for PrecisionField {
    fn default() -> Self {
        Self {
            zeta_min: 0.5,
            sigma_min: 0.0,
            omega_min: 0.0,
            omega_max: f64::INFINITY,
            include_origin: false,
        }
    }
}

impl PrecisionField {
    /// Validate the bounds, naming the field.
    pub fn check(&self) -> Result<()> {
        ZETA_MIN.check(self.zeta_min)?;
        in_range("sigma_min", self.sigma_min, 0.0, f64::MAX)?;
        in_range("omega_min", self.omega_min, 0.0, f64::MAX)?;
        if self.omega_max != f64::INFINITY {
            in_range("omega_max", self.omega_max, self.omega_min, f64::MAX)?;
        }
        Ok(())
    }

    /// Whether `p` lies inside (boundary included).
    pub fn contains(&self, p: Complex64, scale: f64) -> bool {
        let r = p.norm();
        if r <= 1e-8 * scale.max(1.0) {
            return !self.include_origin || (self.sigma_min == 0.0 && self.omega_min == 0.0);
        }
        -p.re / r >= self.zeta_min
            && p.re <= -self.sigma_min
            && r >= self.omega_min
            && r <= self.omega_max
    }

    /// Whether every pole of `poles` lies inside.
    pub fn contains_all(&self, poles: &[Complex64]) -> bool {
        let scale = poles.iter().map(|p| p.norm()).fold(1.0, f64::max);
        poles.iter().all(|p| self.contains(*p, scale))
    }
}

/// Whether every pole has Re p < 0 (the stability field).
pub fn is_stable(poles: &[Complex64]) -> bool {
    let scale = poles.iter().map(|p| p.norm()).fold(1.0, f64::max);
    poles.iter().all(|p| p.re < -1e-9 * scale)
}

/// A closed parameter interval `[from, to]` where all poles lie in the precision field.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct Interval {
    /// Lower end (parameter units).
    pub from: f64,
    /// Upper end.
    pub to: f64,
}

/// The intervals of the ascending `values` in which `build(value)` has all poles inside
/// `field`, with each end refined by bisection between the sweep values that bracket it.
/// Membership is checked at the sweep values: a dip out of the field between two samples that
/// are both inside is not seen, so sample densely enough.
pub fn field_intervals(
    values: &[f64],
    field: &PrecisionField,
    build: &dyn Fn(f64) -> Result<StateSpace>,
) -> Result<Vec<Interval>> {
    field.check()?;
    for (i, w) in values.windows(2).enumerate() {
        if w[1] <= w[0] || w[1].is_nan() || w[0].is_nan() {
            return Err(crate::Error::Invalid {
                what: format!("values must be strictly ascending at index {}", i + 1),
            });
        }
    }
    let inside = |v: f64| -> Result<bool> { Ok(field.contains_all(&build(v)?.poles()?)) };
    let flags: Vec<bool> = values.iter().map(|v| inside(*v)).collect::<Result<_>>()?;
    let boundary = |mut good: f64, mut bad: f64| -> Result<f64> {
        for _ in 0..BOUNDARY_BISECTIONS {
            let mid = 0.5 * (good + bad);
            if inside(mid)? {
                good = mid;
            } else {
                bad = mid;
            }
        }
        Ok(good)
    };
    let mut out = Vec::new();
    let mut k = 0;
    while k < values.len() {
        if !flags[k] {
            k += 1;
            continue;
        }
        let start = k;
        while k + 1 < values.len() && flags[k + 1] {
            k += 1;
        }
        let from = if start > 0 {
            boundary(values[start], values[start - 1])?
        } else {
            values[start]
        };
        let to = if k + 1 < values.len() {
            boundary(values[k], values[k + 1])?
        } else {
            values[k]
        };
        out.push(Interval { from, to });
        k += 1;
    }
    Ok(out)
}
