//! Nyquist data: `G(s)` along the positive imaginary axis, indented around imaginary-axis poles,
//! the criterion's verdict (encirclements N, open-loop right-half-plane poles P, closed-loop
//! Z = N + P) and the image compressed for drawing (python-control 0.10.2's `nyquist_plot`).

use num_complex::Complex64;
use serde::Serialize;

use crate::error::{in_range, Error, Result};
use crate::lti::frequency_response::{check_frequencies, magnitude};
use crate::lti::zpk::ORIGIN_TOL;
use crate::lti::{StateSpace, SystemForms};

/// Default indentation radius (rad/s), python-control's `nyquist.indent_radius`.
pub const DEFAULT_INDENT_RADIUS: f64 = 1e-4;
/// Points on each indentation arc.
const ARC_POINTS: usize = 50;
/// Largest radius of the drawn curve, python-control's `nyquist.max_curve_magnitude` (0.10.2).
pub const MAX_CURVE_MAGNITUDE: f64 = 15.0;
/// Smallest radius of the drawn curve: the unit circle and −1 keep a margin of 2× around them.
pub const MIN_CURVE_MAGNITUDE: f64 = 2.0;
/// Fraction of the drawn radius over which large magnitudes are blended onto it,
/// python-control's `nyquist.blend_fraction`.
pub const BLEND_FRACTION: f64 = 0.15;

/// Nyquist's criterion for the loop `G` under unit negative feedback.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct NyquistCriterion {
    /// N: net clockwise encirclements of −1 ([`NyquistResponse::encirclements`]).
    pub encirclements: i64,
    /// P: open-loop poles with Re p > 0 (poles on the imaginary axis are indented to the right,
    /// so they count as stable here).
    pub open_loop_rhp_poles: usize,
    /// Z = N + P: closed-loop poles in the right half plane by the criterion (0: stable).
    pub closed_loop_rhp_poles: i64,
}

/// The contour sample whose image lies nearest to −1: `distance = min |1 + G(s)|`, the modulus
/// (stability) margin `1/‖S‖∞` read on the samples.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct ClosestApproach {
    /// Index of the sample in the contour (and in the drawn curve).
    pub index: usize,
    /// Im s of that sample (rad/s; the frequency ω on the imaginary axis).
    pub frequency: f64,
    /// |1 + G(s)| there.
    pub distance: f64,
}

/// The image drawn on a Nyquist plot whose large magnitudes are compressed, python-control
/// 0.10.2's `nyquist_plot` convention: a point with `|G| > b`, `b = (1 − BLEND_FRACTION)·M`,
/// keeps its phase and gets the magnitude `b + (M − b)(|G| − b)/(|G| + M − 2b)` (which tends to
/// M as |G| → ∞), and is drawn dashed, as is every point on an indentation arc.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct NyquistCurve {
    /// M: the radius the curve is compressed into. The core picks it so that the circle holds −1
    /// and every crossing of the negative real axis with a margin of 2× (the crossings decide
    /// the encirclements), within [[`MIN_CURVE_MAGNITUDE`], [`MAX_CURVE_MAGNITUDE`]].
    pub max_magnitude: f64,
    /// Re of the drawn point (equal to Re G where not compressed).
    pub re: Vec<f64>,
    /// Im of the drawn point.
    pub im: Vec<f64>,
    /// Whether the point is compressed or on an indentation arc (drawn dashed).
    pub compressed: Vec<bool>,
}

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
    /// The criterion's verdict N, P, Z.
    pub criterion: NyquistCriterion,
    /// The curve as drawn, with large magnitudes compressed.
    pub curve: NyquistCurve,
    /// Nearest approach to −1 (`None` for an empty contour).
    pub closest: Option<ClosestApproach>,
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
        encirclements(&self.re, &self.im)
    }
}

