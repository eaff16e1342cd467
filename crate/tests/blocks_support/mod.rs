//! Helpers shared by the block and model tests: an independent frequency response of a
//! state-space model and JSON block construction.
#![allow(dead_code)]

use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;
use servodyn::blocks::{Block, BlockKind, Node};
use servodyn::lti::StateSpace;

/// `G(jω) = (C (jωI − A)⁻¹ B + D)·e^{−jωT}` by a dense complex LU solve.
pub fn ss_response(g: &StateSpace, w: f64) -> Complex64 {
    let n = g.order();
    let jw = Complex64::new(0.0, w);
    let mut m = DMatrix::<Complex64>::from_fn(n, n, |i, j| Complex64::from(-g.a[(i, j)]));
    for i in 0..n {
        m[(i, i)] += jw;
    }
    let b = DVector::<Complex64>::from_fn(n, |i, _| Complex64::from(g.b[i]));
    let x = if n == 0 {
        b
    } else {
        m.lu().solve(&b).expect("jω is not an eigenvalue")
    };
    let y: Complex64 = (0..n).map(|i| g.c[i] * x[i]).sum();
    (y + g.d) * (-jw * g.delay).exp()
}

/// A block node from a kind and `(key, value)` pairs.
pub fn block(kind: BlockKind, params: &[(&str, f64)]) -> Node {
    Node::Block(Block {
        kind,
        params: params.iter().map(|(k, v)| (k.to_string(), *v)).collect(),
    })
}

/// Relative distance `|a − b| / |b|` (absolute when b = 0).
pub fn rel(a: Complex64, b: Complex64) -> f64 {
    (a - b).norm() / b.norm().max(f64::MIN_POSITIVE)
}
