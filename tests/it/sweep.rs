//! `--sweep`, `--seeds`, `--jsonl`, `--shard` and `--merge`: each row is the lone run of its
//! flags, shards join into the unsharded output byte for byte, bad input writes nothing.

use crate::common::{assert_success, bin, bin_with_timeout, json, names, run_side_by_side};
use serde_json::Value;
use std::path::Path;

/// Cheap runs: short rollouts, few samples, episodes of at most 40 steps.
const SMALL: [&str; 8] = [
    "--horizon",
    "20",
    "--samples",
    "30",
    "--order",
    "6",
    "--steps",
    "40",
];

fn rows(text: &str) -> Vec<Value> {
    text.lines()
        .map(|line| serde_json::from_str(line).expect("a JSON row"))
        .collect()
}

/// The top-level keys of a row in the order they are written.
fn keys_in_order(line: &str) -> Vec<String> {
    let tail = &line[line.find("},\"seed\"").expect("params, then seed") + 2..];
    let mut keys = vec!["index".to_string(), "params".to_string()];
    keys.extend(tail.trim_end_matches('}').split(',').map(|pair| {
        pair.split(':')
            .next()
            .unwrap()
            .trim_matches('"')
            .to_string()
    }));
    keys
}

#[test]
fn each_row_is_the_lone_run_of_its_flags() {
    let args = [
        "--sweep",
        "system=CartPole-v1,MountainCar-v0",
        "--sweep",
        "gamma=0.5,0.8",
        "--seeds",
        "3,7",
    ];
    let out = bin()
        .args(args)
        .args(SMALL)
        .args(["--jsonl", "-"])
        .output()
        .unwrap();
    assert_success(&out);
    // no progress bar (nor anything else) where stderr is no terminal
    assert!(
        out.stderr.is_empty(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    let rows = rows(&text);
    assert_eq!(rows.len(), 8);
    let expected_keys = [
        "index",
        "params",
        "seed",
        "length",
        "return",
        "discounted",
        "success",
        "terminated",
        "truncated",
        "budget_hits",
    ];
    for line in text.lines() {
        assert_eq!(keys_in_order(line), expected_keys);
    }
    // grid order: the first --sweep slowest, the seeds fastest
    let order: Vec<(String, f64, u64)> = rows
        .iter()
        .map(|r| {
            (
                r["params"]["system"].as_str().unwrap().to_string(),
                r["params"]["gamma"].as_f64().unwrap(),
                r["seed"].as_u64().unwrap(),
            )
        })
        .collect();
    let mut sorted = order.clone();
    sorted.sort_by(|a, b| a.partial_cmp(b).unwrap());
    assert_eq!(order, sorted);
    for (i, row) in rows.iter().enumerate() {
        assert_eq!(row["index"], i);
        let p = &row["params"];
        let cap = p["steps"].as_u64().unwrap().to_string();
        let lone = json(&[
            "--system",
            p["system"].as_str().unwrap(),
            "--gamma",
            &p["gamma"].to_string(),
            "--seed",
            &row["seed"].to_string(),
            "--horizon",
            "20",
            "--samples",
            "30",
            "--order",
            "6",
            "--steps",
            &cap,
        ]);
        assert_eq!(lone["params"], *p, "row {i}");
        let trajectory = lone["trajectory"].as_array().unwrap();
        assert_eq!(row["length"], trajectory.len(), "row {i}");
        let gamma = p["gamma"].as_f64().unwrap();
        let (mut discount, mut discounted) = (1.0, 0.0);
        for step in trajectory {
            discounted += discount * step["cost"].as_f64().unwrap();
            discount *= gamma;
        }
        assert_eq!(row["discounted"].as_f64().unwrap(), discounted, "row {i}");
        let terminated = trajectory
            .last()
            .is_some_and(|s| s["terminated"] == Value::Bool(true));
        assert_eq!(row["terminated"], terminated, "row {i}");
        let cap: usize = cap.parse().unwrap();
        assert_eq!(
            row["truncated"],
            !terminated && trajectory.len() == cap,
            "row {i}"
        );
        // the task's rule: the cart-pole lasts to the cap, the car reaches the flag
        let success = match p["system"].as_str().unwrap() {
            "CartPole-v1" => trajectory.len() == cap,
            _ => terminated,
        };
        assert_eq!(row["success"], success, "row {i}");
        if p["system"] == "CartPole-v1" {
            assert_eq!(row["return"].as_f64().unwrap(), trajectory.len() as f64);
        } else {
            // the car's reward is -1 a step
            assert_eq!(row["return"].as_f64().unwrap(), -(trajectory.len() as f64));
        }
        assert_eq!(row["budget_hits"], 0);
    }
}

#[test]
fn budget_hits_count_the_bound_plans_not_certified() {
    let flags = [
        "--controller",
        "bound",
        "--budget",
        "2",
        "--horizon",
        "12",
        "--steps",
        "30",
    ];
    let out = bin()
        .args(["--seeds", "1"])
        .args(flags)
        .args(["--jsonl", "-"])
        .output()
        .unwrap();
    assert_success(&out);
    let row = &rows(&String::from_utf8(out.stdout).unwrap())[0];
    let lone = json(&[flags.as_slice(), &["--seed", "1"]].concat());
    let hits = lone["trajectory"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|s| s["plan"]["certified"] == Value::Bool(false))
        .count();
    assert!(hits > 0, "a budget of 2 certifies nothing here");
    assert_eq!(row["budget_hits"], hits);
}

#[test]
fn bad_input_is_one_line_exit_2_and_nothing_written() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out.jsonl");
    let out = out.to_str().unwrap();
    let cases: [&[&str]; 15] = [
        &["--sweep", "seed=1,2", "--jsonl", out],
        &["--sweep", "gamma=", "--jsonl", out],
        &["--sweep", "gamma=0.5,2", "--jsonl", out],
        &[
            "--sweep",
            "gamma=0.5",
            "--sweep",
            "gamma=0.6",
            "--jsonl",
            out,
        ],
        &["--sweep", "gamma=0.5", "--gamma", "0.6", "--jsonl", out],
        &["--sweep", "gamma=0.5", "--jsonl", out, "--json", "x.json"],
        &["--sweep", "gamma=0.5", "--jsonl", out, "--export", "x.svg"],
        &["--sweep", "gamma=0.5", "--jsonl", out, "--script", "x.keys"],
        &["--sweep", "gamma=0.5"],
        &["--seeds", "5-2", "--jsonl", out],
        &["--seeds", "", "--jsonl", out],
        &["--seeds", "1,,2", "--jsonl", out],
        &["--seeds", "1", "--shard", "0/4", "--jsonl", out],
        &["--seeds", "1", "--shard", "5/4", "--jsonl", out],
        &[
            "--sweep",
            "actions=-10,10;-10,0,10",
            "--order",
            "30",
            "--jsonl",
            out,
        ],
    ];
    for args in cases {
        let result = bin().current_dir(dir.path()).args(args).output().unwrap();
        assert_eq!(result.status.code(), Some(2), "{args:?}");
        let stderr = String::from_utf8_lossy(&result.stderr);
        assert_eq!(stderr.lines().count(), 1, "{args:?}: {stderr}");
        assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
        assert!(names(dir.path()).is_empty(), "{args:?}");
    }
    // a value its flag refuses: the flag's own message, naming the sweep
    let result = bin()
        .args(["--sweep", "gamma=0.5,2", "--jsonl", out])
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&result.stderr);
    assert!(stderr.contains("--sweep gamma=0.5,2"), "{stderr}");
    assert!(stderr.contains("--gamma 2"), "{stderr}");
}

