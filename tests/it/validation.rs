//! Every flag is checked in every mode, before any work, and every requested output is
//! written or the run fails with one line and exit 2, leaving no file.

use crate::common::{bin, names};
use std::fs;
use std::path::Path;

/// Runs in `dir`; expects exit 2 with one line on stderr containing `message`.
fn fails(dir: &Path, args: &[&str], message: &str) {
    let out = bin().current_dir(dir).args(args).output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
    assert_eq!(stderr.lines().count(), 1, "{args:?}: {stderr}");
    assert!(stderr.contains(message), "{args:?}: {stderr}");
    assert!(out.stdout.is_empty(), "{args:?}");
}

#[test]
fn a_bad_theme_fails_in_every_mode() {
    let dir = tempfile::tempdir().unwrap();
    fs::write(dir.path().join("s.keys"), "space\n").unwrap();
    let theme = "--theme=/nonexistent.toml";
    let expected = "--theme /nonexistent.toml: expected one of";
    fails(dir.path(), &[theme, "--json", "j.json"], expected);
    fails(dir.path(), &[theme, "--json", "-"], expected);
    fails(dir.path(), &[theme, "--export", "f.svg"], expected);
    let figure = [theme, "--figure", "origin", "--export", "f.svg"];
    fails(dir.path(), &figure, expected);
    let script = [theme, "--script", "s.keys", "--snapshot", "o.txt"];
    fails(dir.path(), &script, expected);
    fs::write(dir.path().join("bad.toml"), "name = \n").unwrap();
    fails(
        dir.path(),
        &["--theme", "bad.toml", "--json", "j.json"],
        "bad.toml",
    );
    assert_eq!(names(dir.path()), ["bad.toml", "s.keys"]);
}

#[test]
fn json_beside_a_figure_is_refused_not_dropped() {
    let dir = tempfile::tempdir().unwrap();
    let args = [
        "--figure", "origin", "--export", "f.svg", "--json", "j.json",
    ];
    fails(
        dir.path(),
        &args,
        "--json j.json: cannot be combined with --figure",
    );
    assert!(names(dir.path()).is_empty());
}

#[test]
fn export_and_json_are_both_written() {
    let dir = tempfile::tempdir().unwrap();
    let args = [
        "--order",
        "3",
        "--samples",
        "10",
        "--export",
        "f.svg",
        "--json",
        "j.json",
    ];
    bin().current_dir(dir.path()).args(args).assert().success();
    assert_eq!(names(dir.path()), ["f.svg", "j.json"]);
}

#[test]
fn no_output_overwrites_an_input_or_another_output() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    fs::write(d.join("s.keys"), "space\n").unwrap();
    fs::write(d.join("t.toml"), fs::read("themes/light.toml").unwrap()).unwrap();
    std::os::unix::fs::symlink("s.keys", d.join("link.keys")).unwrap();
    fs::hard_link(d.join("s.keys"), d.join("hard.keys")).unwrap();
    fs::create_dir(d.join("sub")).unwrap();
    let script = ["--script", "s.keys", "--snapshot"];
    let reads = "is the file --script reads";
    fails(d, &[&script[..], &["s.keys"]].concat(), reads);
    fails(d, &[&script[..], &["./sub/../s.keys"]].concat(), reads);
    fails(d, &[&script[..], &["link.keys"]].concat(), reads);
    fails(d, &[&script[..], &["hard.keys"]].concat(), reads);
    let themed = ["--theme", "t.toml", "--json", "t.toml"];
    fails(d, &themed, "--json t.toml: is the file --theme reads");
    let both = ["--export", "a.svg", "--json", "./a.svg"];
    fails(d, &both, "is the file --json writes");
    assert_eq!(fs::read_to_string(d.join("s.keys")).unwrap(), "space\n");
    assert_eq!(
        names(d),
        ["hard.keys", "link.keys", "s.keys", "sub", "t.toml"]
    );
}

#[test]
fn an_unwritable_json_folder_fails_before_the_computation() {
    // /proc takes no new files, even from root; order 22 would take minutes to compute
    let heavy = ["--order", "22"];
    let message = "--json /proc/scorelife.json: cannot write in folder /proc";
    fails(
        Path::new("."),
        &[&heavy[..], &["--json", "/proc/scorelife.json"]].concat(),
        message,
    );
    let dir = tempfile::tempdir().unwrap();
    let export = dir.path().join("f.svg");
    let export = export.to_str().unwrap();
    fails(
        Path::new("."),
        &[
            &heavy[..],
            &["--export", export, "--json", "/proc/scorelife.json"],
        ]
        .concat(),
        message,
    );
    assert!(names(dir.path()).is_empty());
}