/// [`NyquistResponse::encirclements`] of the samples `re + j·im`. The steps of arg(1 + G), each
/// on its nearest branch, sum to the last angle less the first, less a whole turn for each step
/// whose principal angle jumps across the negative real axis (where `atan2` wraps from π to −π):
/// a step from below that axis to above it (or back) whose chord passes to the left of 0, where
/// the nearest branch of its angle is the other way round. So two angles and a sign test per
/// step give the count, not an arctangent per sample.
fn encirclements(re: &[f64], im: &[f64]) -> i64 {
    let count = re.len().min(im.len());
    if count < 2 {
        return 0;
    }
    // atan2's branch: a zero imaginary part of either sign is below the axis when negative.
    let below = |k: usize| im[k].is_sign_negative();
    let mut wraps = 0i64;
    for k in 1..count {
        let (x0, y0, x1, y1) = (1.0 + re[k - 1], im[k - 1], 1.0 + re[k], im[k]);
        let cross = x0 * y1 - y0 * x1;
        match (below(k - 1), below(k)) {
            (true, false) if cross < 0.0 => wraps += 1,
            (false, true) if cross > 0.0 => wraps -= 1,
            _ => {}
        }
    }
    let arg = |k: usize| im[k].atan2(1.0 + re[k]);
    let turn = arg(count - 1) - arg(0) - std::f64::consts::TAU * wraps as f64;
    (-turn / std::f64::consts::PI).round() as i64
}

/// |G| at the crossings of the negative real axis by the whole contour: between the samples
/// whose Im G changes sign (linear interpolation), at samples on it, and at the ends of the half
/// contour that lie on the imaginary axis (where it joins its mirror image on the real axis).
fn negative_real_crossings<'a>(
    s_re: &'a [f64],
    re: &'a [f64],
    im: &'a [f64],
) -> impl Iterator<Item = f64> + 'a {
    let ends = [0, re.len().saturating_sub(1)]
        .into_iter()
        .filter(|k| s_re.get(*k) == Some(&0.0))
        .map(|k| re[k]);
    let exact = re
        .iter()
        .zip(im)
        .filter(|(_, i)| **i == 0.0)
        .map(|(r, _)| *r)
        .chain(ends)
        .filter(|r| *r < 0.0)
        .map(f64::abs);
    let between = (1..re.len()).filter_map(move |k| {
        let (i0, i1) = (im[k - 1], im[k]);
        if i0 * i1 >= 0.0 || re[k - 1] + (re[k] - re[k - 1]) * i0 / (i0 - i1) >= 0.0 {
            return None;
        }
        // ln|G| interpolated linearly in the phase (taken in (0, 2π) around π): exact for
        // G ∝ e^{c·θ}, the local shape of a smooth curve, where a chord cuts the corner.
        let phase = |k: usize| im[k].atan2(re[k]).rem_euclid(std::f64::consts::TAU);
        let (a0, a1) = (phase(k - 1), phase(k));
        let (l0, l1) = (re[k - 1].hypot(i0).ln(), re[k].hypot(i1).ln());
        Some((l0 + (l1 - l0) * (std::f64::consts::PI - a0) / (a1 - a0)).exp())
    });
    exact.chain(between)
}

/// The sample nearest to −1 and its distance `|1 + G|` (the first of equals; `None` when no
/// distance is finite). The samples are compared by the squared distance (no `hypot` per
/// sample), unless one of them overflows or underflows there (|1 + G| beyond about 10^±154),
/// when they are compared by `hypot` itself.
fn closest_to_minus_one(re: &[f64], im: &[f64]) -> Option<(usize, f64)> {
    let distance = |k: usize| (1.0 + re[k]).hypot(im[k]);
    let squared = |k: usize| {
        let x = 1.0 + re[k];
        x * x + im[k] * im[k]
    };
    let in_range = (0..re.len()).all(|k| {
        let d = squared(k);
        d.is_normal() || d == 0.0 && 1.0 + re[k] == 0.0 && im[k] == 0.0
    });
    let index = if in_range {
        (0..re.len()).min_by(|a, b| squared(*a).total_cmp(&squared(*b)))
    } else {
        (0..re.len())
            .filter(|k| distance(*k).is_finite())
            .min_by(|a, b| distance(*a).total_cmp(&distance(*b)))
    }?;
    Some((index, distance(index)))
}

