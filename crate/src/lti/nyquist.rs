//! Nyquist data: `G(s)` along the positive imaginary axis, indented around imaginary-axis poles.

use num_complex::Complex64;
use serde::Serialize;

use crate::error::{in_range, Error, Result};
use crate::lti::frequency_response::{check_frequencies, FrequencyEvaluator};
use crate::lti::zpk::ORIGIN_TOL;
use crate::lti::StateSpace;

/// Default indentation radius (rad/s), python-control's `nyquist.indent_radius`.
pub const DEFAULT_INDENT_RADIUS: f64 = 1e-4;
/// Points on each indentation arc.
const ARC_POINTS: usize = 50;

/// The Nyquist contour `s` (half for ω ≥ 0; the other half is its mirror image) and `G(s)`.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct NyquistResponse {
    /// Re s of each contour point (0 on the axis, > 0 on an indentation).
    pub s_re: Vec<f64>,
    /// Im s of each contour point (rad/s).
    pub s_im: Vec<f64>,
    /// Re G(s).
    pub re: Vec<f64>,
    /// Im G(s).
    pub im: Vec<f64>,
}

impl NyquistResponse {
    /// Net clockwise encirclements of the critical point −1 by the whole Nyquist contour (this
    /// half and its mirror image), python-control's `count`: the change of arg(1 + G(s)) along
    /// the half contour, each step between neighbouring points taken on its nearest branch
    /// (|Δ| ≤ π, as numpy's `unwrap`), negated, divided by π and rounded. With P open-loop poles
    /// in the right half plane the closed loop has `count + P` of them (Nyquist's criterion), so
    /// it is reliable only when the contour is fine enough that 1 + G turns by less than π per step
    /// and it ends where |G| is small. 0 for a contour of fewer than two points.
    pub fn encirclements(&self) -> i64 {
        let arg: Vec<f64> = self
            .re
            .iter()
            .zip(&self.im)
            .map(|(re, im)| im.atan2(1.0 + re))
            .collect();
        let turn: f64 = arg
            .windows(2)
            .map(|w| {
                let d = w[1] - w[0];
                d - std::f64::consts::TAU * (d / std::f64::consts::TAU).round()
            })
            .sum();
        (-turn / std::f64::consts::PI).round() as i64
    }
}

/// Nyquist data along `s = jω` for the ascending frequencies `w` (rad/s, > 0). Around every pole
/// `jω_p` on the imaginary axis (|Re p| ≤ [`ORIGIN_TOL`]·scale) with `ω_p ≥ 0` the contour leaves the axis
/// on a half circle of radius `indent_radius` to the right, `jω_p + R·e^{jθ}`, θ from −90° to
/// 90° (0° to 90° for a pole at the origin, where the contour starts at `s = R` and follows
/// 20 log-spaced points per decade up the axis to `w[0]`). Grid points inside an indentation
/// are dropped. The dead time is applied exactly (`e^{−sT}`).
pub fn nyquist_response(
    sys: &StateSpace,
    w: &[f64],
    indent_radius: f64,
) -> Result<NyquistResponse> {
    check_frequencies(w)?;
    in_range("indent_radius", indent_radius, f64::MIN_POSITIVE, 1.0)?;
    let zpk = sys.zpk()?;
    let scale = zpk.scale();
    let r = indent_radius;
    let mut axis_poles: Vec<f64> = zpk
        .poles
        .iter()
        .filter(|p| p.re.abs() <= ORIGIN_TOL * scale && p.im >= -ORIGIN_TOL * scale)
        .map(|p| p.im.max(0.0))
        .collect();
    axis_poles.sort_by(f64::total_cmp);
    axis_poles.dedup_by(|a, b| (*a - *b).abs() < r);
    let mut contour: Vec<Complex64> = Vec::with_capacity(w.len() + ARC_POINTS * axis_poles.len());
    let arc = |wp: f64, from: f64| {
        (0..ARC_POINTS).map(move |k| {
            let th =
                from + (std::f64::consts::FRAC_PI_2 - from) * k as f64 / (ARC_POINTS - 1) as f64;
            Complex64::new(0.0, wp) + Complex64::from_polar(r, th)
        })
    };
    let mut poles = axis_poles.iter().peekable();
    if let Some(first) = w.first() {
        if poles.peek().is_some_and(|p| **p == 0.0) {
            poles.next();
            contour.extend(arc(0.0, 0.0));
            let decades = (first / r).log10();
            let m = (20.0 * decades).ceil().max(0.0) as usize;
            contour.extend(
                (1..m).map(|k| Complex64::new(0.0, r * 10f64.powf(decades * k as f64 / m as f64))),
            );
        }
    }
    for wi in w {
        while let Some(p) = poles.peek() {
            if **p + r <= *wi {
                contour.extend(arc(**p, -std::f64::consts::FRAC_PI_2));
                poles.next();
            } else {
                break;
            }
        }
        if axis_poles.iter().all(|p| (wi - p).abs() >= r) {
            contour.push(Complex64::new(0.0, *wi));
        }
    }
    let eval = FrequencyEvaluator::new(sys)?;
    let mut re = Vec::with_capacity(contour.len());
    let mut im = Vec::with_capacity(contour.len());
    for s in &contour {
        let g = eval
            .rational(*s)
            .ok_or_else(|| Error::Invalid {
                what: format!("the Nyquist contour passes through a pole at s = {s}; use a different indent_radius"),
            })?
            * (-s * sys.delay).exp();
        re.push(g.re);
        im.push(g.im);
    }
    Ok(NyquistResponse {
        s_re: contour.iter().map(|s| s.re).collect(),
        s_im: contour.iter().map(|s| s.im).collect(),
        re,
        im,
    })
}
