//! What a command line announces before its work, without doing it: the estimate of the
//! rollout steps, the seconds and the memory `scorelife-tui` would work out for the same flags
//! (`command::headless::estimate`), whether or not it is large enough to be said aloud.
//! `benches/estimates.sh` sets it against the time the run takes.
//!
//!   cargo run --release --example estimate -- --system CliffWalking-v1 --figure dp \
//!       --order 12 --export /tmp/dp.svg
//!
//! prints one line: `seconds steps bytes` (the flags are the binary's; a bad one is its
//! one-line error, exit 2).

use scorelife::command::cli::{Cli, one_line};
use scorelife::command::headless;
use std::process::ExitCode;

fn main() -> ExitCode {
    let cli = match Cli::try_parse_args(std::env::args_os().collect()) {
        Ok(cli) => cli,
        Err(e) => {
            eprintln!("error: {}", one_line(&e).unwrap_or_else(|| e.to_string()));
            return ExitCode::from(2);
        }
    };
    let mode = match cli.mode() {
        Ok(mode) => mode,
        Err(message) => {
            eprintln!("error: {message}");
            return ExitCode::from(2);
        }
    };
    match headless::estimate(&mode) {
        Some(estimate) => {
            println!(
                "{} {} {}",
                estimate.seconds(),
                estimate.steps,
                estimate.bytes
            );
            ExitCode::SUCCESS
        }
        None => {
            eprintln!("error: this mode estimates each of its runs apart (a sweep) or none");
            ExitCode::from(2)
        }
    }
}
