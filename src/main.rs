//! `scorelife-tui`: parse the flags, then run a headless mode or the explorer.

use clap::Parser;
use clap::error::ErrorKind;
use scorelife::cli::{Cli, one_line};
use scorelife::headless;
use std::process::ExitCode;

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("error: {message}");
            ExitCode::from(2)
        }
    }
}

fn run() -> Result<(), String> {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) if matches!(e.kind(), ErrorKind::DisplayHelp | ErrorKind::DisplayVersion) => {
            e.print().map_err(|e| e.to_string())?;
            return Ok(());
        }
        Err(e) => return Err(one_line(&e)),
    };
    let params = cli.params().map_err(|e| e.to_string())?;
    if let Some(target) = &cli.json {
        return headless::json(&cli, &params, target);
    }
    let (episode, curve) = headless::run_episode(&params, cli.steps)?;
    println!(
        "state {:?} after {} steps: J* = {:.6} at l* = {:.6}; S_poly min {:.6} at {:.6}",
        episode.state,
        episode.steps(),
        curve.exact_min.value,
        curve.exact_min.l,
        curve.poly.min.value,
        curve.poly.min.l
    );
    Ok(())
}
