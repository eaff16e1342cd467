//! Streaming import of delimited text (CSV/TSV) into numeric columns.
//!
//! [`TableParser`] takes the file in chunks of any size (a Web Worker pushes the slices of a
//! `File` and reports [`ParseProgress`] between them), so a million-row file never has to be
//! held twice. The first 64 KiB (or the whole file, if shorter) are buffered to sniff the
//! [`Dialect`]; after that only the unfinished last line of a chunk is kept. Tokenising is done
//! by the `csv` crate. A quoted field must not contain a line break (acquisition files never
//! have one): lines are the unit of chunking and of the line numbers in errors.

use serde::Serialize;

use super::dialect::{
    data_lines, parse_number, reader, significant_len, sniff, Dialect, NumberError, ParseOptions,
    MAX_HEADER_ROWS,
};
use super::header::{split_name_unit, unit_cell};
use crate::error::{in_range, Error, Result};

/// Bytes buffered before sniffing the dialect (unless the file ends first).
const SNIFF_BYTES: usize = 64 * 1024;

/// One column of a table.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Column {
    /// Name from the header, or `column N` (1-based) when there is none.
    pub name: String,
    /// Unit from the header ("s", "cm/s"), if it gave one.
    pub unit: Option<String>,
    /// The values, one per data row.
    pub values: Vec<f64>,
}

/// A parsed file: equal-length numeric columns.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Table {
    /// How the file was written (sniffed or forced).
    pub dialect: Dialect,
    /// The columns, left to right.
    pub columns: Vec<Column>,
    /// The 1-based line number of each data row in the file, for messages about rows.
    pub lines: Vec<usize>,
}

impl Table {
    /// Number of data rows.
    pub fn rows(&self) -> usize {
        self.lines.len()
    }
}

/// How far a streaming parse has got, for a progress bar.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct ParseProgress {
    /// Bytes pushed so far.
    pub bytes: u64,
    /// Data rows parsed so far (rows still buffered for sniffing are not counted).
    pub rows: usize,
}

/// Header and data accumulated once the dialect is known.
struct Body {
    dialect: Dialect,
    names: Vec<(String, Option<String>)>,
    header_seen: usize,
    header_line: usize,
    columns: Vec<Vec<f64>>,
    lines: Vec<usize>,
    skip_lines: usize,
    scratch: Vec<u8>,
    /// Reused buffers of `data_lines`: the data lines of a chunk and their file line numbers.
    kept: Vec<u8>,
    numbers: Vec<usize>,
}

/// A push parser for CSV/TSV; see the module doc. After an error every later call returns it.
pub struct TableParser {
    options: ParseOptions,
    pending: Vec<u8>,
    bytes: u64,
    lines_done: usize,
    bom_checked: bool,
    body: Option<Body>,
    failed: Option<Error>,
}

impl TableParser {
    /// A parser that sniffs what `options` leaves open.
    pub fn new(options: ParseOptions) -> Self {
        Self {
            options,
            pending: Vec::new(),
            bytes: 0,
            lines_done: 0,
            bom_checked: false,
            body: None,
            failed: None,
        }
    }

    /// Feed the next chunk of the file (any size, split anywhere).
    pub fn push(&mut self, chunk: &[u8]) -> Result<ParseProgress> {
        self.guarded(|p| {
            p.pending.extend_from_slice(chunk);
            p.bytes += chunk.len() as u64;
            p.advance(false)
        })
    }

    /// The file has ended: parse what is left and return the table.
    pub fn finish(mut self) -> Result<Table> {
        self.guarded(|p| p.advance(true))?;
        let body = match self.body {
            Some(b) if !b.lines.is_empty() => b,
            _ => {
                return Err(Error::Parse {
                    what: "no data rows: the file is empty or has only header or comment lines"
                        .to_string(),
                })
            }
        };
        let columns = body
            .columns
            .into_iter()
            .zip(body.names)
            .map(|(values, (name, unit))| Column { name, unit, values })
            .collect();
        Ok(Table {
            dialect: body.dialect,
            columns,
            lines: body.lines,
        })
    }

    fn guarded(
        &mut self,
        f: impl FnOnce(&mut Self) -> Result<ParseProgress>,
    ) -> Result<ParseProgress> {
        if let Some(e) = &self.failed {
            return Err(e.clone());
        }
        let out = f(self);
        if let Err(e) = &out {
            self.failed = Some(e.clone());
        }
        out
    }

