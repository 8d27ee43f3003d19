//! `scorelife-tui`: parse the flags into a [`Mode`], then run it.

use clap::Parser;
use scorelife::command::cli::{self, Cli, one_line};
use scorelife::command::headless;
use scorelife::command::mode::Mode;
use scorelife::command::output::Target;
use scorelife::present::theme::Theme;
use scorelife::tui;
use std::process::ExitCode;

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            return match one_line(&e) {
                Some(message) => fail(&message),
                None => {
                    // help, version, an unknown flag (with clap's tip), a missing value:
                    // clap's own words and usage line, and its exit status (0 or 2)
                    let _ = e.print();
                    ExitCode::from(u8::try_from(e.exit_code()).unwrap_or(2))
                }
            };
        }
    };
    match run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => fail(&message),
    }
}

fn fail(message: &str) -> ExitCode {
    eprintln!("error: {message}");
    ExitCode::from(2)
}

fn run(cli: Cli) -> Result<(), String> {
    if let Some(shell) = cli.completions {
        return Target::Stdout.write("completions", &cli::completions(shell));
    }
    if cli.man {
        return Target::Stdout.write("man", &cli::man_page());
    }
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
            tui::run(&options.start, theme)
        }
    }
}
