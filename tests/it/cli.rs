//! The command line as other programs meet it: `--json`'s document, the one-line errors,
//! clap's own words for unknown flags and missing values, the help, completions and man page.

use crate::common::{bin, json};
use predicates::prelude::*;
use serde_json::Value;

/// The schema of docs/design.md §10.
#[test]
fn json_has_every_section_of_the_documented_schema() {
    let doc = json(&["--order", "4", "--samples", "20", "--steps", "3"]);
    for key in [
        "params",
        "state",
        "nodes",
        "faber",
        "exact_min",
        "poly",
        "samples",
        "trajectory",
    ] {
        assert!(doc.get(key).is_some(), "missing {key}");
    }
    for flag in [
        "preset",
        "gamma",
        "horizon",
        "cost",
        "q",
        "order",
        "degree",
        "samples",
        "controller",
        "optimizer",
        "replan",
        "state",
        "seed",
        "steps",
    ] {
        assert!(doc["params"].get(flag).is_some(), "params lacks {flag}");
    }
    assert_eq!(doc["params"]["steps"], 3);
    assert_eq!(doc["nodes"].as_array().unwrap().len(), 17);
    let levels = doc["faber"]["levels"].as_array().unwrap();
    assert_eq!(
        levels
            .iter()
            .map(|l| l.as_array().unwrap().len())
            .collect::<Vec<_>>(),
        [1, 2, 4, 8]
    );
    assert_eq!(doc["samples"].as_array().unwrap().len(), 20);
    assert_eq!(doc["poly"]["coefficients"].as_array().unwrap().len(), 3);
    let trajectory = doc["trajectory"].as_array().unwrap();
    assert_eq!(trajectory.len(), 3);
    assert_eq!(trajectory[0]["step"], 0);
    // the state before the first action is the seed-0 reset state; the curve's is after 3 steps
    assert_eq!(
        trajectory[0]["state"][0].as_f64(),
        Some(0.013696168732145436)
    );
    assert_ne!(doc["state"], trajectory[0]["state"]);
}

#[test]
fn json_exact_min_is_the_smallest_node_and_a0_a1_match_the_ends() {
    let doc = json(&["--preset", "exact-paper", "--order", "6"]);
    let nodes: Vec<[f64; 2]> = serde_json::from_value(doc["nodes"].clone()).unwrap();
    let smallest = nodes.iter().map(|n| n[1]).fold(f64::INFINITY, f64::min);
    assert_eq!(doc["exact_min"]["value"].as_f64(), Some(smallest));
    assert_eq!(doc["faber"]["a0"].as_f64(), Some(nodes[0][1]));
    assert_eq!(
        doc["faber"]["a1"].as_f64(),
        Some(nodes[64][1] - nodes[0][1])
    );
    assert_eq!(doc["params"]["optimizer"], "paper");
    assert_eq!(doc["params"]["cost"], "quadratic");
    assert!(doc["trajectory"].as_array().unwrap().is_empty());
}

#[test]
fn a_given_state_wins_over_the_seed_and_flags_override_the_preset() {
    let doc = json(&[
        "--seed",
        "5",
        "--state",
        "0,0,0.01,0",
        "--preset",
        "exact-paper",
        "--gamma",
        "0.7",
        "--order",
        "3",
    ]);
    assert_eq!(doc["state"], serde_json::json!([0.0, 0.0, 0.01, 0.0]));
    assert_eq!(doc["params"]["gamma"], 0.7);
    assert_eq!(doc["params"]["horizon"], 100);
}

#[test]
fn json_is_the_same_on_one_and_four_threads() {
    let run = |threads: &str| {
        bin()
            .env("RAYON_NUM_THREADS", threads)
            .args(["--order", "6", "--steps", "5", "--json", "-"])
            .output()
            .unwrap()
            .stdout
    };
    assert_eq!(run("1"), run("4"));
}

#[test]
fn steps_stop_at_termination() {
    // from a state about to fall, the episode ends well before the requested 400 steps
    let doc = json(&[
        "--state",
        "0,0,0.2,2",
        "--order",
        "3",
        "--steps",
        "400",
        "--samples",
        "10",
    ]);
    let trajectory = doc["trajectory"].as_array().unwrap();
    assert!(trajectory.len() < 400);
    assert_eq!(trajectory.last().unwrap()["terminated"], true);
}

