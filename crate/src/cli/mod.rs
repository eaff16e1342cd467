//! Subcommands of the `servodyn` command line. Each lives in its own module and exposes
//! `run(args) -> Result<String, String>`: the text to print on success, or the one-line error.

pub mod analysis;
pub mod analyze;
pub mod catalogue;
pub mod control;
pub mod exercise;
pub mod fit;
pub mod frame;
pub mod json_command;
pub mod simulate;

/// Usage text listing every subcommand.
pub const USAGE: &str = "usage: servodyn <command> [args]\n\ncommands:\n  analyze [FILE]   analyse a JSON system description (FILE or stdin), print one JSON report\n  simulate [FILE]  simulate a drive (JSON request, FILE or stdin), print its trajectories\n  catalogue        print the block catalogue and the models' parameter metadata as JSON\n  fit [FILE]       fit model parameters to a measured record (JSON request), print the fit report\n  sweep [FILE]     sweep one parameter: responses, Bode, poles and figures of the family\n  influence [FILE] influence coefficients C = R_PCD/R_PCF ({\"preset\": \"table1\"} for the study's)\n  locus [FILE]     root locus against the loop gain or a parameter, precision-field intervals
  frame [FILE]     one frame of the instrument: the whole design in; time, Bode, Nyquist, roots, figures out
  loop [FILE]      a control loop: reference/disturbance responses, L, S, T, margins, Nyquist
  optimize [FILE]  tune controller or drive parameters: objective, bounds, constraints
  tune [FILE]      PID or PD2 gains for a target crossover frequency and phase margin
  compare [FILE]   several control laws on one drive: overshoot, decay, times, bandwidth, margins
  loss-flow [FILE] the loss-gradient correction that moves the poles into a precision field
  laws             print the control laws and their parameter metadata as JSON
  exercise check|evaluate|attain [FILE]
                   check an exercise document, evaluate a design against it, or check that
                   its goals are attainable within the free ranges";

/// Dispatch `args` (without the program name) to a subcommand.
pub fn dispatch(args: &[String]) -> Result<String, String> {
    match args.first().map(String::as_str) {
        Some("analyze") => analyze::run(&args[1..]),
        Some("simulate") => simulate::run(&args[1..]),
        Some("catalogue") => catalogue::run(&args[1..]),
        Some("fit") => fit::run(&args[1..]),
        Some("sweep") => analysis::sweep(&args[1..]),
        Some("influence") => analysis::influence(&args[1..]),
        Some("locus") => analysis::locus(&args[1..]),
        Some("frame") => frame::run(&args[1..]),
        Some("loop") => control::run_loop(&args[1..]),
        Some("optimize") => control::optimize(&args[1..]),
        Some("tune") => control::tune(&args[1..]),
        Some("compare") => control::compare(&args[1..]),
        Some("loss-flow") => control::loss_flow(&args[1..]),
        Some("laws") => control::laws(&args[1..]),
        Some("exercise") => exercise::run(&args[1..]),
        Some("-h") | Some("--help") | Some("help") => Ok(USAGE.to_string()),
        Some(other) => Err(format!("unknown command '{other}'\n{USAGE}")),
        None => Err(USAGE.to_string()),
    }
}

/// Read the whole input: the named file, or stdin when `path` is `None` or `-`.
pub fn read_input(path: Option<&str>) -> Result<String, String> {
    use std::io::Read;
    match path {
        Some(p) if p != "-" => {
            std::fs::read_to_string(p).map_err(|e| format!("cannot read {p}: {e}"))
        }
        _ => {
            let mut s = String::new();
            std::io::stdin()
                .read_to_string(&mut s)
                .map_err(|e| format!("cannot read stdin: {e}"))?;
            Ok(s)
        }
    }
}
