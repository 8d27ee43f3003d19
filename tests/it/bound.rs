//! The certified minimum of S from the command line: its JSON (`score_min`, the node ties,
//! S at the polynomial's minimiser, what each decision saw), the bound controller, the
//! same document on any number of threads, and its flags refused in one line.

use crate::common::{bin, json, names};
use scorelife::engine::coords::Coords;
use scorelife::engine::life::Life;
use scorelife::engine::params::Preset;
use serde_json::Value;

fn f(v: &Value) -> f64 {
    v.as_f64().expect("a number")
}

#[test]
fn every_document_carries_the_certified_minimum_and_its_life_value() {
    let doc = json(&["--preset", "exact-paper", "--order", "6", "--samples", "50"]);
    let min = &doc["score_min"];
    assert_eq!(min["certified"], true, "{min}");
    let (lower, upper, value) = (f(&min["lower"]), f(&min["upper"]), f(&min["value"]));
    assert!(lower <= upper && upper - lower <= 1e-9, "{min}");
    assert_eq!(value, upper);
    // S at the digits reported is the value, and no node nor sample lies below the bracket
    let digits: Vec<u8> = min["digits"]
        .as_array()
        .unwrap()
        .iter()
        .map(|d| d.as_u64().unwrap() as u8)
        .collect();
    let params = Preset::ExactPaper.params();
    let state: Vec<f64> = doc["state"].as_array().unwrap().iter().map(f).collect();
    let life = Life::new(2, &digits, 0);
    let score = params.model().score(&life, &Coords::new(&state).unwrap());
    assert_eq!(score.to_bits(), value.to_bits());
    assert_eq!(f(&min["l"]), life.value());
    for key in ["nodes", "samples"] {
        for point in doc[key].as_array().unwrap() {
            assert!(f(&point[1]) >= lower, "{key} {point} below min S {lower}");
        }
    }
    // the polynomial's minimum: the fit's value, and S at its l beside it
    let poly = &doc["poly"]["min"];
    let l = f(&poly["l"]);
    let at = Life::from_f64(2, l, params.horizon);
    let s = params.model().score(&at, &Coords::new(&state).unwrap());
    assert_eq!(f(&poly["score"]).to_bits(), s.to_bits());
    assert!(f(&poly["score"]) >= lower);
    // the node ties counted, the reported one included
    let node = f(&doc["exact_min"]["value"]);
    let ties = doc["nodes"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|p| f(&p[1]).to_bits() == node.to_bits())
        .count();
    assert_eq!(doc["exact_min"]["ties"], ties as u64);
    assert!(ties >= 1);
}

#[test]
fn each_trajectory_row_says_what_its_decision_saw() {
    // the exact controller: a plan on the steps that planned (every 3rd), null between
    let doc = json(&[
        "--preset",
        "exact-paper",
        "--order",
        "5",
        "--replan",
        "3",
        "--steps",
        "5",
    ]);
    let rows = doc["trajectory"].as_array().unwrap();
    assert_eq!(rows.len(), 5);
    for (k, row) in rows.iter().enumerate() {
        assert!(row.get("q").is_none());
        if k % 3 == 0 {
            assert!(
                row["plan"]["l"].is_number() && row["plan"]["lower"].is_null(),
                "{row}"
            );
        } else {
            assert!(row["plan"].is_null(), "{row}");
        }
    }
    // the approximate controller: Q per action
    let doc = json(&["--order", "4", "--samples", "30", "--steps", "2"]);
    for row in doc["trajectory"].as_array().unwrap() {
        assert_eq!(row["q"].as_array().unwrap().len(), 2, "{row}");
        assert!(row.get("plan").is_none());
    }
    // the bound controller: the bracket of each plan
    let doc = json(&[
        "--preset",
        "exact-paper",
        "--controller",
        "bound",
        "--replan",
        "2",
        "--steps",
        "4",
        "--order",
        "4",
    ]);
    let rows = doc["trajectory"].as_array().unwrap();
    assert_eq!(rows.len(), 4);
    for (k, row) in rows.iter().enumerate() {
        if k % 2 == 0 {
            let plan = &row["plan"];
            assert_eq!(plan["certified"], true, "{row}");
            assert!(f(&plan["lower"]) <= f(&plan["upper"]), "{row}");
            assert_eq!(plan["value"], plan["upper"]);
            assert!(plan["expanded"].as_u64().unwrap() >= 1);
        } else {
            assert!(row["plan"].is_null(), "{row}");
        }
    }
}