/// Each bad input: one line on stderr naming the flag, the value and what is allowed; exit 2.
#[test]
fn bad_input_is_one_clear_line_and_exit_status_2() {
    let cases: &[(&[&str], &str)] = &[
        (
            &["--gamma", "1.5"],
            "--gamma 1.5: expected a number in (0, 1)",
        ),
        (&["--gamma", "0"], "--gamma 0: expected a number in (0, 1)"),
        (
            &["--gamma", "abc"],
            "--gamma abc: expected a number in (0, 1)",
        ),
        (&["--gamma", "NaN"], "--gamma NaN"),
        (
            &["--order", "0"],
            "--order 0: expected an integer in 1..=24",
        ),
        (&["--order", "25"], "--order 25"),
        (
            &["--degree", "13"],
            "--degree 13: expected an integer in 0..=12",
        ),
        (&["--degree", "5", "--samples", "5"], "--samples 5"),
        (
            &["--horizon", "0"],
            "--horizon 0: expected an integer in 1..=100000",
        ),
        (&["--horizon", "100001"], "--horizon 100001"),
        (
            &["--replan", "11"],
            "--replan 11: expected an integer in 1..=10",
        ),
        (&["--order", "4", "--replan", "5"], "--replan 5"),
        (&["--replan", "0"], "--replan 0"),
        (
            &["--q", "1,2,3"],
            "--q 1,2,3: expected four finite non-negative weights",
        ),
        (&["--q", "1,2,-3,4"], "--q 1,2,-3,4"),
        (&["--q", "1,2,inf,4"], "--q 1,2,inf,4"),
        (
            &["--state", "0,0,nan,0"],
            "--state 0,0,nan,0: expected four finite numbers",
        ),
        (&["--state", "0,0"], "--state 0,0"),
        (
            &["--preset", "nope"],
            "--preset nope: expected one of approx-paper, exact-paper",
        ),
        (
            &["--cost", "linear"],
            "--cost linear: expected one of quadratic, alive",
        ),
        (
            &["--controller", "pid"],
            "--controller pid: expected one of approx, exact",
        ),
        (
            &["--optimizer", "adam"],
            "--optimizer adam: expected one of global, paper",
        ),
        (&["--seed", "-1"], "--seed -1"),
        (
            &["--json", "/no/such/folder/out.json"],
            "--json /no/such/folder/out.json: folder /no/such/folder does not exist",
        ),
        (&["--json", "/tmp"], "--json /tmp: is a directory"),
        (
            &["--completions", "tcsh"],
            "--completions \"tcsh\": expected one of bash, elvish, fish, powershell, zsh",
        ),
    ];
    for (args, message) in cases {
        let assert = bin().args(*args).assert().code(2).stdout("");
        let stderr = String::from_utf8(assert.get_output().stderr.clone()).unwrap();
        assert_eq!(stderr.lines().count(), 1, "{args:?}: {stderr}");
        assert!(
            stderr.starts_with("error: ") && stderr.contains(message),
            "{args:?}: {stderr}"
        );
        assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
    }
}

/// The engine's errors name the parameter and what it allows, in no front end's syntax; the
/// command line puts its flag in front (the messages above).
#[test]
fn parameter_errors_name_the_parameter_and_the_command_line_adds_the_flag() {
    use scorelife::command::cli::flag_error;
    use scorelife::engine::params::{ParamError, Params};
    let error = Params {
        order: 4,
        replan: 5,
        ..Params::default()
    }
    .validate()
    .unwrap_err();
    assert_eq!(
        error,
        ParamError::Replan {
            replan: 5,
            order: 4
        }
    );
    assert_eq!(
        error.to_string(),
        "replan 5: expected an integer in 1..=4 (at most the order)"
    );
    assert_eq!(
        flag_error(&error),
        "--replan 5: expected an integer in 1..=4 (at most the order)"
    );
    let error = Params {
        gamma: 1.0,
        ..Params::default()
    }
    .validate()
    .unwrap_err();
    assert_eq!((error.parameter(), error.value()), ("gamma", "1".into()));
    assert!(!error.to_string().contains("--"), "{error}");
}

