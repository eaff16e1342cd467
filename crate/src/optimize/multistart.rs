//! Deterministic starting points spread over a box, for multi-start optimisation.
//!
//! A local method (Nelder–Mead) started from one point finds the minimum of that point's basin
//! only. Restarting it from points that cover the box evenly makes finding the best basin much
//! more likely, without randomness: the points are the Halton sequence (J. H. Halton, "On the
//! efficiency of certain quasi-random sequences of points", Numer. Math. 2, 1960), whose k-th point
//! has coordinate `i` equal to the radical inverse of `k` in the `i`-th prime base. It is a
//! low-discrepancy set: any prefix of it fills the box evenly, whatever the number of starts.

use super::Bounds;

/// Primes used as Halton bases; enough for this many parameters.
const PRIMES: [u32; 16] = [2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53];

/// Largest number of parameters a multi-start supports (one prime base per parameter; the
/// Halton sequence degrades in higher dimension anyway).
pub const MAX_DIMENSION: usize = PRIMES.len();

/// Radical inverse of `k` in base `b`: the digits of `k` mirrored about the radix point, in (0, 1).
fn radical_inverse(mut k: u64, b: u32) -> f64 {
    let b = u64::from(b);
    let (mut value, mut scale) = (0.0, 1.0);
    while k > 0 {
        scale /= b as f64;
        value += (k % b) as f64 * scale;
        k /= b;
    }
    value
}

/// The first `count` Halton points (indices 1, 2, …: index 0 would be the lower corner),
/// mapped affinely into the box: `x_i = lower_i + h_i · (upper_i − lower_i)`. The caller
/// guarantees finite bounds and at most [`MAX_DIMENSION`] parameters.
pub fn halton_points(bounds: &Bounds, count: usize) -> Vec<Vec<f64>> {
    (1..=count as u64)
        .map(|k| {
            bounds
                .lower()
                .iter()
                .zip(bounds.upper())
                .zip(PRIMES)
                .map(|((&lo, &hi), p)| lo + radical_inverse(k, p) * (hi - lo))
                .collect()
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn radical_inverse_mirrors_the_digits() {
        // 6 = 110₂ → 0.011₂ = 0.375; 5 = 12₃ → 0.21₃ = 7/9.
        assert_eq!(radical_inverse(6, 2), 0.375);
        assert!((radical_inverse(5, 3) - 7.0 / 9.0).abs() < 1e-15);
    }

    #[test]
    fn points_lie_inside_the_box() {
        let b = Bounds::new(vec![-1.0, 10.0], vec![1.0, 20.0]).unwrap();
        let pts = halton_points(&b, 50);
        assert_eq!(pts.len(), 50);
        assert!(pts
            .iter()
            .all(|p| p[0] > -1.0 && p[0] < 1.0 && p[1] > 10.0 && p[1] < 20.0));
        assert_eq!(pts[0][0], 0.0);
        assert!((pts[0][1] - (10.0 + 10.0 / 3.0)).abs() < 1e-12);
    }
}
