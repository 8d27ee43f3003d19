//! `--figure basin --shard K/N --json` and `--merge`: four shard processes side by side,
//! joined into the unsharded map's JSON and SVG byte for byte; the pair of controllers the
//! map shows; shards of another map, doubled or missing rows refused by name.

use crate::common::{assert_success, bin, names, run_side_by_side};
use serde_json::Value;
use std::ffi::OsString;
use std::path::{Path, PathBuf};

/// A small map: 4 × 7 cells (seven rows, so four shards hold two, two, two and one),
/// episodes of at most 25 steps, short rollouts.
const MAP: [&str; 12] = [
    "--figure",
    "basin",
    "--cells",
    "4x7",
    "--steps",
    "25",
    "--samples",
    "30",
    "--horizon",
    "40",
    "--order",
    "7",
];

fn args(extra: &[&str], files: &[(&str, &Path)]) -> Vec<OsString> {
    let mut all: Vec<OsString> = MAP.iter().chain(extra).map(OsString::from).collect();
    for (flag, path) in files {
        all.push(flag.into());
        all.push(path.as_os_str().to_owned());
    }
    all
}

fn shards(dir: &Path, extra: &[&str], name: &str) -> Vec<PathBuf> {
    let paths: Vec<PathBuf> = (1..=4)
        .map(|k| dir.join(format!("{name}{k}.json")))
        .collect();
    let runs: Vec<Vec<OsString>> = (1..=4)
        .map(|k| {
            let shard = format!("{k}/4");
            let extra: Vec<&str> = extra.iter().copied().chain(["--shard", &shard]).collect();
            args(&extra, &[("--json", &paths[k - 1])])
        })
        .collect();
    for out in run_side_by_side(&runs) {
        assert_success(&out);
    }
    paths
}

fn read_json(path: &Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

#[test]
fn four_shards_merged_are_the_unsharded_map_byte_for_byte() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let (whole_json, whole_svg) = (d.join("whole.json"), d.join("whole.svg"));
    assert_success(
        &bin()
            .args(args(
                &[],
                &[("--json", &whole_json), ("--export", &whole_svg)],
            ))
            .output()
            .unwrap(),
    );
    let parts = shards(d, &[], "shard");
    // each shard: the rows r with r % 4 == k - 1, named, both controllers' cells of them
    let whole = read_json(&whole_json);
    for (k, path) in parts.iter().enumerate() {
        let shard = read_json(path);
        let rows: Vec<usize> = serde_json::from_value(shard["rows"].clone()).unwrap();
        let expected: Vec<usize> = (0..7).filter(|r| r % 4 == k).collect();
        assert_eq!(rows, expected);
        for c in 0..2 {
            for key in ["lengths", "returns", "success"] {
                let cells: Vec<Value> = rows
                    .iter()
                    .map(|&r| whole["controllers"][c][key][r].clone())
                    .collect();
                assert_eq!(shard["controllers"][c][key], Value::Array(cells), "{key}");
            }
        }
    }
    // joined in any order, with the map's flags or without: the whole map's bytes
    let (json, svg) = (d.join("merged.json"), d.join("merged.svg"));
    let shuffled = [&parts[2], &parts[0], &parts[3], &parts[1]];
    for with_flags in [false, true] {
        let mut merge = bin();
        if with_flags {
            merge.args(MAP);
        }
        let out = merge
            .arg("--merge")
            .args(shuffled)
            .arg("--json")
            .arg(&json)
            .arg("--export")
            .arg(&svg)
            .output()
            .unwrap();
        assert_success(&out);
        assert!(
            std::fs::read(&json).unwrap() == std::fs::read(&whole_json).unwrap(),
            "JSON, with flags: {with_flags}"
        );
        assert!(
            std::fs::read(&svg).unwrap() == std::fs::read(&whole_svg).unwrap(),
            "SVG, with flags: {with_flags}"
        );
    }
}

