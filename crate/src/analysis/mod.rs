//! Assisted analysis: dynamic figures, parameter sweeps, influence coefficients and the root
//! plane — the study's method of reading which parameter to change for the response needed.

pub mod assignment;
pub mod figure_key;
pub mod figures;
pub mod influence;
pub mod influence_table;
pub mod locus;
pub mod motion;
pub mod parametric;
pub mod precision;
pub mod requests;
pub mod simulated;
pub mod study;
pub mod sweep;

/// The progress callback of the analysis routines (sweep, influence table, locus): called with
/// `(done, total)` after each swept value is evaluated, `done` running 1..=`total`. Cancelling is
/// the host's affair (the web worker is terminated).
pub type Counter<'a> = &'a mut dyn FnMut(usize, usize);

/// A progress callback that ignores progress (the CLI, tests).
pub fn no_count(_done: usize, _total: usize) {}
