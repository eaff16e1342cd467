//! `servodyn fit [FILE]`: fit model parameters to a measured record (JSON request, see
//! `servodyn::identify`), print the fit report as one JSON object. Besides the library's
//! `data.csv` (the file's text) the CLI accepts `data.path`, a CSV/TSV file read relative to the
//! working directory.

use servodyn::identify::FitRequest;

/// Run the subcommand with its arguments (at most one: the file, `-` or none for stdin).
pub fn run(args: &[String]) -> Result<String, String> {
    if args.len() > 1 {
        return Err(format!("fit takes at most one FILE, got {}", args.len()));
    }
    let text = super::read_input(args.first().map(String::as_str))?;
    let mut value: serde_json::Value =
        serde_json::from_str(&text).map_err(|e| format!("invalid fit request: {e}"))?;
    if let Some(data) = value.get_mut("data").and_then(|d| d.as_object_mut()) {
        if let Some(path) = data.remove("path") {
            if data.contains_key("csv") {
                return Err("invalid fit request: data: give either csv or path, not both".into());
            }
            let path = path
                .as_str()
                .ok_or("invalid fit request: data.path must be a string")?;
            let csv = std::fs::read_to_string(path)
                .map_err(|e| format!("data.path: cannot read {path}: {e}"))?;
            data.insert("csv".into(), csv.into());
        }
    }
    let request: FitRequest =
        servodyn::parse::deserialize("fit request", value).map_err(|e| e.to_string())?;
    let report = request.run().map_err(|e| e.to_string())?;
    serde_json::to_string(&report).map_err(|e| format!("cannot write the result: {e}"))
}
