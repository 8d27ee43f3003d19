//! `--script FILE --snapshot FILE|- --size WxH` as users meet it: the real binary replays
//! each tests/scripts/*.keys and its final screen is an insta snapshot. A script's
//! `# args:` comment holds its flags (the replay itself ignores comments). Every run happens
//! in a fresh temporary folder, so `e` never writes into the repository.

use crate::common::{assert_snapshot, bin_with_timeout as bin};
use std::path::{Path, PathBuf};

fn script_path(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/scripts")
        .join(format!("{name}.keys"))
}

/// The flags of a script, from its `# args:` line.
fn script_args(name: &str) -> Vec<String> {
    let text = std::fs::read_to_string(script_path(name)).expect("script");
    text.lines()
        .find_map(|line| line.strip_prefix("# args:"))
        .map(|args| args.split_whitespace().map(String::from).collect())
        .unwrap_or_default()
}

/// Replays a script in `dir` (the current folder of the run) with extra environment;
/// returns the screen written to stdout.
fn replay_in(dir: &Path, name: &str, env: &[(&str, &str)]) -> String {
    let mut cmd = bin();
    cmd.current_dir(dir)
        .args(script_args(name))
        .arg("--script")
        .arg(script_path(name))
        .args(["--snapshot", "-"]);
    for (key, value) in env {
        cmd.env(key, value);
    }
    let out = cmd.output().expect("run");
    assert!(
        out.status.success(),
        "{name}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(out.stderr.is_empty(), "{name}: stderr not empty");
    String::from_utf8(out.stdout).expect("utf-8 screen")
}

fn replay(name: &str) -> String {
    let dir = tempfile::tempdir().expect("temp dir");
    replay_in(dir.path(), name, &[])
}

/// Runs that must fail: exit 2, one `error: ` line naming the problem, nothing on stdout.
fn fails(args: &[&str]) -> String {
    let dir = tempfile::tempdir().expect("temp dir");
    let out = bin()
        .current_dir(dir.path())
        .args(args)
        .output()
        .expect("run");
    assert_eq!(out.status.code(), Some(2), "status of {args:?}");
    assert!(out.stdout.is_empty(), "stdout of {args:?}");
    let stderr = String::from_utf8_lossy(&out.stderr).to_string();
    assert_eq!(stderr.lines().count(), 1, "one line: {stderr:?}");
    assert!(stderr.starts_with("error: "), "{stderr:?}");
    assert!(!stderr.contains("panicked"), "{stderr}");
    stderr
}

fn rows(screen: &str) -> Vec<&str> {
    screen.lines().collect()
}

macro_rules! scripted {
    ($($name:ident),* $(,)?) => {$(
        #[test]
        fn $name() {
            assert_snapshot!(stringify!($name), replay(stringify!($name)));
        }
    )*};
}

scripted!(
    start,
    approx_steps,
    exact_steps,
    exact_preset,
    gamma,
    degree,
    order,
    zoom,
    help,
    help_esc,
    panel,
    resize,
    tiny,
    grow,
    no_wait,
    quit,
    spectrum,
    selfsim,
    figure,
    figure_back,
    figure_paper,
    basin_partial,
    basin,
    actions3,
    actions4,
    mouse,
);

#[test]
fn screens_have_the_terminal_size() {
    let start = replay("start");
    assert_eq!(rows(&start).len(), 40);
    assert!(rows(&start).iter().all(|r| r.chars().count() <= 120));
    let resized = replay("resize");
    assert_eq!(rows(&resized).len(), 24);
    assert!(rows(&resized).iter().all(|r| r.chars().count() <= 80));
    let grown = replay("grow");
    assert_eq!(rows(&grown).len(), 30);
}

#[test]
fn keys_after_quit_are_not_replayed() {
    let screen = replay("quit");
    assert!(screen.contains("step 1/500"), "{screen}");
}

#[test]
fn export_key_writes_a_valid_svg_in_the_current_folder() {
    let dir = tempfile::tempdir().expect("temp dir");
    let screen = replay_in(dir.path(), "export", &[]);
    assert_snapshot!("export", screen);
    assert!(
        screen.contains("exported ./scorelife-step1.svg"),
        "{screen}"
    );
    let names: Vec<String> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(names, ["scorelife-step1.svg"]);
    let svg = std::fs::read_to_string(dir.path().join("scorelife-step1.svg")).unwrap();
    let doc = roxmltree::Document::parse(&svg).expect("valid XML");
    assert_eq!(doc.root_element().tag_name().name(), "svg");
    assert!(
        doc.descendants().any(|n| n.has_tag_name("polyline")),
        "the figure draws lines"
    );
    // a second export never overwrites the first
    let again = replay_in(dir.path(), "export", &[]);
    assert!(
        again.contains("exported ./scorelife-step1-2.svg"),
        "{again}"
    );
    assert!(dir.path().join("scorelife-step1.svg").is_file());
}

#[test]
fn same_script_same_screen_on_one_and_four_threads() {
    let dir = tempfile::tempdir().expect("temp dir");
    for name in ["exact_steps", "zoom"] {
        let one = replay_in(dir.path(), name, &[("RAYON_NUM_THREADS", "1")]);
        let four = replay_in(dir.path(), name, &[("RAYON_NUM_THREADS", "4")]);
        assert_eq!(one, four, "{name}");
        assert_eq!(one, replay(name), "{name}: again, default threads");
    }
}

#[test]
fn steps_flag_pre_steps_the_replay_as_the_keys_would() {
    // --steps 3 and one space: the screen approx_steps reaches with four spaces
    let dir = tempfile::tempdir().expect("temp dir");
    let keys = dir.path().join("one.keys");
    std::fs::write(&keys, "space\n").unwrap();
    let out = bin()
        .current_dir(dir.path())
        .args(script_args("approx_steps"))
        .args(["--steps", "3", "--script"])
        .arg(&keys)
        .args(["--snapshot", "-"])
        .output()
        .expect("run");
    crate::common::assert_success(&out);
    let screen = String::from_utf8(out.stdout).unwrap();
    assert!(screen.contains("step 4/500"), "{screen}");
    assert_eq!(screen, replay("approx_steps"));
}

#[test]
fn snapshot_to_a_file_is_the_same_text() {
    let dir = tempfile::tempdir().expect("temp dir");
    let file = dir.path().join("screen.txt");
    let out = bin()
        .current_dir(dir.path())
        .args(script_args("approx_steps"))
        .arg("--script")
        .arg(script_path("approx_steps"))
        .arg("--snapshot")
        .arg(&file)
        .output()
        .expect("run");
    crate::common::assert_success(&out);
    assert!(out.stdout.is_empty());
    assert_eq!(
        std::fs::read_to_string(&file).unwrap(),
        replay("approx_steps")
    );
    // only the snapshot: no temporary file left beside it
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
}

#[test]
fn a_bad_line_is_named_by_number_and_text() {
    let dir = tempfile::tempdir().expect("temp dir");
    let script = dir.path().join("demo.keys");
    std::fs::write(&script, "# demo\nspace\n\nwiat\nq\n").unwrap();
    let error = fails(&["--script", script.to_str().unwrap(), "--snapshot", "-"]);
    assert!(
        error.contains("demo.keys: line 4: \"wiat\": expected a key (space, enter"),
        "{error}"
    );
    assert!(
        error.contains("wait, wait N, resize WxH, click COL ROW, or wheel up|down COL ROW"),
        "{error}"
    );
    std::fs::write(&script, "space\nresize 10x5\n").unwrap();
    let error = fails(&["--script", script.to_str().unwrap(), "--snapshot", "-"]);
    assert!(
        error.contains("line 2: \"resize 10x5\": expected WxH with W in 20..=1000"),
        "{error}"
    );
}

#[test]
fn a_bad_size_is_refused() {
    let script = script_path("start");
    let script = script.to_str().unwrap();
    for size in ["5x5", "120", "1001x40", "120x501", "wide"] {
        let error = fails(&["--script", script, "--snapshot", "-", "--size", size]);
        assert!(
            error.starts_with(&format!("error: --size {size}: expected WxH")),
            "{error}"
        );
    }
}

#[test]
fn missing_or_unusable_paths_fail_before_replaying() {
    let error = fails(&["--script", "no-such.keys", "--snapshot", "-"]);
    assert_eq!(error.trim(), "error: --script no-such.keys: no such file");
    let script = script_path("export");
    let script = script.to_str().unwrap();
    let error = fails(&["--script", script]);
    assert!(error.contains("expected --snapshot"), "{error}");
    let error = fails(&["--script", script, "--snapshot", "missing/screen.txt"]);
    assert!(
        error.contains("--snapshot missing/screen.txt: folder missing does not exist"),
        "{error}"
    );
    let error = fails(&["--script", script, "--snapshot", "."]);
    assert!(error.contains("is a directory"), "{error}");
    let error = fails(&["--script", ".", "--snapshot", "-"]);
    assert!(error.contains("--script .: is a directory"), "{error}");
    let error = fails(&["--snapshot", "-"]);
    assert!(
        error.contains("--snapshot: expected --script FILE"),
        "{error}"
    );
    let error = fails(&["--script", script, "--snapshot", "-", "--json", "-"]);
    assert!(error.contains("cannot be combined with --json"), "{error}");
}

#[test]
fn export_dir_is_an_existing_folder_checked_first() {
    let dir = tempfile::tempdir().expect("temp dir");
    let file = dir.path().join("a-file");
    std::fs::write(&file, "").unwrap();
    let missing = dir.path().join("missing");
    let keys = script_path("export");
    let keys = keys.to_str().unwrap();
    let cases: Vec<(Vec<&str>, String)> = vec![
        // the explorer: refused before the terminal is touched
        (
            vec!["--export-dir", missing.to_str().unwrap()],
            format!(
                "error: --export-dir {}: no such folder, expected an existing folder to write in",
                missing.display()
            ),
        ),
        (
            vec![
                "--export-dir",
                file.to_str().unwrap(),
                "--script",
                keys,
                "--snapshot",
                "-",
            ],
            format!(
                "error: --export-dir {}: is not a folder, expected an existing folder to write in",
                file.display()
            ),
        ),
        // where no e is pressed it is refused rather than dropped
        (
            vec!["--export-dir", ".", "--json", "-"],
            "error: --export-dir .: cannot be combined with --json".to_string(),
        ),
        (
            vec!["--export-dir", ".", "--export", "view.svg"],
            "error: --export-dir .: cannot be combined with --export".to_string(),
        ),
    ];
    for (args, expected) in cases {
        let stderr = fails(&args);
        assert!(stderr.starts_with(&expected), "{args:?}: {stderr}");
    }
}

#[test]
fn e_in_a_script_writes_into_the_export_dir() {
    let run = tempfile::tempdir().expect("temp dir");
    let out = tempfile::tempdir().expect("temp dir");
    let screen = {
        let mut cmd = bin();
        cmd.current_dir(run.path())
            .args(script_args("export"))
            .arg("--export-dir")
            .arg(out.path())
            .arg("--script")
            .arg(script_path("export"))
            .args(["--snapshot", "-"]);
        let output = cmd.output().expect("run");
        assert!(
            output.status.success(),
            "{}",
            String::from_utf8_lossy(&output.stderr)
        );
        String::from_utf8(output.stdout).unwrap()
    };
    let written = out.path().join("scorelife-step1.svg");
    assert!(
        screen.contains(&format!("exported {}", written.display())),
        "{screen}"
    );
    assert!(written.is_file());
    // nothing in the folder the run started in
    assert_eq!(std::fs::read_dir(run.path()).unwrap().count(), 0);
}

#[test]
fn a_script_s_export_never_lands_where_its_snapshot_goes() {
    // `e` would take scorelife-step1.svg, the snapshot's name: it moves on to -2, and both
    // files are there at the end (the issue: the export silently overwritten)
    let dir = tempfile::tempdir().expect("temp dir");
    let out = bin()
        .current_dir(dir.path())
        .args(script_args("export"))
        .arg("--script")
        .arg(script_path("export"))
        .arg("--snapshot")
        .arg(dir.path().join("scorelife-step1.svg"))
        .arg("--export-dir")
        .arg(dir.path())
        .output()
        .expect("run");
    crate::common::assert_success(&out);
    let mut names: Vec<String> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(names, ["scorelife-step1-2.svg", "scorelife-step1.svg"]);
    // the export is the figure (lines), the snapshot the screen's picture
    let export = std::fs::read_to_string(dir.path().join("scorelife-step1-2.svg")).unwrap();
    assert!(export.contains("<polyline"), "the export is the figure");
    let snapshot = std::fs::read_to_string(dir.path().join("scorelife-step1.svg")).unwrap();
    assert!(
        snapshot.contains("scorelife-step1-2.svg"),
        "the snapshot's status line names the export"
    );
}
