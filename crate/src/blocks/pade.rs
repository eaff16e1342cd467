//! The error of a Padé approximation of a dead time over a frequency band.
//!
//! The diagonal (n, n) Padé approximant of `e^{−sT}` ([`crate::lti::delay::pade`]) is
//! `D(−s)/D(s)`: all-pass, so its magnitude is exactly 1 and only its phase differs from the
//! dead time's `−ωT`. This module measures that difference where the user looks at it.

use num_complex::Complex64;
use serde::Serialize;

use crate::error::{in_range, Result};
use crate::lti::delay::pade;

/// Worst deviation of a Padé approximation from the exact dead time over a band.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct PadeError {
    /// Dead time approximated (s).
    pub delay: f64,
    /// Padé order used.
    pub order: usize,
    /// Largest `|arg P(jω) + ωT|` over the band, in degrees.
    pub max_phase_error_deg: f64,
    /// Frequency (rad/s) where the phase error is largest.
    pub at_frequency: f64,
    /// Largest `| |P(jω)| − 1 |` over the band (rounding only: the approximant is all-pass).
    pub max_magnitude_error: f64,
}

/// Grid density of the error scan; the phase of `D(jω)` grows monotonically by at most n·π/2
/// in total (Mikhailov), so 200 points per decade keep every unwrapping step far below π.
const POINTS_PER_DECADE: f64 = 200.0;

/// Error of the order-`order` Padé approximation of `e^{−s·delay}` over `[w_min, w_max]` rad/s.
/// The phase is unwrapped continuously from far below the band (where it is ≈ 0), so bands
/// beyond the first phase wrap are measured correctly.
pub fn pade_error(delay: f64, order: usize, w_min: f64, w_max: f64) -> Result<PadeError> {
    in_range("w_min", w_min, f64::MIN_POSITIVE, 1e12)?;
    in_range("w_max", w_max, w_min, 1e12)?;
    let tf = pade(delay, order)?;
    let (num, den) = (tf.num(), tf.den());
    let mut worst = PadeError {
        delay,
        order,
        max_phase_error_deg: 0.0,
        at_frequency: w_min,
        max_magnitude_error: 0.0,
    };
    if delay == 0.0 {
        return Ok(worst);
    }
    let w_start = w_min.min(1e-3 / delay);
    let decades = (w_max / w_start).log10();
    let steps = ((decades * POINTS_PER_DECADE).ceil() as usize).max(64);
    let mut arg_d = 0.0_f64;
    let mut last = 0.0_f64;
    for i in 0..=steps {
        let w = w_start * 10f64.powf(decades * i as f64 / steps as f64);
        let s = Complex64::new(0.0, w);
        let d = den.eval(s);
        // Unwrap arg D(jω): add the principal step between neighbouring grid points.
        let principal = d.arg();
        let mut step = principal - last;
        step -= (2.0 * std::f64::consts::PI) * (step / (2.0 * std::f64::consts::PI)).round();
        arg_d += step;
        last = principal;
        if w < w_min {
            continue;
        }
        let phase_error = (-2.0 * arg_d + w * delay).abs().to_degrees();
        if phase_error > worst.max_phase_error_deg {
            worst.max_phase_error_deg = phase_error;
            worst.at_frequency = w;
        }
        let magnitude = (num.eval(s) / d).norm();
        worst.max_magnitude_error = worst.max_magnitude_error.max((magnitude - 1.0).abs());
    }
    Ok(worst)
}