#[test]
fn shards_of_another_map_doubled_or_missing_rows_are_refused_by_name() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let parts = shards(d, &[], "shard");
    let other = shards(d, &["--gamma", "0.7"], "other");
    let out = d.join("out.json");
    let refused = |files: &[&PathBuf], extra: &[&str], named: &str| {
        let result = bin()
            .args(extra)
            .arg("--merge")
            .args(files)
            .arg("--json")
            .arg(&out)
            .output()
            .unwrap();
        assert_eq!(result.status.code(), Some(2), "{files:?}");
        let stderr = String::from_utf8_lossy(&result.stderr);
        assert_eq!(stderr.lines().count(), 1, "{stderr}");
        assert!(stderr.contains(named), "{named}: {stderr}");
        assert!(!out.exists());
    };
    refused(&[&parts[0], &parts[1], &parts[2]], &[], "shard1.json");
    refused(
        &[&parts[0], &parts[1], &parts[1], &parts[2], &parts[3]],
        &[],
        "shard2.json",
    );
    refused(
        &[&parts[0], &parts[1], &parts[2], &other[3]],
        &[],
        "other4.json",
    );
    // checked against the flags given: the shards of γ 0.7 are not this command's map
    refused(
        &[&other[0], &other[1], &other[2], &other[3]],
        &MAP,
        "other1.json",
    );
    // a sweep's rows are no basin document
    std::fs::write(d.join("rows.jsonl"), "{\"index\":0}\n").unwrap();
    refused(&[&d.join("rows.jsonl")], &[], "rows.jsonl");
}

#[test]
fn bad_shard_and_merge_flags_are_one_line_exit_2_and_nothing_written() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::write(d.join("a.json"), "{}").unwrap();
    let cases: [&[&str]; 9] = [
        &["--shard", "1/4", "--export", "x.svg"],
        &["--shard", "1/4", "--export", "x.svg", "--json", "x.json"],
        &["--shard", "0/4", "--json", "x.json"],
        &["--shard", "5/4", "--json", "x.json"],
        &["--merge", "a.json", "--shard", "1/2", "--json", "x.json"],
        &["--merge", "missing.json", "--json", "x.json"],
        &["--merge", "a.json", "--json", "a.json"],
        &["--merge", "a.json", "--seeds", "0-3", "--json", "x.json"],
        &[
            "--merge", "a.json", "--jsonl", "x.jsonl", "--json", "x.json",
        ],
    ];
    for extra in cases {
        let result = bin().current_dir(d).args(MAP).args(extra).output().unwrap();
        assert_eq!(result.status.code(), Some(2), "{extra:?}");
        let stderr = String::from_utf8_lossy(&result.stderr);
        assert_eq!(stderr.lines().count(), 1, "{extra:?}: {stderr}");
        assert!(!stderr.contains("panicked"), "{extra:?}: {stderr}");
        assert_eq!(names(d), ["a.json"], "{extra:?}");
    }
    // --merge with another figure
    let result = bin()
        .current_dir(d)
        .args([
            "--figure", "origin", "--merge", "a.json", "--export", "x.svg",
        ])
        .output()
        .unwrap();
    assert_eq!(result.status.code(), Some(2));
    assert_eq!(names(d), ["a.json"]);
}

fn controllers(extra: &[&str]) -> Vec<Value> {
    // a finite system's map is its board, every cell
    let cells: &[&str] = if extra.contains(&"--system") {
        &[]
    } else {
        &["--cells", "2x2"]
    };
    let out = bin()
        .args(["--figure", "basin", "--steps", "3"])
        .args(cells)
        .args(extra)
        .args(["--json", "-"])
        .output()
        .unwrap();
    assert_success(&out);
    let doc: Value = serde_json::from_slice(&out.stdout).unwrap();
    doc["controllers"].as_array().unwrap().clone()
}

