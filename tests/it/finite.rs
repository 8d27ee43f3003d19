//! The finite systems (CliffWalking-v1, Taxi-v4) on the command line: their JSON, and every
//! flag they refuse with one line and exit 2.

use crate::common::{bin, json};

/// Exit 2, one line on stderr naming `message`, nothing on stdout.
fn fails(args: &[&str], message: &str) {
    let out = bin()
        .args(args)
        .args(["--json", "-"])
        .output()
        .expect("run");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
    assert_eq!(stderr.lines().count(), 1, "{args:?}: {stderr}");
    assert!(stderr.contains(message), "{args:?}: {stderr}");
    assert!(out.stdout.is_empty(), "{args:?}");
}

#[test]
fn a_finite_state_is_its_index_and_its_actions_are_the_digits() {
    let doc = json(&[
        "--system",
        "CliffWalking-v1",
        "--order",
        "3",
        "--samples",
        "20",
    ]);
    assert_eq!(doc["params"]["system"], "CliffWalking-v1");
    assert_eq!(doc["params"]["cost"], "reward");
    assert_eq!(
        doc["params"]["actions"],
        serde_json::json!([0.0, 1.0, 2.0, 3.0])
    );
    // the start, 36, whatever the seed
    assert_eq!(doc["state"], serde_json::json!([36.0]));
    assert_eq!(doc["nodes"].as_array().unwrap().len(), 4usize.pow(3) + 1);
    let doc = json(&[
        "--system",
        "Taxi-v4",
        "--order",
        "2",
        "--samples",
        "20",
        "--state",
        "7",
    ]);
    assert_eq!(doc["state"], serde_json::json!([7.0]));
    assert_eq!(doc["params"]["state"], serde_json::json!([7.0]));
    assert_eq!(doc["nodes"].as_array().unwrap().len(), 6usize.pow(2) + 1);
    // gymnasium's reset(seed=0) of Taxi-v4 (tests/golden/finite_tables.json)
    let doc = json(&["--system", "Taxi-v4", "--order", "2", "--samples", "20"]);
    assert_eq!(doc["state"], serde_json::json!([314.0]));
}

#[test]
fn steps_are_gymnasiums_transitions() {
    // from the start, the exact controller's steps: each state is where the step began
    let doc = json(&[
        "--system",
        "CliffWalking-v1",
        "--controller",
        "exact",
        "--order",
        "4",
        "--steps",
        "3",
    ]);
    let trajectory = doc["trajectory"].as_array().unwrap();
    assert_eq!(trajectory.len(), 3);
    assert_eq!(trajectory[0]["state"], serde_json::json!([36.0]));
    for t in trajectory {
        let cost = t["cost"].as_f64().unwrap();
        // -reward: 1 a step or 100 into the cliff
        assert!(cost == 1.0 || cost == 100.0, "{t}");
    }
}

#[test]
fn what_a_finite_system_does_not_have_is_refused_in_one_line() {
    for system in ["CliffWalking-v1", "Taxi-v4"] {
        let args = ["--system", system, "--cost", "quadratic"];
        fails(&args, "--cost quadratic: expected reward or alive");
        let args = ["--system", system, "--q", "1"];
        fails(&args, "--q 1: expected no weights");
        let args = ["--system", system, "--actions", "0,1"];
        fails(&args, "--actions 0,1: expected no action set");
        for bad in ["-1", "1.5", "x", "1,2", "500", ""] {
            let args = ["--system", system, "--state", bad];
            fails(&args, "expected one integer state index in 0..=");
        }
        let args = [
            "--system",
            system,
            "--figure",
            "basin",
            "--export",
            "/tmp/no.svg",
        ];
        let out = bin().args(args).output().expect("run");
        assert_eq!(out.status.code(), Some(2));
        assert!(String::from_utf8_lossy(&out.stderr).contains("--figure basin"));
    }
    fails(&["--system", "CliffWalking-v1", "--state", "48"], "0..=47");
    fails(&["--system", "Taxi-v4", "--state", "500"], "0..=499");
    fails(
        &["--system", "Taxi-v4", "--actions", "0,1"],
        "(0 south, 1 north, 2 east, 3 west, 4 pickup, 5 dropoff)",
    );
}