/// In JSON, that is: a figure draws what is finite and names what it cannot show.
#[test]
fn overflowing_values_are_an_error_naming_the_parameter() {
    let dir = tempfile::tempdir().unwrap();
    let small = ["--order", "3", "--samples", "10", "--cost", "quadratic"];
    fails(
        dir.path(),
        &[&small[..], &["--state", "1e200,0,0,0", "--json", "j.json"]].concat(),
        "--state 1e200,0,0,0: the Score-life values overflow",
    );
    fails(
        dir.path(),
        &[&small[..], &["--q", "1e308,1,1,1", "--json", "-"]].concat(),
        "--q 1e308,1,1,1: the Score-life values overflow",
    );
    fails(
        dir.path(),
        &[
            &small[..],
            &[
                "--state",
                "0,0,0,1e160",
                "--export",
                "f.svg",
                "--json",
                "j.json",
            ],
        ]
        .concat(),
        "--state 0,0,0,1e160",
    );
    assert!(names(dir.path()).is_empty());
}

/// Values too large for a fit of degree 4 and more (whose minimum needs the eigenvalues of
/// a companion matrix) end at once with a line naming the parameter at fault, in every mode
/// (they used to spin in the eigenvalue iteration for good).
#[test]
fn values_too_large_to_fit_end_at_once_naming_the_parameter() {
    let dir = tempfile::tempdir().unwrap();
    let small = ["--order", "3", "--samples", "30", "--cost", "quadratic"];
    for (args, message) in [
        (
            vec![
                "--state",
                "1e200,0,0,0",
                "--degree",
                "4",
                "--json",
                "j.json",
            ],
            "--state 1e200,0,0,0: the Score-life values are too large to fit a degree-4 polynomial",
        ),
        (
            vec!["--state", "1e154,0,0,0", "--degree", "12", "--json", "-"],
            "--state 1e154,0,0,0: the Score-life values are too large to fit a degree-12",
        ),
        (
            vec![
                "--q",
                "1e308,1e308,1e308,1e308",
                "--degree",
                "4",
                "--json",
                "j.json",
            ],
            "--q 1e308,1e308,1e308,1e308: the Score-life values are too large to fit",
        ),
        (
            vec![
                "--state",
                "1e200,0,0,0",
                "--degree",
                "5",
                "--steps",
                "2",
                "--export",
                "f.svg",
            ],
            "--state 1e200,0,0,0: the Score-life values are too large to fit a degree-5",
        ),
        (
            vec![
                "--figure",
                "poly",
                "--state",
                "1e200,0,0,0",
                "--export",
                "f.svg",
            ],
            "the minimum of the degree-5 fit cannot be found",
        ),
    ] {
        fails(dir.path(), &[&small[..], &args].concat(), message);
    }
    assert!(names(dir.path()).is_empty());
}

/// A basin axis whose span overflows (its grid values would not be finite) is refused at
/// once, in every mode (it used to panic drawing the map, and write nulls as JSON).
#[test]
fn a_basin_axis_whose_span_overflows_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let axis = [
        "--figure",
        "basin",
        "--basin-x",
        "theta:-1e308:1e308",
        "--cells",
        "2x2",
    ];
    let message = "--basin-x theta:-1e308:1e308: expected VAR:LO:HI";
    fails(
        dir.path(),
        &[&axis[..], &["--steps", "2", "--export", "o.svg"]].concat(),
        message,
    );
    fails(
        dir.path(),
        &[&axis[..], &["--steps", "2", "--json", "-"]].concat(),
        message,
    );
    assert!(names(dir.path()).is_empty());
}

/// Standard output takes one document: a second output on `-` is refused before any work
/// (it used to write both documents one after the other).
#[test]
fn two_outputs_on_stdout_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    fails(
        dir.path(),
        &["--order", "3", "--export", "-", "--json", "-"],
        "--export -: expected a file, stdout (-) is --json's already",
    );
    assert!(names(dir.path()).is_empty());
}
