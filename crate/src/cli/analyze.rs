//! `servodyn analyze [FILE]`: read a JSON system description (see `servodyn::description`),
//! print the `servodyn::report::Report` as one JSON object.

use servodyn::description::Description;
use servodyn::report::analyze;

/// Run the subcommand with its arguments (at most one: the file, `-` or none for stdin).
pub fn run(args: &[String]) -> Result<String, String> {
    if args.len() > 1 {
        return Err(format!(
            "analyze takes at most one FILE, got {}",
            args.len()
        ));
    }
    let text = super::read_input(args.first().map(String::as_str))?;
    let description = Description::from_json(&text).map_err(|e| e.to_string())?;
    let report = analyze(&description).map_err(|e| e.to_string())?;
    serde_json::to_string(&report).map_err(|e| format!("cannot write the report: {e}"))
}
