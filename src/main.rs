//! `scorelife-tui`: parse the flags, then run a headless mode or the explorer.

use clap::Parser;
use clap::error::ErrorKind;
use scorelife::command::cli::{Cli, one_line};
use scorelife::command::headless;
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
    let params = cli.params().map_err(|e| e.to_string())?;
    if let Some(script) = &cli.script {
        if let Some(other) = [
            cli.figure.is_some().then_some("--figure"),
            cli.export.is_some().then_some("--export"),
            cli.json.is_some().then_some("--json"),
        ]
        .into_iter()
        .flatten()
        .next()
        {
            return Err(format!(
                "--script {}: cannot be combined with {other}",
                script.display()
            ));
        }
        return tui::script::run(&cli, &params);
    }
    if let Some(flag) = [
        cli.snapshot.is_some().then_some("--snapshot"),
        cli.size.is_some().then_some("--size"),
    ]
    .into_iter()
    .flatten()
    .next()
    {
        return Err(format!("{flag}: expected --script FILE beside it"));
    }
    if let Some(name) = cli.figure {
        return headless::figure(&cli, &params, name);
    }
    if cli.export.is_some() {
        return headless::export(&cli, &params);
    }
    if let Some(target) = &cli.json {
        return headless::json(&cli, &params, target);
    }
    // the theme is read and checked before the terminal is touched, so a bad one is a
    // plain one-line error on a normal screen
    let theme = Theme::load(cli.theme.as_deref().unwrap_or("default"))?;
    tui::run(params, theme)
}