    fn progress(&self) -> ParseProgress {
        ParseProgress {
            bytes: self.bytes,
            rows: self.body.as_ref().map_or(0, |b| b.lines.len()),
        }
    }

    /// Parse the complete lines buffered (all of them at the end of the file).
    fn advance(&mut self, at_end: bool) -> Result<ParseProgress> {
        if !self.bom_checked && (self.pending.len() >= 3 || at_end) {
            if self.pending.starts_with(b"\xEF\xBB\xBF") {
                self.pending.drain(..3);
            }
            self.bom_checked = true;
        }
        if self.body.is_none() {
            check_options(&self.options)?;
            if self.pending.len() < SNIFF_BYTES && !at_end {
                return Ok(self.progress());
            }
            // The first SNIFF_BYTES, cut after a line end when there is one.
            let cut = self.pending.len().min(SNIFF_BYTES);
            let cut = match self.pending[..cut].iter().rposition(|&b| b == b'\n') {
                Some(i) if !at_end || cut < self.pending.len() => i + 1,
                _ => cut,
            };
            let dialect = sniff(&self.pending[..cut], &self.options);
            self.body = Some(Body::new(dialect, self.options.skip_lines));
        }
        let end = if at_end {
            self.pending.len()
        } else {
            match self.pending.iter().rposition(|&b| b == b'\n') {
                Some(i) => i + 1,
                None => return Ok(self.progress()),
            }
        };
        if let Some(body) = self.body.as_mut() {
            body.read(&self.pending[..end], self.lines_done)?;
        }
        self.lines_done += self.pending[..end].iter().filter(|&&b| b == b'\n').count();
        self.pending.drain(..end);
        Ok(self.progress())
    }
}

fn check_options(options: &ParseOptions) -> Result<()> {
    if let Some(d) = options.delimiter {
        if !matches!(d, b',' | b';' | b'\t') {
            return Err(Error::Invalid {
                what: format!(
                    "options.delimiter must be ',', ';' or a tab, got {:?}",
                    char::from(d)
                ),
            });
        }
    }
    if let Some(h) = options.header_rows {
        in_range("options.header_rows", h as f64, 0.0, MAX_HEADER_ROWS as f64)?;
    }
    Ok(())
}

/// Parse a whole file held in memory (one push, then finish).
pub fn parse_table(bytes: &[u8], options: ParseOptions) -> Result<Table> {
    let mut parser = TableParser::new(options);
    parser.push(bytes)?;
    parser.finish()
}

/// Header text as a string: UTF-8 if it is, else Latin-1 (Windows acquisition software
/// writes "µm" as the single byte 0xB5).
fn text(bytes: &[u8]) -> String {
    match std::str::from_utf8(bytes) {
        Ok(s) => s.to_string(),
        Err(_) => bytes.iter().map(|&b| char::from(b)).collect(),
    }
}

/// A field holding a line break can only come from a quote: one left open (which swallows
/// the rows after it into one field) or a quoted line break. Neither is a number or a column
/// name; the message names the quote, in one line.
fn check_quotes(record: &csv::ByteRecord, line: usize) -> Result<()> {
    match record
        .iter()
        .position(|f| f.contains(&b'\n') || f.contains(&b'\r'))
    {
        Some(i) => Err(Error::Parse {
            what: format!(
                "line {line}, column {}: a quote (\") opens a field that runs past the end of \
                 the line: close the quote on the same line (a quote left open swallows the \
                 rows after it; line breaks inside a quoted field are not allowed)",
                i + 1
            ),
        }),
        None => Ok(()),
    }
}

/// A field quoted for an error message, cut to a readable length, on one line.
fn shown(bytes: &[u8]) -> String {
    let t: String = text(bytes)
        .chars()
        .map(|c| if c.is_control() { ' ' } else { c })
        .collect();
    if t.chars().count() > 40 {
        format!("'{}…'", t.chars().take(40).collect::<String>())
    } else {
        format!("'{t}'")
    }
}

impl Body {
    fn new(dialect: Dialect, skip_lines: usize) -> Self {
        Self {
            dialect,
            skip_lines,
            names: Vec::new(),
            header_seen: 0,
            header_line: 0,
            columns: Vec::new(),
            lines: Vec::new(),
            scratch: Vec::new(),
            kept: Vec::new(),
            numbers: Vec::new(),
        }
    }