#[test]
fn the_map_shows_the_named_controller_beside_the_other_method_at_its_preset() {
    let field = |c: &Value, key: &str| c["params"][key].clone();
    // no flags: the pair of the paper, approx-paper beside exact-paper
    let pair = controllers(&[]);
    assert_eq!(pair[0]["name"], "approx");
    assert_eq!(field(&pair[0], "preset"), "approx-paper");
    assert_eq!(pair[1]["name"], "exact");
    assert_eq!(field(&pair[1], "preset"), "exact-paper");
    assert_eq!(field(&pair[1], "gamma"), 0.5);
    // the exact controller with every flag as given, beside approx at approx-paper
    let pair = controllers(&[
        "--controller",
        "exact",
        "--optimizer",
        "global",
        "--replan",
        "2",
        "--order",
        "8",
    ]);
    assert_eq!(pair[0]["name"], "exact");
    let given: [(&str, Value); 3] = [
        ("optimizer", "global".into()),
        ("replan", 2.into()),
        ("order", 8.into()),
    ];
    for (key, value) in given {
        assert_eq!(field(&pair[0], key), value, "{key}");
    }
    assert_eq!(pair[1]["name"], "approx");
    assert_eq!(field(&pair[1], "preset"), "approx-paper");
    assert_eq!(
        field(&pair[1], "order"),
        10,
        "the preset's order, not the flag's"
    );
    assert_eq!(field(&pair[1], "replan"), 10);
    // the bound controller, with its budget
    let pair = controllers(&["--controller", "bound", "--budget", "64"]);
    assert_eq!(pair[0]["name"], "bound");
    assert_eq!(field(&pair[0], "budget"), 64);
    assert_eq!(pair[1]["name"], "approx");
    assert_eq!(field(&pair[1], "budget"), 65536);
    // dp on a finite system
    let pair = controllers(&["--system", "CliffWalking-v1", "--controller", "dp"]);
    assert_eq!(pair[0]["name"], "dp");
    assert_eq!(pair[1]["name"], "approx");
    // the system, cost, gamma and horizon given apply to both; the rest to the named one
    let pair = controllers(&[
        "--cost",
        "quadratic",
        "--q",
        "1,1,1,1",
        "--gamma",
        "0.7",
        "--horizon",
        "50",
        "--samples",
        "40",
    ]);
    for c in &pair {
        assert_eq!(field(c, "cost"), "quadratic");
        assert_eq!(field(c, "q"), serde_json::json!([1.0, 1.0, 1.0, 1.0]));
        assert_eq!(field(c, "gamma"), 0.7);
        assert_eq!(field(c, "horizon"), 50);
    }
    assert_eq!(field(&pair[0], "samples"), 40);
    assert_eq!(field(&pair[1], "samples"), 200);
    assert_eq!(field(&pair[1], "optimizer"), "paper");
    // each map is its controller's lone episodes: the first cell (θ -0.2, θ̇ -2) of each
    let flags = [
        "--controller",
        "exact",
        "--optimizer",
        "global",
        "--steps",
        "3",
    ];
    let pair = controllers(&flags[..4]);
    let state = ["--state", "0,0,-0.2,-2"];
    let named: Vec<&str> = flags.iter().chain(&state).copied().collect();
    let partner: Vec<&str> = ["--steps", "3"].iter().chain(&state).copied().collect();
    for (c, lone) in pair.iter().zip([named, partner]) {
        let run = crate::common::json(&lone);
        let length = run["trajectory"].as_array().unwrap().len();
        assert_eq!(c["lengths"][0][0], length, "{lone:?}");
    }
}

#[test]
fn a_maps_document_read_back_by_params_gives_the_same_map() {
    let dir = tempfile::tempdir().unwrap();
    let map = ["--figure", "basin", "--cells", "3x2", "--steps", "6"];
    for extra in [
        &[][..],
        &["--gamma", "0.9"],
        &["--controller", "exact", "--horizon", "50"],
    ] {
        let (first, again) = (dir.path().join("first.json"), dir.path().join("again.json"));
        let out = bin()
            .args(map)
            .args(extra)
            .arg("--json")
            .arg(&first)
            .output()
            .unwrap();
        assert_success(&out);
        let out = bin()
            .arg("--params")
            .arg(&first)
            .args(map)
            .arg("--json")
            .arg(&again)
            .output()
            .unwrap();
        assert_success(&out);
        assert!(
            std::fs::read(&first).unwrap() == std::fs::read(&again).unwrap(),
            "{extra:?}"
        );
    }
}