#[test]
fn a_failed_json_write_leaves_no_file_and_keeps_an_old_one() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("out.json");
    std::fs::write(&path, "old").unwrap();
    // the parameters are bad, so nothing is computed or written
    bin()
        .args(["--gamma", "2", "--json"])
        .arg(&path)
        .assert()
        .code(2);
    assert_eq!(std::fs::read_to_string(&path).unwrap(), "old");
    bin()
        .args(["--order", "3", "--samples", "10", "--json"])
        .arg(&path)
        .assert()
        .success();
    let doc: Value = serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    assert_eq!(doc["nodes"].as_array().unwrap().len(), 9);
    let leftovers: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(leftovers.len(), 1, "{leftovers:?}");
}

#[test]
fn help_and_version_exit_0() {
    bin()
        .arg("--help")
        .assert()
        .success()
        .stdout(predicate::str::contains("--gamma"));
    bin().arg("--version").assert().success();
}

fn stderr_of(args: &[&str]) -> String {
    let assert = bin().args(args).assert().code(2).stdout("");
    String::from_utf8(assert.get_output().stderr.clone()).expect("utf-8")
}

#[test]
fn unknown_flags_and_missing_values_get_clap_s_tip_and_usage() {
    let stderr = stderr_of(&["--gammma", "0.5"]);
    for want in [
        "error: unexpected argument '--gammma' found",
        "tip: a similar argument exists: '--gamma'",
        "Usage: scorelife-tui",
        "--help",
    ] {
        assert!(stderr.contains(want), "{want:?} in {stderr}");
    }
    let stderr = stderr_of(&["--json"]);
    assert!(
        stderr
            .starts_with("error: a value is required for '--json <FILE|->' but none was supplied"),
        "{stderr}"
    );
    assert!(!stderr.contains("expected one of"), "{stderr}");
    // a flag that ends the line is missing its value too, not a bad value
    let stderr = stderr_of(&["--order", "6", "--gamma"]);
    assert!(
        stderr.contains("a value is required for '--gamma <F>'"),
        "{stderr}"
    );
}

#[test]
fn long_help_has_examples_keys_key_scripts_and_the_environment() {
    let out = bin().arg("--help").output().expect("run");
    assert!(out.status.success());
    let help = String::from_utf8(out.stdout).expect("utf-8");
    for want in [
        "Examples:",
        "scorelife-tui --figure faber --export faber.svg",
        "scorelife-tui --completions bash",
        "Keys:",
        "q Esc Ctrl-C",
        "Key scripts:",
        "resize WxH",
        "Environment:",
        "NO_COLOR",
        "Exit status:",
    ] {
        assert!(help.contains(want), "{want:?} not in --help");
    }
    // every row of the keymap, from the table itself (wrapped to the width)
    let flat = help.split_whitespace().collect::<Vec<_>>().join(" ");
    for binding in scorelife::command::keymap::KEYMAP {
        assert!(
            flat.contains(binding.description),
            "{}",
            binding.description
        );
    }
    for line in help.lines().skip_while(|l| !l.starts_with("Examples:")) {
        assert!(
            line.chars().count() <= 80,
            "wider than 80 columns: {line:?}"
        );
    }
    // the short help points at the long one
    let short = bin().arg("-h").output().expect("run");
    let short = String::from_utf8(short.stdout).expect("utf-8");
    assert!(short.contains("NO_COLOR: --help"), "{short}");
    assert!(!short.contains("Key scripts:"), "{short}");
}

