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
