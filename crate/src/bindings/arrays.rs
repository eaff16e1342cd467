//! The sampled records as they cross into JavaScript: the core's `Vec<f64>` series become
//! `Float64Array`s (one copy each, transferable to and from a worker), everything else goes
//! through serde as in the CLI's JSON. Each type here is the wire form of one core record, built
//! from it by `From`, and its TypeScript is generated like every other record's.
// Without the `lab` feature (the web page's first module) the measured-data forms below are
// not built by any binding, but their TypeScript declarations are still emitted for the UI.
#![cfg_attr(not(feature = "lab"), allow(dead_code))]

use js_sys::{Float64Array, Object, Reflect, Uint32Array};
use serde::{Deserialize, Serialize};
use tsify::Tsify;
use wasm_bindgen::prelude::wasm_bindgen;
use wasm_bindgen::{JsCast, JsError, JsValue};

use crate::analysis::motion::Motion;
use crate::data::{
    Column, Comparison, Dialect, ErrorFigures, Measurement, Overlap, Sampling, Table,
};
use crate::lti::frequency_response::FrequencyResponse;
use crate::lti::nyquist::{ClosestApproach, NyquistCriterion, NyquistCurve, NyquistResponse};
use crate::lti::time_response::TimeResponse;
use crate::models::hydraulic::HydraulicResponse;
use crate::models::pneumatic::{LpmResponse, LpmStop};
use crate::ode::Stats;
use crate::optimize::Progress;

use super::with_key;

/// One series of samples as a `Float64Array`.
#[derive(Serialize, Deserialize, Tsify)]
#[serde(transparent)]
pub struct Samples(
    #[serde(with = "serde_wasm_bindgen::preserve")]
    #[tsify(type = "Float64Array")]
    Float64Array,
);

impl From<&[f64]> for Samples {
    fn from(values: &[f64]) -> Self {
        Samples(Float64Array::from(values))
    }
}

impl From<&Vec<f64>> for Samples {
    fn from(values: &Vec<f64>) -> Self {
        Samples::from(values.as_slice())
    }
}

impl Samples {
    /// `values` in the array `refill` holds at `key` when it has the same length (its buffer
    /// rewritten, nothing allocated), else in a new array. See [`Refill`].
    pub fn refilled(refill: &Refill, key: &'static str, values: &[f64]) -> Self {
        match refill.array(key) {
            Some(array) if array.length() as usize == values.len() => {
                array.copy_from(values);
                Samples(array)
            }
            _ => Samples::from(values),
        }
    }

    /// The array itself.
    pub fn into_js(self) -> JsValue {
        self.0.into()
    }

    /// The samples copied back into Rust.
    pub fn to_vec(&self) -> Vec<f64> {
        self.0.to_vec()
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.0.length() as usize
    }
}

/// An earlier answer of the same call that the caller no longer reads, whose `Float64Array`s a
/// new answer may rewrite instead of allocating its own: an array is reused where the earlier
/// answer has one of the same length at the same place. A frame of the instrument crosses ≈ 17
/// arrays (≈ 90 kB); in Chromium allocating a typed array costs 5–20 µs against ≈ 1 µs for
/// copying into one already there, and the page touches no new memory while a slider moves.
/// `Refill::none()` (or an `undefined` answer) allocates every array.
#[derive(Clone)]
pub struct Refill(Option<Object>);

impl Refill {
    /// No earlier answer: every array is new.
    pub fn none() -> Self {
        Refill(None)
    }

    /// The earlier answer `value` (`undefined`, `null` or a non-object: none).
    pub fn of(value: JsValue) -> Self {
        Refill(value.dyn_into::<Object>().ok())
    }

    /// The earlier answer's field `key` (an object), to refill a nested record from.
    pub fn at(&self, key: &'static str) -> Refill {
        Refill(self.field(key).and_then(|v| v.dyn_into::<Object>().ok()))
    }

    fn field(&self, key: &'static str) -> Option<JsValue> {
        let object = self.0.as_ref()?;
        with_key(key, |key| Reflect::get(object, key)).ok()
    }

