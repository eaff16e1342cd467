//! Operations on sampled signals `(t, y)`: validation, linear resampling onto other times, the
//! span two records share, and the numerical derivative.

use serde::Serialize;

use crate::error::{finite, Error, Result};

/// Check a sampled signal: `t` and `y` of equal length, at least `min_points` samples, all
/// finite, `t` strictly increasing. `field` names the signal in errors.
pub fn check_signal(field: &str, t: &[f64], y: &[f64], min_points: usize) -> Result<()> {
    if t.len() != y.len() {
        return Err(Error::Dimension {
            field: field.to_string(),
            expected: format!("as many values as time stamps ({})", t.len()),
            got: y.len().to_string(),
        });
    }
    if t.len() < min_points {
        return Err(Error::Invalid {
            what: format!(
                "{field}: {} samples, at least {min_points} are needed",
                t.len()
            ),
        });
    }
    check_finite(&format!("{field}.t"), t)?;
    check_finite(&format!("{field}.y"), y)?;
    if let Some(k) = t.windows(2).position(|w| w[1] <= w[0]) {
        return Err(Error::Invalid {
            what: format!(
                "{field}.t must strictly increase, but t[{}] = {} follows t[{k}] = {}",
                k + 1,
                t[k + 1],
                t[k]
            ),
        });
    }
    Ok(())
}

/// Check that every value is finite; the error names `field[index]` of the first that is not.
/// (Unlike `error::all_finite`, no string is built per element: a record has 10⁶ of them.)
pub fn check_finite(field: &str, values: &[f64]) -> Result<()> {
    match values.iter().position(|v| !v.is_finite()) {
        Some(i) => finite(&format!("{field}[{i}]"), values[i]).map(|_| ()),
        None => Ok(()),
    }
}

/// Linear interpolation of the signal `(t, y)` (checked as by [`check_signal`]) at the times
/// `at`, each of which must lie in `[t[0], t[last]]`.
///
/// Each point reuses the previous segment when it still brackets it (sorted `at`, the usual
/// case, then costs O(1) per point) and is otherwise located by bisection. Points outside the
/// span are an error, never extrapolated.
pub fn interpolate_linear(t: &[f64], y: &[f64], at: &[f64]) -> Result<Vec<f64>> {
    check_signal("interpolation source", t, y, 1)?;
    let (t0, t1) = (t[0], t[t.len() - 1]);
    let mut out = Vec::with_capacity(at.len());
    let mut k = 0; // segment index: t[k] ≤ x ≤ t[k + 1]
    for &x in at {
        if !(t0..=t1).contains(&x) {
            return Err(Error::OutOfRange {
                field: "interpolation time".to_string(),
                value: x,
                min: t0,
                max: t1,
            });
        }
        if t.len() == 1 {
            out.push(y[0]);
            continue;
        }
        if !(t[k] <= x && x <= t[k + 1]) {
            k = (t.partition_point(|&ti| ti <= x).saturating_sub(1)).min(t.len() - 2);
        }
        let w = (x - t[k]) / (t[k + 1] - t[k]);
        out.push(y[k] + w * (y[k + 1] - y[k]));
    }
    Ok(out)
}

/// The measured samples that lie inside the span covered by both records.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct Overlap {
    /// Start (s) of the common span, `max(t_m[0], t_s[0])`.
    pub start: f64,
    /// End (s) of the common span, `min(t_m[last], t_s[last])`.
    pub end: f64,
    /// Index of the first measured sample inside the span.
    pub first: usize,
    /// Number of measured samples inside the span (the ones compared).
    pub count: usize,
    /// Number of measured samples in total (those outside the span are not compared).
    pub total: usize,
}

/// The span shared by the measured times `t_m` and the simulated times `t_s` (both strictly
/// increasing and non-empty, checked by the caller), with the measured samples inside it.
/// Error if the spans do not overlap.
pub(crate) fn overlap(t_m: &[f64], t_s: &[f64]) -> Result<Overlap> {
    let (m0, m1, s0, s1) = match (t_m.first(), t_m.last(), t_s.first(), t_s.last()) {
        (Some(&a), Some(&b), Some(&c), Some(&d)) => (a, b, c, d),
        _ => {
            return Err(Error::Empty {
                field: "measured or simulated time".to_string(),
            })
        }
    };
    let (start, end) = (m0.max(s0), m1.min(s1));
    if start > end {
        return Err(Error::Invalid {
            what: format!(
                "the measured record [{m0}, {m1}] s and the simulated one [{s0}, {s1}] s do not overlap"
            ),
        });
    }
    let first = t_m.partition_point(|&t| t < start);
    let count = t_m.partition_point(|&t| t <= end).saturating_sub(first);
    Ok(Overlap {
        start,
        end,
        first,
        count,
        total: t_m.len(),
    })
}

/// Derivative dy/dt of a sampled signal (checked as by [`check_signal`], at least 2 samples):
/// second-order central differences on the non-uniform grid inside, first-order one-sided
/// differences at the two ends — the definition of `numpy.gradient` with `edge_order=1`
/// (Fornberg 1988, "Generation of finite difference formulas on arbitrarily spaced grids",
/// Math. Comp. 51).
pub fn derivative(t: &[f64], y: &[f64]) -> Result<Vec<f64>> {
    check_signal("signal", t, y, 2)?;
    let n = t.len();
    let mut d = Vec::with_capacity(n);
    d.push((y[1] - y[0]) / (t[1] - t[0]));
    for i in 1..n - 1 {
        let h1 = t[i] - t[i - 1];
        let h2 = t[i + 1] - t[i];
        d.push(
            (h1 * h1 * y[i + 1] - h2 * h2 * y[i - 1] + (h2 * h2 - h1 * h1) * y[i])
                / (h1 * h2 * (h1 + h2)),
        );
    }
    d.push((y[n - 1] - y[n - 2]) / (t[n - 1] - t[n - 2]));
    Ok(d)
}
