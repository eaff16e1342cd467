//! Zero-pole-gain form, DC gain and the cancellation of common pole/zero pairs.

use num_complex::Complex64;

use crate::error::{in_range, Result};
use crate::lti::{Polynomial, TransferFunction};

/// A pole or zero counts as lying at the origin when `|p| ≤ ORIGIN_TOL·max(1, ρ)`, with ρ the
/// largest pole or zero magnitude. A simple root at the origin comes out at ~`ε·ρ`, a double one
/// (s²·G, double integrators) at ~`√ε·ρ ≈ 1.5e-8·ρ`; 1e-6 covers both, and a genuine pole below
/// 10⁻⁶·ρ acts as an integrator over any horizon the core would choose.
pub const ORIGIN_TOL: f64 = 1e-6;

/// `G(s) = gain·∏(s − zᵢ)/∏(s − pᵢ)·e^{−s·delay}`; roots sorted by real then imaginary part.
#[derive(Debug, Clone, PartialEq)]
pub struct Zpk {
    /// Finite transmission zeros.
    pub zeros: Vec<Complex64>,
    /// Poles.
    pub poles: Vec<Complex64>,
    /// High-frequency gain: `G(s)·s^{n−m} → gain` as `s → ∞` (the ratio of leading coefficients).
    pub gain: f64,
    /// Dead time in seconds.
    pub delay: f64,
}

/// Zero-frequency gain `G(0)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum DcGain {
    /// A finite value.
    Finite(f64),
    /// Infinite: at least one more pole than zeros at the origin (an integrating system).
    Infinite,
}

impl DcGain {
    /// The finite value, `None` when infinite.
    pub fn value(self) -> Option<f64> {
        match self {
            DcGain::Finite(g) => Some(g),
            DcGain::Infinite => None,
        }
    }
}

/// Low-frequency asymptote `G(s) ≈ k0·s^{−integrators}` as `s → 0`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LowFrequency {
    /// Net number of poles at the origin (poles minus zeros there); negative for differentiators.
    pub integrators: i32,
    /// The real coefficient `k0`.
    pub k0: f64,
}

impl Zpk {
    /// Magnitude scale of the dynamics: the largest pole or zero magnitude, at least 1.
    pub fn scale(&self) -> f64 {
        self.poles
            .iter()
            .chain(&self.zeros)
            .map(|p| p.norm())
            .fold(1.0, f64::max)
    }

    /// Low-frequency asymptote: roots within the origin tolerance count as integrators
    /// (poles) or differentiators (zeros); `k0 = gain·∏(−zᵢ)/∏(−pᵢ)` over the others.
    pub fn low_frequency(&self) -> LowFrequency {
        let tol = ORIGIN_TOL * self.scale();
        let mut k0 = Complex64::new(self.gain, 0.0);
        let mut integrators = 0;
        for z in &self.zeros {
            if z.norm() <= tol {
                integrators -= 1;
            } else {
                k0 *= -z;
            }
        }
        for p in &self.poles {
            if p.norm() <= tol {
                integrators += 1;
            } else {
                k0 /= -p;
            }
        }
        LowFrequency {
            integrators,
            k0: k0.re,
        }
    }

    /// DC gain `G(0)`: infinite when the poles at the origin outnumber the zeros there.
    pub fn dc_gain(&self) -> DcGain {
        if self.gain == 0.0 {
            return DcGain::Finite(0.0); // G ≡ 0, whatever its poles
        }
        let lf = self.low_frequency();
        match lf.integrators {
            i if i > 0 => DcGain::Infinite,
            0 => DcGain::Finite(lf.k0),
            _ => DcGain::Finite(0.0),
        }
    }

    /// Cancel common pole/zero pairs: a zero `z` and a pole `p` cancel when
    /// `|z − p| ≤ tol·max(1, |p|)` (relative above 1 rad/s, absolute below). Each zero cancels
    /// at most one pole, nearest first. `tol` must lie in [0, 1].
    pub fn cancel_common(&self, tol: f64) -> Result<Zpk> {
        in_range("tol", tol, 0.0, 1.0)?;
        let mut poles = self.poles.clone();
        let mut zeros = Vec::with_capacity(self.zeros.len());
        for z in &self.zeros {
            let nearest = poles
                .iter()
                .enumerate()
                .map(|(i, p)| (i, (z - p).norm() / p.norm().max(1.0)))
                .min_by(|x, y| x.1.total_cmp(&y.1));
            match nearest {
                Some((i, dist)) if dist <= tol => {
                    poles.remove(i);
                }
                _ => zeros.push(*z),
            }
        }
        Ok(Zpk {
            zeros,
            poles,
            gain: self.gain,
            delay: self.delay,
        })
    }

    /// The transfer function `gain·∏(s − zᵢ) / ∏(s − pᵢ)` with the same dead time.
    pub fn to_transfer_function(&self) -> Result<TransferFunction> {
        let num = Polynomial::from_roots(&self.zeros).scaled(self.gain);
        let den = Polynomial::from_roots(&self.poles);
        TransferFunction::new(num.coeffs(), den.coeffs(), self.delay)
    }
}
