//! Measured data and identification ([`crate::data`], [`crate::identify`]): chunked CSV/TSV
//! import, the column mapping, the measurement, its comparison with a simulation, its dynamic
//! figures; the fit is in [`super::fit`].
//!
//! A parsed table crosses as `ImportedTable` (`{dialect, columns: [{name, unit, values}],
//! lines}`, values as `Float64Array`, the file line of each row as `Uint32Array`) and is given
//! back as is to [`guess_mapping`], [`measurement`], [`measured_figures`] and [`fit`], so that a
//! worker can import a file and hand the table to the page (every array is transferable).
//! Mappings, windows, step options and fit problems are the core's own types read by serde.

use serde::{Deserialize, Serialize};
use tsify::Tsify;
use wasm_bindgen::prelude::*;

use super::arrays::{ComparisonArrays, ImportedTable, MeasuredRecord};
use super::records::to_js;
use super::{from_js, js_error};
use crate::data::measurement::trajectory_figures;
use crate::data::{
    compare as compare_series, guess_mapping as guess, ColumnMapping, Measurement, ParseOptions,
    StepOptions, Table, TableParser, TimeWindow,
};
use crate::error::Error;

/// A streaming CSV/TSV import ([`TableParser`]): `new CsvImport(options?)`, then `push` each
/// chunk of the file's bytes (any size, split anywhere), then `finish`. After an error every
/// later call throws the same error; after `finish` the object is spent.
#[wasm_bindgen(js_name = CsvImport)]
pub struct CsvImport {
    parser: Option<TableParser>,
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

#[wasm_bindgen(js_class = CsvImport)]
impl CsvImport {
    /// A parser; `options` (`{delimiter?, header_rows?, skip_lines?}`) forces what it gives.
    #[wasm_bindgen(constructor)]
    pub fn new(
        #[wasm_bindgen(unchecked_optional_param_type = "ImportOptions")] options: Option<JsValue>,
    ) -> Result<CsvImport, JsError> {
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
                    what: format!("options.delimiter: '{other}' is not one of ',', ';', tab"),
                }))
            }
        };
        Ok(CsvImport {
            parser: Some(TableParser::new(ParseOptions {
                delimiter,
                header_rows: options.header_rows,
                skip_lines: options.skip_lines,
            })),
        })
    }

    /// Feed the next chunk; returns `{bytes, rows}` so far (rows buffered for sniffing are not
    /// counted yet). Throws on the first line that does not fit, naming its line number.
    #[wasm_bindgen(unchecked_return_type = "ParseProgress")]
    pub fn push(&mut self, chunk: &[u8]) -> Result<JsValue, JsError> {
        let parser = self.parser.as_mut().ok_or_else(spent)?;
        to_js(&parser.push(chunk).map_err(js_error)?)
    }

    /// The file has ended: the table.
    #[wasm_bindgen(unchecked_return_type = "ImportedTable")]
    pub fn finish(&mut self) -> Result<JsValue, JsError> {
        let parser = self.parser.take().ok_or_else(spent)?;
        to_js(&ImportedTable::from(&parser.finish().map_err(js_error)?))
    }

    /// The file has ended: the table, kept in this instance ([`MeasuredTable`]).
    #[wasm_bindgen(js_name = finishTable)]
    pub fn finish_table(&mut self) -> Result<MeasuredTable, JsError> {
        let parser = self.parser.take().ok_or_else(spent)?;
        Ok(MeasuredTable {
            table: parser.finish().map_err(js_error)?,
        })
    }
}

fn spent() -> JsError {
    JsError::new("this CsvImport has finished; create a new one for another file")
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
pub fn simulated_figures(t: &[f64], z: &[f64], a: &[f64]) -> Result<JsValue, JsError> {
    to_js(&trajectory_figures(t, z, a, &StepOptions::default()).map_err(js_error)?)
}

/// Measured `(tMeasured, yMeasured)` against simulated `(tSim, ySim)` ([`crate::data::compare()`]):
/// the simulation interpolated at the measured times of the common span; returns `{overlap,
/// figures, t, measured, simulated, residual}` (NRMSE fit %, maximum error %, RMSE, the study's
/// relative modelling error % and `passes` its 10 % criterion; samples as `Float64Array`s).
#[wasm_bindgen(js_name = compare, unchecked_return_type = "ComparisonArrays")]
pub fn compare(
    t_measured: &[f64],
    y_measured: &[f64],
    t_sim: &[f64],
    y_sim: &[f64],
) -> Result<JsValue, JsError> {
    let c = compare_series(t_measured, y_measured, t_sim, y_sim).map_err(js_error)?;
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

/// Read an `ImportedTable` back into the core's table.
fn table_from_js(value: JsValue) -> Result<Table, JsError> {
    let table: ImportedTable = from_js(value, "table")?;
    table.to_table().map_err(|what| {
        js_error(Error::Invalid {
            what: format!("table: {what}"),
        })
    })
}

/// An imported table kept in this WebAssembly instance (`CsvImport.finishTable()`): the
/// worker that imported a record answers every comparison and fit from it, so a 10⁶-row record
/// crosses to JavaScript never, and to the page only as the decimated overlay.
#[wasm_bindgen(js_name = MeasuredTable)]
pub struct MeasuredTable {
    table: Table,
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

#[wasm_bindgen(js_class = MeasuredTable)]
impl MeasuredTable {
    /// Dialect, column names and units, rows, guessed mapping.
    #[wasm_bindgen(unchecked_return_type = "TableSummary")]
    pub fn summary(&self) -> Result<JsValue, JsError> {
        to_js(&TableSummary {
            dialect: self.table.dialect,
            columns: self
                .table
                .columns
                .iter()
                .map(|c| ColumnName {
                    name: c.name.clone(),
                    unit: c.unit.clone(),
                })
                .collect(),
            rows: self.table.rows(),
            mapping: guess(&self.table),
        })
    }

    /// The record under `mapping` and `window` against the instrument's design of the frame
    /// `request` ([`crate::frame::measured::compare_design`]): the record decimated for the
    /// time plots (display units), the error figures of each measured characteristic, the
    /// dynamic figures of both sides, the notes.
    #[wasm_bindgen(js_name = compareDesign, unchecked_return_type = "DesignComparison")]
    pub fn compare_design(
        &self,
        #[wasm_bindgen(unchecked_param_type = "ColumnMapping")] mapping: JsValue,
        #[wasm_bindgen(unchecked_param_type = "TimeWindow")] window: JsValue,
        #[wasm_bindgen(unchecked_param_type = "FrameRequest")] request: JsValue,
    ) -> Result<JsValue, JsError> {
        let m = self.measurement(mapping, window)?;
        let request: crate::frame::FrameRequest = from_js(request, "frame request")?;
        to_js(&crate::frame::compare_design(&request, &m).map_err(js_error)?)
    }
}

impl MeasuredTable {
    /// The measurement of the kept table under a JS mapping and window.
    pub(super) fn measurement(
        &self,
        mapping: JsValue,
        window: JsValue,
    ) -> Result<Measurement, JsError> {
        let mapping: ColumnMapping = from_js(mapping, "column mapping")?;
        let window: TimeWindow = from_js(window, "time window")?;
        Measurement::from_table(&self.table, &mapping, &window).map_err(js_error)
    }
}
