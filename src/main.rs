//! `scorelife-tui`: parse the flags into a [`Mode`], then run it.

use clap::Parser;
use clap::error::ErrorKind;
use scorelife::command::cli::{Cli, one_line};
use scorelife::command::headless;
use scorelife::command::mode::Mode;
use scorelife::present::theme::Theme;
use scorelife::tui;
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
    match cli.mode()? {
        Mode::Script(options) => tui::script::run(&options),
        Mode::Figure(options) => headless::figure(&options),
        Mode::Basin(options) => headless::basin(&options),
        Mode::Export(options) => headless::export(&options),
        Mode::Json(options) => headless::json(&options),
        Mode::Explore(options) => {
            // the theme is read and checked before the terminal is touched, so a bad one is
            // a plain one-line error on a normal screen
            let theme = Theme::load(options.theme.as_deref().unwrap_or("default"))?;
            tui::run(options.params, theme)
        }
    }
}
