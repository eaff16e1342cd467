//! Dense linear-algebra helpers shared by the LTI analyses: balancing and eigenvalues.

use nalgebra::{DMatrix, DVector, Dyn, RowDVector, Schur};
use num_complex::Complex64;

use crate::error::{Error, Result};

/// Diagonal similarity `A' = D⁻¹·A·D` with `D = diag(scale)`, powers of two only (exact in
/// floating point), that makes each row and column of `A` have comparable 1-norms.
///
/// Parlett & Reinsch, "Balancing a matrix for calculation of eigenvalues and eigenvectors",
/// Numer. Math. 13 (1969) 293–304; the scaling loop of LAPACK `dgebal` without permutations.
/// Balancing matters for stiff drive models (eigenvalues from 0 to ~10⁴ rad/s): it keeps the
/// rounding errors of the eigenvalue and zero computations relative to each eigenvalue's scale.
pub fn balance(a: &DMatrix<f64>) -> (DMatrix<f64>, Vec<f64>) {
    balance_leading(a.clone(), a.nrows())
}

/// Balance a SISO system: the same diagonal state scaling applied to the system matrix
/// `[[A, B], [C, 0]]`, so that `B` and `C` are balanced against `A` as well (the idea of
/// SLICOT's `TB01ID`). Returns `(D⁻¹AD, D⁻¹B, CD, diag D)`.
pub fn balance_system(
    a: &DMatrix<f64>,
    b: &DVector<f64>,
    c: &RowDVector<f64>,
) -> (DMatrix<f64>, DVector<f64>, RowDVector<f64>, Vec<f64>) {
    let n = a.nrows();
    let mut m = DMatrix::zeros(n + 1, n + 1);
    m.view_mut((0, 0), (n, n)).copy_from(a);
    m.view_mut((0, n), (n, 1)).copy_from(b);
    m.view_mut((n, 0), (1, n)).copy_from(c);
    let (m, scale) = balance_leading(m, n);
    (
        m.view((0, 0), (n, n)).into_owned(),
        m.view((0, n), (n, 1)).column(0).into_owned(),
        m.row(n).columns(0, n).into_owned(),
        scale,
    )
}

/// `Σ a_k·b_k` in order from −0 (the bits of the iterator sum `a.iter().zip(b).map(…).sum()`),
/// as a plain loop: the first screen's size-optimised build keeps an iterator's closures as
/// calls, and these sums are the innermost loops of every time response.
pub(crate) fn dot(a: &[f64], b: &[f64]) -> f64 {
    let mut sum = -0.0;
    for k in 0..a.len().min(b.len()) {
        sum += a[k] * b[k];
    }
    sum
}

/// `$body` (a closure of the order `n`) called with `n` a constant for the orders 1 to 8, and
/// with `n` itself above: the small fixed-size loops inside are then specialised for each order
/// (unrolled, bounds known), where a loop over a variable length spends more on its own control
/// than on the few products of a drive model's order 3 to 6. The body must be marked
/// `#[inline(always)]` where it is a function. Only where the `lab` feature is on (native
/// builds and the full WebAssembly module): the first screen's module, built for size, keeps
/// one copy of each loop (+3.3 kB gzip with nine). The same operations in the same order
/// either way, so the same bits (the bench page checks both modules' frames number for number).
#[cfg(feature = "lab")]
macro_rules! with_order {
    ($n:expr, |$m:ident| $body:expr) => {
        $crate::lti::linalg::with_order!(@orders $n, $m, $body, 1 2 3 4 5 6 7 8)
    };
    (@orders $n:expr, $m:ident, $body:expr, $($k:literal)*) => {
        match $n {
            $($k => {
                let $m = $k;
                $body
            })*
            $m => $body,
        }
    };
}
/// `with_order` without the copies (see the definition above).
#[cfg(not(feature = "lab"))]
macro_rules! with_order {
    ($n:expr, |$m:ident| $body:expr) => {{
        #[allow(clippy::redundant_locals)] // the order is often passed as `n` itself
        let $m = $n;
        $body
    }};
}
pub(crate) use with_order;

/// Above this 1-norm bound [`expm`] scales the matrix down itself (a power of two, exact).
/// nalgebra's `exp` (Higham 2005, scaling and squaring with Padé approximants) chooses its
/// scaling from ‖M^k‖^{1/k} for k up to 10, estimated from powers of the *unscaled* matrix,
/// which overflow for ‖M‖ beyond about 1e30: a stable pole at −1e100 rad/s over a 0.25 s step
/// (`den = [1e-100, 1]`, `t_end = 1`) gave ∞/NaN and was reported as an unstable overflow.
/// Below the bound nalgebra's result is used unchanged.
const EXPM_PRESCALE_NORM: f64 = 18_446_744_073_709_551_616.0; // 2^64

