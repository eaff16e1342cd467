//! How a delimited text file is written: separator, decimal mark, header rows; and sniffing them.
//!
//! Acquisition software writes comma-, semicolon- or tab-separated text. A decimal comma
//! (`1,5`) is only possible when the separator is not a comma, so with `;` or tab separators a
//! `,` inside a number is read as the decimal mark; with `,` separators it never is.

use serde::{Deserialize, Serialize};

/// The separators tried when sniffing, in order of preference: a file whose first lines split
/// consistently on tab wins over `;`, which wins over `,` (a decimal-comma file "1,5;2,25"
/// splits into more fields on `,` but those fields are not numbers).
const CANDIDATES: [u8; 3] = [b'\t', b';', b','];

/// At most this many header rows: the names, then optionally a units row ("(s),(cm)").
pub const MAX_HEADER_ROWS: usize = 2;

/// How many records of the first lines are looked at when sniffing.
const SNIFF_RECORDS: usize = 64;

/// The dialect of a delimited file.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct Dialect {
    /// Field separator: `,`, `;` or `\t`.
    pub delimiter: char,
    /// Whether `,` inside a number is the decimal mark (true for `;` and tab separators).
    pub decimal_comma: bool,
    /// Rows before the data: 0 (no header), 1 (names, possibly with units) or 2 (names, units).
    pub header_rows: usize,
}

impl Dialect {
    /// The dialect for a separator; the decimal comma follows from it (see the module doc).
    pub fn with_delimiter(delimiter: u8, header_rows: usize) -> Self {
        Self {
            delimiter: char::from(delimiter),
            decimal_comma: delimiter != b',',
            header_rows,
        }
    }

    /// The separator as the byte the tokenizer uses.
    pub(crate) fn delimiter_byte(&self) -> u8 {
        // The delimiter is always one of the ASCII candidates, so this is lossless.
        self.delimiter as u8
    }
}

/// Choices that override sniffing; the defaults sniff everything.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct ParseOptions {
    /// Force the separator (`b','`, `b';'` or `b'\t'`).
    pub delimiter: Option<u8>,
    /// Force the number of header rows (0, 1 or 2), counted after the skipped lines.
    pub header_rows: Option<usize>,
    /// Ignore the first lines of the file (a logger's preamble that is not `#`-commented).
    pub skip_lines: usize,
}

/// Why a field is not a usable number.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum NumberError {
    Empty,
    NotUtf8,
    NotNumber,
    NotFinite,
}

/// Parse one field, surrounding whitespace ignored, as a finite number. `scratch` is reused
/// to rewrite a decimal comma.
pub(crate) fn parse_number(
    field: &[u8],
    decimal_comma: bool,
    scratch: &mut Vec<u8>,
) -> Result<f64, NumberError> {
    let field = field.trim_ascii();
    if field.is_empty() {
        return Err(NumberError::Empty);
    }
    let bytes = if decimal_comma && field.contains(&b',') {
        scratch.clear();
        scratch.extend(field.iter().map(|&b| if b == b',' { b'.' } else { b }));
        scratch.as_slice()
    } else {
        field
    };
    let text = std::str::from_utf8(bytes).map_err(|_| NumberError::NotUtf8)?;
    let value: f64 = text.parse().map_err(|_| NumberError::NotNumber)?;
    if value.is_finite() {
        Ok(value)
    } else {
        Err(NumberError::NotFinite)
    }
}

/// The lines of `bytes` that can hold data, appended to `kept` with `\n` line ends: blank
/// lines, comment lines (`#` after optional whitespace) and the file's first `skip_lines`
/// lines are left out, and a `\r\n` end becomes `\n`. `numbers` gets the 1-based file line
/// number of each kept line, the first line of `bytes` being line `first_line`. Done here rather than by the tokenizer so that
/// line numbers stay exact (the tokenizer's record positions do not count skipped lines).
pub(crate) fn data_lines(
    bytes: &[u8],
    first_line: usize,
    skip_lines: usize,
    kept: &mut Vec<u8>,
    numbers: &mut Vec<usize>,
) {
    for (i, line) in bytes.split_inclusive(|&b| b == b'\n').enumerate() {
        if first_line + i <= skip_lines {
            continue;
        }
        let body = line.strip_suffix(b"\n").unwrap_or(line);
        let body = body.strip_suffix(b"\r").unwrap_or(body);
        match body.iter().find(|b| !b.is_ascii_whitespace()) {
            None | Some(b'#') => continue,
            Some(_) => {}
        }
        kept.extend_from_slice(body);
        kept.push(b'\n');
        numbers.push(first_line + i);
    }
}