    /// Read the records of `bytes`, whose first line is line `lines_before + 1` of the file.
    fn read(&mut self, bytes: &[u8], lines_before: usize) -> Result<()> {
        let mut kept = std::mem::take(&mut self.kept);
        let mut numbers = std::mem::take(&mut self.numbers);
        kept.clear();
        numbers.clear();
        data_lines(
            bytes,
            lines_before + 1,
            self.skip_lines,
            &mut kept,
            &mut numbers,
        );
        let result = self.read_kept(&kept, &numbers);
        self.kept = kept;
        self.numbers = numbers;
        result
    }

    /// Read the records of the data lines `kept`, the k-th of which is file line `numbers[k]`.
    fn read_kept(&mut self, kept: &[u8], numbers: &[usize]) -> Result<()> {
        // The tokenizer numbers the kept lines 1, 2, …; map back to the file's lines.
        let line_of = |r: &csv::ByteRecord| {
            let k = r.position().map_or(1, |p| p.line() as usize);
            numbers.get(k.saturating_sub(1)).copied().unwrap_or(k)
        };
        let mut rdr = reader(kept, self.dialect.delimiter_byte());
        let mut record = csv::ByteRecord::new();
        loop {
            let more = rdr
                .read_byte_record(&mut record)
                .map_err(|e| Error::Parse {
                    what: format!("line {}: {e}", line_of(&record)),
                })?;
            if !more {
                return Ok(());
            }
            if significant_len(&record) == 0 {
                continue; // a line of separators only
            }
            let line = line_of(&record);
            check_quotes(&record, line)?;
            if self.header_seen < self.dialect.header_rows {
                self.header(&record, line)?;
            } else {
                self.data(&record, line)?;
            }
        }
    }

    fn header(&mut self, record: &csv::ByteRecord, line: usize) -> Result<()> {
        if self.header_seen == 0 {
            let n = significant_len(record);
            self.names = (0..n).map(|i| split_name_unit(&text(&record[i]))).collect();
            self.header_line = line;
        } else {
            self.check_width(record, line)?;
            for (i, (_, unit)) in self.names.iter_mut().enumerate() {
                *unit = unit_cell(&text(&record[i])).or(unit.take());
            }
        }
        self.header_seen += 1;
        Ok(())
    }

    /// A record fits when it has at least one field per column and nothing but empty fields
    /// (trailing separators) beyond them; an empty field inside is a missing number.
    fn check_width(&self, record: &csv::ByteRecord, line: usize) -> Result<()> {
        let width = self.names.len();
        let n = if record.len() < width {
            record.len()
        } else {
            significant_len(record)
        };
        if n <= width && record.len() >= width {
            return Ok(());
        }
        let reference = if self.header_line > 0 {
            self.header_line
        } else {
            self.lines.first().copied().unwrap_or(line)
        };
        Err(Error::Parse {
            what: format!(
                "line {line}: expected {} fields (as in line {reference}), found {n}",
                self.names.len()
            ),
        })
    }

    fn data(&mut self, record: &csv::ByteRecord, line: usize) -> Result<()> {
        if self.columns.is_empty() {
            if self.names.is_empty() {
                let n = significant_len(record);
                self.names = (1..=n).map(|i| (format!("column {i}"), None)).collect();
            }
            for (i, (name, _)) in self.names.iter_mut().enumerate() {
                if name.is_empty() {
                    *name = format!("column {}", i + 1);
                }
            }
            self.columns = vec![Vec::new(); self.names.len()];
        }
        self.check_width(record, line)?;
        for (i, column) in self.columns.iter_mut().enumerate() {
            let field = &record[i];
            let value = parse_number(field, self.dialect.decimal_comma, &mut self.scratch)
                .map_err(|e| {
                    let found = match e {
                        NumberError::Empty => "an empty field".to_string(),
                        NumberError::NotUtf8 => "text that is not valid UTF-8".to_string(),
                        NumberError::NotNumber | NumberError::NotFinite => {
                            shown(field.trim_ascii())
                        }
                    };
                    let expected = if e == NumberError::NotFinite {
                        "a finite number"
                    } else {
                        "a number"
                    };
                    Error::Parse {
                        what: format!(
                            "line {line}, column {}: expected {expected}, found {found}",
                            i + 1
                        ),
                    }
                })?;
            column.push(value);
        }
        self.lines.push(line);
        Ok(())
    }
}