    fn array(&self, key: &'static str) -> Option<Float64Array> {
        self.field(key)?.dyn_into::<Float64Array>().ok()
    }
}

// A plain loop: `Array.from(bytes, (b) => b !== 0)` took 18 µs for the Nyquist curve's 629
// flags (V8, the mapping function called per element), the loop 1.5 µs.
#[wasm_bindgen(inline_js = "export function flagsOf(bytes) {
  const flags = new Array(bytes.length);
  for (let i = 0; i < bytes.length; i++) flags[i] = bytes[i] !== 0;
  return flags;
}")]
extern "C" {
    /// The bytes as a list of booleans (nonzero: `true`), built in JavaScript in one call.
    #[wasm_bindgen(js_name = flagsOf)]
    fn flags_of(bytes: &[u8]) -> JsValue;
}

/// One flag per sample as a list of booleans, crossing as one view of the module's bytes and built into the
/// list in JavaScript (serde would set each element from WebAssembly: one crossing per flag).
#[derive(Serialize, Tsify)]
#[serde(transparent)]
pub struct Flags(
    #[serde(with = "serde_wasm_bindgen::preserve")]
    #[tsify(type = "boolean[]")]
    JsValue,
);

impl From<&[bool]> for Flags {
    fn from(flags: &[bool]) -> Self {
        let bytes: Vec<u8> = flags.iter().map(|f| u8::from(*f)).collect();
        Flags(flags_of(&bytes))
    }
}

/// Output samples `y` at the uniform times `t` (s), starting at 0 ([`TimeResponse`]).
#[derive(Serialize, Tsify)]
pub struct TimeResponseArrays {
    /// Times (s).
    pub t: Samples,
    /// Output.
    pub y: Samples,
}

impl From<&TimeResponse> for TimeResponseArrays {
    fn from(r: &TimeResponse) -> Self {
        Self {
            t: (&r.t).into(),
            y: (&r.y).into(),
        }
    }
}

/// Frequency response at `w` (rad/s): |G| (ratio and dB), unwrapped phase (°), Re and Im of G
/// ([`FrequencyResponse`]).
#[derive(Serialize, Tsify)]
pub struct FrequencyResponseArrays {
    /// Frequencies (rad/s).
    pub w: Samples,
    /// |G(jω)|.
    pub mag: Samples,
    /// 20·log10 |G(jω)| (dB).
    pub mag_db: Samples,
    /// Unwrapped phase (°), dead time included.
    pub phase_deg: Samples,
    /// Re G(jω).
    pub re: Samples,
    /// Im G(jω).
    pub im: Samples,
}

impl From<&FrequencyResponse> for FrequencyResponseArrays {
    fn from(r: &FrequencyResponse) -> Self {
        Self::refilled(r, &Refill::none())
    }
}

impl FrequencyResponseArrays {
    /// `r`, its arrays refilled from an earlier answer where they fit ([`Refill`]).
    pub fn refilled(r: &FrequencyResponse, refill: &Refill) -> Self {
        let samples = |key, values: &[f64]| Samples::refilled(refill, key, values);
        Self {
            w: samples("w", &r.w),
            mag: samples("mag", &r.mag),
            mag_db: samples("mag_db", &r.mag_db),
            phase_deg: samples("phase_deg", &r.phase_deg),
            re: samples("re", &r.re),
            im: samples("im", &r.im),
        }
    }
}

/// Nyquist contour points `s = s_re + j·s_im` (ω ≥ 0, indented around axis poles) and `G(s)`
/// ([`NyquistResponse`]).
#[derive(Serialize, Tsify)]
pub struct NyquistResponseArrays {
    /// Re s.
    pub s_re: Samples,
    /// Im s.
    pub s_im: Samples,
    /// Re G(s).
    pub re: Samples,
    /// Im G(s).
    pub im: Samples,
    /// Net clockwise encirclements of −1 by the whole contour (python-control's `count`).
    pub encirclements: i64,
    /// The criterion's verdict N, P, Z = N + P.
    pub criterion: NyquistCriterion,
    /// The curve as drawn, large magnitudes compressed.
    pub curve: NyquistCurveArrays,
    /// Nearest approach to −1.
    pub closest: Option<ClosestApproach>,
}