/// The matrix exponential `e^M`, for any finite `M`: nalgebra's `exp`, after scaling `M` by
/// 2^−k so that its 1-norm bound is at most [`EXPM_PRESCALE_NORM`], squared k times again
/// (the same squaring Higham's method ends with; a stable fast mode squares towards 0, an
/// unstable one overflows, as its response does).
pub fn expm(m: &DMatrix<f64>) -> DMatrix<f64> {
    let bound = m
        .column_iter()
        .map(|c| c.iter().map(|x| x.abs()).sum::<f64>())
        .fold(0.0, f64::max);
    if bound <= EXPM_PRESCALE_NORM || !bound.is_finite() {
        return m.clone().exp();
    }
    let k = (bound / EXPM_PRESCALE_NORM).log2().ceil() as i32;
    let mut e = (m * 2f64.powi(-k)).exp();
    for _ in 0..k {
        e = &e * &e;
    }
    e
}

/// Parlett–Reinsch on the leading `scaled` indices of `m` (the others keep scale 1).
fn balance_leading(mut m: DMatrix<f64>, scaled: usize) -> (DMatrix<f64>, Vec<f64>) {
    let n = m.nrows();
    let mut scale = vec![1.0; scaled];
    let mut converged = false;
    // 2^10 passes is far beyond what Parlett–Reinsch needs; the cap only guards termination.
    let mut passes = 0;
    while !converged && passes < 1024 {
        converged = true;
        passes += 1;
        for i in 0..scaled {
            let mut c = 0.0;
            let mut r = 0.0;
            for j in 0..n {
                if j != i {
                    c += m[(j, i)].abs();
                    r += m[(i, j)].abs();
                }
            }
            // A zero sum leaves nothing to balance; an overflowed one (entries near f64::MAX)
            // cannot be compared, and halving infinity never ends, so such a row is left as is.
            if c == 0.0 || r == 0.0 || !(c + r).is_finite() {
                continue;
            }
            let s = c + r;
            let mut f = 1.0;
            let (mut cc, mut rr) = (c, r);
            while cc < rr / 2.0 {
                cc *= 2.0;
                rr /= 2.0;
                f *= 2.0;
            }
            while cc >= rr * 2.0 {
                cc /= 2.0;
                rr *= 2.0;
                f /= 2.0;
            }
            if cc + rr < 0.95 * s {
                converged = false;
                scale[i] *= f;
                // The diagonal is invariant under the similarity; dividing it first and then
                // multiplying overflowed for entries near f64::MAX (a pole at −1e308 became
                // −∞, then NaN in the Schur form: `den = [1e-308, 1]`).
                for j in (0..n).filter(|&j| j != i) {
                    m[(i, j)] /= f;
                    m[(j, i)] *= f;
                }
            }
        }
    }
    (m, scale)
}

/// Eigenvalues of a real square matrix, sorted by real then imaginary part.
///
/// 1. Exactly isolated eigenvalues are deflated first (the permutation step of LAPACK `dgebal`):
///    a row or column whose off-diagonal entries are all zero holds an eigenvalue on its diagonal
///    and is removed. This solves integrator chains (`1/s³`, companion matrices with trailing zero
///    coefficients) exactly, where QR iterations stall on a nilpotent block.
/// 2. The rest is balanced ([`balance`]), scaled by a power of two so that its largest entry is
///    about 1 (exact; avoids overflow inside the iteration for coefficients near `f64::MAX`) and
///    reduced to real Schur form (nalgebra, Francis double-shift QR).
/// 3. nalgebra's QR has no exceptional shifts and can cycle on highly repeated roots such as
///    (s² + 1)⁵; then the eigenvalues of `A + σI` are computed instead, for a few shifts σ of the
///    order of ‖A‖ (a shift changes the QR iteration but not the eigenvectors; the rounding it
///    adds is of order ε·‖A‖, the backward error of the Schur form itself).
///
/// A matrix with a non-finite entry, or eigenvalues that overflow when scaled back, is refused.
pub fn eigenvalues(a: &DMatrix<f64>) -> Result<Vec<Complex64>> {
    let n = a.nrows();
    if let Some(x) = a.iter().find(|x| !x.is_finite()) {
        return Err(Error::Invalid {
            what: format!(
                "the {n}×{n} system matrix has an entry {x} (its coefficients span more than the \
                 range of floating-point numbers): rescale the system"
            ),
        });
    }
    let (mut eig, rest) = deflate_isolated(a);
    if rest.nrows() > 0 {
        eig.extend(schur_eigenvalues(&rest)?);
    }
    if eig.iter().any(|z| !z.re.is_finite() || !z.im.is_finite()) {
        return Err(Error::Invalid {
            what: format!(
                "the eigenvalues of the {n}×{n} system matrix overflow the range of \
                 floating-point numbers: rescale the system"
            ),
        });
    }
    // An exact zero eigenvalue may come out as −0.0; print it as 0.
    for z in &mut eig {
        *z += Complex64::new(0.0, 0.0);
    }
    sort_complex(&mut eig);
    Ok(eig)
}

