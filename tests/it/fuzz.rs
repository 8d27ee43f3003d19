//! Property tests that throw random input at the parsers and the app: random key scripts
//! (parsed, and replayed on a virtual terminal), random theme files mutated from the shipped
//! ones, and random argument vectors. Nothing may panic; every error is one clean line.
//!
//! The number of cases follows `SCORELIFE_FUZZ_CASES` (256 by default); the replay
//! property, a whole explorer session per case, takes at most 5,000 of them. (proptest's
//! own `PROPTEST_CASES` overrides every property alike, the replay's cap included.) The
//! long campaign in CONTRIBUTING.md runs this file with a large number.

use clap::Parser;
use proptest::prelude::*;
use scorelife::command::cli::{Cli, one_line};
use scorelife::command::mode::{Size, Start};
use scorelife::engine::params::Preset;
use scorelife::present::theme::Theme;
use scorelife::tui::script;
use std::path::PathBuf;
use std::sync::OnceLock;

/// `SCORELIFE_FUZZ_CASES` (or `default`), at most `cap`.
fn cases(default: u32, cap: u32) -> ProptestConfig {
    let wanted = std::env::var("SCORELIFE_FUZZ_CASES")
        .ok()
        .and_then(|n| n.parse().ok())
        .unwrap_or(default);
    ProptestConfig {
        cases: wanted.min(cap).max(1),
        // a failure is shrunk, but not for longer than a campaign can wait
        max_shrink_iters: 2048,
        ..ProptestConfig::default()
    }
}

fn one_clean_line(message: &str) {
    assert!(!message.is_empty(), "an empty error");
    assert!(!message.contains('\n'), "more than one line: {message:?}");
    assert!(!message.contains("panicked"), "{message}");
}

// ---- key scripts ----

/// Lines a script may hold: every key name, commands, comments, and near misses.
fn script_line() -> impl Strategy<Value = String> {
    const NAMES: &[&str] = &[
        "space",
        "enter",
        "esc",
        "left",
        "right",
        "up",
        "down",
        "tab",
        "backspace",
        "ctrl-c",
        "ctrl-z",
        "wait",
        "q",
        "?",
        "r",
        "R",
        "c",
        "o",
        "g",
        "G",
        "d",
        "D",
        "n",
        "N",
        "h",
        "H",
        "+",
        "-",
        "z",
        "Z",
        "p",
        "t",
        "m",
        "f",
        "s",
        "F",
        "e",
        "#",
        "# comment",
        "",
        "  ",
        "resize",
        "resize ",
        "wait # done",
        "click 40 12",
        "wheel up 40 12",
        "wheel down 0 0",
        "click",
        "click 1",
        "click 1 2 3",
        "click -1 0",
        "click 70000 0",
        "wheel",
        "wheel left 1 2",
        "SPACE",
        "ctrl-",
        "ctrl-1",
        "é",
        "\u{feff}space",
    ];
    prop_oneof![
        4 => proptest::sample::select(NAMES).prop_map(str::to_string),
        1 => (0u32..1200, 0u32..600).prop_map(|(w, h)| format!("resize {w}x{h}")),
        1 => "[ -~]{0,12}",
        1 => any::<String>(),
    ]
}

proptest! {
    #![proptest_config(cases(256, u32::MAX))]

    #[test]
    fn any_script_text_parses_or_fails_cleanly(lines in prop::collection::vec(script_line(), 0..30)) {
        let text = lines.join("\n");
        match script::parse("fuzz.keys", &text) {
            Ok(parsed) => prop_assert!(parsed.commands.len() <= lines.len()),
            Err(error) => {
                let message = error.to_string();
                one_clean_line(&message);
                prop_assert!(message.starts_with("--script fuzz.keys: line "), "{}", message);
            }
        }
    }

    #[test]
    fn any_bytes_as_a_script_parse_or_fail_cleanly(text in any::<String>()) {
        if let Err(error) = script::parse("fuzz.keys", &text) {
            one_clean_line(&error.to_string());
        }
    }
}

/// Keys whose work stays light from the small start below (no order up, no preset, no
/// paper figure: each of those is seconds of work in a debug build).
fn light_key() -> impl Strategy<Value = String> {
    const KEYS: &[&str] = &[
        "space",
        "enter",
        "esc",
        "left",
        "right",
        "up",
        "down",
        "tab",
        "backspace",
        "q",
        "?",
        "r",
        "R",
        "c",
        "o",
        "g",
        "G",
        "d",
        "D",
        "n",
        "h",
        "H",
        "+",
        "-",
        "z",
        "Z",
        "t",
        "m",
        "f",
        "s",
        "e",
        "wait",
        "ctrl-c",
        "x",
    ];
    const MOUSE: &[&str] = &["click", "wheel up", "wheel down"];
    prop_oneof![
        8 => proptest::sample::select(KEYS).prop_map(str::to_string),
        1 => (20u32..200, 10u32..80).prop_map(|(w, h)| format!("resize {w}x{h}")),
        2 => (proptest::sample::select(MOUSE), 0u16..200, 0u16..80)
            .prop_map(|(what, column, row)| format!("{what} {column} {row}")),
    ]
}

