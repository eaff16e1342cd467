//! The shape every JSON subcommand shares: read one request (FILE, `-` or stdin), run it,
//! print one JSON object; any failure is one line naming what is wrong.

use serde::de::DeserializeOwned;
use serde::Serialize;

/// Run subcommand `name` on `args` (at most one FILE): parse the request as `Req`, `run` it and
/// serialise the result.
pub fn run<Req, Out>(
    name: &str,
    args: &[String],
    run: impl Fn(&Req) -> servodyn::Result<Out>,
) -> Result<String, String>
where
    Req: DeserializeOwned,
    Out: Serialize,
{
    if args.len() > 1 {
        return Err(format!("{name} takes at most one FILE, got {}", args.len()));
    }
    let text = super::read_input(args.first().map(String::as_str))?;
    let request: Req =
        servodyn::parse::from_json(&format!("{name} request"), &text).map_err(|e| e.to_string())?;
    let result = run(&request).map_err(|e| e.to_string())?;
    serde_json::to_string(&result).map_err(|e| format!("cannot write the result: {e}"))
}
