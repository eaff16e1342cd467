//! Measured data and identification ([`crate::data`], [`crate::identify`]): chunked CSV/TSV
//! import, the column mapping, the measurement, its comparison with a simulation, its dynamic
//! figures; the fit is in [`super::fit`]. Sample arrays are read through the guard
//! ([`super::guard::floats`]): sizes beyond its budget are refused before anything is allocated.
//!
//! A parsed table crosses as `ImportedTable` (`{dialect, columns: [{name, unit, values}],
//! lines}`, values as `Float64Array`, the file line of each row as `Uint32Array`) and is given
//! back as is to [`guess_mapping`], [`measurement`], [`measured_figures`] and [`fit`], so that a
//! worker can import a file and hand the table to the page (every array is transferable).
//! Mappings, windows, step options and fit problems are the core's own types read by serde.

use serde::{Deserialize, Serialize};
use tsify::Tsify;
use wasm_bindgen::prelude::*;

use std::cell::RefCell;
use std::collections::HashMap;

use super::arrays::{ComparisonArrays, ImportedTable, MeasuredRecord};
use super::guard::floats;
use super::to_js;
use super::{from_js, js_error};
use crate::data::measurement::trajectory_figures;
use crate::data::{
    compare as compare_series, guess_mapping as guess, ColumnMapping, Measurement, ParseOptions,
    StepOptions, Table, TableParser, TimeWindow,
};
use crate::error::Error;

thread_local! {
    /// The imports in progress by handle (the wasm instance is single-threaded), and the next
    /// handle. An import is a handle, not a class: a class's method called on a freed object
    /// throws from inside WebAssembly (wasm-bindgen's null check), which leaks the shadow stack;
    /// a stale handle is an ordinary error.
    static IMPORTS: RefCell<(u32, HashMap<u32, TableParser>)> = RefCell::new((1, HashMap::new()));
    /// The table this instance keeps ([`csv_import_keep`]): the worker that imported a record
    /// answers every comparison and fit from it, so a 10⁶-row record never crosses to
    /// JavaScript. One per instance (the worker's one record); the next keep replaces it.
    static KEPT: RefCell<Option<Table>> = const { RefCell::new(None) };
}

/// Options of an import; every field optional (sniffed when absent).
#[derive(Deserialize, Default, Tsify)]
#[serde(deny_unknown_fields)]
pub struct ImportOptions {
    /// `","`, `";"` or `"\t"`.
    #[serde(default)]
    #[tsify(type = "',' | ';' | '\\t'")]
    delimiter: Option<String>,
    /// 0, 1 or 2 header rows after the skipped lines.
    #[serde(default)]
    header_rows: Option<usize>,
    /// Lines to ignore at the start.
    #[serde(default)]
    skip_lines: usize,
}

/// Start a streaming CSV/TSV import ([`TableParser`]) and return its handle: then
/// [`csv_import_push`] each chunk of the file's bytes (any size, split anywhere), then
/// [`csv_import_finish`] (or [`csv_import_abort`]). `options` (`{delimiter?, header_rows?,
/// skip_lines?}`) forces what it gives.
#[wasm_bindgen(js_name = csvImportStart)]
pub fn csv_import_start(
    #[wasm_bindgen(unchecked_optional_param_type = "ImportOptions")] options: Option<JsValue>,
) -> Result<u32, JsError> {
    let options: ImportOptions = match options {
        Some(v) if !v.is_undefined() && !v.is_null() => from_js(v, "import options")?,
        _ => ImportOptions::default(),
    };
    let delimiter = match options.delimiter.as_deref() {
        None => None,
        Some(",") => Some(b','),
        Some(";") => Some(b';'),
        Some("\t") => Some(b'\t'),
        Some(other) => {
            return Err(js_error(Error::Invalid {
                what: format!(
                    "options.delimiter: '{}' is not one of ',', ';', tab",
                    crate::error::one_line(other)
                ),
            }))
        }
    };
    let parser = TableParser::new(ParseOptions {
        delimiter,
        header_rows: options.header_rows,
        skip_lines: options.skip_lines,
    });
    Ok(IMPORTS.with_borrow_mut(|(next, imports)| {
        let handle = *next;
        *next = next.wrapping_add(1).max(1);
        imports.insert(handle, parser);
        handle
    }))
}

/// Feed the next chunk (a `Uint8Array` of at most [`super::guard::MAX_CHUNK_BYTES`] bytes) to
/// import `handle`; returns `{bytes, rows}` so far (rows buffered for sniffing are not counted
/// yet). Throws on the first line that does not fit, naming its line number; after an error
/// every later push throws the same error.
#[wasm_bindgen(js_name = csvImportPush, unchecked_return_type = "ParseProgress")]
pub fn csv_import_push(
    handle: u32,
    #[wasm_bindgen(unchecked_param_type = "Uint8Array")] chunk: JsValue,
) -> Result<JsValue, JsError> {
    let chunk = super::guard::bytes(&chunk, "chunk")?;
    let progress = IMPORTS.with_borrow_mut(|(_, imports)| {
        let parser = imports.get_mut(&handle).ok_or_else(|| spent(handle))?;
        parser.push(&chunk).map_err(js_error)
    })?;
    to_js(&progress)
}

