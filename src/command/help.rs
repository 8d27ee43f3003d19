//! What `--help` says after the flags, and the man page's extra sections: examples, the keys
//! (from the keymap table itself), key scripts, the environment and the exit status. Written
//! once here, as plain text for `--help` and as roff for `--man`. The flags themselves are
//! `cli`'s, which reads these texts: nothing here reads `cli`.

use super::keymap::{KEYMAP, MOUSE, keys_label};
use crate::engine::cost::Cost;
use crate::engine::params::{actions_allowed, state_allowed};
use crate::engine::systems::SystemId;
use crate::present::systems;
use std::io::{self, Write};

/// A section of the long help: a title and its (term, text) entries; a term may be empty
/// (a paragraph).
struct Section {
    title: &'static str,
    entries: Vec<(String, String)>,
}

fn entry(term: &str, text: &str) -> (String, String) {
    (term.to_string(), text.to_string())
}

/// Numbers joined by commas, as a flag takes them (`-10,10`).
fn list(values: impl IntoIterator<Item = f64>) -> String {
    let texts: Vec<String> = values.into_iter().map(|v| v.to_string()).collect();
    texts.join(",")
}

/// A system's coordinates with their units: `x (m), x_dot (m/s), ...`.
fn coordinates(system: SystemId) -> String {
    let names: Vec<String> = system
        .spec()
        .coordinates
        .iter()
        .map(|c| format!("{} ({})", c.name, c.unit))
        .collect();
    names.join(", ")
}

/// A number as the help writes it: at most six significant digits (π as 3.14159).
fn short(v: f64) -> String {
    crate::present::format::number(v, 6, crate::present::format::SCREEN)
}

/// What a system's flags take, in full: its `--state` and the coordinates' names and units,
/// its reset, `--q`, `--actions`, the basin map's axes, its reward and its task's success,
/// each read from the system's own descriptor and presentation.
fn system_text(system: SystemId) -> String {
    let d = system.descriptor();
    let cap = system
        .model(system.default_actions(), Cost::Alive, 0.5, 1)
        .max_episode_steps();
    let mut parts = Vec::new();
    match system.board() {
        Some((rows, cols)) => parts.push(format!(
            "--state {}, the agent's cell on a {rows} × {cols} board and what else the \
             state holds; no --q (the cost is reward or alive)",
            state_allowed(system)
        )),
        None => {
            parts.push(format!(
                "--state {}: {}",
                state_allowed(system),
                coordinates(system)
            ));
            let reset: Vec<&str> = d.reset_box.iter().map(|r| r.text).collect();
            let reset = match reset.split_first() {
                Some((first, rest)) if rest.iter().all(|r| r == first) && !rest.is_empty() => {
                    format!("{first} each")
                }
                _ => reset.join(", "),
            };
            parts.push(format!("reset uniform in {reset}"));
            parts.push(format!(
                "--q one weight a coordinate [default: {}]",
                list(system.default_q().iter().copied())
            ));
        }
    }
    parts.push(match system.fixed_actions() {
        Some(fixed) => format!("actions fixed: {fixed}"),
        None => format!(
            "--actions {} [default: {}]",
            actions_allowed(system),
            list(system.default_actions().as_slice().iter().copied())
        ),
    });
    parts.push(match system.basin_axes() {
        Some(axes) => {
            let names: Vec<&str> = system.spec().coordinates.iter().map(|c| c.name).collect();
            let axis = |a: crate::engine::systems::BasinAxis| {
                format!("{}:{}:{}", names[a.index], short(a.lo), short(a.hi))
            };
            format!(
                "--basin-x/-y VAR one of {} [default: {} and {}]",
                names.join(", "),
                axis(axes[0]),
                axis(axes[1])
            )
        }
        None => "the basin map is every cell of the board".to_string(),
    });
    parts.push(format!("reward {}", systems::reward_rule(system)));
    parts.push(format!(
        "success: {} (episodes of at most {cap} steps)",
        systems::success_words(system, cap)
    ));
    format!("The {}. {}.", systems::name(system), parts.join("; "))
}

