//! Prints docs/usage.md, the command line's manual, from the flag definitions themselves:
//! `cargo run --example usage > docs/usage.md`. A test in tests/it/docs.rs fails when
//! docs/usage.md differs from this output, so the manual cannot fall behind `--help`.

use clap::CommandFactory;
use scorelife::command::cli::Cli;

fn main() {
    print!("{}", markdown());
}

/// docs/usage.md: the flags as a table, then the long help's sections (examples, systems,
/// keys, key scripts, environment, exit status) as clap prints them after the flags.
pub fn markdown() -> String {
    let mut command = Cli::command();
    command.build();
    let name = command.get_name().to_string();
    let mut out = format!("# The `{name}` command line\n\n");
    out.push_str(&format!(
        "Generated from the flag definitions by `cargo run --example usage > docs/usage.md` \
         (a test fails when this file differs from its output). `{name} --help` prints the \
         same text, `-h` a summary, `--man` a man page; `{name} --system ID --help` names \
         the values of `--state`, `--q` and `--actions` in that system's words.\n\n"
    ));
    if let Some(about) = command.get_long_about().or(command.get_about()) {
        out.push_str(&format!("{about}\n\n"));
    }
    out.push_str(&format!("```text\n{}\n```\n\n", command.render_usage()));
    out.push_str("## Flags\n\n| flag | meaning |\n|---|---|\n");
    for arg in command.get_arguments().filter(|a| !a.is_hide_set()) {
        out.push_str(&format!(
            "| `{}` | {} |\n",
            cell(&flag(arg)),
            cell(&meaning(arg))
        ));
    }
    if let Some(after) = command.get_after_long_help() {
        for (title, body) in sections(&after.to_string()) {
            out.push_str(&format!("\n## {title}\n\n```text\n{body}\n```\n"));
        }
    }
    out
}

/// The flag as it is typed: `-h, --help`, `--gamma <F>`, `--merge <FILE>...`.
fn flag(arg: &clap::Arg) -> String {
    let mut names: Vec<String> = Vec::new();
    if let Some(short) = arg.get_short() {
        names.push(format!("-{short}"));
    }
    if let Some(long) = arg.get_long() {
        names.push(format!("--{long}"));
    }
    let mut text = names.join(", ");
    if arg.get_action().takes_values() {
        for value in arg.get_value_names().unwrap_or_default() {
            text.push_str(&format!(" <{value}>"));
        }
        if arg.get_num_args().is_some_and(|n| n.max_values() > 1) {
            text.push_str("...");
        }
    }
    text
}

/// The flag's help, with the default and the allowed values where clap shows them.
fn meaning(arg: &clap::Arg) -> String {
    let help = arg.get_long_help().or(arg.get_help());
    let mut text = help.map(|h| h.to_string()).unwrap_or_default();
    let takes_values = arg.get_action().takes_values();
    let defaults: Vec<String> = arg
        .get_default_values()
        .iter()
        .map(|v| v.to_string_lossy().into_owned())
        .collect();
    if takes_values && !defaults.is_empty() && !arg.is_hide_default_value_set() {
        text.push_str(&format!(" [default: {}]", defaults.join(", ")));
    }
    let values: Vec<String> = arg
        .get_possible_values()
        .iter()
        .filter(|v| !v.is_hide_set())
        .map(|v| v.get_name().to_string())
        .collect();
    if takes_values && !values.is_empty() && !arg.is_hide_possible_values_set() {
        text.push_str(&format!(" [possible values: {}]", values.join(", ")));
    }
    text.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// Text made safe for a Markdown table cell.
fn cell(text: &str) -> String {
    text.replace('|', "\\|").replace('*', "\\*")
}

/// The long help's sections: a line `Title:` at the margin starts one, its lines indented
/// under it are its body (given here without that indent).
fn sections(text: &str) -> Vec<(String, String)> {
    let mut sections: Vec<(String, Vec<&str>)> = Vec::new();
    for line in text.lines() {
        match line.strip_suffix(':') {
            Some(title) if !line.starts_with(' ') => sections.push((title.to_string(), vec![])),
            _ => {
                if let Some((_, body)) = sections.last_mut() {
                    body.push(line.strip_prefix("  ").unwrap_or(line));
                }
            }
        }
    }
    sections
        .into_iter()
        .map(|(title, body)| (title, body.join("\n").trim_end().to_string()))
        .collect()
}