/// The file of import `handle` has ended: the table. The handle is spent afterwards.
#[wasm_bindgen(js_name = csvImportFinish, unchecked_return_type = "ImportedTable")]
pub fn csv_import_finish(handle: u32) -> Result<JsValue, JsError> {
    let parser = IMPORTS
        .with_borrow_mut(|(_, imports)| imports.remove(&handle))
        .ok_or_else(|| spent(handle))?;
    to_js(&ImportedTable::from(&parser.finish().map_err(js_error)?))
}

/// The file of import `handle` has ended: keep its table in this instance (replacing the one
/// kept before; a failed import keeps the old one) and return its summary. The handle is spent
/// afterwards.
#[wasm_bindgen(js_name = csvImportKeep, unchecked_return_type = "TableSummary")]
pub fn csv_import_keep(handle: u32) -> Result<JsValue, JsError> {
    let parser = IMPORTS
        .with_borrow_mut(|(_, imports)| imports.remove(&handle))
        .ok_or_else(|| spent(handle))?;
    let table = parser.finish().map_err(js_error)?;
    let summary = TableSummary {
        dialect: table.dialect,
        columns: table
            .columns
            .iter()
            .map(|c| ColumnName {
                name: c.name.clone(),
                unit: c.unit.clone(),
            })
            .collect(),
        rows: table.rows(),
        mapping: guess(&table),
    };
    KEPT.set(Some(table));
    to_js(&summary)
}

/// What the page shows of a kept table: its dialect, columns (name, unit), rows and the
/// mapping guessed from the header.
#[derive(Serialize, Tsify)]
pub struct TableSummary {
    /// How the file was written.
    dialect: crate::data::Dialect,
    /// Each column's name and unit (values stay in the worker).
    columns: Vec<ColumnName>,
    /// Data rows.
    rows: usize,
    /// The mapping proposed from the header ([`crate::data::guess_mapping`]).
    mapping: ColumnMapping,
}

/// A column's name and unit.
#[derive(Serialize, Tsify)]
pub struct ColumnName {
    /// Name from the header (or `column N`).
    name: String,
    /// Unit from the header.
    unit: Option<String>,
}

/// The kept table's measurement under a JS mapping and window; an error when none is kept.
pub(super) fn kept_measurement(mapping: JsValue, window: JsValue) -> Result<Measurement, JsError> {
    let mapping: ColumnMapping = from_js(mapping, "column mapping")?;
    let window: TimeWindow = from_js(window, "time window")?;
    KEPT.with_borrow(|kept| {
        let table = kept.as_ref().ok_or_else(|| {
            JsError::new(
                "no imported record is kept in this instance: import one with csvImportKeep",
            )
        })?;
        Measurement::from_table(table, &mapping, &window).map_err(js_error)
    })
}

/// The kept record under `mapping` and `window` against the instrument's design of the frame
/// `request` ([`crate::frame::measured::compare_design`]): the record decimated for the time
/// plots (display units), the error figures of each measured characteristic, the dynamic
/// figures of both sides, the notes.
#[wasm_bindgen(js_name = keptCompareDesign, unchecked_return_type = "DesignComparison")]
pub fn kept_compare_design(
    #[wasm_bindgen(unchecked_param_type = "ColumnMapping")] mapping: JsValue,
    #[wasm_bindgen(unchecked_param_type = "TimeWindow")] window: JsValue,
    #[wasm_bindgen(unchecked_param_type = "FrameRequest")] request: JsValue,
) -> Result<JsValue, JsError> {
    let m = kept_measurement(mapping, window)?;
    let request: crate::frame::FrameRequest = from_js(request, "frame request")?;
    to_js(&crate::frame::compare_design(&request, &m).map_err(js_error)?)
}

/// Drop import `handle` without a table (a cancelled or failed read); a spent handle is ignored.
#[wasm_bindgen(js_name = csvImportAbort)]
pub fn csv_import_abort(handle: u32) {
    IMPORTS.with_borrow_mut(|(_, imports)| imports.remove(&handle));
}

fn spent(handle: u32) -> JsError {
    JsError::new(&format!(
        "import {handle}: no such import (it has finished or was aborted); start a new one with \
         csvImportStart"
    ))
}

/// The mapping proposed from the header names and units ([`crate::data::guess_mapping`]):
/// `{time: {kind: "column", index} | {kind: "sample_rate", hz} | null, displacement, velocity,
/// acceleration, input}` with 0-based column indices or `null`.
#[wasm_bindgen(js_name = guessMapping, unchecked_return_type = "ColumnMapping")]
pub fn guess_mapping(
    #[wasm_bindgen(unchecked_param_type = "ImportedTable")] table: JsValue,
) -> Result<JsValue, JsError> {
    to_js(&guess(&table_from_js(table)?))
}

