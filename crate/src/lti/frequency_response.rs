//! Frequency response `G(jω)`: magnitude (absolute and dB), unwrapped phase with exact dead time.

#[cfg(feature = "lab")]
use std::cell::RefCell;

#[cfg(feature = "lab")]
use nalgebra::{gauss_step, gauss_step_swap};
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;
use serde::Serialize;

use crate::error::{all_finite, in_range, short, Error, Result};
use crate::lti::linalg::{balance_system, real_schur};
use crate::lti::{StateSpace, SystemForms, Zpk};

/// Most frequencies a caller may request.
pub const MAX_FREQUENCIES: usize = 1_000_000;
/// Highest frequency (rad/s) an analysis accepts: far beyond any physical system, and low enough
/// that `ω²`-sized intermediate terms (a contour around an integrator, a delay phase `ω·T`)
/// cannot overflow.
pub const MAX_FREQUENCY: f64 = 1e300;
/// Number of automatic frequencies (python-control's `freqplot.number_of_samples`).
pub const AUTO_FREQUENCIES: usize = 1000;

/// Evaluates `G(jω) = (C·(jωI − A)⁻¹·B + D)·e^{−jωT}` in O(n²/2) per frequency: `A` is balanced
/// and reduced once by an orthogonal similarity to real Schur form `T = Qᵀ·A·Q`
/// (quasi-triangular, 2×2 blocks for complex pairs), so each frequency is one back substitution
/// of `(jωI − T)·x = Qᵀ·B` — no elimination, half the work of Laub's Hessenberg method
/// ("Efficient multivariable frequency response computations", IEEE TAC 26 (1981)) with the
/// same backward stability (orthogonal reduction, Golub & Van Loan §7.6).
///
/// The orthogonal reduction is backward stable normwise, not componentwise: on the cascades of
/// sections a series connection builds (block triangular, strongly non-normal) it loses up to
/// 10⁻⁸ of |G| where an LU solve of `(jωI − A)·x = B` with the balanced `A` keeps 10⁻¹⁶. So
/// the plotted grids use the Schur form and every refined figure [`Self::precise`].
#[derive(Debug, Clone)]
pub struct FrequencyEvaluator {
    /// Real Schur form, row-major n×n.
    t: Vec<f64>,
    b: Vec<f64>,
    c: Vec<f64>,
    d: f64,
    delay: f64,
    /// The balanced realisation `(A, B, C)` (for [`Self::precise`]).
    balanced: (DMatrix<f64>, Vec<f64>, Vec<f64>),
    /// [`Self::precise`]'s matrices, reused from one frequency to the next.
    #[cfg(feature = "lab")]
    work: RefCell<PreciseWork>,
}

/// The scratch space of one exact evaluation: `jωI − A` and then its LU factors in place, the
/// row swaps of the partial pivoting, and the two right-hand sides. Allocated at the first
/// evaluation of an order, then refilled: a frame's ≈ 40 refinements allocate nothing.
#[cfg(feature = "lab")]
#[derive(Debug, Clone)]
struct PreciseWork {
    lu: DMatrix<Complex64>,
    swaps: Vec<(usize, usize)>,
    x: DVector<Complex64>,
    x2: DVector<Complex64>,
}

#[cfg(feature = "lab")]
impl PreciseWork {
    fn new() -> Self {
        Self {
            lu: DMatrix::zeros(0, 0),
            swaps: Vec::new(),
            x: DVector::zeros(0),
            x2: DVector::zeros(0),
        }
    }

    /// Factor `lu` in place with partial pivoting: nalgebra's `LU::new` step by step (its own
    /// pivot choice and elimination steps, so the same factors to the bit) without the
    /// matrix and permutation it allocates.
    fn factor(&mut self) {
        self.swaps.clear();
        let m = &mut self.lu;
        for i in 0..m.nrows().min(m.ncols()) {
            let piv = m.view_range(i.., i).icamax() + i;
            let diag = m[(piv, i)];
            if diag == Complex64::new(0.0, 0.0) {
                continue;
            }
            if piv != i {
                self.swaps.push((i, piv));
                m.columns_range_mut(..i).swap_rows(i, piv);
                gauss_step_swap(m, diag, i, piv);
            } else {
                gauss_step(m, diag, i);
            }
        }
    }

