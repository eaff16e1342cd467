//! Dense linear-algebra helpers shared by the LTI analyses: balancing and eigenvalues.

use nalgebra::{DMatrix, DVector, RowDVector, Schur};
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
            if c == 0.0 || r == 0.0 {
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
                for j in 0..n {
                    m[(i, j)] /= f;
                    m[(j, i)] *= f;
                }
            }
        }
    }
    (m, scale)
}

/// Eigenvalues of a real square matrix (balanced first), sorted by real then imaginary part.
/// Uses nalgebra's real Schur decomposition (Francis double-shift QR).
pub fn eigenvalues(a: &DMatrix<f64>) -> Result<Vec<Complex64>> {
    let n = a.nrows();
    if n == 0 {
        return Ok(Vec::new());
    }
    let (balanced, _) = balance(a);
    let schur = Schur::try_new(balanced, f64::EPSILON, 1000 * n).ok_or(Error::NoConvergence {
        what: format!("the eigenvalue iteration (Schur decomposition) of a {n}×{n} matrix"),
    })?;
    let mut eig: Vec<Complex64> = schur.complex_eigenvalues().iter().copied().collect();
    sort_complex(&mut eig);
    Ok(eig)
}

/// Sort complex numbers by real part, then imaginary part (the fixtures' order).
pub fn sort_complex(values: &mut [Complex64]) {
    values.sort_by(|x, y| x.re.total_cmp(&y.re).then(x.im.total_cmp(&y.im)));
}
