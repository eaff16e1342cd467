//! The shape every JSON subcommand shares: read one request (FILE, `-` or stdin), run it,
//! print one JSON object; any failure is one line naming what is wrong. A running request
//! reports its progress on stderr every half second ([`Heartbeat`]: the fraction of its work
//! where the command counts it); the result is printed only when complete, so an interrupt
//! (SIGINT) leaves no partial output.

use std::io::{IsTerminal, Write};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::mpsc::{channel, RecvTimeoutError, Sender};
use std::sync::Arc;
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use serde::de::DeserializeOwned;
use serde::Serialize;
use servodyn::analysis::Counter;

/// How often a long request reports its progress (and the delay before its first report),
/// unless `SERVODYN_PROGRESS_MS` sets it (ms, [`HEARTBEAT_MS_RANGE`]).
const HEARTBEAT: Duration = Duration::from_millis(500);
/// The allowed `SERVODYN_PROGRESS_MS` (ms).
const HEARTBEAT_MS_RANGE: (u64, u64) = (10, 60_000);

/// The progress interval: `SERVODYN_PROGRESS_MS` (whole ms in [`HEARTBEAT_MS_RANGE`]) or
/// [`HEARTBEAT`]; another value is refused in one line.
fn heartbeat_interval() -> Result<Duration, String> {
    let Ok(text) = std::env::var("SERVODYN_PROGRESS_MS") else {
        return Ok(HEARTBEAT);
    };
    let (min, max) = HEARTBEAT_MS_RANGE;
    match text.trim().parse::<u64>() {
        Ok(ms) if (min..=max).contains(&ms) => Ok(Duration::from_millis(ms)),
        _ => Err(format!(
            "SERVODYN_PROGRESS_MS = {text:?}: expected a whole number of milliseconds in [{min}, {max}]"
        )),
    }
}

/// The work a running request has done, `(done, total)` units as its [`Counter`] last reported
/// them (`total` 0 until it reports): swept values for `sweep`, `influence` and `locus`,
/// objective evaluations for `optimize`.
#[derive(Default)]
struct Work {
    done: AtomicUsize,
    total: AtomicUsize,
}

impl Work {
    /// One progress line: `servodyn sweep: 37 % (740/2000), 1.2 s`, or `servodyn loop: working,
    /// 1.5 s` for a command that does not count its work.
    fn line(&self, name: &str, elapsed: Duration) -> String {
        let (done, total) = (
            self.done.load(Ordering::Relaxed),
            self.total.load(Ordering::Relaxed),
        );
        let seconds = elapsed.as_secs_f64();
        match (done.min(total) * 100).checked_div(total) {
            None => format!("servodyn {name}: working, {seconds:.1} s"),
            Some(percent) => {
                format!("servodyn {name}: {percent} % ({done}/{total}), {seconds:.1} s")
            }
        }
    }
}

/// A progress line on stderr every [`heartbeat_interval`] while a request runs, when stderr is a
/// terminal or `SERVODYN_PROGRESS=1` (scripts that read stderr see nothing otherwise): the
/// fraction of its work done where the command counts it ([`Work::line`]), else the time.
/// Every command's work is bounded by its budget (docs/robustness.md), so the lines end.
struct Heartbeat {
    stop: Sender<()>,
    thread: JoinHandle<()>,
}

impl Heartbeat {
    fn start(name: &str, work: Arc<Work>, interval: Duration) -> Option<Self> {
        let wanted = std::env::var("SERVODYN_PROGRESS")
            .map_or_else(|_| std::io::stderr().is_terminal(), |v| v == "1");
        if !wanted {
            return None;
        }
        let (stop, stopped) = channel::<()>();
        let name = name.to_string();
        let started = Instant::now();
        let thread = std::thread::spawn(move || {
            while let Err(RecvTimeoutError::Timeout) = stopped.recv_timeout(interval) {
                let _ = writeln!(std::io::stderr(), "{}", work.line(&name, started.elapsed()));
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
    run_counted(name, args, |request: &Req, _| run(request))
}

/// [`run`] for a command that counts its work: `run` reports `(done, total)` to the
/// [`Counter`] it is given, and the progress lines show the fraction.
pub fn run_counted<Req, Out>(
    name: &str,
    args: &[String],
    run: impl Fn(&Req, Counter) -> servodyn::Result<Out>,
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
    let work = Arc::new(Work::default());
    let heartbeat = Heartbeat::start(name, Arc::clone(&work), heartbeat_interval()?);
    let mut count = |done: usize, total: usize| {
        work.done.store(done, Ordering::Relaxed);
        work.total.store(total, Ordering::Relaxed);
    };
    let result = run(&request, &mut count).map_err(|e| e.to_string());
    if let Some(h) = heartbeat {
        h.end();
    }
    let result = result?;
    serde_json::to_string(&result).map_err(|e| format!("cannot write the result: {e}"))
}
