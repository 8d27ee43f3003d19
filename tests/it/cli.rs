//! The command line as other programs meet it: `--json`'s document (its schema, its
//! numbers, the same on any thread count, byte for byte with the default forces given)
//! and the explorer's start as the flags give it. `cli_errors` has the one-line errors
//! and clap's own words for unknown flags and missing values, `cli_help` the help,
//! completions and man page.

use crate::common::{bin, json};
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