    /// Overwrite `b` with the solution of `LU·x = b` (nalgebra's `LU::solve_mut`); `false`
    /// when a pivot is zero.
    fn solve(
        lu: &DMatrix<Complex64>,
        swaps: &[(usize, usize)],
        b: &mut DVector<Complex64>,
    ) -> bool {
        for &(i, piv) in swaps {
            b.swap_rows(i, piv);
        }
        let _ = lu.solve_lower_triangular_with_diag_mut(b, Complex64::new(1.0, 0.0));
        lu.solve_upper_triangular_mut(b)
    }
}

impl FrequencyEvaluator {
    /// Prepare the Schur form of `sys`.
    pub fn new(sys: &StateSpace) -> Result<Self> {
        let n = sys.order();
        let mut eval = Self {
            t: Vec::new(),
            b: Vec::new(),
            c: Vec::new(),
            d: sys.d,
            delay: sys.delay,
            balanced: (DMatrix::zeros(0, 0), Vec::new(), Vec::new()),
            #[cfg(feature = "lab")]
            work: RefCell::new(PreciseWork::new()),
        };
        if n == 0 {
            return Ok(eval);
        }
        let (ab, bs, cs, _) = balance_system(&sys.a, &sys.b, &sys.c);
        eval.balanced = (
            ab.clone(),
            bs.iter().copied().collect(),
            cs.iter().copied().collect(),
        );
        let (q, t) = real_schur(&ab)?;
        eval.t = (0..n * n).map(|k| t[(k / n, k % n)]).collect();
        eval.b = (0..n)
            .map(|j| (0..n).map(|i| q[(i, j)] * bs[i]).sum())
            .collect();
        eval.c = (0..n)
            .map(|j| (0..n).map(|i| cs[i] * q[(i, j)]).sum())
            .collect();
        Ok(eval)
    }

    /// The rational part `C·(sI − A)⁻¹·B + D` at a complex `s`; `None` where `sI − A` is singular
    /// (s is a pole).
    pub fn rational(&self, s: Complex64) -> Option<Complex64> {
        self.rational_in(s, &mut Vec::new())
    }

    /// [`Self::rational`] with caller-provided scratch space (reused across frequencies so that
    /// a sweep allocates nothing per point). Back substitution from the last row: a 1×1 block
    /// gives `x_i = (b_i + Σ_{l>i} t_il·x_l)/(s − t_ii)`, a 2×2 block (nonzero subdiagonal, which
    /// nalgebra's Schur sets exactly to zero elsewhere) is solved by Cramer's rule.
    pub(crate) fn rational_in(&self, s: Complex64, x: &mut Vec<Complex64>) -> Option<Complex64> {
        crate::lti::linalg::with_order!(self.b.len(), |n| self.rational_of_order(n, s, x))
    }

    /// [`Self::rational`] at each of the points `s`, in order. With the `lab` feature the order
    /// is dispatched once for the sweep (see [`crate::lti::linalg::with_order`]) and the solve
    /// inlined into it; the first screen's module keeps its one copy of the solve
    /// ([`Self::rational_in`], called per point). The same values either way.
    pub(crate) fn rationals(&self, s: &[Complex64]) -> Vec<Option<Complex64>> {
        let mut x = Vec::new();
        #[cfg(feature = "lab")]
        return crate::lti::linalg::with_order!(self.b.len(), |n| {
            s.iter()
                .map(|s| self.rational_of_order(n, *s, &mut x))
                .collect()
        });
        #[cfg(not(feature = "lab"))]
        s.iter().map(|s| self.rational_in(*s, &mut x)).collect()
    }

    /// [`Self::rational_in`] for the order `n` (a constant where the caller specialises it).
    #[inline(always)]
    fn rational_of_order(
        &self,
        n: usize,
        s: Complex64,
        x: &mut Vec<Complex64>,
    ) -> Option<Complex64> {
        // Sized once for a sweep (a no-op after its first point), then overwritten.
        x.resize(n, Complex64::new(0.0, 0.0));
        let x = &mut x[..n];
        for (xi, bi) in x.iter_mut().zip(&self.b[..n]) {
            *xi = Complex64::new(*bi, 0.0);
        }
        self.solve_in(n, s, x)?;
        let g = dot(&self.c[..n], x) + self.d;
        g.is_finite().then_some(g)
    }