/// Shifts tried, as multiples of the largest entry, when the QR iteration does not converge.
const FALLBACK_SHIFTS: [f64; 4] = [0.375, -0.625, 1.25, -2.5];

/// A real Schur decomposition of `unit·(A/unit + σI)`: `a = unit·(Q·T·Qᵀ − σ·I)`.
struct ShiftedSchur {
    schur: Schur<f64, Dyn>,
    sigma: f64,
    unit: f64,
}

/// Real Schur form (nalgebra, Francis double-shift QR) of `a` scaled by a power of two `unit`
/// to a largest entry near 1 (exact, and no overflow inside the iteration), retried on
/// `a/unit + σI` for the [`FALLBACK_SHIFTS`] when the iteration does not converge.
fn shifted_schur(a: &DMatrix<f64>) -> Result<ShiftedSchur> {
    let n = a.nrows();
    let amax = a.amax();
    let unit = if amax > 0.0 {
        2f64.powi(amax.log2().round() as i32)
    } else {
        1.0
    };
    let scaled = a / unit;
    std::iter::once(0.0)
        .chain(FALLBACK_SHIFTS.iter().map(|f| f * scaled.amax()))
        .find_map(|sigma| {
            let shifted = &scaled + DMatrix::identity(n, n) * sigma;
            Schur::try_new(shifted, f64::EPSILON, 1000 * n).map(|schur| ShiftedSchur {
                schur,
                sigma,
                unit,
            })
        })
        .ok_or_else(|| Error::NoConvergence {
            what: format!("the eigenvalue iteration (Schur decomposition) of a {n}×{n} matrix"),
        })
}

/// Real Schur form `A = Q·T·Qᵀ` (Q orthogonal, T quasi-upper-triangular with 2×2 blocks for
/// complex pairs), robust as [`eigenvalues`] is: scaled, and shifted when QR cycles.
pub fn real_schur(a: &DMatrix<f64>) -> Result<(DMatrix<f64>, DMatrix<f64>)> {
    let ShiftedSchur { schur, sigma, unit } = shifted_schur(a)?;
    let (q, mut t) = schur.unpack();
    for i in 0..t.nrows() {
        t[(i, i)] -= sigma;
    }
    Ok((q, t * unit))
}

/// Eigenvalues of the balanced matrix through [`shifted_schur`].
fn schur_eigenvalues(a: &DMatrix<f64>) -> Result<Vec<Complex64>> {
    let (balanced, _) = balance(a);
    let ShiftedSchur { schur, sigma, unit } = shifted_schur(&balanced)?;
    Ok(schur
        .complex_eigenvalues()
        .iter()
        .map(|z| (z - sigma) * unit)
        .collect())
}

/// Split off the eigenvalues that a symmetric permutation isolates exactly: repeatedly, a row
/// (or column) whose off-diagonal entries are zero within the remaining indices gives its
/// diagonal entry as an eigenvalue and is removed. Returns those eigenvalues and the remaining
/// principal submatrix (whose eigenvalues are the others).
fn deflate_isolated(a: &DMatrix<f64>) -> (Vec<Complex64>, DMatrix<f64>) {
    let mut keep: Vec<usize> = (0..a.nrows()).collect();
    let mut isolated = Vec::new();
    loop {
        let zero_off = |i: usize, row: bool| {
            keep.iter()
                .all(|&j| j == i || (if row { a[(i, j)] } else { a[(j, i)] }) == 0.0)
        };
        let Some(pos) = keep
            .iter()
            .position(|&i| zero_off(i, true) || zero_off(i, false))
        else {
            break;
        };
        let i = keep.remove(pos);
        isolated.push(Complex64::new(a[(i, i)], 0.0));
    }
    let rest = DMatrix::from_fn(keep.len(), keep.len(), |i, j| a[(keep[i], keep[j])]);
    (isolated, rest)
}

/// Sort complex numbers by real part, then imaginary part (the fixtures' order).
pub use crate::total_order::sort_complex;