impl From<&NyquistResponse> for NyquistResponseArrays {
    fn from(r: &NyquistResponse) -> Self {
        Self::refilled(r, &Refill::none())
    }
}

impl NyquistResponseArrays {
    /// `r`, its arrays refilled from an earlier answer where they fit ([`Refill`]).
    pub fn refilled(r: &NyquistResponse, refill: &Refill) -> Self {
        let samples = |key, values: &[f64]| Samples::refilled(refill, key, values);
        Self {
            s_re: samples("s_re", &r.s_re),
            s_im: samples("s_im", &r.s_im),
            re: samples("re", &r.re),
            im: samples("im", &r.im),
            encirclements: r.criterion.encirclements,
            criterion: r.criterion,
            curve: NyquistCurveArrays::refilled(&r.curve, &refill.at("curve")),
            closest: r.closest,
        }
    }
}

/// The Nyquist curve as drawn ([`NyquistCurve`]): its points as `Float64Array`s (one copy
/// each, where a list of numbers is built element by element).
#[derive(Serialize, Tsify)]
pub struct NyquistCurveArrays {
    /// M: the radius the curve is compressed into.
    pub max_magnitude: f64,
    /// Re of the drawn point.
    pub re: Samples,
    /// Im of the drawn point.
    pub im: Samples,
    /// Whether the point is compressed or on an indentation arc (drawn dashed).
    pub compressed: Flags,
}

impl From<&NyquistCurve> for NyquistCurveArrays {
    fn from(c: &NyquistCurve) -> Self {
        Self::refilled(c, &Refill::none())
    }
}

impl NyquistCurveArrays {
    /// `c`, its arrays refilled from an earlier answer where they fit ([`Refill`]).
    pub fn refilled(c: &NyquistCurve, refill: &Refill) -> Self {
        Self {
            max_magnitude: c.max_magnitude,
            re: Samples::refilled(refill, "re", &c.re),
            im: Samples::refilled(refill, "im", &c.im),
            compressed: c.compressed.as_slice().into(),
        }
    }
}

/// Motion of a linear design under a command: displacement, and velocity and acceleration where
/// the derivative is proper (`null` otherwise).
#[derive(Serialize, Tsify)]
pub struct MotionArrays {
    /// Times (s).
    pub t: Samples,
    /// z (cm).
    pub displacement: Samples,
    /// ż (cm/s), or `null`.
    pub velocity: Option<Samples>,
    /// z̈ (cm/s²), or `null`.
    pub acceleration: Option<Samples>,
}

impl From<&Motion> for MotionArrays {
    fn from(m: &Motion) -> Self {
        Self {
            t: (&m.t).into(),
            displacement: (&m.displacement).into(),
            velocity: m.velocity.as_ref().map(Into::into),
            acceleration: m.acceleration.as_ref().map(Into::into),
        }
    }
}

/// A simulated pneumatic motor ([`LpmResponse`]), with its end-stop impacts.
#[derive(Serialize, Tsify)]
pub struct LpmTrajectories {
    /// Times (s).
    pub t: Samples,
    /// z (cm).
    pub displacement: Samples,
    /// ż (cm/s).
    pub velocity: Samples,
    /// z̈ (cm/s²).
    pub acceleration: Samples,
    /// Chamber pressure (daN/cm²).
    pub pressure: Samples,
    /// Supplied flow (cm³/s).
    pub flow: Samples,
    /// End-stop impacts.
    pub stops: Vec<LpmStop>,
}

impl From<&LpmResponse> for LpmTrajectories {
    fn from(r: &LpmResponse) -> Self {
        Self {
            t: (&r.t).into(),
            displacement: (&r.displacement).into(),
            velocity: (&r.velocity).into(),
            acceleration: (&r.acceleration).into(),
            pressure: (&r.pressure).into(),
            flow: (&r.flow).into(),
            stops: r.stops.clone(),
        }
    }
}

