//! Frequency response `G(jω)`: magnitude (absolute and dB), unwrapped phase with exact dead time.

use nalgebra::Hessenberg;
use num_complex::Complex64;
use serde::Serialize;

use crate::error::{all_finite, in_range, Error, Result};
use crate::lti::linalg::balance;
use crate::lti::{StateSpace, Zpk};

/// Most frequencies a caller may request.
pub const MAX_FREQUENCIES: usize = 1_000_000;
/// Number of automatic frequencies (python-control's `freqplot.number_of_samples`).
pub const AUTO_FREQUENCIES: usize = 1000;

/// Evaluates `G(jω) = (C·(jωI − A)⁻¹·B + D)·e^{−jωT}` in O(n²) per frequency: `A` is balanced and
/// reduced once to upper Hessenberg form `H = Qᵀ·A·Q`, then each frequency solves the Hessenberg
/// system `(jωI − H)·x = Qᵀ·B` by Gaussian elimination with adjacent-row pivoting
/// (Laub, "Efficient multivariable frequency response computations", IEEE TAC 26 (1981)).
#[derive(Debug, Clone)]
pub struct FrequencyEvaluator {
    /// Hessenberg form, row-major n×n.
    h: Vec<f64>,
    b: Vec<f64>,
    c: Vec<f64>,
    d: f64,
    delay: f64,
}

impl FrequencyEvaluator {
    /// Prepare the Hessenberg form of `sys`.
    pub fn new(sys: &StateSpace) -> Self {
        let n = sys.order();
        let (ab, scale) = balance(&sys.a);
        if n == 0 {
            return Self {
                h: Vec::new(),
                b: Vec::new(),
                c: Vec::new(),
                d: sys.d,
                delay: sys.delay,
            };
        }
        let (q, hm) = Hessenberg::new(ab).unpack();
        let h = (0..n * n).map(|k| hm[(k / n, k % n)]).collect();
        let bs: Vec<f64> = sys.b.iter().zip(&scale).map(|(x, s)| x / s).collect();
        let cs: Vec<f64> = sys.c.iter().zip(&scale).map(|(x, s)| x * s).collect();
        let b = (0..n)
            .map(|j| (0..n).map(|i| q[(i, j)] * bs[i]).sum())
            .collect();
        let c = (0..n)
            .map(|j| (0..n).map(|i| cs[i] * q[(i, j)]).sum())
            .collect();
        Self {
            h,
            b,
            c,
            d: sys.d,
            delay: sys.delay,
        }
    }

    /// The rational part `C·(sI − A)⁻¹·B + D` at a complex `s`; `None` where `sI − A` is singular
    /// (s is a pole).
    pub fn rational(&self, s: Complex64) -> Option<Complex64> {
        let n = self.b.len();
        let zero = Complex64::new(0.0, 0.0);
        // Row-major sI − H (only the Hessenberg band is read) and the right-hand side.
        let mut m: Vec<Complex64> = self.h.iter().map(|h| Complex64::new(-h, 0.0)).collect();
        for k in 0..n {
            m[k * n + k] += s;
        }
        let mut x: Vec<Complex64> = self.b.iter().map(|v| Complex64::new(*v, 0.0)).collect();
        for k in 0..n.saturating_sub(1) {
            let (upper, lower) = m.split_at_mut((k + 1) * n);
            let (rk, rk1) = (&mut upper[k * n..], &mut lower[..n]);
            if rk1[k].norm_sqr() > rk[k].norm_sqr() {
                rk[k..].swap_with_slice(&mut rk1[k..]);
                x.swap(k, k + 1);
            }
            if rk[k] == zero || rk1[k] == zero {
                continue;
            }
            let l = rk1[k] / rk[k];
            for (a, b) in rk1[k..].iter_mut().zip(&rk[k..]) {
                *a -= l * b;
            }
            let xk = x[k];
            x[k + 1] -= l * xk;
        }
        for k in (0..n).rev() {
            let row = &m[k * n..(k + 1) * n];
            let acc = x[k]
                - row[k + 1..]
                    .iter()
                    .zip(&x[k + 1..])
                    .map(|(a, b)| a * b)
                    .sum::<Complex64>();
            if row[k] == zero {
                return None;
            }
            x[k] = acc / row[k];
        }
        let g = self.c.iter().zip(&x).map(|(c, x)| x * c).sum::<Complex64>() + self.d;
        g.is_finite().then_some(g)
    }

    /// `G(jω)` including the dead time; `None` at a pole on the imaginary axis.
    pub fn at(&self, w: f64) -> Option<Complex64> {
        let r = self.rational(Complex64::new(0.0, w))?;
        Some(r * Complex64::from_polar(1.0, -w * self.delay))
    }
}

/// Bode and Nyquist data at the frequencies `w` (rad/s).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FrequencyResponse {
    /// Angular frequencies (rad/s), as given.
    pub w: Vec<f64>,
    /// |G(jω)| (ratio).
    pub mag: Vec<f64>,
    /// 20·log10|G(jω)| (dB).
    pub mag_db: Vec<f64>,
    /// Phase (degrees), unwrapped along `w`, including `−ω·T·180/π` of the dead time.
    pub phase_deg: Vec<f64>,
    /// Re G(jω).
    pub re: Vec<f64>,
    /// Im G(jω).
    pub im: Vec<f64>,
}

