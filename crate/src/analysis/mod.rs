//! Assisted analysis: dynamic figures, parameter sweeps, influence coefficients and the root
//! plane — the study's method of reading which parameter to change for the response needed.

pub mod figures;
pub mod influence;