    /// Overwrite `x` with `(sI − T)⁻¹·x` (`n` states); `None` where `sI − T` is singular.
    #[inline(always)]
    fn solve_in(&self, n: usize, s: Complex64, x: &mut [Complex64]) -> Option<()> {
        let t = &self.t[..n * n];
        let zero = Complex64::new(0.0, 0.0);
        let tail = |i: usize, from: usize, x: &[Complex64]| -> Complex64 {
            dot(&t[i * n + from..(i + 1) * n], &x[from..])
        };
        let mut k = n;
        while k > 0 {
            let i = k - 1;
            if i > 0 && t[i * n + i - 1] != 0.0 {
                let j = i - 1;
                let rj = x[j] + tail(j, k, x);
                let ri = x[i] + tail(i, k, x);
                let (m00, m01) = (s - t[j * n + j], Complex64::new(-t[j * n + i], 0.0));
                let (m10, m11) = (Complex64::new(-t[i * n + j], 0.0), s - t[i * n + i]);
                let det = m00 * m11 - m01 * m10;
                if det == zero {
                    return None;
                }
                x[j] = divide(rj * m11 - m01 * ri, det);
                x[i] = divide(m00 * ri - m10 * rj, det);
                k -= 2;
            } else {
                let pivot = s - t[i * n + i];
                if pivot == zero {
                    return None;
                }
                x[i] = divide(x[i] + tail(i, k, x), pivot);
                k -= 1;
            }
        }
        Some(())
    }

    /// `(G(jω), dG/dω, size)` (dead time included) by an LU solve with the balanced `A`
    /// (see the type's docs), with `size = Σ|c_i·x_i| + |D|`, `x = (jωI − A)⁻¹·B`: the terms `G`
    /// is summed from. Rounding leaves ~n·ε of that size in `G`, so a `G` not far above it
    /// (deep in a roll-off whose leading terms cancel) has a phase made of rounding. `None` at
    /// a pole.
    pub fn precise(&self, w: f64) -> Option<(Complex64, Complex64, f64)> {
        let n = self.balanced.1.len();
        let e = self.delay_factor(w);
        let j = Complex64::new(0.0, 1.0);
        let (r, dr, size) = if n == 0 {
            (
                Complex64::new(self.d, 0.0),
                Complex64::new(0.0, 0.0),
                self.d.abs(),
            )
        } else {
            self.solved(Complex64::new(0.0, w))?
        };
        let (g, dg) = (r * e, j * (dr - self.delay * r) * e);
        (g.is_finite() && dg.is_finite()).then_some((g, dg, size))
    }

    /// `(C·x + D, −C·x₂, Σ|c_i·x_i| + |D|)` with `x = (sI − A)⁻¹·B` and `x₂ = (sI − A)⁻¹·x`
    /// (balanced `A`, `B`, `C`), by nalgebra's LU with partial pivoting; `None` where it is
    /// singular. With the `lab` feature in one workspace reused from call to call (nalgebra's
    /// own LU steps on it, the same bits); the first screen's module, built for size, allocates
    /// as nalgebra's `LU` does (+0.36 kB gzip otherwise).
    #[cfg(feature = "lab")]
    fn solved(&self, s: Complex64) -> Option<(Complex64, Complex64, f64)> {
        let (a, b, _) = &self.balanced;
        let n = b.len();
        // A fresh workspace only if this were ever re-entered (it is not: no callbacks).
        let mut shared = self.work.try_borrow_mut().ok();
        let mut fresh = PreciseWork::new();
        let work = shared.as_deref_mut().unwrap_or(&mut fresh);
        if work.lu.shape() != (n, n) {
            work.lu = DMatrix::zeros(n, n);
            work.x = DVector::zeros(n);
            work.x2 = DVector::zeros(n);
        }
        for k in 0..n {
            for i in 0..n {
                work.lu[(i, k)] = if i == k {
                    s - a[(i, k)]
                } else {
                    Complex64::new(-a[(i, k)], 0.0)
                };
            }
            work.x[k] = Complex64::new(b[k], 0.0);
        }
        work.factor();
        let PreciseWork { lu, swaps, x, x2 } = work;
        if !PreciseWork::solve(lu, swaps, x) {
            return None;
        }
        x2.copy_from(x);
        if !PreciseWork::solve(lu, swaps, x2) {
            return None;
        }
        Some(self.outputs(x, x2))
    }

