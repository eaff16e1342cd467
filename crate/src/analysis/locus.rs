//! Root loci: the poles of a design traced continuously against the loop gain or any other
//! parameter, each branch matched between steps and refined where branches move fast or meet.

use num_complex::Complex64;
use serde::Serialize;

use crate::analysis::assignment::assign;
use crate::analysis::{no_count, Counter};
use crate::error::{in_range_with, Error, Result};
use crate::lti::linalg::eigenvalues;
use crate::lti::ComplexPair;
use crate::lti::StateSpace;

/// A step is refined when some pole moves farther than this fraction of the pole scale.
pub const MAX_RELATIVE_MOVE: f64 = 0.05;
/// Most bisections of one step.
pub const MAX_REFINE_DEPTH: u32 = 8;
/// Most points of a refined locus.
pub const MAX_LOCUS_POINTS: usize = 20_000;

/// A traced locus: `branches[b][k]` is branch b at `values[k]`.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct Locus {
    /// Name of the varied quantity ("k" for the loop gain, else a parameter key).
    pub parameter: String,
    /// Parameter values after refinement (ascending along the trace).
    pub values: Vec<f64>,
    /// One `[re, im]` per value, per branch.
    pub branches: Vec<Vec<ComplexPair>>,
    /// Open-loop zeros (where gain-locus branches end), `[re, im]`; empty for parameter loci.
    pub zeros: Vec<ComplexPair>,
}

/// Closed-loop poles of `1 + k·L(s) = 0` (unity negative feedback of `k·L`), for each gain:
/// eigenvalues of `A − B·k/(1 + k·D)·C`. Dead time is not allowed (approximate it first).
pub fn gain_locus(open_loop: &StateSpace, gains: &[f64]) -> Result<Locus> {
    gain_locus_with_progress(open_loop, gains, &mut no_count)
}

/// [`gain_locus`], calling `progress(done, gains.len())` after each gain.
pub fn gain_locus_with_progress(
    open_loop: &StateSpace,
    gains: &[f64],
    progress: Counter,
) -> Result<Locus> {
    if open_loop.delay != 0.0 {
        return Err(Error::Invalid {
            what: "the root locus of a loop with dead time needs a Padé approximation".into(),
        });
    }
    let poles_at = |k: f64| -> Result<Vec<Complex64>> {
        let den = 1.0 + k * open_loop.d;
        if den.abs() < 1e-12 {
            return Err(Error::Invalid {
                what: format!("k = {k} makes an algebraic loop (1 + k·D = 0)"),
            });
        }
        eigenvalues(&(&open_loop.a - &open_loop.b * (k / den) * &open_loop.c))
    };
    let mut locus = trace("k", gains, &poles_at, progress)?;
    locus.zeros = open_loop.zeros()?.iter().map(|z| [z.re, z.im]).collect();
    Ok(locus)
}

/// Poles of `build(value)` for each value (any parameter of any model).
pub fn parameter_locus(
    parameter: &str,
    values: &[f64],
    build: &dyn Fn(f64) -> Result<StateSpace>,
) -> Result<Locus> {
    parameter_locus_with_progress(parameter, values, build, &mut no_count)
}

/// [`parameter_locus`], calling `progress(done, values.len())` after each value.
pub fn parameter_locus_with_progress(
    parameter: &str,
    values: &[f64],
    build: &dyn Fn(f64) -> Result<StateSpace>,
    progress: Counter,
) -> Result<Locus> {
    trace(parameter, values, &|v| build(v)?.poles(), progress)
}

/// Trace pole sets along `values`, matching each set to the previous one by minimum total
/// squared distance and bisecting steps where a pole moves more than [`MAX_RELATIVE_MOVE`] of
/// the pole scale (up to [`MAX_REFINE_DEPTH`] times per step).
fn trace(
    parameter: &str,
    values: &[f64],
    poles_at: &dyn Fn(f64) -> Result<Vec<Complex64>>,
    progress: Counter,
) -> Result<Locus> {
    if values.is_empty() {
        return Err(Error::Empty {
            field: "values".into(),
        });
    }
    for (i, v) in values.iter().enumerate() {
        in_range_with(|| format!("values[{i}]"), *v, -f64::MAX, f64::MAX)?;
    }
    let mut out_values = vec![values[0]];
    let mut sets = vec![poles_at(values[0])?];
    progress(1, values.len());
    let n = sets[0].len();
    for (i, w) in values.windows(2).enumerate() {
        refine(w[0], w[1], 0, poles_at, &mut out_values, &mut sets, n)?;
        progress(i + 2, values.len());
    }
    let branches = (0..n)
        .map(|b| sets.iter().map(|s| [s[b].re, s[b].im]).collect())
        .collect();
    Ok(Locus {
        parameter: parameter.to_string(),
        values: out_values,
        branches,
        zeros: Vec::new(),
    })
}

/// Append the matched pole set at `b` (and, where needed, at bisection points of `(a, b)`).
fn refine(
    a: f64,
    b: f64,
    depth: u32,
    poles_at: &dyn Fn(f64) -> Result<Vec<Complex64>>,
    values: &mut Vec<f64>,
    sets: &mut Vec<Vec<Complex64>>,
    n: usize,
) -> Result<()> {
    let raw = poles_at(b)?;
    if raw.len() != n {
        return Err(Error::Invalid {
            what: format!(
                "the number of poles changes along the locus ({n} → {})",
                raw.len()
            ),
        });
    }
    let prev = sets.last().cloned().unwrap_or_default();
    let matched = match_to(&prev, &raw);
    let scale = prev
        .iter()
        .chain(&matched)
        .map(|p| p.norm())
        .fold(1e-12, f64::max);
    let moved = prev
        .iter()
        .zip(&matched)
        .map(|(p, q)| (p - q).norm())
        .fold(0.0, f64::max);
    if moved > MAX_RELATIVE_MOVE * scale
        && depth < MAX_REFINE_DEPTH
        && values.len() < MAX_LOCUS_POINTS
    {
        let mid = midpoint(a, b);
        refine(a, mid, depth + 1, poles_at, values, sets, n)?;
        return refine(mid, b, depth + 1, poles_at, values, sets, n);
    }
    values.push(b);
    sets.push(matched);
    Ok(())
}

/// Geometric midpoint for same-signed nonzero ends (gains and physical parameters are usually
/// swept logarithmically), arithmetic otherwise.
fn midpoint(a: f64, b: f64) -> f64 {
    if a > 0.0 && b > 0.0 || a < 0.0 && b < 0.0 {
        // √a·√b, not √(a·b): the product of 1e-300 and 1e-20 underflows to 0.
        a.signum() * a.abs().sqrt() * b.abs().sqrt()
    } else {
        0.5 * (a + b)
    }
}

/// Reorder `next` so that `next[i]` continues `prev[i]` (minimum total squared distance).
fn match_to(prev: &[Complex64], next: &[Complex64]) -> Vec<Complex64> {
    let cost: Vec<Vec<f64>> = prev
        .iter()
        .map(|p| next.iter().map(|q| (p - q).norm_sqr()).collect())
        .collect();
    assign(&cost).iter().map(|&j| next[j]).collect()
}
