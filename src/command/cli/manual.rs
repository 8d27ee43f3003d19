//! What is printed about the command line itself: `--completions SHELL`'s script and
//! `--man`'s page.

use super::Cli;
use crate::command::help;
use clap::{Command, CommandFactory};
use std::io::{self, Write};

/// `--completions SHELL`: the completion script.
pub fn completions(shell: clap_complete::Shell) -> Vec<u8> {
    let mut command = Cli::command();
    let mut out = Vec::new();
    clap_complete::generate(shell, &mut command, "scorelife-tui", &mut out);
    if shell == clap_complete::Shell::Zsh {
        zsh_value_names_escaped(&command, out)
    } else {
        out
    }
}

/// zsh's `_arguments` spec `--flag=[help]:message:action` splits at colons, and
/// clap_complete leaves those of a value name bare (`--basin-x`'s `VAR:LO:HI` then reads as
/// the message `VAR` and the action `LO`): they are escaped here, as it escapes the help's.
fn zsh_value_names_escaped(command: &Command, script: Vec<u8>) -> Vec<u8> {
    let Ok(mut text) = String::from_utf8(script) else {
        unreachable!("clap_complete writes UTF-8");
    };
    for arg in command.get_arguments() {
        for name in arg.get_value_names().into_iter().flatten() {
            if name.contains(':') {
                let escaped = name.replace(':', "\\:");
                text = text.replace(&format!("]:{name}:"), &format!("]:{escaped}:"));
            }
        }
    }
    text.into_bytes()
}

/// `--man`: the man page.
pub fn man_page() -> Vec<u8> {
    let mut out = Vec::new();
    // writing into memory cannot fail
    let _ = man(&mut out);
    out
}

/// The man page: clap's sections for the name, synopsis, description and flags, then
/// `help`'s sections.
fn man(out: &mut dyn Write) -> io::Result<()> {
    let page = clap_mangen::Man::new(Cli::command());
    page.render_title(out)?;
    page.render_name_section(out)?;
    page.render_synopsis_section(out)?;
    page.render_description_section(out)?;
    page.render_options_section(out)?;
    help::write_roff(out)?;
    page.render_version_section(out)
}
