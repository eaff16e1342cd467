//! Measured data and identification ([`crate::data`], [`crate::identify`]): chunked CSV/TSV
//! import, the column mapping, the measurement, its comparison with a simulation, its dynamic
//! figures; the fit is in [`super::fit`].
//!
//! A parsed table crosses as `ImportedTable` (`{dialect, columns: [{name, unit, values}],
//! lines}`, values as `Float64Array`, the file line of each row as `Uint32Array`) and is given
//! back as is to [`guess_mapping`], [`measurement`], [`measured_figures`] and [`fit`], so that a
//! worker can import a file and hand the table to the page (every array is transferable).
//! Mappings, windows and fit problems are plain objects read by serde (mirrors of the core's
//! types, with the same field names as the core's serialised records).

use js_sys::{Array, Float64Array, Object, Reflect, Uint32Array};
use serde::Deserialize;
use wasm_bindgen::prelude::*;

use super::records::to_js;
use super::time::arrays;
use super::{from_js, js_error};
use crate::data::{
    compare as compare_series, guess_mapping as guess, Column, ColumnMapping, Dialect, Measurement,
    ParseOptions, StepOptions, Table, TableParser, TimeSource, TimeWindow,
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
#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct ImportOptions {
    /// `","`, `";"` or `"\t"`.
    delimiter: Option<String>,
    /// 0, 1 or 2 header rows after the skipped lines.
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
    #[wasm_bindgen(unchecked_return_type = "ImportProgress")]
    pub fn push(&mut self, chunk: &[u8]) -> Result<JsValue, JsError> {
        let parser = self.parser.as_mut().ok_or_else(spent)?;
        to_js(&parser.push(chunk).map_err(js_error)?)
    }

    /// The file has ended: the table.
    #[wasm_bindgen(unchecked_return_type = "ImportedTable")]
    pub fn finish(&mut self) -> Result<JsValue, JsError> {
        let parser = self.parser.take().ok_or_else(spent)?;
        table_to_js(&parser.finish().map_err(js_error)?)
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
    to_js(&guess(&table_from_js(&table)?))
}

/// The measured record ([`Measurement::from_table`]): `t` (s, shifted by `window.offset`,
/// trimmed to `[window.start, window.end]`) and each mapped channel `{name, unit, values}` (or
/// `null`), with the `sampling` and `notes`.
#[wasm_bindgen(js_name = measurement, unchecked_return_type = "MeasuredRecord")]
pub fn measurement(
    #[wasm_bindgen(unchecked_param_type = "ImportedTable")] table: JsValue,
    #[wasm_bindgen(unchecked_param_type = "ColumnMapping")] mapping: JsValue,
    #[wasm_bindgen(unchecked_param_type = "TimeWindowInput")] window: JsValue,
) -> Result<JsValue, JsError> {
    let m = measured(&table, mapping, window)?;
    let object = arrays(&[("t", &m.t)])?;
    for (name, channel) in [
        ("displacement", &m.displacement),
        ("velocity", &m.velocity),
        ("acceleration", &m.acceleration),
        ("input", &m.input),
    ] {
        let value = match channel {
            Some(c) => column_to_js(c)?,
            None => JsValue::NULL,
        };
        set(&object, name, &value)?;
    }
    set(&object, "sampling", &to_js(&m.sampling)?)?;
    set(&object, "notes", &to_js(&m.notes)?)?;
    Ok(object)
}

/// The dynamic figures of the measured record ([`Measurement::figures`]): step figures of the
/// displacement and the largest |acceleration| with its source. `options` overrides the step
/// thresholds (`{settling_band, steady_state_fraction, rise_low, rise_high}`, fractions).
#[wasm_bindgen(js_name = measuredFigures, unchecked_return_type = "MeasuredFigures")]
pub fn measured_figures(
    #[wasm_bindgen(unchecked_param_type = "ImportedTable")] table: JsValue,
    #[wasm_bindgen(unchecked_param_type = "ColumnMapping")] mapping: JsValue,
    #[wasm_bindgen(unchecked_param_type = "TimeWindowInput")] window: JsValue,
    #[wasm_bindgen(unchecked_optional_param_type = "Partial<StepOptions>")] options: Option<
        JsValue,
    >,
) -> Result<JsValue, JsError> {
    let m = measured(&table, mapping, window)?;
    let mut o = StepOptions::default();
    if let Some(v) = options.filter(|v| !v.is_undefined() && !v.is_null()) {
        let given: StepOptionsInput = from_js(v, "step options")?;
        o.settling_band = given.settling_band.unwrap_or(o.settling_band);
        o.steady_state_fraction = given
            .steady_state_fraction
            .unwrap_or(o.steady_state_fraction);
        o.rise_low = given.rise_low.unwrap_or(o.rise_low);
        o.rise_high = given.rise_high.unwrap_or(o.rise_high);
    }
    to_js(&m.figures(&o).map_err(js_error)?)
}

/// Measured `(tMeasured, yMeasured)` against simulated `(tSim, ySim)` ([`crate::data::compare()`]):
/// the simulation interpolated at the measured times of the common span; returns `{overlap,
/// figures, t, measured, simulated, residual}` (NRMSE fit %, maximum error %, RMSE, the study's
/// relative modelling error % and `passes` its 10 % criterion; samples as `Float64Array`s).
#[wasm_bindgen(js_name = compare, unchecked_return_type = "Comparison")]
pub fn compare(
    t_measured: &[f64],
    y_measured: &[f64],
    t_sim: &[f64],
    y_sim: &[f64],
) -> Result<JsValue, JsError> {
    let c = compare_series(t_measured, y_measured, t_sim, y_sim).map_err(js_error)?;
    let object = arrays(&[
        ("t", &c.t),
        ("measured", &c.measured),
        ("simulated", &c.simulated),
        ("residual", &c.residual),
    ])?;
    set(&object, "overlap", &to_js(&c.overlap)?)?;
    set(&object, "figures", &to_js(&c.figures)?)?;
    Ok(object)
}

/// Mirror of [`StepOptions`], every field optional.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct StepOptionsInput {
    settling_band: Option<f64>,
    steady_state_fraction: Option<f64>,
    rise_low: Option<f64>,
    rise_high: Option<f64>,
}