    /// [`Self::solved`] without the workspace (the first screen's module).
    #[cfg(not(feature = "lab"))]
    fn solved(&self, s: Complex64) -> Option<(Complex64, Complex64, f64)> {
        let (a, b, _) = &self.balanced;
        let n = b.len();
        let m = DMatrix::from_fn(n, n, |i, k| {
            if i == k {
                s - a[(i, k)]
            } else {
                Complex64::new(-a[(i, k)], 0.0)
            }
        });
        let lu = m.lu();
        let rhs = DVector::from_iterator(n, b.iter().map(|v| Complex64::new(*v, 0.0)));
        let x = lu.solve(&rhs)?;
        let x2 = lu.solve(&x)?;
        Some(self.outputs(&x, &x2))
    }

    /// The outputs of [`Self::solved`] from its two solutions.
    fn outputs(
        &self,
        x: &DVector<Complex64>,
        x2: &DVector<Complex64>,
    ) -> (Complex64, Complex64, f64) {
        let c = &self.balanced.2;
        let dot = |v: &DVector<Complex64>| -> Complex64 {
            c.iter().zip(v.iter()).map(|(c, v)| v * c).sum()
        };
        let size = c
            .iter()
            .zip(x.iter())
            .map(|(c, x)| (x * c).norm())
            .sum::<f64>();
        (dot(x) + self.d, -dot(x2), size + self.d.abs())
    }

    /// `G(jω)` including the dead time; `None` at a pole on the imaginary axis.
    pub fn at(&self, w: f64) -> Option<Complex64> {
        self.at_in(w, &mut Vec::new())
    }

    /// [`Self::at`] with caller-provided scratch space (a scan allocates nothing per point).
    pub(crate) fn at_in(&self, w: f64, x: &mut Vec<Complex64>) -> Option<Complex64> {
        let r = self.rational_in(Complex64::new(0.0, w), x)?;
        Some(r * self.delay_factor(w))
    }

    /// `e^(−jωτ)`; without a dead time the constant it then equals, `(1, −0)` (no sine and
    /// cosine per frequency, the same bits).
    fn delay_factor(&self, w: f64) -> Complex64 {
        if self.delay == 0.0 {
            Complex64::new(1.0, -0.0)
        } else {
            Complex64::from_polar(1.0, -w * self.delay)
        }
    }
}

/// `Σ x_k·r_k` from 0, in order (the bits of the iterator sum `Σ (x·r)`): a plain loop, which
/// the first screen's size-optimised build keeps inline where the iterator's closures stay
/// calls (the innermost loop of every frequency response).
#[inline(always)]
fn dot(r: &[f64], x: &[Complex64]) -> Complex64 {
    let mut sum = Complex64::new(0.0, 0.0);
    for k in 0..r.len().min(x.len()) {
        sum += x[k] * r[k];
    }
    sum
}

/// `a / b` without forming `|b|²`, which overflows for |b| beyond 1e154 (a pole at −1e308
/// evaluated at 1e299 rad/s) and made a finite quotient 0: Smith's algorithm (R. L. Smith,
/// "Algorithm 116: Complex division", CACM 5(8), 1962).
fn divide(a: Complex64, b: Complex64) -> Complex64 {
    if b.re.abs() >= b.im.abs() {
        let r = b.im / b.re;
        let d = b.re + b.im * r;
        Complex64::new((a.re + a.im * r) / d, (a.im - a.re * r) / d)
    } else {
        let r = b.re / b.im;
        let d = b.re * r + b.im;
        Complex64::new((a.re * r + a.im) / d, (a.im * r - a.re) / d)
    }
}

/// Bode and Nyquist data at the frequencies `w` (rad/s); every series empty for `G ≡ 0`.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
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

impl FrequencyResponse {
    /// The response of `G ≡ 0`: no point (its magnitude is −∞ dB at every frequency).
    pub fn empty() -> Self {
        Self {
            w: Vec::new(),
            mag: Vec::new(),
            mag_db: Vec::new(),
            phase_deg: Vec::new(),
            re: Vec::new(),
            im: Vec::new(),
        }
    }
}

