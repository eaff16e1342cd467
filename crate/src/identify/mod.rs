//! Parameter identification: fit chosen parameters of any system description to a measured
//! record by bounded least squares ([`crate::optimize::least_squares()`], Levenberg–Marquardt,
//! checked against `scipy.optimize.least_squares(method='trf')`).
//!
//! One mechanism serves every model: a [`crate::description::Description`] (a drive model, a
//! block tree, a transfer function), a list of parameter keys with start and bounds (keys as
//! [`crate::analysis::parametric::with_param`] takes them: `"A"`, `"m"`, `"b_m"`, `"a_m"`, `"V"`
//! for the pneumatic motor, `"b<k>.<param>"` for block `k` of a tree, `"den[i]"` for a transfer
//! function), the input that drove the record and the characteristics to match. An elementary
//! structure is a block tree, e.g. a PT2 with dead time:
//! `{"blocks": {"series": [{"block": {"kind": "pt2"}}, {"block": {"kind": "dead_time"}}]}}`
//! with keys `b0.K`, `b0.T`, `b0.zeta`, `b1.T_t`.
//!
//! **Residuals**: `r = w·(ŷ(t_i; x) − y_i)` for every fitted characteristic (weight `w`),
//! concatenated, at the measured times `t_i` (≥ 0 for a known signal); `ŷ` is simulated as
//! [`predict`] describes (exact LTI responses, or the pneumatic motor's own simulation with end
//! stops), `y` is the measured column times the target's `scale`. **Uncertainty**: standard
//! errors `√(s²·[(JᵀJ)⁻¹]_jj)`, `s² = ‖r‖²/(m − n)`, from the Jacobian at the optimum
//! ([`crate::optimize::jacobian::standard_errors`]). **Figures** before and after:
//! [`crate::data::error_figures`] (fit %, maximum error %, the study's relative modelling error
//! with its 10 % criterion).
//!
//! ## JSON request (`servodyn fit [FILE]`, [`FitRequest`])
//!
//! ```json
//! {"system": {"model": "lpm", "params": {"F": 0}},
//!  "parameters": [{"key": "m", "start": 0.2, "lower": 0.1, "upper": 0.6},
//!                 {"key": "b_m", "start": 1.0, "lower": 0.8, "upper": 1.8}],
//!  "data": {"csv": "t [s],v [cm/s]\n0,0\n…", "mapping": {"time": "t", "velocity": "v"},
//!           "offset": 0, "start": 0, "end": 2},
//!  "input": {"signal": {"kind": "step", "base": 0, "amplitude": 50, "t_start": 0}},
//!  "fit": ["velocity", {"characteristic": "displacement", "weight": 0.5, "scale": 0.1}],
//!  "options": {"ftol": 1e-8, "xtol": 1e-8, "gtol": 1e-8, "max_evaluations": 200,
//!              "jacobian": "forward"}}
//! ```
//! - `system`: any description (see [`crate::description`]); a drive model must keep its
//!   `output` at the displacement.
//! - `data.csv`: the file's text (the CLI also accepts `"path": "file.csv"`, read relative to
//!   the working directory); `mapping` entries are column indices (0-based), header names, or
//!   for `time` also `{"sample_rate": hz}`; entries left out are guessed from the header.
//!   `offset`, `start`, `end` (s) shift and trim the time axis ([`crate::data::TimeWindow`]).
//! - `input`: `{"signal": <InputSignal>}` (a known test signal, model at rest at t = 0) or
//!   `{"measured": {"scale": 1}}` (the mapped input column, model at rest at the first sample).
//! - `fit`: characteristics `"displacement"`, `"velocity"`, `"acceleration"`, plain or with a
//!   `weight` (> 0, default 1) and a `scale` (measured column × scale = model units).
//! - `options`: [`crate::optimize::LeastSquaresOptions`], all optional.
//!
//! The answer is a [`FitReport`]: fitted values with standard errors and `at_bound`, error
//! figures before/after per characteristic with the curves, the cost history, the termination.
//!
//! ## From Rust (or the bindings)
//!
//! [`identify`]`(&FitProblem, &Measurement, progress)` fits an already imported
//! [`crate::data::Measurement`]; `progress` is called once per accepted step and cancels by
//! returning [`crate::optimize::Control::Cancel`]. [`FitRequest::parts`] turns the JSON request
//! into both, [`FitRequest::run`] runs it to the end, and [`FitProblem::system_with`] applies
//! the fitted values to the description.

pub mod fit;
pub mod predict;
pub mod request;

pub use fit::{identify, CharacteristicFit, FitProblem, FitReport, FittedParameter};
pub use request::{
    Characteristic, ColumnRef, DataSpec, FitInput, FitParameter, FitRequest, MappingSpec,
    MeasuredInput, Target, TimeRef, WeightedTarget,
};