proptest! {
    #![proptest_config(cases(64, 5_000))]

    #[test]
    fn any_light_script_replays_without_a_panic(
        keys in prop::collection::vec(light_key(), 0..12),
        width in 20u16..160,
        height in 10u16..60,
    ) {
        let mut params = Preset::ApproxPaper.params();
        params.order = 3;
        params.replan = 3;
        params.samples = 10;
        params.horizon = 20;
        let parsed = script::parse("fuzz.keys", &keys.join("\n")).expect("light keys parse");
        // the e key writes its SVG files here
        let export_dir = tempfile::tempdir().expect("tempdir");
        let start = Start {
            export_dir: export_dir.path().to_path_buf(),
            ..Start::at(params)
        };
        let screen = script::replay(
            &parsed,
            &start,
            Theme::builtin("default").unwrap(),
            Size { width, height },
        );
        match screen {
            Ok(text) => prop_assert!(text.lines().count() >= usize::from(height.min(10))),
            Err(error) => one_clean_line(&error.to_string()),
        }
    }
}

// ---- themes ----

fn shipped_themes() -> &'static [String] {
    static THEMES: OnceLock<Vec<String>> = OnceLock::new();
    THEMES.get_or_init(|| {
        let mut texts: Vec<String> = std::fs::read_dir("themes")
            .expect("themes/")
            .map(|e| e.expect("entry").path())
            .filter(|p| p.extension().is_some_and(|e| e == "toml"))
            .map(|p| std::fs::read_to_string(p).expect("theme"))
            .collect();
        texts.sort();
        texts
    })
}

/// One change to a theme's text.
#[derive(Debug, Clone)]
enum Mutation {
    DeleteLine(usize),
    DuplicateLine(usize),
    SwapLines(usize, usize),
    ReplaceChar(usize, char),
    Insert(usize, String),
    Truncate(usize),
    ReplaceValue(usize, String),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    let value = prop_oneof![
        Just("\"#zzzzzz\"".to_string()),
        Just("\"#+fffff\"".to_string()),
        Just("\"red\"".to_string()),
        Just("\"\"".to_string()),
        Just("12".to_string()),
        Just("[1, 2]".to_string()),
        Just("{ a = 1 }".to_string()),
        "\"[ -~]{0,10}\"",
        any::<String>(),
    ];
    prop_oneof![
        any::<usize>().prop_map(Mutation::DeleteLine),
        any::<usize>().prop_map(Mutation::DuplicateLine),
        (any::<usize>(), any::<usize>()).prop_map(|(a, b)| Mutation::SwapLines(a, b)),
        (any::<usize>(), any::<char>()).prop_map(|(at, c)| Mutation::ReplaceChar(at, c)),
        (any::<usize>(), any::<String>()).prop_map(|(at, s)| Mutation::Insert(at, s)),
        any::<usize>().prop_map(Mutation::Truncate),
        (any::<usize>(), value).prop_map(|(line, v)| Mutation::ReplaceValue(line, v)),
    ]
}

fn apply(text: &str, mutation: &Mutation) -> String {
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    let n = lines.len().max(1);
    let chars: Vec<char> = text.chars().collect();
    let at_char = |at: usize| at % (chars.len() + 1);
    match mutation {
        Mutation::DeleteLine(i) if !lines.is_empty() => {
            lines.remove(i % n);
        }
        Mutation::DuplicateLine(i) if !lines.is_empty() => {
            let line = lines[i % n].clone();
            lines.insert(i % n, line);
        }
        Mutation::SwapLines(a, b) if !lines.is_empty() => lines.swap(a % n, b % n),
        Mutation::ReplaceChar(at, c) => {
            let mut chars = chars.clone();
            if !chars.is_empty() {
                let at = at % chars.len();
                chars[at] = *c;
            }
            return chars.into_iter().collect();
        }
        Mutation::Insert(at, s) => {
            let at = at_char(*at);
            let mut out: String = chars[..at].iter().collect();
            out.push_str(s);
            out.extend(&chars[at..]);
            return out;
        }
        Mutation::Truncate(at) => return chars[..at_char(*at)].iter().collect(),
        Mutation::ReplaceValue(i, value) if !lines.is_empty() => {
            let line = &mut lines[i % n];
            if let Some((key, _)) = line.split_once('=') {
                *line = format!("{key}= {value}");
            }
        }
        _ => {}
    }
    lines.join("\n")
}