/// Frequency response at the ascending frequencies `w` (rad/s, > 0).
///
/// Phase: python-control's `bode_plot` convention. The phase at the first frequency lies in
/// (−360°, 0°] (so k = 1, 2, 3 integrators start near −90°·k, and a phase slightly above 0°
/// starts near −360°); each later step is unwrapped to the nearest branch (|Δφ| ≤ 180°, as
/// numpy's `unwrap`). The dead time then adds `−ω·T` exactly, unwrapped by construction.
/// Errors: empty, non-finite, non-positive or non-ascending `w`; a frequency on an
/// imaginary-axis pole or zero (the magnitude in dB would be infinite). A system that is 0 at
/// every frequency (`G ≡ 0`) has the empty response ([`FrequencyResponse::empty`]).
pub fn frequency_response(sys: &StateSpace, w: &[f64]) -> Result<FrequencyResponse> {
    check_frequencies(w)?;
    response_of(sys, &FrequencyEvaluator::new(sys)?, w)
}

/// [`frequency_response`] of a system with its shared forms.
pub fn frequency_response_of(forms: &SystemForms, w: &[f64]) -> Result<FrequencyResponse> {
    check_frequencies(w)?;
    response_of(forms.sys, forms.evaluator()?, w)
}

/// [`frequency_response`] with the evaluator of `sys`, at checked frequencies.
fn response_of(
    sys: &StateSpace,
    eval: &FrequencyEvaluator,
    w: &[f64],
) -> Result<FrequencyResponse> {
    let s: Vec<Complex64> = w.iter().map(|w| Complex64::new(0.0, *w)).collect();
    let g = eval.rationals(&s);
    if g.iter().all(|v| *v == Some(Complex64::new(0.0, 0.0))) {
        // G ≡ 0 (a zero gain, a set-point weight b = 0, a pilot past its stop): a valid
        // system whose magnitude is 0 (−∞ dB) everywhere, so its Bode plot has no point.
        return Ok(FrequencyResponse::empty());
    }
    let mut kept = Vec::with_capacity(w.len());
    // |G| once a point: `magnitude` is positive and finite exactly where `hypot` is (it is
    // `hypot` wherever |G|² is not a normal number).
    let mut mag = Vec::with_capacity(w.len());
    for (i, (wi, v)) in w.iter().zip(g).enumerate() {
        match v.map(|v| (v, magnitude(v))) {
            Some((v, m)) if m > 0.0 && m.is_finite() => {
                kept.push(v);
                mag.push(m);
            }
            _ => {
                return Err(Error::Invalid {
                    what: format!(
                        "|G(jω)| is 0 or infinite at w[{i}] = {} rad/s (a pole or zero on \
                         the imaginary axis): no Bode point there",
                        short(*wi)
                    ),
                })
            }
        }
    }
    let g = kept;
    let mut phase_deg = Vec::with_capacity(w.len());
    let first = g[0].arg().to_degrees();
    let mut prev = if first > 0.0 { first - 360.0 } else { first };
    for gi in &g {
        let raw = gi.arg().to_degrees();
        let turns = (prev - raw) / 360.0;
        // Within half a turn (every point of a smooth curve) the rounding is ±0 with the
        // sign of `turns`, as `round` gives it, without its call.
        let whole = if turns.abs() < 0.5 {
            0f64.copysign(turns)
        } else {
            turns.round()
        };
        let next = raw + 360.0 * whole;
        phase_deg.push(next);
        prev = next;
    }
    for (i, (p, wi)) in phase_deg.iter_mut().zip(w).enumerate() {
        let lag = (wi * sys.delay).to_degrees();
        if !lag.is_finite() {
            return Err(Error::Invalid {
                what: format!(
                    "delay = {} s: its phase lag ω·delay at w[{i}] = {} rad/s overflows \
                     (keep delay × frequency below about 1e306: a shorter delay or lower \
                     frequencies)",
                    short(sys.delay),
                    short(*wi)
                ),
            });
        }
        *p -= lag;
    }
    let rot: Vec<Complex64> = if sys.delay == 0.0 {
        g
    } else {
        g.iter()
            .zip(w)
            .map(|(v, wi)| v * Complex64::from_polar(1.0, -wi * sys.delay))
            .collect()
    };
    Ok(FrequencyResponse {
        w: w.to_vec(),
        mag_db: mag.iter().map(|m| 20.0 * m.log10()).collect(),
        mag,
        phase_deg,
        re: rot.iter().map(|v| v.re).collect(),
        im: rot.iter().map(|v| v.im).collect(),
    })
}

