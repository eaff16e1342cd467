//! `servodyn`: the command line of the servodyn core (see `servodyn help`).

use std::io::Write;

#[path = "../cli/mod.rs"]
mod cli;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match cli::dispatch(&args) {
        Ok(out) => {
            // A closed pipe (e.g. `| head`) is not an error worth a panic.
            let mut stdout = std::io::stdout().lock();
            if writeln!(stdout, "{out}").is_err() {
                std::process::exit(1);
            }
        }
        Err(message) => {
            eprintln!("servodyn: {}", servodyn::error::one_line(&message));
            std::process::exit(1);
        }
    }
}