#[test]
fn completions_for_every_shell_and_a_man_page() {
    for shell in ["bash", "zsh", "fish", "elvish", "powershell"] {
        let out = bin().args(["--completions", shell]).output().expect("run");
        assert!(out.status.success(), "{shell}");
        let script = String::from_utf8(out.stdout).expect("utf-8");
        assert!(script.contains("scorelife-tui"), "{shell}: {script}");
        assert!(
            script.contains("gamma") && script.contains("export"),
            "{shell}"
        );
    }
    // zsh splits an option's spec at bare colons: a value name's are escaped
    let out = bin().args(["--completions", "zsh"]).output().expect("run");
    let zsh = String::from_utf8(out.stdout).expect("utf-8");
    for flag in ["--basin-x", "--basin-y"] {
        let spec = zsh
            .lines()
            .find(|l| l.starts_with(&format!("'{flag}=")))
            .unwrap_or_else(|| panic!("no {flag} in the zsh script"));
        assert!(spec.ends_with(r":VAR\:LO\:HI:_default' \"), "{spec}");
    }
    let out = bin().arg("--man").output().expect("run");
    assert!(out.status.success());
    let man = String::from_utf8(out.stdout).expect("utf-8");
    for want in [
        ".TH scorelife-tui 1",
        ".SH NAME",
        ".SH SYNOPSIS",
        ".SH OPTIONS",
        "\\-\\-gamma",
        ".SH EXAMPLES",
        ".SH KEYS",
        "export the view as SVG",
        ".SH \"KEY SCRIPTS\"",
        ".SH ENVIRONMENT",
        "NO_COLOR",
    ] {
        assert!(man.contains(want), "{want:?} not in the man page");
    }
    // each stands alone
    let stderr = stderr_of(&["--completions", "bash", "--gamma", "0.5"]);
    assert!(stderr.contains("cannot be used with"), "{stderr}");
}

fn raw_json(args: &[&str]) -> Vec<u8> {
    let out = bin()
        .args(args)
        .args(["--json", "-"])
        .output()
        .expect("run");
    crate::common::assert_success(&out);
    out.stdout
}

/// Gymnasium's two forces given on the command line change nothing, byte for byte.
#[test]
fn actions_minus_10_10_is_the_default_to_the_byte() {
    for args in [
        &["--order", "4", "--samples", "20", "--steps", "3"][..],
        &["--preset", "exact-paper", "--order", "6", "--steps", "12"],
        &[
            "--preset",
            "exact-paper",
            "--optimizer",
            "global",
            "--steps",
            "4",
        ],
    ] {
        let plain = raw_json(args);
        let given = raw_json(&[args, &["--actions", "-10,10"]].concat());
        assert_eq!(plain, given, "{args:?}");
        let doc: Value = serde_json::from_slice(&plain).unwrap();
        assert_eq!(doc["params"]["actions"], serde_json::json!([-10.0, 10.0]));
    }
}

#[test]
fn json_of_the_papers_four_forces() {
    let doc = json(&[
        "--actions",
        "-10,-5,5,10",
        "--samples",
        "20",
        "--steps",
        "3",
    ]);
    assert_eq!(
        doc["params"]["actions"],
        serde_json::json!([-10.0, -5.0, 5.0, 10.0])
    );
    // the presets' order for four actions: 4^5 <= 2^10 < 4^6
    assert_eq!(doc["params"]["order"], 5);
    assert_eq!(doc["params"]["replan"], 5);
    let nodes: Vec<[f64; 2]> = serde_json::from_value(doc["nodes"].clone()).unwrap();
    assert_eq!(nodes.len(), 1025);
    for (k, node) in nodes.iter().enumerate() {
        assert_eq!(node[0], k as f64 / 1024.0);
    }
    let levels: Vec<usize> = doc["faber"]["levels"]
        .as_array()
        .unwrap()
        .iter()
        .map(|l| l.as_array().unwrap().len())
        .collect();
    assert_eq!(levels, [3, 12, 48, 192, 768]);
    let trajectory = doc["trajectory"].as_array().unwrap();
    assert_eq!(trajectory.len(), 3);
    assert!(trajectory.iter().all(|t| t["action"].as_u64().unwrap() < 4));
    // the samples are base-4 life values, so they spread over all of [0, 1]
    let samples: Vec<[f64; 2]> = serde_json::from_value(doc["samples"].clone()).unwrap();
    assert!(samples.iter().all(|s| (0.0..=1.0).contains(&s[0])));
}

#[test]
fn json_of_three_forces_with_a_zero_push() {
    let doc = json(&[
        "--actions",
        "-10,0,10",
        "--preset",
        "exact-paper",
        "--optimizer",
        "global",
        "--steps",
        "7",
    ]);
    assert_eq!(doc["params"]["order"], 6);
    assert_eq!(doc["nodes"].as_array().unwrap().len(), 730);
    let levels: Vec<usize> = doc["faber"]["levels"]
        .as_array()
        .unwrap()
        .iter()
        .map(|l| l.as_array().unwrap().len())
        .collect();
    assert_eq!(levels, [2, 6, 18, 54, 162, 486]);
    let digits: Vec<u64> = doc["trajectory"]
        .as_array()
        .unwrap()
        .iter()
        .map(|t| t["action"].as_u64().unwrap())
        .collect();
    assert_eq!(digits.len(), 7);
    assert!(digits.iter().all(|&d| d < 3));
    // an order given wins over the presets' one; replanning follows it down
    let doc = json(&["--actions", "-10,0,10", "--order", "3", "--samples", "20"]);
    assert_eq!(doc["nodes"].as_array().unwrap().len(), 28);
    assert_eq!(doc["params"]["replan"], 3);
}

#[test]
fn bad_action_sets_and_orders_are_one_clear_line_and_exit_status_2() {
    let allowed = "expected 2 to 16 distinct finite forces in newtons, each in -100..=100";
    let seventeen: Vec<String> = (0..17).map(|i| i.to_string()).collect();
    let seventeen = seventeen.join(",");
    let cases: Vec<(Vec<&str>, String)> = vec![
        (vec!["--actions", "5"], format!("--actions 5: {allowed}")),
        (
            vec!["--actions", &seventeen],
            format!("--actions {seventeen}: {allowed}"),
        ),
        (
            vec!["--actions", "1,2,1"],
            format!("--actions 1,2,1: {allowed}"),
        ),
        (
            vec!["--actions", "0,-0"],
            format!("--actions 0,-0: {allowed}"),
        ),
        (
            vec!["--actions", "1,nan"],
            format!("--actions 1,nan: {allowed}"),
        ),
        (
            vec!["--actions", "1,inf"],
            format!("--actions 1,inf: {allowed}"),
        ),
        (
            vec!["--actions", "-101,5"],
            format!("--actions -101,5: {allowed}"),
        ),
        (
            vec!["--actions", "1,,2"],
            format!("--actions 1,,2: {allowed}"),
        ),
        (
            vec!["--actions", "a,b"],
            format!("--actions a,b: {allowed}"),
        ),
        (
            vec!["--actions", "-10,-5,5,10", "--order", "13"],
            "--order 13: expected an integer in 1..=12 (4^order <= 2^24 nodes for 4 actions)"
                .into(),
        ),
        (
            vec!["--actions", "-10,0,10", "--order", "16"],
            "--order 16: expected an integer in 1..=15".into(),
        ),
        (
            vec!["--actions", "-10,0,10", "--replan", "7"],
            "--replan 7: expected an integer in 1..=6".into(),
        ),
    ];
    for (args, message) in &cases {
        let assert = bin()
            .args(args)
            .args(["--json", "-"])
            .assert()
            .code(2)
            .stdout("");
        let stderr = String::from_utf8(assert.get_output().stderr.clone()).unwrap();
        assert_eq!(stderr.lines().count(), 1, "{args:?}: {stderr}");
        assert!(
            stderr.starts_with("error: ") && stderr.contains(message.as_str()),
            "{args:?}: {stderr}"
        );
    }
    // the largest orders allowed run (checked, not computed: --order alone is validated)
    use clap::Parser;
    for (actions, order) in [("-10,-5,5,10", "12"), ("-10,0,10", "15")] {
        let params = scorelife::command::cli::Cli::try_parse_from([
            "scorelife-tui",
            "--actions",
            actions,
            "--order",
            order,
        ])
        .expect("flags parse")
        .params();
        assert!(params.is_ok(), "{actions} order {order}: {params:?}");
    }
}

/// The explorer's start as the flags give it (the mode `main` runs).
fn start_of(args: &[&str]) -> scorelife::command::mode::Start {
    use clap::Parser;
    use scorelife::command::mode::Mode;
    let cli = scorelife::command::cli::Cli::try_parse_from(
        std::iter::once("scorelife-tui").chain(args.iter().copied()),
    )
    .expect("flags parse");
    match cli.mode().expect("a mode") {
        Mode::Explore(options) => options.start,
        Mode::Script(options) => options.start,
        other => panic!("not the explorer: {other:?}"),
    }
}

#[test]
fn the_explorer_starts_with_the_replan_chosen_and_the_steps_asked_for() {
    // no --replan: the presets' 10, which the order keys follow back up to
    let start = start_of(&["--order", "6"]);
    assert_eq!((start.params.replan, start.replan_choice), (6, 10));
    // an explicit one is the choice, even where it equals the order
    let start = start_of(&["--order", "6", "--replan", "6"]);
    assert_eq!((start.params.replan, start.replan_choice), (6, 6));
    let start = start_of(&["--replan", "3", "--script", "x.keys", "--snapshot", "-"]);
    assert_eq!((start.params.replan, start.replan_choice), (3, 3));
    // --steps reaches the explorer (and the replay) too
    assert_eq!(start_of(&["--steps", "7"]).steps, 7);
    assert_eq!(start_of(&[]).steps, 0);
    // and --export-dir, the folder of the e key (the current one by default)
    assert_eq!(start_of(&[]).export_dir, std::path::Path::new("."));
    let dir = std::env::temp_dir();
    let start = start_of(&["--export-dir", dir.to_str().unwrap()]);
    assert_eq!(start.export_dir, dir);
    // headless, an unset --replan follows a smaller --order down to min(10, order)
    let doc = json(&["--preset", "exact-paper", "--order", "4", "--samples", "20"]);
    assert_eq!(doc["params"]["replan"], 4);
}

#[test]
fn empty_values_repeated_flags_and_conflicts_are_one_line() {
    for (args, want) in [
        (
            &["--gamma", ""][..],
            "error: --gamma '': expected a number in (0, 1)\n",
        ),
        (
            &["--gamma="],
            "error: --gamma '': expected a number in (0, 1)\n",
        ),
        (
            &["--preset", ""],
            "error: --preset '': expected one of approx-paper, exact-paper\n",
        ),
        (
            &["--gamma", "0.9", "--gamma", "0.8"],
            "error: the argument '--gamma <F>' cannot be used multiple times\n",
        ),
        (
            &["--script", "a.keys", "--json", "-"],
            "error: --script a.keys: cannot be combined with --json\n",
        ),
    ] {
        assert_eq!(stderr_of(args), want, "{args:?}");
    }
}

/// `--help` says what each system's flags take, from the system itself: its id, its
/// coordinates in `--state`'s order with their names and units, its actions; `-h` a line a
/// system. The value names belong to no one system.
#[test]
fn help_describes_every_system_in_its_own_words() {
    use scorelife::engine::systems::SystemId;
    let run = |flag: &str| {
        let out = bin().arg(flag).output().expect("run");
        assert!(out.status.success(), "{flag}");
        String::from_utf8(out.stdout).expect("utf-8")
    };
    let (long, short) = (run("--help"), run("-h"));
    let man = run("--man");
    assert!(man.contains(".SH SYSTEMS"), "no Systems in the man page");
    let systems = long
        .split("\nSystems:\n")
        .nth(1)
        .and_then(|rest| rest.split("\n\n").next())
        .expect("a Systems section in --help");
    let flat = systems.split_whitespace().collect::<Vec<_>>().join(" ");
    for system in SystemId::ALL {
        let id = system.id();
        assert!(flat.contains(&format!("{id} The ")), "{id} in\n{systems}");
        let line = short
            .lines()
            .find(|l| l.trim_start().starts_with(&format!("{id} ")))
            .unwrap_or_else(|| panic!("no line for {id} in -h:\n{short}"));
        if system.is_finite() {
            assert!(line.contains("--state s (one index"), "{line}");
        } else {
            let shorts = system.spec().shorts();
            assert!(line.contains(&format!("--state {shorts} ")), "{line}");
            assert!(flat.contains(&shorts), "{id}: {shorts}");
            for c in system.spec().coordinates {
                assert!(
                    flat.contains(&format!("{} ({})", c.name, c.unit)),
                    "{id}: {}",
                    c.name
                );
            }
        }
        match system.fixed_actions() {
            Some(fixed) => assert!(flat.contains(fixed), "{id}: {fixed}"),
            None => assert!(line.contains("--actions"), "{line}"),
        }
    }
    for (flag, name) in [
        ("--state", "STATE"),
        ("--q", "WEIGHTS"),
        ("--actions", "VALUES"),
    ] {
        assert!(long.contains(&format!("{flag} <{name}>")), "{flag}");
    }
    // with --system before it, the value names are that system's own
    for system in SystemId::ALL {
        let out = bin()
            .args(["--system", system.id(), "--help"])
            .output()
            .expect("run");
        let help = String::from_utf8(out.stdout).expect("utf-8");
        let state = if system.is_finite() {
            "s".to_string()
        } else {
            system.spec().shorts()
        };
        assert!(
            help.contains(&format!("--state <{state}>")),
            "{}: --state <{state}>",
            system.id()
        );
    }
    let out = bin()
        .args(["--system=Pendulum-v1", "--state"])
        .output()
        .expect("run");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("'--state <th,thd>'"), "{stderr}");
    for cart_pole_words in ["x1,x2", "u0,u1", "w1,w2", "x, x_dot, theta, theta_dot)"] {
        let flags = long.split("\nExamples:\n").next().unwrap_or_default();
        assert!(!flags.contains(cart_pole_words), "{cart_pole_words}");
    }
}
