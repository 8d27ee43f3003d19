//! `--params FILE.json` (the `params` of an earlier `--json` document, or of a
//! basin figure's JSON, under the flags given), and the completions offering the values of
//! the flags that take a name.

use crate::common::bin;
use scorelife::analysis::{BASIN, DP, FIGURES};
use scorelife::command::cli::completions;
use scorelife::engine::systems::SystemId;
use serde_json::Value;
use std::path::Path;

fn run(args: &[&str]) -> std::process::Output {
    bin().args(args).output().expect("run")
}

fn write_json(path: &Path, args: &[&str]) -> Vec<u8> {
    let path = path.to_str().expect("utf-8 path");
    let out = run(&[args, &["--json", path]].concat());
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    std::fs::read(path).expect("written")
}

#[test]
fn json_then_params_then_json_is_the_same_document() {
    let dir = tempfile::tempdir().expect("temp dir");
    let cases: [&[&str]; 4] = [
        &["--order", "4", "--samples", "20"],
        &[
            "--preset",
            "exact-paper",
            "--order",
            "5",
            "--gamma",
            "0.73",
            "--steps",
            "3",
            "--state",
            "0.01,-0.2,0.03,0.1",
            "--replan",
            "2",
        ],
        &[
            "--actions",
            "-10,0,10",
            "--cost",
            "quadratic",
            "--q",
            "1,0.5,9,0.25",
            "--horizon",
            "40",
            "--degree",
            "4",
            "--samples",
            "50",
            "--seed",
            "7",
            "--steps",
            "2",
        ],
        &[
            "--system",
            "Pendulum-v1",
            "--order",
            "3",
            "--steps",
            "2",
            "--seed",
            "3",
        ],
    ];
    for (i, args) in cases.iter().enumerate() {
        let first = dir.path().join(format!("first-{i}.json"));
        let again = dir.path().join(format!("again-{i}.json"));
        let before = write_json(&first, args);
        let first = first.to_str().expect("utf-8");
        let after = write_json(&again, &["--params", first]);
        assert!(before == after, "{args:?}: the documents differ");
    }
}

#[test]
fn the_flags_given_beside_params_win() {
    let dir = tempfile::tempdir().expect("temp dir");
    let first = dir.path().join("first.json");
    let before: Value = serde_json::from_slice(&write_json(
        &first,
        &[
            "--order",
            "4",
            "--samples",
            "30",
            "--gamma",
            "0.9",
            "--steps",
            "2",
        ],
    ))
    .expect("json");
    let out = run(&[
        "--params",
        first.to_str().expect("utf-8"),
        "--gamma",
        "0.5",
        "--json",
        "-",
    ]);
    assert!(out.status.success());
    let after: Value = serde_json::from_slice(&out.stdout).expect("json");
    assert_eq!(after["params"]["gamma"], 0.5);
    for key in ["order", "samples", "steps", "horizon", "seed", "preset"] {
        assert_eq!(after["params"][key], before["params"][key], "{key}");
    }
}

#[test]
fn a_basin_figures_json_gives_its_first_controllers_params() {
    let dir = tempfile::tempdir().expect("temp dir");
    let basin = dir.path().join("basin.json");
    let doc: Value = serde_json::from_slice(&write_json(
        &basin,
        &[
            "--figure", "basin", "--cells", "2x2", "--steps", "5", "--order", "3", "--gamma", "0.7",
        ],
    ))
    .expect("json");
    let out = run(&["--params", basin.to_str().expect("utf-8"), "--json", "-"]);
    crate::common::assert_success(&out);
    let again: Value = serde_json::from_slice(&out.stdout).expect("json");
    assert_eq!(again["params"], doc["controllers"][0]["params"]);
}