/// A csv tokenizer over data lines (see [`data_lines`]): rows of differing length allowed
/// (their width is checked by the caller). Fields are not trimmed here (the csv crate's trim
/// allocates per record); [`parse_number`] and the header parsing ignore surrounding spaces.
pub(crate) fn reader(bytes: &[u8], delimiter: u8) -> csv::Reader<&[u8]> {
    csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .delimiter(delimiter)
        .from_reader(bytes)
}

/// The fields of a record that matter: trailing blank fields (a trailing separator) dropped.
pub(crate) fn significant_len(record: &csv::ByteRecord) -> usize {
    let mut n = record.len();
    while n > 0 && record[n - 1].trim_ascii().is_empty() {
        n -= 1;
    }
    n
}

/// Whether every significant field of `record` is a number in this decimal convention.
fn all_numeric(record: &csv::ByteRecord, decimal_comma: bool, scratch: &mut Vec<u8>) -> bool {
    let n = significant_len(record);
    n > 0 && (0..n).all(|i| parse_number(&record[i], decimal_comma, scratch).is_ok())
}

/// Whether no significant field of `record` is a number (a units row such as "(s);(cm)").
fn none_numeric(record: &csv::ByteRecord, decimal_comma: bool, scratch: &mut Vec<u8>) -> bool {
    let n = significant_len(record);
    (0..n).all(|i| parse_number(&record[i], decimal_comma, scratch).is_err())
}

/// How well one separator explains the sample.
struct Candidate {
    delimiter: u8,
    fields: usize,
    numeric_rows: usize,
    header_rows: usize,
}

fn evaluate(sample: &[u8], delimiter: u8, skip_lines: usize) -> Candidate {
    let decimal_comma = delimiter != b',';
    let mut scratch = Vec::new();
    let mut records = Vec::new();
    let (mut lines, mut numbers) = (Vec::new(), Vec::new());
    data_lines(sample, 1, skip_lines, &mut lines, &mut numbers);
    let mut rdr = reader(&lines, delimiter);
    let mut record = csv::ByteRecord::new();
    while records.len() < SNIFF_RECORDS && matches!(rdr.read_byte_record(&mut record), Ok(true)) {
        if significant_len(&record) > 0 {
            records.push(record.clone());
        }
    }
    // Header rows: a first row that is not all numbers; then a units row with no number at all.
    let mut header_rows = 0;
    if let Some(first) = records.first() {
        if !all_numeric(first, decimal_comma, &mut scratch) {
            header_rows = 1;
            if let Some(second) = records.get(1) {
                if none_numeric(second, decimal_comma, &mut scratch) {
                    header_rows = 2;
                }
            }
        }
    }
    let data = records.get(header_rows..).unwrap_or(&[]);
    let fields = data.first().map_or(0, significant_len);
    let numeric_rows = data
        .iter()
        .filter(|r| significant_len(r) == fields && all_numeric(r, decimal_comma, &mut scratch))
        .count();
    Candidate {
        delimiter,
        fields,
        numeric_rows,
        header_rows,
    }
}

/// Sniff the dialect from the first lines of a file (`sample`, BOM already removed).
///
/// Each candidate separator tokenizes the sample; leading rows that are not all numbers are
/// header rows (at most [`MAX_HEADER_ROWS`]); the separator giving the most numeric data rows
/// of a consistent width of at least two fields wins, ties going to tab, then `;`, then `,`.
/// If no separator yields two or more numeric fields the file is read as a single column.
/// What `options` forces (separator, header rows, skipped lines) is taken as given.
///
/// Sniffing never fails: a file it cannot make sense of is read with `,` and the parser then
/// reports the first line that does not fit, with its line number.
pub fn sniff(sample: &[u8], options: &ParseOptions) -> Dialect {
    let mut dialect = sniff_delimiter(sample, options);
    if let Some(h) = options.header_rows {
        dialect.header_rows = h;
    }
    dialect
}

fn sniff_delimiter(sample: &[u8], options: &ParseOptions) -> Dialect {
    let skip = options.skip_lines;
    let candidates: Vec<Candidate> = match options.delimiter {
        Some(d) => vec![evaluate(sample, d, skip)],
        None => CANDIDATES
            .iter()
            .map(|&d| evaluate(sample, d, skip))
            .collect(),
    };
    let best = |min_fields: usize| {
        candidates
            .iter()
            .filter(|c| c.fields >= min_fields && c.numeric_rows > 0)
            // max_by_key keeps the last maximum; iterate reversed so ties go to the preferred.
            .rev()
            .max_by_key(|c| c.numeric_rows)
    };
    match best(2).or_else(|| best(1)) {
        Some(c) => Dialect::with_delimiter(c.delimiter, c.header_rows),
        None => {
            let fallback = candidates.last().map_or(b',', |c| c.delimiter);
            let header_rows = candidates.last().map_or(0, |c| c.header_rows);
            Dialect::with_delimiter(fallback, header_rows)
        }
    }
}