/// Frequency response at the ascending frequencies `w` (rad/s, > 0).
///
/// Phase: python-control's `bode_plot` convention. The phase at the first frequency lies in
/// (−360°, 0°] (so k = 1, 2, 3 integrators start near −90°·k, and a phase slightly above 0°
/// starts near −360°); each later step is unwrapped to the nearest branch (|Δφ| ≤ 180°, as
/// numpy's `unwrap`). The dead time then adds `−ω·T` exactly, unwrapped by construction.
/// Errors: empty, non-finite, non-positive or non-ascending `w`; a frequency on an
/// imaginary-axis pole or zero (the magnitude in dB would be infinite).
pub fn frequency_response(sys: &StateSpace, w: &[f64]) -> Result<FrequencyResponse> {
    check_frequencies(w)?;
    let eval = FrequencyEvaluator::new(sys);
    let mut g = Vec::with_capacity(w.len());
    for (i, wi) in w.iter().enumerate() {
        match eval.rational(Complex64::new(0.0, *wi)) {
            Some(v) if v.norm() > 0.0 => g.push(v),
            _ => {
                return Err(Error::Invalid {
                    what: format!(
                        "|G(jω)| is 0 or infinite at w[{i}] = {wi} rad/s (a pole or zero on \
                         the imaginary axis, or G ≡ 0): no Bode point there"
                    ),
                })
            }
        }
    }
    let mut phase_deg = Vec::with_capacity(w.len());
    let first = g[0].arg().to_degrees();
    let mut prev = if first > 0.0 { first - 360.0 } else { first };
    for gi in &g {
        let raw = gi.arg().to_degrees();
        let next = raw + 360.0 * ((prev - raw) / 360.0).round();
        phase_deg.push(next);
        prev = next;
    }
    for (p, wi) in phase_deg.iter_mut().zip(w) {
        *p -= (wi * sys.delay).to_degrees();
    }
    let mag: Vec<f64> = g.iter().map(|v| v.norm()).collect();
    let rot: Vec<Complex64> = g
        .iter()
        .zip(w)
        .map(|(v, wi)| v * Complex64::from_polar(1.0, -wi * sys.delay))
        .collect();
    Ok(FrequencyResponse {
        w: w.to_vec(),
        mag_db: mag.iter().map(|m| 20.0 * m.log10()).collect(),
        mag,
        phase_deg,
        re: rot.iter().map(|v| v.re).collect(),
        im: rot.iter().map(|v| v.im).collect(),
    })
}

/// `n` log-spaced frequencies (rad/s) from `w_min` to `w_max` inclusive.
pub fn log_frequencies(w_min: f64, w_max: f64, n: usize) -> Result<Vec<f64>> {
    in_range("w_min", w_min, f64::MIN_POSITIVE, f64::INFINITY)?;
    in_range("w_max", w_max, w_min, f64::INFINITY)?;
    in_range("n_w", n as f64, 2.0, MAX_FREQUENCIES as f64)?;
    let (l0, l1) = (w_min.log10(), w_max.log10());
    Ok((0..n)
        .map(|i| 10f64.powf(l0 + (l1 - l0) * i as f64 / (n - 1) as f64))
        .collect())
}

/// The decade range python-control's `_default_frequency_range` gives: one decade beyond the
/// smallest and largest pole/zero magnitude (roots within 10⁻⁸ of 0 ignored), exponents rounded
/// to integers; 0.1 … 10 rad/s without such roots. Returns `(w_min, w_max)` in rad/s.
pub fn auto_frequency_range(zpk: &Zpk) -> (f64, f64) {
    let logs: Vec<f64> = zpk
        .poles
        .iter()
        .chain(&zpk.zeros)
        .map(|p| p.norm())
        .filter(|m| *m > 1e-8)
        .map(f64::log10)
        .collect();
    let lo = logs.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = logs.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    if logs.is_empty() {
        (0.1, 10.0)
    } else {
        (
            10f64.powf((lo - 1.0).round()),
            10f64.powf((hi + 1.0).round()),
        )
    }
}

/// [`AUTO_FREQUENCIES`] log-spaced frequencies over [`auto_frequency_range`].
pub fn auto_frequencies(sys: &StateSpace) -> Result<Vec<f64>> {
    let (lo, hi) = auto_frequency_range(&sys.zpk()?);
    log_frequencies(lo, hi, AUTO_FREQUENCIES)
}

pub(crate) fn check_frequencies(w: &[f64]) -> Result<()> {
    if w.is_empty() {
        return Err(Error::Empty { field: "w".into() });
    }
    if w.len() > MAX_FREQUENCIES {
        return Err(Error::OutOfRange {
            field: "len(w)".into(),
            value: w.len() as f64,
            min: 1.0,
            max: MAX_FREQUENCIES as f64,
        });
    }
    all_finite("w", w)?;
    for (i, wi) in w.iter().enumerate() {
        in_range(&format!("w[{i}]"), *wi, f64::MIN_POSITIVE, f64::INFINITY)?;
        if i > 0 && *wi <= w[i - 1] {
            return Err(Error::Invalid {
                what: format!("w must be strictly ascending: w[{i}] = {wi} ≤ w[{}]", i - 1),
            });
        }
    }
    Ok(())
}
