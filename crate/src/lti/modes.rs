//! The mode of each pole, as MATLAB's `damp` and python-control's `damp` report it: damping
//! ratio, natural frequency and time constant, read on the root plane.

use num_complex::Complex64;
use serde::Serialize;

/// One pole and the mode it stands for.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct PoleMode {
    /// Re p (1/s).
    pub re: f64,
    /// Im p (rad/s).
    pub im: f64,
    /// ζ = −Re p / |p| (1 for a pole at the origin; negative for an unstable pole).
    pub damping_ratio: f64,
    /// ω_n = |p| (rad/s).
    pub natural_frequency: f64,
    /// τ = −1/Re p (s): the decay time of the mode's envelope; `None` when Re p ≥ 0 (the mode
    /// does not decay).
    pub time_constant: Option<f64>,
}

impl PoleMode {
    /// The mode of pole `p`.
    pub fn of(p: Complex64) -> Self {
        let wn = p.norm();
        PoleMode {
            re: p.re,
            im: p.im,
            damping_ratio: if wn > 0.0 { -p.re / wn } else { 1.0 },
            natural_frequency: wn,
            time_constant: (p.re < 0.0).then(|| -1.0 / p.re),
        }
    }
}
