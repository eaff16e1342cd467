//! The one stability rule of the core: where a system's poles lie relative to the imaginary
//! axis, with one tolerance for every analysis (reports, step metrics, figures, frames).

use num_complex::Complex64;
use serde::Serialize;

use crate::lti::zpk::ORIGIN_TOL;

/// Where the poles lie. A pole counts as on the imaginary axis when `|Re p| ≤ ORIGIN_TOL·ρ`,
/// with ρ the magnitude scale of the dynamics (at least 1): the same tolerance that decides
/// whether a pole is an integrator, so a drive's integrator is marginal, never unstable.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub enum Stability {
    /// Every pole has `Re p < −ORIGIN_TOL·ρ`.
    Stable,
    /// No pole right of the axis, at least one on it (an integrator, an undamped pair).
    Marginal,
    /// A pole has `Re p > ORIGIN_TOL·ρ`.
    Unstable,
}

impl Stability {
    /// Classify `poles`; `scale` is ρ (e.g. [`crate::lti::Zpk::scale`]; values below 1 count as 1).
    pub fn of(poles: &[Complex64], scale: f64) -> Self {
        let tol = ORIGIN_TOL * scale.max(1.0);
        if poles.iter().any(|p| p.re > tol) {
            Stability::Unstable
        } else if poles.iter().all(|p| p.re < -tol) {
            Stability::Stable
        } else {
            Stability::Marginal
        }
    }

    /// Classify the poles with their own magnitude scale.
    pub fn of_poles(poles: &[Complex64]) -> Self {
        Self::of(poles, own_scale(poles))
    }

    /// True for [`Stability::Stable`].
    pub fn is_stable(self) -> bool {
        self == Stability::Stable
    }
}

/// ρ of `poles` alone: their largest magnitude, at least 1.
fn own_scale(poles: &[Complex64]) -> f64 {
    poles.iter().map(|p| p.norm()).fold(1.0, f64::max)
}

/// How many of `poles` lie right of the imaginary axis by the rule of
/// [`Stability::of_poles`] (`Re p > ORIGIN_TOL·ρ`, ρ their own scale): the unstable modes.
pub fn right_half_plane_poles(poles: &[Complex64]) -> usize {
    let tol = ORIGIN_TOL * own_scale(poles);
    poles.iter().filter(|p| p.re > tol).count()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_integrator_is_marginal_and_a_right_half_plane_pole_unstable() {
        let c = |re, im| Complex64::new(re, im);
        assert_eq!(
            Stability::of_poles(&[c(-1.0, 0.0), c(-2.0, 3.0)]),
            Stability::Stable
        );
        assert_eq!(
            Stability::of_poles(&[c(-1.0, 0.0), c(1e-12, 0.0)]),
            Stability::Marginal
        );
        assert_eq!(
            Stability::of_poles(&[c(0.0, 2.0), c(0.0, -2.0)]),
            Stability::Marginal
        );
        assert_eq!(
            Stability::of_poles(&[c(-1.0, 0.0), c(0.1, 0.0)]),
            Stability::Unstable
        );
    }

    #[test]
    fn the_unstable_count_follows_the_same_tolerance() {
        let c = |re, im| Complex64::new(re, im);
        assert_eq!(right_half_plane_poles(&[c(-1.0, 0.0), c(1e-12, 0.0)]), 0);
        assert_eq!(
            right_half_plane_poles(&[c(0.1, 2.0), c(0.1, -2.0), c(-3.0, 0.0)]),
            2
        );
        // ρ is at least 1: 1e-6 right of the axis is on it, 2e-6 right of it.
        assert_eq!(right_half_plane_poles(&[c(1e-6, 0.0)]), 0);
        assert_eq!(right_half_plane_poles(&[c(2e-6, 0.0)]), 1);
    }
}