/// The measured record ([`Measurement::from_table`]): `t` (s, shifted by `window.offset`,
/// trimmed to `[window.start, window.end]`) and each mapped channel `{name, unit, values}` (or
/// `null`), with the `sampling` and `notes`.
#[wasm_bindgen(js_name = measurement, unchecked_return_type = "MeasuredRecord")]
pub fn measurement(
    #[wasm_bindgen(unchecked_param_type = "ImportedTable")] table: JsValue,
    #[wasm_bindgen(unchecked_param_type = "ColumnMapping")] mapping: JsValue,
    #[wasm_bindgen(unchecked_param_type = "TimeWindow")] window: JsValue,
) -> Result<JsValue, JsError> {
    to_js(&MeasuredRecord::from(&measured(table, mapping, window)?))
}

/// The dynamic figures of the measured record ([`Measurement::figures`]): step figures of the
/// displacement and the largest |acceleration| with its source. `options` overrides the step
/// thresholds (`{settling_band, steady_state_fraction, rise_low, rise_high}`, fractions).
#[wasm_bindgen(js_name = measuredFigures, unchecked_return_type = "MeasuredFigures")]
pub fn measured_figures(
    #[wasm_bindgen(unchecked_param_type = "ImportedTable")] table: JsValue,
    #[wasm_bindgen(unchecked_param_type = "ColumnMapping")] mapping: JsValue,
    #[wasm_bindgen(unchecked_param_type = "TimeWindow")] window: JsValue,
    #[wasm_bindgen(unchecked_optional_param_type = "StepOptions")] options: Option<JsValue>,
) -> Result<JsValue, JsError> {
    let m = measured(table, mapping, window)?;
    let o: StepOptions = match options.filter(|v| !v.is_undefined() && !v.is_null()) {
        Some(v) => from_js(v, "step options")?,
        None => StepOptions::default(),
    };
    to_js(&m.figures(&o).map_err(js_error)?)
}

/// The figures of a simulated trajectory `(t, z, a)` by the measured record's definitions
/// ([`trajectory_figures`], default step thresholds), to set beside [`measured_figures`].
#[wasm_bindgen(js_name = simulatedFigures, unchecked_return_type = "MeasuredFigures")]
pub fn simulated_figures(
    #[wasm_bindgen(unchecked_param_type = "Float64Array | number[]")] t: JsValue,
    #[wasm_bindgen(unchecked_param_type = "Float64Array | number[]")] z: JsValue,
    #[wasm_bindgen(unchecked_param_type = "Float64Array | number[]")] a: JsValue,
) -> Result<JsValue, JsError> {
    let (t, z, a) = (floats(&t, "t")?, floats(&z, "z")?, floats(&a, "a")?);
    to_js(&trajectory_figures(&t, &z, &a, &StepOptions::default()).map_err(js_error)?)
}

/// Measured `(tMeasured, yMeasured)` against simulated `(tSim, ySim)` ([`crate::data::compare()`]):
/// the simulation interpolated at the measured times of the common span; returns `{overlap,
/// figures, t, measured, simulated, residual}` (NRMSE fit %, maximum error %, RMSE, the study's
/// relative modelling error % and `passes` its 10 % criterion; samples as `Float64Array`s).
#[wasm_bindgen(js_name = compare, unchecked_return_type = "ComparisonArrays")]
pub fn compare(
    #[wasm_bindgen(unchecked_param_type = "Float64Array | number[]")] t_measured: JsValue,
    #[wasm_bindgen(unchecked_param_type = "Float64Array | number[]")] y_measured: JsValue,
    #[wasm_bindgen(unchecked_param_type = "Float64Array | number[]")] t_sim: JsValue,
    #[wasm_bindgen(unchecked_param_type = "Float64Array | number[]")] y_sim: JsValue,
) -> Result<JsValue, JsError> {
    let c = compare_series(
        &floats(&t_measured, "tMeasured")?,
        &floats(&y_measured, "yMeasured")?,
        &floats(&t_sim, "tSim")?,
        &floats(&y_sim, "ySim")?,
    )
    .map_err(js_error)?;
    to_js(&ComparisonArrays::from(&c))
}

/// The measurement of a JS table under a JS mapping and window.
pub(super) fn measured(
    table: JsValue,
    mapping: JsValue,
    window: JsValue,
) -> Result<Measurement, JsError> {
    let table = table_from_js(table)?;
    let mapping: ColumnMapping = from_js(mapping, "column mapping")?;
    let window: TimeWindow = from_js(window, "time window")?;
    Measurement::from_table(&table, &mapping, &window).map_err(js_error)
}

/// Read an `ImportedTable` back into the core's table. Its columns are `Float64Array`s that
/// cross as they are (10⁶ rows would be tens of MB as JSON text), so it is read from the JS
/// value itself (serde-wasm-bindgen), unlike every other request ([`from_js`]).
fn table_from_js(value: JsValue) -> Result<Table, JsError> {
    super::guard::check(&value, "table")?;
    let table: ImportedTable =
        crate::parse::deserialize("table", serde_wasm_bindgen::Deserializer::from(value))
            .map_err(js_error)?;
    table.to_table().map_err(|what| {
        js_error(Error::Invalid {
            what: format!("table: {what}"),
        })
    })
}
