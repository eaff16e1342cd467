//! Exact discretisation of `ẋ = A x + B u` over one time step by the matrix exponential.

use nalgebra::DMatrix;

/// The exact one-step map over a step `h` (s) for an input that is constant (`gamma0`) plus a
/// constant slope (`gamma1`) over the step:
/// `x(t+h) = Φ·x(t) + Γ₀·u(t) + Γ₁·u̇`. Zero-order hold uses `u̇ = 0`, first-order hold
/// (linear interpolation between samples) uses `u̇ = (u_{k+1} − u_k)/h`.
///
/// All three blocks come from one exponential of the augmented generator
/// `exp([[A, B, 0], [0, 0, 1], [0, 0, 0]]·h) = [[Φ, Γ₀, Γ₁], [0, 1, h], [0, 0, 1]]`
/// (Van Loan, "Computing integrals involving the matrix exponential", IEEE TAC 23 (1978));
/// nalgebra's `exp` uses scaling and squaring with Padé approximants (Higham 2005).
/// Matrices are stored row-major in flat vectors for a tight time-stepping loop.
#[derive(Debug, Clone)]
pub struct StepMap {
    /// Number of states.
    pub n: usize,
    /// Φ = e^{A·h}, row-major n×n.
    pub phi: Vec<f64>,
    /// Γ₀ = ∫₀ʰ e^{A·τ} dτ · B.
    pub gamma0: Vec<f64>,
    /// Γ₁ = ∫₀ʰ e^{A·τ}·(h − τ) dτ · B, the response to a unit input slope.
    pub gamma1: Vec<f64>,
}

impl StepMap {
    /// Discretise `(A, B)` over the step `h` (s, ≥ 0).
    pub fn new(a: &DMatrix<f64>, b: &[f64], h: f64) -> Self {
        let n = a.nrows();
        let mut m = DMatrix::zeros(n + 2, n + 2);
        m.view_mut((0, 0), (n, n)).copy_from(&(a * h));
        for i in 0..n {
            m[(i, n)] = b[i] * h;
        }
        m[(n, n + 1)] = h;
        let e = m.exp();
        let phi = (0..n * n).map(|k| e[(k / n, k % n)]).collect();
        let gamma0 = (0..n).map(|i| e[(i, n)]).collect();
        let gamma1 = (0..n).map(|i| e[(i, n + 1)]).collect();
        Self {
            n,
            phi,
            gamma0,
            gamma1,
        }
    }

    /// `out = Φ·x + Γ₀·u + Γ₁·slope`.
    pub fn apply(&self, x: &[f64], u: f64, slope: f64, out: &mut [f64]) {
        let n = self.n;
        for (i, o) in out.iter_mut().enumerate().take(n) {
            let row = &self.phi[i * n..(i + 1) * n];
            let acc: f64 = row.iter().zip(x).map(|(p, xj)| p * xj).sum();
            *o = acc + self.gamma0[i] * u + self.gamma1[i] * slope;
        }
    }
}