/// Mirror of [`ColumnMapping`] (the shape `guessMapping` returns).
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct MappingInput {
    time: Option<TimeInput>,
    displacement: Option<usize>,
    velocity: Option<usize>,
    acceleration: Option<usize>,
    input: Option<usize>,
}

/// Mirror of [`TimeSource`].
#[derive(Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
enum TimeInput {
    Column { index: usize },
    SampleRate { hz: f64 },
}

/// Mirror of [`TimeWindow`]: `offset` (default 0), `start`, `end` (s, `null` = no limit).
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct WindowInput {
    #[serde(default)]
    offset: f64,
    start: Option<f64>,
    end: Option<f64>,
}

/// The measurement of a JS table under a JS mapping and window.
pub(super) fn measured(
    table: &JsValue,
    mapping: JsValue,
    window: JsValue,
) -> Result<Measurement, JsError> {
    let table = table_from_js(table)?;
    let m: MappingInput = from_js(mapping, "column mapping")?;
    let w: WindowInput = from_js(window, "time window")?;
    let mapping = ColumnMapping {
        time: m.time.map(|t| match t {
            TimeInput::Column { index } => TimeSource::Column { index },
            TimeInput::SampleRate { hz } => TimeSource::SampleRate { hz },
        }),
        displacement: m.displacement,
        velocity: m.velocity,
        acceleration: m.acceleration,
        input: m.input,
    };
    let window = TimeWindow {
        offset: w.offset,
        start: w.start,
        end: w.end,
    };
    Measurement::from_table(&table, &mapping, &window).map_err(js_error)
}

fn table_to_js(table: &Table) -> Result<JsValue, JsError> {
    let object = Object::new();
    let columns = Array::new();
    for c in &table.columns {
        columns.push(&column_to_js(c)?);
    }
    let lines: Vec<u32> = table.lines.iter().map(|&l| l as u32).collect();
    set(&object, "dialect", &to_js(&table.dialect)?)?;
    set(&object, "columns", &columns)?;
    set(&object, "lines", &Uint32Array::from(lines.as_slice()))?;
    Ok(object.into())
}

fn column_to_js(c: &Column) -> Result<JsValue, JsError> {
    let object = arrays(&[("values", &c.values)])?;
    set(&object, "name", &JsValue::from_str(&c.name))?;
    let unit = c.unit.as_deref().map_or(JsValue::NULL, JsValue::from_str);
    set(&object, "unit", &unit)?;
    Ok(object)
}

/// Mirror of [`Dialect`] as `table_to_js` writes it.
#[derive(Deserialize)]
struct DialectInput {
    delimiter: char,
    decimal_comma: bool,
    header_rows: usize,
}

/// Read an `ImportedTable` back; the columns must be `Float64Array`s of one length and `lines`
/// (optional; rows numbered from 1 without it) must have that length too.
fn table_from_js(value: &JsValue) -> Result<Table, JsError> {
    let bad = |what: &str| {
        js_error(Error::Invalid {
            what: format!("table: {what}"),
        })
    };
    let d: DialectInput = from_js(get(value, "dialect")?, "table.dialect")?;
    let columns_js = get(value, "columns")?;
    if !Array::is_array(&columns_js) {
        return Err(bad("columns must be an array"));
    }
    let mut columns = Vec::new();
    for (i, c) in Array::from(&columns_js).iter().enumerate() {
        let values = get(&c, "values")?
            .dyn_into::<Float64Array>()
            .map_err(|_| bad(&format!("columns[{i}].values must be a Float64Array")))?
            .to_vec();
        columns.push(Column {
            name: get(&c, "name")?.as_string().unwrap_or_default(),
            unit: get(&c, "unit")?.as_string(),
            values,
        });
    }
    let rows = columns.first().map_or(0, |c| c.values.len());
    if columns.is_empty() || columns.iter().any(|c| c.values.len() != rows) {
        return Err(bad("needs at least one column, all of the same length"));
    }
    let lines_js = get(value, "lines")?;
    let lines = if lines_js.is_undefined() || lines_js.is_null() {
        (1..=rows).collect()
    } else {
        let lines: Vec<usize> = lines_js
            .dyn_into::<Uint32Array>()
            .map_err(|_| bad("lines must be a Uint32Array"))?
            .to_vec()
            .into_iter()
            .map(|l| l as usize)
            .collect();
        if lines.len() != rows {
            return Err(bad("lines must have one entry per row"));
        }
        lines
    };
    if ![',', ';', '\t'].contains(&d.delimiter) {
        return Err(bad("dialect.delimiter must be ',', ';' or a tab"));
    }
    let mut dialect = Dialect::with_delimiter(d.delimiter as u8, d.header_rows);
    dialect.decimal_comma = d.decimal_comma;
    Ok(Table {
        dialect,
        columns,
        lines,
    })
}

fn get(object: &JsValue, name: &str) -> Result<JsValue, JsError> {
    Reflect::get(object, &JsValue::from_str(name))
        .map_err(|_| JsError::new(&format!("could not read the field {name}")))
}

fn set(object: &JsValue, name: &str, value: &JsValue) -> Result<(), JsError> {
    Reflect::set(object, &JsValue::from_str(name), value)
        .map(|_| ())
        .map_err(|_| JsError::new("could not build the result object"))
}