fn sweep(dir: &Path, name: &str, extra: &[&str]) -> Vec<u8> {
    let path = dir.join(name);
    let out = bin_with_timeout()
        .args(["--sweep", "gamma=0.5,0.8", "--seeds", "0-8"])
        .args(SMALL)
        .args(extra)
        .arg("--jsonl")
        .arg(&path)
        .output()
        .unwrap();
    assert_success(&out);
    std::fs::read(path).unwrap()
}

#[test]
fn four_shards_merged_are_the_unsharded_output_byte_for_byte() {
    let dir = tempfile::tempdir().unwrap();
    let whole = sweep(dir.path(), "all.jsonl", &[]);
    // the four shards as four processes, side by side
    let runs: Vec<Vec<std::ffi::OsString>> = (1..=4)
        .map(|k| {
            ["--sweep", "gamma=0.5,0.8", "--seeds", "0-8"]
                .into_iter()
                .chain(SMALL)
                .map(Into::into)
                .chain([
                    "--shard".into(),
                    format!("{k}/4").into(),
                    "--jsonl".into(),
                    dir.path().join(format!("shard{k}.jsonl")).into_os_string(),
                ])
                .collect()
        })
        .collect();
    for shard in run_side_by_side(&runs) {
        assert_success(&shard);
    }
    for k in 1..=4 {
        let text = std::fs::read_to_string(dir.path().join(format!("shard{k}.jsonl"))).unwrap();
        for row in rows(&text) {
            assert_eq!(row["index"].as_u64().unwrap() % 4, k - 1);
        }
    }
    // the shards in any order; with the sweep's flags, each row checked against the grid
    let shard = |k: usize| dir.path().join(format!("shard{k}.jsonl"));
    let merged = dir.path().join("merged.jsonl");
    let flags: Vec<&str> = ["--sweep", "gamma=0.5,0.8", "--seeds", "0-8"]
        .into_iter()
        .chain(SMALL)
        .collect();
    for with_flags in [true, false] {
        let mut merge = bin();
        if with_flags {
            merge.args(&flags);
        }
        let out = merge
            .arg("--merge")
            .args([shard(3), shard(1), shard(4), shard(2)])
            .arg("--jsonl")
            .arg(&merged)
            .output()
            .unwrap();
        assert_success(&out);
        assert!(
            std::fs::read(&merged).unwrap() == whole,
            "with flags: {with_flags}"
        );
    }
    // a missing shard, a shard twice, and a shard of another sweep are refused by name
    let refused = |files: Vec<std::path::PathBuf>, extra: &[&str], named: &str| {
        let out = bin()
            .args(extra)
            .arg("--merge")
            .args(&files)
            .arg("--jsonl")
            .arg(dir.path().join("refused.jsonl"))
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(2));
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(stderr.contains(named), "{stderr}");
        assert!(!dir.path().join("refused.jsonl").exists());
    };
    refused(vec![shard(1), shard(2), shard(3)], &[], "shard1.jsonl");
    refused(
        vec![shard(1), shard(2), shard(2), shard(3)],
        &[],
        "shard2.jsonl",
    );
    // the fourth shard of a sweep with another degree: its rows are not this grid's
    let _ = sweep(
        dir.path(),
        "other.jsonl",
        &["--degree", "1", "--shard", "4/4"],
    );
    refused(
        vec![shard(1), shard(2), shard(3), dir.path().join("other.jsonl")],
        &flags,
        "other.jsonl",
    );
}

