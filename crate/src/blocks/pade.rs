//! Padé approximation of a dead time, and its error over a frequency band.
//!
//! The diagonal (n, n) Padé approximant of `e^{−sT}` is `D(−s)/D(s)` with
//! `D(s) = Σ_k c_k·(sT)^k`, `c_k = (2n−k)!·n! / ((2n)!·k!·(n−k)!)`
//! (Golub & Van Loan, *Matrix Computations*, 3rd ed., §11.3.1, p. 572; the same recursion as
//! python-control's `pade`). It is all-pass, so its magnitude is exactly 1 and only the phase
//! differs from the dead time's `−ωT`.

use num_complex::Complex64;
use serde::Serialize;

use crate::error::{in_range, Error, Result};
use crate::lti::TransferFunction;

/// Highest Padé order offered: beyond 10 the coefficients span more than 30 decades for
/// T = 1 s and the realisation loses accuracy.
pub const MAX_PADE_ORDER: usize = 10;

/// The (order, order) Padé approximation of `e^{−s·delay}` (delay in s, order 1..=10), with
/// constant terms 1. A zero delay gives `1/1`.
pub fn pade(delay: f64, order: usize) -> Result<TransferFunction> {
    in_range("delay", delay, 0.0, 1e3)?;
    check_order(order)?;
    if delay == 0.0 {
        return TransferFunction::new(&[1.0], &[1.0], 0.0);
    }
    let den = denominator(delay, order);
    let num: Vec<f64> = den
        .iter()
        .enumerate()
        .map(|(i, c)| if (order - i) % 2 == 1 { -c } else { *c })
        .collect();
    TransferFunction::new(&num, &den, 0.0)
}

/// `D(s)` coefficients, highest power first: `c_k = c_{k−1}·T·(n−k+1)/((2n−k+1)·k)`, `c_0 = 1`.
fn denominator(delay: f64, n: usize) -> Vec<f64> {
    let mut ascending = vec![1.0];
    for k in 1..=n {
        let prev = ascending[k - 1];
        ascending.push(prev * delay * (n - k + 1) as f64 / (((2 * n - k + 1) * k) as f64));
    }
    ascending.reverse();
    ascending
}

fn check_order(order: usize) -> Result<()> {
    if order == 0 || order > MAX_PADE_ORDER {
        return Err(Error::OutOfRange {
            field: "pade_order".into(),
            value: order as f64,
            min: 1.0,
            max: MAX_PADE_ORDER as f64,
        });
    }
    Ok(())
}

/// Value of a real polynomial (highest power first) at complex `s`, by Horner's rule.
pub(crate) fn horner(coeffs: &[f64], s: Complex64) -> Complex64 {
    coeffs
        .iter()
        .fold(Complex64::new(0.0, 0.0), |acc, c| acc * s + c)
}

/// Worst deviation of a Padé approximation from the exact dead time over a band.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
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
    let den = tf.den().coeffs().to_vec();
    let num = tf.num().coeffs().to_vec();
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
        let d = horner(&den, s);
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
        let magnitude = (horner(&num, s) / d).norm();
        worst.max_magnitude_error = worst.max_magnitude_error.max((magnitude - 1.0).abs());
    }
    Ok(worst)
}