#[test]
fn the_bound_controller_reaches_the_goal_where_dp_does() {
    // CliffWalking from its start: min S = V* there, so the plan's first digits are an
    // optimal path; replanning every step it walks the 13 steps of pi*
    let args = |controller: &str| {
        json(&[
            "--system",
            "CliffWalking-v1",
            "--controller",
            controller,
            "--replan",
            "1",
            "--gamma",
            "0.9",
            "--horizon",
            "30",
            "--order",
            "3",
            "--samples",
            "20",
            "--steps",
            "500",
        ])
    };
    let bound = args("bound");
    let dp = args("dp");
    let actions = |doc: &Value| -> Vec<u64> {
        doc["trajectory"]
            .as_array()
            .unwrap()
            .iter()
            .map(|r| r["action"].as_u64().unwrap())
            .collect()
    };
    assert_eq!(actions(&bound).len(), 13);
    assert_eq!(actions(&bound), actions(&dp));
    let last = bound["trajectory"]
        .as_array()
        .unwrap()
        .last()
        .unwrap()
        .clone();
    assert_eq!(last["terminated"], true);
}

#[test]
fn the_document_is_the_same_on_1_2_and_7_threads() {
    let run = |threads: &str| {
        let out = bin()
            .env("RAYON_NUM_THREADS", threads)
            .args(["--preset", "exact-paper", "--gamma", "0.7", "--order", "6"])
            .args(["--controller", "bound", "--steps", "3", "--json", "-"])
            .output()
            .unwrap();
        assert!(out.status.success());
        out.stdout
    };
    let one = run("1");
    assert_eq!(one, run("2"));
    assert_eq!(one, run("7"));
}

#[test]
fn a_spent_budget_is_a_bracket_not_an_error() {
    let doc = json(&[
        "--preset",
        "exact-paper",
        "--gamma",
        "0.9",
        "--budget",
        "5",
        "--order",
        "4",
    ]);
    let min = &doc["score_min"];
    assert_eq!(min["certified"], false, "{min}");
    assert_eq!(min["expanded"], 5);
    assert!(f(&min["lower"]) < f(&min["upper"]), "{min}");
    assert_eq!(doc["params"]["budget"], 5);
}

#[test]
fn bad_tolerances_and_budgets_are_refused_in_one_line() {
    let dir = tempfile::tempdir().unwrap();
    for (args, message) in [
        (
            &["--tolerance", "0"][..],
            "--tolerance 0: expected a finite number above 0",
        ),
        (
            &["--tolerance", "-1e-9"],
            "--tolerance -1e-9: expected a finite number above 0",
        ),
        (
            &["--tolerance", "inf"],
            "--tolerance inf: expected a finite number above 0",
        ),
        (
            &["--tolerance", "nan"],
            "--tolerance nan: expected a finite number above 0",
        ),
        (
            &["--budget", "0"],
            "--budget 0: expected an integer in 1..=4294967296",
        ),
        (
            &["--budget", "4294967297"],
            "--budget 4294967297: expected an integer in 1..=4294967296",
        ),
        (
            &["--controller", "bound", "--horizon", "20", "--replan", "21"],
            "--replan 21: expected an integer in 1..=20 (at most the horizon)",
        ),
    ] {
        let out = bin()
            .current_dir(dir.path())
            .args(args)
            .args(["--json", "out.json"])
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
        assert_eq!(stderr.lines().count(), 1, "{args:?}: {stderr}");
        assert!(stderr.contains(message), "{args:?}: {stderr}");
    }
    assert!(names(dir.path()).is_empty());
}

#[test]
fn a_search_whose_prefixes_cannot_be_held_is_refused_before_it_starts() {
    // 2^32 expansions of four children each: terabytes, whatever the machine
    let dir = tempfile::tempdir().unwrap();
    let out = bin()
        .current_dir(dir.path())
        .args([
            "--actions",
            "-10,-5,5,10",
            "--budget",
            "4294967296",
            "--order",
            "3",
        ])
        .args(["--json", "out.json"])
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.starts_with("error: --budget 4294967296: the work needs about ")
            && stderr.trim_end().ends_with("expected a smaller budget"),
        "{stderr}"
    );
    assert!(names(dir.path()).is_empty());
}

#[test]
fn the_params_of_a_document_give_it_back() {
    let dir = tempfile::tempdir().unwrap();
    let first = dir.path().join("first.json");
    let out = bin()
        .args([
            "--preset",
            "exact-paper",
            "--controller",
            "bound",
            "--tolerance",
            "1e-6",
        ])
        .args([
            "--budget", "300", "--replan", "12", "--order", "5", "--steps", "2",
        ])
        .arg("--json")
        .arg(&first)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let again = bin()
        .arg("--params")
        .arg(&first)
        .args(["--json", "-"])
        .output()
        .unwrap();
    assert!(
        again.status.success(),
        "{}",
        String::from_utf8_lossy(&again.stderr)
    );
    assert_eq!(std::fs::read(&first).unwrap(), again.stdout);
}