/// A simulated nonlinear hydraulic motor ([`HydraulicResponse`]), with the integrator's
/// statistics.
#[derive(Serialize, Tsify)]
pub struct HydraulicTrajectories {
    /// Times (s).
    pub t: Samples,
    /// z (cm).
    pub displacement: Samples,
    /// ż (cm/s).
    pub velocity: Samples,
    /// z̈ (cm/s²).
    pub acceleration: Samples,
    /// Solenoid current (A).
    pub current: Samples,
    /// Pilot position (cm).
    pub pilot_position: Samples,
    /// Spool position (cm).
    pub spool_position: Samples,
    /// Load pressure (daN/cm²).
    pub pressure: Samples,
    /// Integrator statistics.
    pub stats: Stats,
}

impl From<&HydraulicResponse> for HydraulicTrajectories {
    fn from(r: &HydraulicResponse) -> Self {
        Self {
            t: (&r.t).into(),
            displacement: (&r.displacement).into(),
            velocity: (&r.velocity).into(),
            acceleration: (&r.acceleration).into(),
            current: (&r.current).into(),
            pilot_position: (&r.pilot_position).into(),
            spool_position: (&r.spool_position).into(),
            pressure: (&r.pressure).into(),
            stats: r.stats.clone(),
        }
    }
}

/// A drive simulation: the pneumatic motor's or the hydraulic motor's trajectories.
#[derive(Serialize, Tsify)]
#[serde(untagged)]
pub enum DriveTrajectories {
    /// Pneumatic motor.
    Lpm(LpmTrajectories),
    /// Hydraulic motor.
    Lhmpd(HydraulicTrajectories),
}

/// One column of an imported file: header name (or "column N"), unit or `null`, the values.
#[derive(Serialize, Deserialize, Tsify)]
pub struct MeasuredColumn {
    /// Header name.
    pub name: String,
    /// Unit from the header, or `null`.
    pub unit: Option<String>,
    /// The values.
    pub values: Samples,
}

impl From<&Column> for MeasuredColumn {
    fn from(c: &Column) -> Self {
        Self {
            name: c.name.clone(),
            unit: c.unit.clone(),
            values: (&c.values).into(),
        }
    }
}

impl From<&MeasuredColumn> for Column {
    fn from(c: &MeasuredColumn) -> Self {
        Column {
            name: c.name.clone(),
            unit: c.unit.clone(),
            values: c.values.to_vec(),
        }
    }
}

/// The 1-based file line of each data row.
#[derive(Serialize, Deserialize, Tsify)]
#[serde(transparent)]
pub struct Lines(
    #[serde(with = "serde_wasm_bindgen::preserve")]
    #[tsify(type = "Uint32Array")]
    Uint32Array,
);

/// A parsed file ([`Table`]); `lines[k]` is the file line of data row k. Handed back as is to `guessMapping`, `measurement`, `measuredFigures`, `fit`.
#[derive(Serialize, Deserialize, Tsify)]
pub struct ImportedTable {
    /// How the file was written.
    pub dialect: Dialect,
    /// The columns, all of one length.
    pub columns: Vec<MeasuredColumn>,
    /// File line of each row.
    pub lines: Lines,
}

impl From<&Table> for ImportedTable {
    fn from(table: &Table) -> Self {
        let lines: Vec<u32> = table.lines.iter().map(|&l| l as u32).collect();
        Self {
            dialect: table.dialect,
            columns: table.columns.iter().map(MeasuredColumn::from).collect(),
            lines: Lines(Uint32Array::from(lines.as_slice())),
        }
    }
}

impl ImportedTable {
    /// The core's table; the error names what does not fit (columns of unequal length, a line
    /// list of another length).
    pub fn to_table(&self) -> Result<Table, String> {
        let columns: Vec<Column> = self.columns.iter().map(Column::from).collect();
        let rows = columns.first().map_or(0, |c| c.values.len());
        if columns.is_empty() || columns.iter().any(|c| c.values.len() != rows) {
            return Err("needs at least one column, all of the same length".into());
        }
        let lines: Vec<usize> = self
            .lines
            .0
            .to_vec()
            .into_iter()
            .map(|l| l as usize)
            .collect();
        if lines.len() != rows {
            return Err("lines must have one entry per row".into());
        }
        if ![',', ';', '\t'].contains(&self.dialect.delimiter) {
            return Err("dialect.delimiter must be ',', ';' or a tab".into());
        }
        let mut dialect =
            Dialect::with_delimiter(self.dialect.delimiter as u8, self.dialect.header_rows);
        dialect.decimal_comma = self.dialect.decimal_comma;
        Ok(Table {
            dialect,
            columns,
            lines,
        })
    }
}

