//! The command line's errors: one line on stderr naming the flag, the value and what is
//! allowed, exit status 2; the engine's errors with the flag put in front; clap's own
//! words (its tip and usage) for unknown flags and missing values.

use crate::common::{bin, stderr_of};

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