/// The Systems section: each system by its id, what its flags take.
fn systems_section() -> Section {
    Section {
        title: "Systems",
        entries: std::iter::once(entry(
            "",
            "--system picks one by its id (CartPole-v1 by default); --state, --q, --actions \
             and --basin-x/-y take its own coordinates and actions, in the order below:",
        ))
        .chain(
            SystemId::ALL
                .into_iter()
                .map(|s| (s.id().to_string(), system_text(s))),
        )
        .collect(),
    }
}

fn sections() -> Vec<Section> {
    vec![
        Section {
            title: "Examples",
            entries: vec![
                entry(
                    "scorelife-tui",
                    "open the explorer (approx-paper preset, seed 0); ? lists the keys",
                ),
                entry(
                    "scorelife-tui --preset exact-paper --order 12",
                    "the paper's exact controller on a finer expansion",
                ),
                entry(
                    "scorelife-tui --preset exact-paper --steps 8",
                    "open the explorer at step 8 (the steps taken on its worker; q quits meanwhile)",
                ),
                entry(
                    "scorelife-tui --export-dir ~/figures",
                    "the explorer, its e key offering ~/figures/scorelife-stepN.svg (edit the \
                     path, Enter writes, Esc cancels; an existing file is never replaced)",
                ),
                entry(
                    "scorelife-tui --steps 30 --export fig.svg",
                    "30 controller steps, then the figure as SVG",
                ),
                entry(
                    "scorelife-tui --figure faber --export faber.svg --width 800 --height 600",
                    "one of the paper's figures (origin, faber, poly, gammas, episodes, \
                     quadratic, selfsim, spectrum, basin; dp on the finite systems)",
                ),
                entry(
                    "scorelife-tui --order 8 --json - | head -c 300",
                    "the curve's data as JSON on stdout",
                ),
                entry(
                    "scorelife-tui --script demo.keys --snapshot - --size 100x30",
                    "replay a key script on a virtual terminal, print the final screen",
                ),
                entry(
                    "scorelife-tui --script demo.keys --snapshot screen.svg",
                    "the same screen as a picture (its cells and colours, as SVG)",
                ),
                entry(
                    "scorelife-tui --completions bash > scorelife-tui.bash",
                    "shell completions (bash, zsh, fish, elvish, powershell)",
                ),
                entry(
                    "scorelife-tui --man > scorelife-tui.1",
                    "this help as a man page",
                ),
            ],
        },
        systems_section(),
        Section {
            title: "Keys",
            entries: std::iter::once(entry("", "In the explorer (? lists them there too):"))
                .chain(
                    KEYMAP
                        .iter()
                        .map(|b| (keys_label(b), b.description.to_string())),
                )
                .chain(std::iter::once(entry(MOUSE.0, MOUSE.1)))
                .collect(),
        },
        Section {
            title: "Key scripts",
            entries: vec![
                entry(
                    "",
                    "--script FILE replays one command a line on a virtual terminal; blank \
                     lines and lines starting with # are skipped; the script ends with an \
                     implicit wait. e writes to its default path at once (no prompt).",
                ),
                entry(
                    "KEY",
                    "a key as the keymap names it: space, enter, esc, left, right, up, down, \
                     tab, backspace, ctrl-LETTER, or one printable character",
                ),
                entry(
                    "wait",
                    "until no computation is in flight (results are taken in only here)",
                ),
                entry("resize WxH", "resize the virtual terminal"),
                entry(
                    "click COL ROW",
                    "a left click on the cell at column COL, row ROW (from 0 at the top left)",
                ),
                entry("wheel up|down COL ROW", "the mouse wheel turned there"),
            ],
        },
        Section {
            title: "Environment",
            entries: vec![
                entry(
                    "NO_COLOR",
                    "set to anything but empty: no colours, in the explorer and in these \
                     messages (https://no-color.org)",
                ),
                entry(
                    "COLORTERM, TERM",
                    "how many colours the explorer draws: 24-bit with COLORTERM=truecolor (or \
                     24bit), the nearest of 256 with a TERM naming 256 colours \
                     (xterm-256color), else the nearest of the 16 ANSI colours; none with \
                     TERM=dumb",
                ),
                entry(
                    "FORCE_COLOR",
                    "0, 1, 2 or 3: no colour, 16, 256 or 24-bit whatever the terminal announces",
                ),
            ],
        },
        Section {
            title: "Exit status",
            entries: vec![
                entry("0", "success"),
                entry(
                    "2",
                    "bad input or a failed output: one line on stderr naming the flag, the \
                     value and what is allowed; no output file is written",
                ),
            ],
        },
    ]
}