/// `|v|` from `|v|²` (cheaper than `hypot`), unless that under- or overflows (|v| beyond about
/// 10^±154) or is 0, when by `hypot`.
pub(crate) fn magnitude(v: Complex64) -> f64 {
    let squared = v.norm_sqr();
    if squared.is_normal() {
        squared.sqrt()
    } else {
        v.norm()
    }
}

/// `n` log-spaced frequencies (rad/s) from `w_min` to `w_max` inclusive.
pub fn log_frequencies(w_min: f64, w_max: f64, n: usize) -> Result<Vec<f64>> {
    in_range("w_min", w_min, f64::MIN_POSITIVE, MAX_FREQUENCY)?;
    in_range("w_max", w_max, w_min, MAX_FREQUENCY)?;
    if w_max == w_min {
        return Err(Error::Invalid {
            what: format!("w_max = {} must be greater than w_min", short(w_max)),
        });
    }
    in_range("n_w", n as f64, 2.0, MAX_FREQUENCIES as f64)?;
    Ok(log_grid(w_min, w_max, n))
}

/// `n ≥ 2` log-spaced values from `lo` to `hi` (both > 0); the end points are `lo` and `hi`
/// exactly (`10^log10(x)` may differ from `x` in the last bit, which would put a grid that spans
/// a parameter's whole range just outside it). The inner points are `e^{ln lo + i·Δ}`, within a
/// few units in the last place of `10^{log10 lo + i·Δ/ln 10}`: one exponential per point, where
/// a power costs about three in WebAssembly (the frame's two grids of 500 points).
pub fn log_grid(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    let (l0, l1) = (lo.ln(), hi.ln());
    let step = (l1 - l0) / n.saturating_sub(1).max(1) as f64;
    (0..n)
        .map(|i| match i {
            0 => lo,
            _ if i == n - 1 => hi,
            _ => (l0 + step * i as f64).exp(),
        })
        .collect()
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
        // Clamped to the accepted band for roots near the ends of the floating-point range.
        let top = MAX_FREQUENCY.log10();
        (
            10f64.powf((lo - 1.0).round().min(top - 1.0)),
            10f64.powf((hi + 1.0).round().min(top)),
        )
    }
}

/// [`AUTO_FREQUENCIES`] log-spaced frequencies over [`auto_frequency_range`].
pub fn auto_frequencies(sys: &StateSpace) -> Result<Vec<f64>> {
    let (lo, hi) = auto_frequency_range(&sys.zpk()?);
    log_frequencies(lo, hi, AUTO_FREQUENCIES)
}

/// Refuse frequencies `w` (rad/s) that are empty, too many, not finite, not in
/// `(0, MAX_FREQUENCY]` or not strictly ascending; the error names the first bad one.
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
    // One pass for a good grid (positive, strictly ascending, at most MAX_FREQUENCY, so
    // finite); only a refused one goes through the checks below, which name its first fault.
    let mut prev = 0.0;
    if w.iter().all(|&wi| {
        let good = wi > prev && wi <= MAX_FREQUENCY;
        prev = wi;
        good
    }) {
        return Ok(());
    }
    all_finite("w", w)?;
    for (i, wi) in w.iter().enumerate() {
        // The field's name is formatted only for a refusal (not per frequency of every frame).
        if !(*wi > 0.0 && *wi <= MAX_FREQUENCY) {
            let field = format!("w[{i}]");
            if *wi <= 0.0 {
                in_range(&field, *wi, f64::MIN_POSITIVE, MAX_FREQUENCY)?;
            }
            in_range(&field, *wi, 0.0, MAX_FREQUENCY)?;
        }
        if i > 0 && *wi <= w[i - 1] {
            return Err(Error::Invalid {
                what: format!(
                    "w must be strictly ascending: w[{i}] = {} ≤ w[{}]",
                    short(*wi),
                    i - 1
                ),
            });
        }
    }
    Ok(())
}