/// The compressed image of `G(s)` along the contour (see [`NyquistCurve`]).
fn compressed_curve(s_re: &[f64], re: &[f64], im: &[f64]) -> NyquistCurve {
    let reach = negative_real_crossings(s_re, re, im)
        .filter(|m| m.is_finite())
        .fold(1.0, f64::max);
    let m = (2.0 * reach).clamp(MIN_CURVE_MAGNITUDE, MAX_CURVE_MAGNITUDE);
    let b = (1.0 - BLEND_FRACTION) * m;
    let mut curve = NyquistCurve {
        max_magnitude: m,
        re: Vec::with_capacity(re.len()),
        im: Vec::with_capacity(re.len()),
        compressed: Vec::with_capacity(re.len()),
    };
    for ((x, y), sr) in re.iter().zip(im).zip(s_re) {
        let g = Complex64::new(*x, *y);
        let mag = magnitude(g);
        let drawn = if mag > b {
            g / mag * (b + (m - b) * (mag - b) / (mag + m - 2.0 * b))
        } else {
            g
        };
        curve.re.push(drawn.re);
        curve.im.push(drawn.im);
        curve.compressed.push(mag > b || *sr != 0.0);
    }
    curve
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
    nyquist_response_of(&SystemForms::new(sys)?, w, indent_radius)
}

/// [`nyquist_response`] of a system with its shared forms.
pub fn nyquist_response_of(
    forms: &SystemForms,
    w: &[f64],
    indent_radius: f64,
) -> Result<NyquistResponse> {
    check_frequencies(w)?;
    in_range("indent_radius", indent_radius, f64::MIN_POSITIVE, 1.0)?;
    let sys = forms.sys;
    let zpk = forms.zpk()?;
    let scale = zpk.scale();
    let r = indent_radius;
    let mut axis_poles: Vec<f64> = zpk
        .poles
        .iter()
        .filter(|p| p.re.abs() <= ORIGIN_TOL * scale && p.im >= -ORIGIN_TOL * scale)
        .map(|p| p.im.max(0.0))
        .collect();
    crate::total_order::sort_f64(&mut axis_poles);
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
    let eval = forms.evaluator()?;
    let mut re = Vec::with_capacity(contour.len());
    let mut im = Vec::with_capacity(contour.len());
    let rationals = eval.rationals(&contour);
    for (s, rational) in contour.iter().zip(rationals) {
        let rational = rational.ok_or_else(|| Error::Invalid {
            what: format!(
                "the Nyquist contour passes through a pole at s = {s}; use a different indent_radius"
            ),
        })?;
        // Without a dead time e^{−sT} is 1: no complex exponential per point.
        let g = if sys.delay == 0.0 {
            rational
        } else {
            rational * (-s * sys.delay).exp()
        };
        re.push(g.re);
        im.push(g.im);
    }
    let s_re: Vec<f64> = contour.iter().map(|s| s.re).collect();
    let n = encirclements(&re, &im);
    let closest = closest_to_minus_one(&re, &im).map(|(index, distance)| ClosestApproach {
        index,
        frequency: contour[index].im,
        distance,
    });
    let p = zpk
        .poles
        .iter()
        .filter(|p| p.re > ORIGIN_TOL * scale)
        .count();
    Ok(NyquistResponse {
        curve: compressed_curve(&s_re, &re, &im),
        s_im: contour.iter().map(|s| s.im).collect(),
        s_re,
        re,
        im,
        criterion: NyquistCriterion {
            encirclements: n,
            open_loop_rhp_poles: p,
            closed_loop_rhp_poles: n + p as i64,
        },
        closest,
    })
}