/// The width `--help`'s sections are wrapped to.
const WIDTH: usize = 80;

/// Words into lines of at most `width` characters (a longer word stays whole).
fn wrap(text: &str, width: usize) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    for word in text.split_whitespace() {
        match lines.last_mut() {
            Some(line) if line.chars().count() + 1 + word.chars().count() <= width => {
                line.push(' ');
                line.push_str(word);
            }
            _ => lines.push(word.to_string()),
        }
    }
    lines
}

/// The long help's text after the flags (clap's `after_long_help`): terms in a column,
/// or, where a term is too long for one (the examples), on a line of its own.
pub fn long_help() -> String {
    let mut out = String::new();
    for section in sections() {
        out.push_str(&format!("{}:\n", section.title));
        let terms = section.entries.iter().map(|(t, _)| t.chars().count());
        let widest = terms.max().unwrap_or(0);
        let column = if widest <= 16 { widest + 4 } else { 6 };
        for (term, text) in &section.entries {
            let indent = if term.is_empty() { 2 } else { column };
            let lines = wrap(text, WIDTH - indent);
            let mut lines = lines.iter();
            if !term.is_empty() {
                if widest <= 16 {
                    let first = lines.next().map_or("", String::as_str);
                    let pad = column - 2 - term.chars().count();
                    out.push_str(&format!("  {term}{:pad$}{first}\n", ""));
                } else {
                    out.push_str(&format!("  {term}\n"));
                }
            }
            for line in lines {
                out.push_str(&format!("{:indent$}{line}\n", ""));
            }
        }
        out.push('\n');
    }
    out.trim_end().to_string()
}

/// The short help's pointer to the rest (clap's `after_help`).
pub const SHORT_HELP_FOOTER: &str =
    "Systems in full, examples, keys, key scripts, NO_COLOR: --help (or --man).";

/// The short help's text after the flags: a line a system, its id and what `--state` takes
/// on it, then [`SHORT_HELP_FOOTER`].
pub fn short_help() -> String {
    let widest = SystemId::ALL
        .iter()
        .map(|s| s.id().len())
        .max()
        .unwrap_or(0);
    let mut out = String::from("Systems (--system ID), what --state takes on each:\n");
    for system in SystemId::ALL {
        let state = match system.table() {
            Some(table) => format!("s (one index, 0..={})", table.states() - 1),
            None => system.spec().shorts(),
        };
        let actions = match system.fixed_actions() {
            Some(_) => "actions fixed".to_string(),
            None => format!(
                "--actions {} [default: {} {}]",
                system.action_rules().plural,
                list(system.default_actions().as_slice().iter().copied()),
                system.action_rules().unit
            ),
        };
        out.push_str(&format!(
            "  {:widest$}  --state {state} · {actions}\n",
            system.id()
        ));
    }
    out.push('\n');
    out.push_str(SHORT_HELP_FOOTER);
    out
}

/// The sections above as roff, for the man page after clap's own (`cli::man_page`).
pub fn write_roff(out: &mut dyn Write) -> io::Result<()> {
    let mut roff = roff::Roff::new();
    for section in sections() {
        roff.control("SH", [section.title.to_uppercase().as_str()]);
        for (term, text) in &section.entries {
            if term.is_empty() {
                roff.control("PP", []).text([roff::roman(text.as_str())]);
            } else {
                roff.control("TP", [])
                    .text([roff::bold(term.as_str())])
                    .text([roff::roman(text.as_str())]);
            }
        }
    }
    roff.to_writer(out)
}
