//! Measured data: import of acquired CSV/TSV records, their comparison with simulations, and the
//! dynamic figures computed from samples.
//!
//! The flow the UI follows: push the file through a [`TableParser`] (or call [`parse_table`]),
//! propose a [`ColumnMapping`] with [`guess_mapping`], let the user correct it and choose a
//! [`TimeWindow`], build a [`Measurement`], then [`compare()`] each characteristic with the
//! simulated one and show [`Measurement::figures`] beside the simulated figures.

pub mod compare;
pub mod dialect;
pub mod header;
pub mod measurement;
pub mod signal;
pub mod step_figures;
pub mod table;

pub use compare::{
    compare, error_figures, Comparison, ErrorFigures, MODELLING_ERROR_LIMIT_PERCENT,
};
pub use dialect::{sniff, Dialect, ParseOptions};
pub use header::{guess_role, split_name_unit, Role};
pub use measurement::{
    guess_mapping, AccelerationSource, ColumnMapping, MeasuredFigures, Measurement, Sampling,
    TimeSource, TimeWindow,
};
pub use signal::{check_finite, check_signal, derivative, interpolate_linear, Overlap};
pub use step_figures::{peak_abs, step_figures, PeakAbs, StepFigures, StepOptions};
pub use table::{parse_table, Column, ParseProgress, Table, TableParser};
