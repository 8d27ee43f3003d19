//! `scorelife-tui`: parse the flags into a [`Mode`], then run it.

use clap::error::ErrorKind;
use scorelife::command::cli::{self, Cli, CliError, one_line};
use scorelife::command::headless::{self, HeadlessError};
use scorelife::command::mode::Mode;
use scorelife::command::output::{self, OutputError};
use scorelife::command::sweep::{self, SweepError};
use scorelife::present::theme::{Theme, ThemeError};
use scorelife::tui::{self, ExplorerError};
use std::process::ExitCode;

fn main() -> ExitCode {
    let cli = match Cli::try_parse_args(std::env::args_os().collect()) {
        Ok(cli) => cli,
        Err(e) => {
            // `--preset ''` is an empty value, not a missing one (clap tells them apart only
            // by the words it prints)
            let empty_given = std::env::args_os()
                .skip(1)
                .any(|arg| arg.is_empty() || arg.as_encoded_bytes().ends_with(b"="));
            return match one_line(&e).or_else(|| cli::one_line_empty(&e, empty_given)) {
                Some(message) => fail(&message),
                None if output::stdout_was_closed()
                    && matches!(e.kind(), ErrorKind::DisplayHelp | ErrorKind::DisplayVersion) =>
                {
                    // help and version go to stdout: with nowhere to go they are an error
                    let flag = if e.kind() == ErrorKind::DisplayHelp {
                        "--help"
                    } else {
                        "--version"
                    };
                    fail(&format!("{flag}: stdout is closed"))
                }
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
        Err(failure) => fail(&failure.to_string()),
    }
}

/// Why a run ended without its result: the one line printed, with exit status 2.
#[derive(Debug, thiserror::Error)]
enum Failure {
    #[error(transparent)]
    Cli(#[from] CliError),
    #[error(transparent)]
    Output(#[from] OutputError),
    #[error(transparent)]
    Headless(#[from] HeadlessError),
    #[error(transparent)]
    Sweep(#[from] SweepError),
    #[error(transparent)]
    Theme(#[from] ThemeError),
    #[error(transparent)]
    Explorer(#[from] ExplorerError),
}

fn fail(message: &str) -> ExitCode {
    eprintln!("error: {message}");
    ExitCode::from(2)
}

fn run(cli: Cli) -> Result<(), Failure> {
    if let Some(shell) = cli.completions {
        return Ok(output::write_to_stdout(
            &format!("--completions {shell}"),
            &cli::completions(shell),
        )?);
    }
    if cli.man {
        return Ok(output::write_to_stdout("--man", &cli::man_page())?);
    }
    match cli.mode()? {
        Mode::Script(options) => Ok(tui::script::run(&options)?),
        Mode::Figure(options) => Ok(on_the_pool(|| headless::figure(&options))?),
        Mode::Basin(options) => Ok(on_the_pool(|| headless::basin(&options))?),
        Mode::Export(options) => Ok(on_the_pool(|| headless::export(&options))?),
        Mode::Json(options) => Ok(on_the_pool(|| headless::json(&options))?),
        // the rows are written here while the runs take the pool's threads
        Mode::Sweep(options) => Ok(sweep::run(&options)?),
        Mode::Merge(options) => Ok(sweep::merge(&options)?),
        Mode::BasinMerge(options) => Ok(headless::basin_merge(&options)?),
        Mode::Explore(options) => {
            // the theme is read and checked before the terminal is touched, so a bad one is
            // a plain one-line error on a normal screen
            let theme = Theme::load(options.theme.as_deref().unwrap_or("default"))?;
            Ok(tui::run(&options.start, theme)?)
        }
    }
}

/// Runs headless work on a thread of a rayon pool as wide as the machine, so that its serial
/// parts (the fits, the episode's own steps) take one of the pool's threads instead of a
/// third beside them: on two cores a third thread makes the pool's idle threads, spinning
/// before they sleep, take time from it (a 500-step episode ran about 12% faster so). Without
/// a pool the work runs here.
fn on_the_pool<T: Send>(work: impl FnOnce() -> T + Send) -> T {
    match rayon::ThreadPoolBuilder::new().build() {
        Ok(pool) => pool.install(work),
        Err(_) => work(),
    }
}
