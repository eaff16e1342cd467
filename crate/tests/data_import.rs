//! Import of acquisition files (crate/src/data/{dialect,header,table,measurement}.rs): the
//! small files under tests/fixtures/data/, chunked parsing, a million rows, errors.

use servodyn::data::{
    guess_mapping, parse_table, split_name_unit, ColumnMapping, Measurement, ParseOptions, Role,
    Table, TableParser, TimeSource, TimeWindow,
};
use servodyn::Error;

fn read(name: &str) -> Vec<u8> {
    let path = format!(
        "{}/../tests/fixtures/data/{name}",
        env!("CARGO_MANIFEST_DIR")
    );
    std::fs::read(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

fn table(name: &str) -> Table {
    parse_table(&read(name), ParseOptions::default()).unwrap_or_else(|e| panic!("{name}: {e}"))
}

fn parse_error(name: &str) -> String {
    match parse_table(&read(name), ParseOptions::default()) {
        Err(Error::Parse { what }) => what,
        other => panic!("{name}: expected a parse error, got {other:?}"),
    }
}

fn names_units(t: &Table) -> Vec<(String, Option<String>)> {
    t.columns
        .iter()
        .map(|c| (c.name.clone(), c.unit.clone()))
        .collect()
}

fn nu(name: &str, unit: Option<&str>) -> (String, Option<String>) {
    (name.to_string(), unit.map(str::to_string))
}

#[test]
fn comma_file_with_three_unit_styles() {
    let t = table("comma_units.csv");
    assert_eq!(t.dialect.delimiter, ',');
    assert!(!t.dialect.decimal_comma);
    assert_eq!(t.dialect.header_rows, 1);
    assert_eq!(
        names_units(&t),
        vec![
            nu("t", Some("s")),
            nu("z", Some("cm")),
            nu("v", Some("cm/s")),
            nu("i", Some("A"))
        ]
    );
    assert_eq!(t.rows(), 5);
    assert_eq!(t.columns[0].values, vec![0.0, 0.001, 0.002, 0.003, 0.004]);
    assert_eq!(t.columns[1].values, vec![0.0, 0.5, 1.0, 1.5, 2.0]);
    assert_eq!(t.lines, vec![2, 3, 4, 5, 6]);
    let m = guess_mapping(&t);
    assert_eq!(m.time, Some(TimeSource::Column { index: 0 }));
    assert_eq!(
        (m.displacement, m.velocity, m.acceleration, m.input),
        (Some(1), Some(2), None, Some(3))
    );
}

#[test]
fn semicolon_decimal_comma_with_comments_and_blank_lines() {
    let t = table("semicolon_decimal_comma.csv");
    assert_eq!(t.dialect.delimiter, ';');
    assert!(t.dialect.decimal_comma);
    assert_eq!(names_units(&t)[2], nu("Beschleunigung", Some("cm/s²")));
    assert_eq!(t.columns[0].values, vec![0.0, 0.001, 0.002]);
    assert_eq!(t.columns[1].values, vec![0.0, 1.5, 2.25]);
    assert_eq!(t.columns[2].values, vec![12.5, -3.25, 1000.0]);
    // Line numbers count the comment and blank lines: data on lines 4, 7, 8.
    assert_eq!(t.lines, vec![4, 7, 8]);
    let m = guess_mapping(&t);
    assert_eq!(m.time, Some(TimeSource::Column { index: 0 }));
    assert_eq!((m.displacement, m.acceleration), (Some(1), Some(2)));
}

#[test]
fn tab_separated_decimal_comma_with_bom_and_crlf() {
    let t = table("tab_bom_crlf.tsv");
    assert_eq!(t.dialect.delimiter, '\t');
    assert_eq!(names_units(&t), vec![nu("t", None), nu("z", None)]);
    assert_eq!(t.columns[0].values, vec![0.5, 1.5, 2.5]);
    assert_eq!(t.columns[1].values, vec![2.25, 3.75, 4.0]);
    assert_eq!(t.lines, vec![2, 3, 4]);
}

#[test]
fn the_three_separator_conventions_of_the_brief() {
    for (text, delimiter) in [
        ("1,5;2,25\n3,5;4,75\n", ';'),
        ("1.5,2.25\n3.5,4.75\n", ','),
        ("1,5\t2,25\n3,5\t4,75\n", '\t'),
        (" 1.5 , 2.25\n3.5,\t4.75 \n", ','), // spaces around fields are ignored
    ] {
        let t = parse_table(text.as_bytes(), ParseOptions::default()).unwrap();
        assert_eq!(t.dialect.delimiter, delimiter, "{text:?}");
        assert_eq!(t.dialect.header_rows, 0);
        assert_eq!(t.columns[0].values, vec![1.5, 3.5], "{text:?}");
        assert_eq!(t.columns[1].values, vec![2.25, 4.75], "{text:?}");
    }
}

#[test]
fn file_without_header_gets_numbered_columns_and_a_guessed_time() {
    let t = table("no_header.csv");
    assert_eq!(t.dialect.header_rows, 0);
    assert_eq!(
        names_units(&t),
        vec![nu("column 1", None), nu("column 2", None)]
    );
    assert_eq!(t.columns[1].values, vec![1.5, 2.25, 2.5, 2.75]);
    let m = guess_mapping(&t);
    assert_eq!(m.time, Some(TimeSource::Column { index: 0 }));
    assert_eq!(m.displacement, Some(1));
}

#[test]
fn units_row_and_milliseconds() {
    let t = table("units_row.csv");
    assert_eq!(t.dialect.header_rows, 2);
    assert_eq!(
        names_units(&t),
        vec![nu("Time", Some("ms")), nu("Channel A", Some("cm"))]
    );
    let mapping = guess_mapping(&t);
    assert_eq!(mapping.time, Some(TimeSource::Column { index: 0 }));
    assert_eq!(mapping.displacement, Some(1), "by its unit cm");
    let m = Measurement::from_table(&t, &mapping, &TimeWindow::default()).unwrap();
    assert_eq!(m.t, vec![-0.005, -0.004, -0.003, -0.002]);
    assert!(m.sampling.uniform);
    assert!((m.sampling.dt_mean - 0.001).abs() < 1e-15);
}

#[test]
fn latin1_header_and_trailing_separator() {
    let t = table("latin1_trailing_sep.csv");
    assert_eq!(
        names_units(&t),
        vec![nu("t", Some("s")), nu("Weg", Some("µm"))]
    );
    assert_eq!(t.columns[0].values, vec![0.0, 0.5, 1.0]);
    assert_eq!(t.columns[1].values, vec![10.0, 20.0, 30.0]);
}

#[test]
fn single_column_with_a_sample_rate() {
    let t = table("single_column.txt");
    assert_eq!(t.columns.len(), 1);
    let mut mapping = guess_mapping(&t);
    assert_eq!(mapping.time, None, "no time column to guess");
    assert_eq!(mapping.displacement, Some(0));
    let unnamed = parse_table(b"1.5\n2.5\n", ParseOptions::default()).unwrap();
    assert_eq!(guess_mapping(&unnamed).displacement, Some(0));
    assert!(Measurement::from_table(&t, &mapping, &TimeWindow::default()).is_err());
    mapping.time = Some(TimeSource::SampleRate { hz: 4.0 });
    let m = Measurement::from_table(&t, &mapping, &TimeWindow::default()).unwrap();
    assert_eq!(m.t, vec![0.0, 0.25, 0.5, 0.75]);
    assert_eq!(m.displacement.unwrap().values, vec![1.5, 2.5, 3.5, 4.5]);
    mapping.time = Some(TimeSource::SampleRate { hz: -1.0 });
    assert!(matches!(
        Measurement::from_table(&t, &mapping, &TimeWindow::default()),
        Err(Error::OutOfRange { .. })
    ));
}

#[test]
fn header_name_and_unit_forms() {
    let cases = [
        ("t [s]", "t", Some("s")),
        ("z (cm)", "z", Some("cm")),
        ("v/cm/s", "v", Some("cm/s")),
        ("Weg in mm", "Weg", Some("mm")),
        (" time ", "time", None),
        ("a [cm/s^2]", "a", Some("cm/s^2")),
        ("x []", "x", None),
    ];
    for (cell, name, unit) in cases {
        assert_eq!(split_name_unit(cell), nu(name, unit), "{cell:?}");
    }
    use servodyn::data::guess_role;
    assert_eq!(guess_role("Zeit", None), Some(Role::Time));
    assert_eq!(guess_role("Position_2", None), Some(Role::Displacement));
    assert_eq!(guess_role("vel", None), Some(Role::Velocity));
    assert_eq!(guess_role("ch3", Some("cm/s/s")), Some(Role::Acceleration));
    assert_eq!(guess_role("Q", None), Some(Role::Input));
    assert_eq!(guess_role("temperature", Some("°C")), None);
}

#[test]
fn errors_name_the_line_and_what_was_expected() {
    assert_eq!(
        parse_error("bad_number.csv"),
        "line 17, column 3: expected a number, found 'abc'"
    );
    assert_eq!(
        parse_error("ragged.csv"),
        "line 4: expected 3 fields (as in line 1), found 2"
    );
    assert_eq!(
        parse_error("empty_field.csv"),
        "line 3, column 2: expected a number, found an empty field"
    );
    assert_eq!(
        parse_error("nan.csv"),
        "line 3, column 2: expected a finite number, found 'NaN'"
    );
    assert!(parse_error("header_only.csv").starts_with("no data rows"));
    assert!(parse_error("empty.csv").starts_with("no data rows"));
}

#[test]
fn time_must_increase_and_the_error_names_the_line() {
    let t = table("non_monotonic.csv");
    let mapping = guess_mapping(&t);
    // The guess declines a decreasing first column only when unnamed; here it is named t.
    assert_eq!(mapping.time, Some(TimeSource::Column { index: 0 }));
    match Measurement::from_table(&t, &mapping, &TimeWindow::default()) {
        Err(Error::Invalid { what }) => {
            assert!(
                what.starts_with("line 5: time 0.2 s is not after 0.3 s on line 4"),
                "{what}"
            )
        }
        other => panic!("expected an error, got {other:?}"),
    }
}

#[test]
fn non_uniform_time_is_allowed_and_reported() {
    let t = table("non_uniform.csv");
    let m = Measurement::from_table(&t, &guess_mapping(&t), &TimeWindow::default()).unwrap();
    assert!(!m.sampling.uniform);
    assert!((m.sampling.dt_max - 0.3).abs() < 1e-12);
    assert!(m
        .notes
        .iter()
        .any(|n| n.starts_with("non-uniform sampling")));
}

#[test]
fn offset_then_trim() {
    let t = table("non_uniform.csv"); // t = 0, 0.1, 0.2, 0.5, 0.6
    let mapping = guess_mapping(&t);
    let window = TimeWindow {
        offset: 0.1,
        start: Some(0.0),
        end: Some(0.45),
    };
    let m = Measurement::from_table(&t, &mapping, &window).unwrap();
    let expected = [0.0, 0.1, 0.4]; // file times 0.1, 0.2, 0.5 shifted by −0.1
    assert_eq!(m.t.len(), 3);
    for (a, b) in m.t.iter().zip(expected) {
        assert!((a - b).abs() < 1e-15, "{a} vs {b}");
    }
    assert_eq!(m.displacement.as_ref().unwrap().values, vec![1.0, 2.0, 3.0]);
    assert!(m.notes.iter().any(|n| n == "trimmed to 3 of 5 samples"));
    let narrow = TimeWindow {
        offset: 0.0,
        start: Some(0.25),
        end: Some(0.45),
    };
    assert!(Measurement::from_table(&t, &mapping, &narrow).is_err());
    let bad_column = ColumnMapping {
        velocity: Some(9),
        ..mapping
    };
    assert!(matches!(
        Measurement::from_table(&t, &bad_column, &TimeWindow::default()),
        Err(Error::OutOfRange { .. })
    ));
}

#[test]
fn chunks_split_anywhere_give_the_same_table() {
    let bytes = read("semicolon_decimal_comma.csv");
    let whole = table("semicolon_decimal_comma.csv");
    for size in [1, 2, 3, 5, 7, 64] {
        let mut parser = TableParser::new(ParseOptions::default());
        for chunk in bytes.chunks(size) {
            parser.push(chunk).unwrap();
        }
        assert_eq!(parser.finish().unwrap(), whole, "chunk size {size}");
    }
    // A BOM split over chunks, and the error of a bad file reached chunk by chunk.
    let mut parser = TableParser::new(ParseOptions::default());
    for chunk in read("tab_bom_crlf.tsv").chunks(1) {
        parser.push(chunk).unwrap();
    }
    assert_eq!(parser.finish().unwrap(), table("tab_bom_crlf.tsv"));
    let mut parser = TableParser::new(ParseOptions::default());
    let results: Vec<_> = read("bad_number.csv")
        .chunks(4)
        .map(|c| parser.push(c))
        .collect();
    assert!(
        results.iter().all(|r| r.is_ok()),
        "bad row still inside the sniffing buffer"
    );
    assert!(
        matches!(parser.finish(), Err(Error::Parse { what }) if what.starts_with("line 17, column 3"))
    );
}

#[test]
fn forced_options_override_sniffing() {
    let text = b"1;2\n3;4\n";
    let options = ParseOptions {
        delimiter: Some(b';'),
        header_rows: Some(1),
        skip_lines: 0,
    };
    let t = parse_table(text, options).unwrap();
    assert_eq!(names_units(&t), vec![nu("1", None), nu("2", None)]);
    assert_eq!(t.columns[0].values, vec![3.0]);
}

/// A million rows built in memory, pushed in 1 MiB chunks like a worker would; every value
/// is checked. (Release build, by hand: see the report for the time.)
#[test]
fn a_million_rows() {
    const N: usize = 1_000_000;
    let mut text = String::with_capacity(40 * N);
    text.push_str("t [s];z [cm];v [cm/s]\r\n");
    for k in 0..N {
        // t = k ms printed exactly; z, v decimal-comma values that are exact in binary.
        text.push_str(&format!(
            "{},{:03};{},5;-{},25\r\n",
            k / 1000,
            k % 1000,
            k % 97,
            k % 13
        ));
    }
    let mut parser = TableParser::new(ParseOptions::default());
    let mut last = None;
    for chunk in text.as_bytes().chunks(1 << 20) {
        last = Some(parser.push(chunk).unwrap());
    }
    let progress = last.unwrap();
    assert_eq!(progress.bytes, text.len() as u64);
    assert!(
        progress.rows > N - 100_000,
        "progress counts rows as they are parsed"
    );
    let t = parser.finish().unwrap();
    assert_eq!(t.rows(), N);
    assert_eq!(t.dialect.delimiter, ';');
    for k in 0..N {
        let expected_t = (k / 1000) as f64 + (k % 1000) as f64 / 1000.0;
        assert!(
            (t.columns[0].values[k] - expected_t).abs() < 1e-12,
            "row {k}"
        );
        assert_eq!(t.columns[1].values[k], (k % 97) as f64 + 0.5);
        assert_eq!(t.columns[2].values[k], -((k % 13) as f64) - 0.25);
        assert_eq!(t.lines[k], k + 2);
    }
    let m = Measurement::from_table(&t, &guess_mapping(&t), &TimeWindow::default()).unwrap();
    assert!(m.sampling.uniform);
    assert_eq!(m.t.len(), N);
}

#[test]
fn a_preamble_can_be_skipped() {
    let text = b"LabVIEW Measurement\nWriter_Version\t2\nChannels\t2\n***End_of_Header***\n\
                 X_Value\tz [cm]\n0\t1\n0,1\t2,5\n";
    assert!(parse_table(text, ParseOptions::default()).is_err());
    let options = ParseOptions {
        skip_lines: 4,
        ..ParseOptions::default()
    };
    let t = parse_table(text, options).unwrap();
    assert_eq!(
        names_units(&t),
        vec![nu("X_Value", None), nu("z", Some("cm"))]
    );
    assert_eq!(t.columns[1].values, vec![1.0, 2.5]);
    assert_eq!(t.lines, vec![6, 7]);
}

#[test]
fn forced_options_are_checked() {
    let bad = [
        ParseOptions {
            delimiter: Some(b'|'),
            ..ParseOptions::default()
        },
        ParseOptions {
            header_rows: Some(3),
            ..ParseOptions::default()
        },
    ];
    for options in bad {
        let mut parser = TableParser::new(options);
        assert!(parser.push(b"1,2\n").is_err(), "{options:?}");
        assert!(parser.finish().is_err(), "the error sticks");
    }
}