proptest! {
    #![proptest_config(cases(256, u32::MAX))]

    #[test]
    fn any_mutated_theme_loads_or_fails_cleanly(
        which in any::<usize>(),
        mutations in prop::collection::vec(mutation(), 1..5),
    ) {
        let themes = shipped_themes();
        let mut text = themes[which % themes.len()].clone();
        for m in &mutations {
            text = apply(&text, m);
        }
        if let Err(error) = Theme::parse("fuzz.toml", &text) {
            let message = error.to_string();
            one_clean_line(&message);
            prop_assert!(message.starts_with("theme fuzz.toml: "), "{}", message);
        }
    }
}

// ---- argument vectors ----

/// Files the argument vectors may name, all inside one temporary folder made here (kept
/// for the run: proptest's cases share it; nothing writes to it).
fn arg_dir() -> &'static PathBuf {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let dir = tempfile::tempdir().expect("tempdir").keep();
        std::fs::write(dir.join("s.keys"), "space\nwait\n").expect("script");
        std::fs::write(dir.join("bad.toml"), "name = 1\n").expect("theme");
        std::fs::copy("themes/light.toml", dir.join("t.toml")).expect("theme");
        std::fs::create_dir_all(dir.join("sub")).expect("folder");
        dir
    })
}

fn value() -> impl Strategy<Value = String> {
    let dir = arg_dir().display().to_string();
    let files: Vec<String> = [
        "s.keys", "bad.toml", "t.toml", "sub", "new.json", "f.svg", "x/y.svg",
    ]
    .iter()
    .map(|name| format!("{dir}/{name}"))
    .collect();
    let words = [
        "-",
        "0",
        "1",
        "-1",
        "24",
        "25",
        "0.5",
        "1e308",
        "nan",
        "inf",
        "-inf",
        "1,2,3,4",
        "0,0,0,0",
        "1e200,0,0,0",
        "a,b,c,d",
        "120x40",
        "19x9",
        "x",
        "exact-paper",
        "approx-paper",
        "quadratic",
        "alive",
        "approx",
        "exact",
        "global",
        "paper",
        "origin",
        "basin",
        "light",
        "theta:-0.2:0.2",
        "x:1:0",
        "21x21",
        "-10,10",
        "-10,-5,5,10",
        "",
    ];
    prop_oneof![
        3 => proptest::sample::select(words.to_vec()).prop_map(str::to_string),
        2 => proptest::sample::select(files),
        1 => any::<i64>().prop_map(|n| n.to_string()),
        1 => any::<f64>().prop_map(|v| v.to_string()),
        1 => "[ -~]{0,16}",
    ]
}

fn argument() -> impl Strategy<Value = Vec<String>> {
    const FLAGS: &[&str] = &[
        "--preset",
        "--gamma",
        "--horizon",
        "--cost",
        "--q",
        "--order",
        "--degree",
        "--samples",
        "--controller",
        "--optimizer",
        "--replan",
        "--state",
        "--seed",
        "--theme",
        "--steps",
        "--export",
        "--figure",
        "--json",
        "--width",
        "--height",
        "--script",
        "--snapshot",
        "--size",
        "--basin-x",
        "--basin-y",
        "--cells",
        "--actions",
        "--bogus",
    ];
    prop_oneof![
        6 => (proptest::sample::select(FLAGS), value())
            .prop_map(|(flag, value)| vec![flag.to_string(), value]),
        1 => (proptest::sample::select(FLAGS), value())
            .prop_map(|(flag, value)| vec![format!("{flag}={value}")]),
        1 => proptest::sample::select(FLAGS).prop_map(|flag| vec![flag.to_string()]),
        1 => value().prop_map(|value| vec![value]),
    ]
}

proptest! {
    #![proptest_config(cases(256, u32::MAX))]

    #[test]
    fn any_argument_vector_parses_or_fails_cleanly(
        args in prop::collection::vec(argument(), 0..8),
    ) {
        let argv: Vec<String> = std::iter::once("scorelife-tui".to_string())
            .chain(args.into_iter().flatten())
            .collect();
        match Cli::try_parse_from(&argv) {
            // help and version are printed by main; a bad value is one line; an unknown
            // flag or a missing value is clap's own message (tip, usage), exit status 2
            Err(e) if matches!(
                e.kind(),
                clap::error::ErrorKind::DisplayHelp | clap::error::ErrorKind::DisplayVersion
            ) => {}
            Err(e) => match one_line(&e) {
                Some(line) => one_clean_line(&line),
                None => {
                    prop_assert_eq!(e.exit_code(), 2);
                    let text = e.render().to_string();
                    prop_assert!(text.starts_with("error: "), "{}", text);
                    prop_assert!(!text.contains("panicked"), "{}", text);
                }
            },
            Ok(cli) => {
                if let Err(message) = cli.mode() {
                    one_clean_line(&message.to_string());
                }
            }
        }
    }
}