#[test]
fn a_signal_leaves_the_complete_rows_so_far() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("rows.jsonl");
    // a sweep long enough to be stopped part-way
    let mut child = std::process::Command::new(assert_cmd::cargo::cargo_bin("scorelife-tui"))
        .args(["--seeds", "0-399", "--jsonl"])
        .arg(&path)
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    // until the temporary file holds a row
    let written = || {
        std::fs::read_dir(dir.path())
            .unwrap()
            .flatten()
            .any(|e| e.metadata().is_ok_and(|m| m.len() > 0))
    };
    for _ in 0..1200 {
        if written() {
            break;
        }
        std::thread::sleep(std::time::Duration::from_millis(50));
    }
    // SAFETY: kill sends a signal to the child started here.
    unsafe { libc::kill(child.id() as i32, libc::SIGTERM) };
    let status = child.wait().unwrap();
    assert!(!status.success());
    assert_eq!(names(dir.path()), ["rows.jsonl"], "no temporary file left");
    let text = std::fs::read_to_string(&path).unwrap();
    assert!(text.ends_with('\n'), "no partial line");
    let rows = rows(&text);
    assert!(!rows.is_empty() && rows.len() < 400);
    for (i, row) in rows.iter().enumerate() {
        assert_eq!(row["index"], i);
    }
}

#[test]
fn the_progress_bar_is_drawn_on_a_terminal() {
    use std::io::Read;
    use std::os::fd::FromRawFd;
    let dir = tempfile::tempdir().unwrap();
    let (mut master, mut slave) = (0, 0);
    let size = libc::winsize {
        ws_row: 24,
        ws_col: 100,
        ws_xpixel: 0,
        ws_ypixel: 0,
    };
    // SAFETY: openpty writes the two descriptors it opens; no name, default settings.
    let opened = unsafe {
        libc::openpty(
            &mut master,
            &mut slave,
            std::ptr::null_mut(),
            std::ptr::null(),
            &size,
        )
    };
    assert_eq!(opened, 0, "a pseudo-terminal");
    // SAFETY: each descriptor was just opened and is owned by one File from here on.
    let (master, slave) = unsafe {
        (
            std::fs::File::from_raw_fd(master),
            std::fs::File::from_raw_fd(slave),
        )
    };
    // a sweep of a few seconds (40 episodes of 500 steps, 2 x 400 rollouts a decision), its
    // stderr the terminal (the bar appears after a second)
    let mut command = std::process::Command::new(assert_cmd::cargo::cargo_bin("scorelife-tui"));
    command
        .args(["--seeds", "0-39", "--samples", "400", "--jsonl"])
        .arg(dir.path().join("rows.jsonl"))
        .stdin(std::process::Stdio::null())
        .stdout(std::process::Stdio::null())
        .stderr(slave);
    let mut child = command.spawn().unwrap();
    // the slave's last copy here closes, so the reads end when the child's does
    drop(command);
    let reader = std::thread::spawn(move || {
        let mut master = master;
        let mut seen = Vec::new();
        // ends with EIO once the child's end closes; what was read is kept
        let _ = master.read_to_end(&mut seen);
        String::from_utf8_lossy(&seen).into_owned()
    });
    assert!(child.wait().unwrap().success());
    let seen = reader.join().unwrap();
    assert!(seen.contains("/40 runs"), "the bar: {seen:?}");
    assert!(seen.contains("ETA"), "time left: {seen:?}");
    let rows = std::fs::read_to_string(dir.path().join("rows.jsonl")).unwrap();
    assert_eq!(rows.lines().count(), 40);
}