#[test]
fn a_bad_params_file_is_one_line_naming_it() {
    let dir = tempfile::tempdir().expect("temp dir");
    let cases = [
        (
            "gamma.json",
            r#"{"params": {"gamma": 1.5}}"#,
            "--gamma 1.5: expected",
        ),
        (
            "unknown.json",
            r#"{"params": {"gama": 0.5}}"#,
            "params.gama: expected only",
        ),
        ("none.json", r#"{"nodes": []}"#, "with its `params`"),
        ("text.json", "not json", "expected a JSON document"),
    ];
    for (name, text, want) in cases {
        let path = dir.path().join(name);
        std::fs::write(&path, text).expect("write");
        let out = run(&["--params", path.to_str().expect("utf-8"), "--json", "-"]);
        assert_eq!(out.status.code(), Some(2), "{name}");
        assert!(out.stdout.is_empty(), "{name}");
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(stderr.trim_end().lines().count(), 1, "{name}: {stderr}");
        assert!(
            stderr.contains("--params") && stderr.contains(want),
            "{name}: {stderr}"
        );
    }
}

/// The flags that take one of a few names, and the names.
fn named_flags() -> Vec<(&'static str, Vec<&'static str>)> {
    let figures = FIGURES
        .iter()
        .chain([&BASIN, &DP])
        .map(|(n, _)| *n)
        .collect();
    vec![
        ("figure", figures),
        ("preset", vec!["approx-paper", "exact-paper"]),
        ("controller", vec!["approx", "exact", "bound", "dp"]),
        ("cost", vec!["quadratic", "alive", "reward"]),
        ("optimizer", vec!["global", "paper"]),
        ("system", SystemId::ALL.iter().map(|s| s.id()).collect()),
    ]
}

#[test]
fn bash_completion_offers_the_values() {
    let script = String::from_utf8(completions(clap_complete::Shell::Bash)).expect("utf-8");
    for (flag, values) in named_flags() {
        let case = format!("--{flag})\n");
        let at = script
            .find(&case)
            .unwrap_or_else(|| panic!("no case for --{flag}"));
        let reply = script[at + case.len()..].lines().next().unwrap_or_default();
        let words = format!("compgen -W \"{}\"", values.join(" "));
        assert!(reply.contains(&words), "--{flag}: {reply}");
    }
}

#[test]
fn zsh_completion_offers_the_values() {
    let script = String::from_utf8(completions(clap_complete::Shell::Zsh)).expect("utf-8");
    for (flag, values) in named_flags() {
        let line = script
            .lines()
            .find(|l| l.trim_start().starts_with(&format!("'--{flag}=")))
            .unwrap_or_else(|| panic!("no spec for --{flag}"));
        let choices = format!(":({})'", values.join(" "));
        assert!(
            line.trim_end()
                .trim_end_matches('\\')
                .trim_end()
                .ends_with(&choices),
            "--{flag}: {line}"
        );
    }
}

#[test]
fn help_and_man_name_every_figure() {
    let help = String::from_utf8(run(&["--help"]).stdout).expect("utf-8");
    let man = String::from_utf8(run(&["--man"]).stdout).expect("utf-8");
    let flag_help = help
        .split("--figure <NAME>")
        .nth(1)
        .and_then(|rest| rest.split("\n\n").next())
        .expect("--figure in --help");
    for (name, _) in FIGURES.iter().chain([&BASIN, &DP]) {
        assert!(
            flag_help.contains(name),
            "--figure's help lacks {name}: {flag_help}"
        );
        assert!(man.contains(name), "the man page lacks {name}");
    }
}

#[test]
fn the_trajectory_says_truncated_on_the_last_step_of_the_limit() {
    // the pendulum never terminates and is truncated at 200 steps
    let out = run(&[
        "--system",
        "Pendulum-v1",
        "--order",
        "2",
        "--horizon",
        "5",
        "--samples",
        "10",
        "--steps",
        "250",
        "--json",
        "-",
    ]);
    crate::common::assert_success(&out);
    let doc: Value = serde_json::from_slice(&out.stdout).expect("json");
    let steps = doc["trajectory"].as_array().expect("a list");
    assert_eq!(steps.len(), 200);
    let truncated: Vec<usize> = steps
        .iter()
        .enumerate()
        .filter(|(_, t)| t["truncated"] == Value::Bool(true))
        .map(|(i, _)| i)
        .collect();
    assert_eq!(truncated, [199]);
    assert!(steps.iter().all(|t| t["terminated"] == Value::Bool(false)));
}

#[test]
fn a_leading_tilde_is_the_home_folder() {
    use scorelife::command::output::expand_home;
    let Some(home) = std::env::var_os("HOME").filter(|h| !h.is_empty()) else {
        println!("skipped: no HOME");
        return;
    };
    let home = Path::new(&home);
    assert_eq!(expand_home(Path::new("~/figures")), home.join("figures"));
    assert_eq!(expand_home(Path::new("~")), home);
    assert_eq!(
        expand_home(Path::new("~x/figures")),
        Path::new("~x/figures")
    );
    assert_eq!(expand_home(Path::new("a/~/b")), Path::new("a/~/b"));
    // --export-dir=~/... (no shell expands it there) names the folder it looked for
    let missing = "~/scorelife-no-such-folder-21";
    let out = run(&[
        &format!("--export-dir={missing}"),
        "--script",
        "/dev/null",
        "--snapshot",
        "-",
    ]);
    assert_eq!(out.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains(
            &home
                .join("scorelife-no-such-folder-21")
                .display()
                .to_string()
        ),
        "{stderr}"
    );
    assert!(stderr.contains("no such folder"), "{stderr}");
}

#[test]
fn a_params_file_refuses_twice_given_keys_misplaced_nulls_and_wrong_types() {
    let dir = tempfile::tempdir().expect("temp dir");
    let cases = [
        (
            "twice.json",
            r#"{"params": {"gamma": 0.5, "gamma": 0.6}}"#,
            "params.gamma: given twice",
        ),
        (
            "null.json",
            r#"{"params": {"order": null}}"#,
            "params.order null: expected a value",
        ),
        (
            "string.json",
            r#"{"params": {"gamma": "0.5"}}"#,
            "params.gamma \"0.5\": expected a number",
        ),
        (
            "list.json",
            r#"{"params": {"q": [1, "x", 1, 1]}}"#,
            "params.q",
        ),
    ];
    for (name, text, want) in cases {
        let path = dir.path().join(name);
        std::fs::write(&path, text).expect("write");
        let out = run(&["--params", path.to_str().expect("utf-8"), "--json", "-"]);
        assert_eq!(out.status.code(), Some(2), "{name}");
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(stderr.trim_end().lines().count(), 1, "{name}: {stderr}");
        assert!(
            stderr.contains(name) && stderr.contains(want),
            "{name}: {stderr}"
        );
    }
    // null is "no state given", as --json writes it
    let path = dir.path().join("state.json");
    std::fs::write(
        &path,
        r#"{"params": {"state": null, "order": 3, "samples": 10}}"#,
    )
    .expect("write");
    crate::common::assert_success(&run(&[
        "--params",
        path.to_str().expect("utf-8"),
        "--json",
        "-",
    ]));
}

#[test]
fn a_pipe_with_no_writer_is_refused_at_once() {
    let dir = tempfile::tempdir().expect("temp dir");
    let fifo = dir.path().join("params.fifo");
    let name = std::ffi::CString::new(fifo.to_str().expect("utf-8")).expect("no NUL");
    // SAFETY: mkfifo reads the NUL-terminated path given.
    assert_eq!(unsafe { libc::mkfifo(name.as_ptr(), 0o600) }, 0, "mkfifo");
    // were the pipe opened for a writer to come, this would wait for ever: the guard kills
    // it, and the assertions below fail on what it printed
    let out = bin()
        .timeout(std::time::Duration::from_secs(20))
        .args(["--params", fifo.to_str().expect("utf-8"), "--json", "-"])
        .output()
        .expect("run");
    assert_eq!(out.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(stderr.trim_end().lines().count(), 1, "{stderr}");
    assert!(stderr.contains("no writer"), "{stderr}");
}

/// The file `--params` reads is never one an output writes: the run is refused before it
/// starts, naming both flags, and the file is left as it was.
#[test]
fn the_params_file_is_never_an_output() {
    let dir = tempfile::tempdir().expect("temp dir");
    let file = dir.path().join("run.json");
    let before = write_json(&file, &["--order", "2", "--samples", "5", "--horizon", "5"]);
    let path = file.to_str().expect("utf-8 path");
    let svg = dir.path().join("run.svg");
    for outputs in [
        vec!["--json", path],
        vec!["--export", path],
        vec!["--export", svg.to_str().expect("utf-8"), "--json", path],
    ] {
        let out = run(&[&["--params", path][..], &outputs].concat());
        assert_eq!(out.status.code(), Some(2), "{outputs:?}");
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(
            stderr.contains("is the file --params reads") && stderr.lines().count() == 1,
            "{outputs:?}: {stderr}"
        );
        assert_eq!(std::fs::read(&file).expect("kept"), before, "{outputs:?}");
    }
}
