//! The shape every JSON subcommand shares: read one request (FILE, `-` or stdin), run it,
//! print one JSON object; any failure is one line naming what is wrong. A request still running
//! after a second reports on stderr once a second ([`Heartbeat`]); the result is printed only
//! when complete, so an interrupt (SIGINT) leaves no partial output.

use std::io::{IsTerminal, Write};
use std::sync::mpsc::{channel, RecvTimeoutError, Sender};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use serde::de::DeserializeOwned;
use serde::Serialize;

/// How often a long request reports that it is still working.
const HEARTBEAT: Duration = Duration::from_secs(1);

/// `servodyn <command>: working, N s` on stderr once a second while a request runs, when stderr
/// is a terminal or `SERVODYN_PROGRESS=1` (scripts that read stderr see nothing otherwise).
/// Every command's work is bounded by its budget (docs/robustness.md), so the count ends.
struct Heartbeat {
    stop: Sender<()>,
    thread: JoinHandle<()>,
}

impl Heartbeat {
    fn start(name: &str) -> Option<Self> {
        let wanted = std::env::var("SERVODYN_PROGRESS")
            .map_or_else(|_| std::io::stderr().is_terminal(), |v| v == "1");
        if !wanted {
            return None;
        }
        let (stop, stopped) = channel::<()>();
        let name = name.to_string();
        let started = Instant::now();
        let thread = std::thread::spawn(move || {
            while let Err(RecvTimeoutError::Timeout) = stopped.recv_timeout(HEARTBEAT) {
                let seconds = started.elapsed().as_secs();
                let _ = writeln!(std::io::stderr(), "servodyn {name}: working, {seconds} s");
            }
        });
        Some(Self { stop, thread })
    }

    fn end(self) {
        let _ = self.stop.send(());
        let _ = self.thread.join();
    }
}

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
    let heartbeat = Heartbeat::start(name);
    let result = run(&request).map_err(|e| e.to_string());
    if let Some(h) = heartbeat {
        h.end();
    }
    let result = result?;
    serde_json::to_string(&result).map_err(|e| format!("cannot write the result: {e}"))
}