/// A mapped, shifted, trimmed record ([`Measurement`]).
#[derive(Serialize, Tsify)]
pub struct MeasuredRecord {
    /// Times (s).
    pub t: Samples,
    /// z, or `null`.
    pub displacement: Option<MeasuredColumn>,
    /// ż, or `null`.
    pub velocity: Option<MeasuredColumn>,
    /// z̈, or `null`.
    pub acceleration: Option<MeasuredColumn>,
    /// The input, or `null`.
    pub input: Option<MeasuredColumn>,
    /// Spacing of the kept samples.
    pub sampling: Sampling,
    /// What was assumed or dropped.
    pub notes: Vec<String>,
}

impl From<&Measurement> for MeasuredRecord {
    fn from(m: &Measurement) -> Self {
        Self {
            t: (&m.t).into(),
            displacement: m.displacement.as_ref().map(MeasuredColumn::from),
            velocity: m.velocity.as_ref().map(MeasuredColumn::from),
            acceleration: m.acceleration.as_ref().map(MeasuredColumn::from),
            input: m.input.as_ref().map(MeasuredColumn::from),
            sampling: m.sampling,
            notes: m.notes.clone(),
        }
    }
}

/// Measured against simulated at the measured times of the common span ([`Comparison`]).
#[derive(Serialize, Tsify)]
pub struct ComparisonArrays {
    /// The common span.
    pub overlap: Overlap,
    /// Error figures.
    pub figures: ErrorFigures,
    /// Times (s).
    pub t: Samples,
    /// Measured values.
    pub measured: Samples,
    /// Simulated values interpolated at `t`.
    pub simulated: Samples,
    /// measured − simulated.
    pub residual: Samples,
}

impl From<&Comparison> for ComparisonArrays {
    fn from(c: &Comparison) -> Self {
        Self {
            overlap: c.overlap,
            figures: c.figures,
            t: (&c.t).into(),
            measured: (&c.measured).into(),
            simulated: (&c.simulated).into(),
            residual: (&c.residual).into(),
        }
    }
}

/// Reported after every iteration of a fit or an optimisation ([`Progress`]); `best_value` is
/// the objective at `best_x` (for least squares the cost ½‖r‖²).
#[derive(Serialize, Tsify)]
pub struct FitProgress {
    /// Iterations completed so far.
    pub iteration: usize,
    /// Objective evaluations so far.
    pub evaluations: usize,
    /// Best point found so far.
    pub best_x: Samples,
    /// Objective value at `best_x`.
    pub best_value: f64,
    /// Size of the search region, in the units of `x`.
    pub size: f64,
}

impl From<&Progress<'_>> for FitProgress {
    fn from(p: &Progress<'_>) -> Self {
        Self {
            iteration: p.iteration,
            evaluations: p.evaluations,
            best_x: p.best_x.into(),
            best_value: p.best_value,
            size: p.size,
        }
    }
}

/// A plain JS object whose fields are `Float64Array`s of the given slices, leaving out the
/// fields that are `None` (e.g. an improper derivative); each array refilled from the same field
/// of an earlier answer where it fits ([`Refill`]).
pub(super) fn present_arrays(
    fields: &[(&'static str, Option<&[f64]>)],
    refill: &Refill,
) -> Result<JsValue, JsError> {
    let object = Object::new();
    for (name, values) in fields {
        let Some(values) = values else { continue };
        let samples = Samples::refilled(refill, name, values);
        with_key(name, |key| Reflect::set(&object, key, &samples.0))
            .map_err(|_| JsError::new("could not build the result object"))?;
    }
    Ok(object.into())
}
