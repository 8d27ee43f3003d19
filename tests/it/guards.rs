//! Resource guards and small robustness items: heavy work says so before it starts (on
//! stderr, and on the explorer's status line), SVG exports hold no more points than their
//! pixels show, theme and script errors point at the right place.

use crate::common::{OPTIONS, bin};
use scorelife::analysis::basin::Grid;
use scorelife::engine::params::Preset;
use scorelife::present::theme::{Color, Theme};
use scorelife::tui::app::BasinSetup;
use scorelife::tui::script;
use scorelife::tui::{Action, App};

#[test]
fn heavy_headless_work_says_so_before_it_starts() {
    // half a day of work: the note comes first, and the bad folder stops it before any
    let out = bin()
        .args(["--order", "24", "--horizon", "100000"])
        .args(["--json", "/proc/scorelife.json"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let stderr = String::from_utf8(out.stderr).unwrap();
    assert!(stderr.contains("cannot write in folder /proc"), "{stderr}");

    // the note itself, before days of work: the run is stopped once its first line is read
    // (whatever the machine's speed), and nothing is written
    let dir = tempfile::tempdir().unwrap();
    let mut child = std::process::Command::new(assert_cmd::cargo::cargo_bin("scorelife-tui"))
        .args([
            "--preset",
            "exact-paper",
            "--order",
            "22",
            "--horizon",
            "100000",
        ])
        .arg("--json")
        .arg(dir.path().join("out.json"))
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let mut first = String::new();
    let stderr = child.stderr.take().unwrap();
    std::io::BufRead::read_line(&mut std::io::BufReader::new(stderr), &mut first).unwrap();
    child.kill().unwrap();
    assert!(!child.wait().unwrap().success());
    assert!(
        first.starts_with("note: this run needs about ")
            && first.contains(" on 2 threads (4.2e11 rollout steps, "),
        "{first}"
    );
    assert!(std::fs::read_dir(dir.path()).unwrap().next().is_none());

    // light work is quiet
    let out = bin()
        .args(["--order", "3", "--samples", "10", "--json", "-"])
        .output()
        .unwrap();
    assert!(out.status.success());
    assert_eq!(String::from_utf8(out.stderr).unwrap(), "");
}

#[test]
fn heavy_explorer_work_is_named_on_the_status_line() {
    let mut params = Preset::ExactPaper.params();
    params.order = 19;
    params.horizon = 100_000;
    let mut app = App::new(params, Theme::builtin("default").unwrap(), OPTIONS);
    app.update(Action::OrderUp);
    let status = &app.status().text;
    assert!(
        status.starts_with("order 20")
            && status.contains(": this curve needs about ")
            && status.contains("(1.0e11 rollout steps, "),
        "{status}"
    );
    // the app is dropped here: the curve stops, nothing waits for it
}

#[test]
fn an_exported_order_16_curve_is_thinned_to_its_pixels() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("f.svg");
    bin()
        .args([
            "--preset",
            "exact-paper",
            "--order",
            "16",
            "--horizon",
            "20",
        ])
        .args(["--width", "800", "--height", "600", "--export"])
        .arg(&path)
        .assert()
        .success();
    let svg = std::fs::read_to_string(&path).unwrap();
    // 65537 nodes; the plot is under 800 pixels wide: at most 4 points a column
    let longest = svg
        .split("<polyline")
        .skip(1)
        .map(|line| {
            let points = line.split("points=\"").nth(1).unwrap_or_default();
            points
                .split('"')
                .next()
                .unwrap_or_default()
                .split(' ')
                .count()
        })
        .max()
        .unwrap_or(0);
    assert!(
        (800..=4 * 800).contains(&longest),
        "longest line has {longest} points"
    );
    assert!(svg.len() < 2_000_000, "{} bytes", svg.len());
}

#[test]
fn a_colour_is_six_hex_digits() {
    assert!(Color::parse("#ffffff").is_ok());
    for bad in ["#+fffff", "#-fffff", "#fffff", "#fffffff", "# fffff"] {
        assert!(Color::parse(bad).is_err(), "{bad}");
    }
}

#[test]
fn a_missing_theme_key_is_named_without_a_wrong_line() {
    let full = std::fs::read_to_string("themes/default.toml").unwrap();
    let text: String = full
        .lines()
        .filter(|line| !line.starts_with("cursor ="))
        .map(|line| format!("{line}\n"))
        .collect();
    let error = Theme::parse("t.toml", &text).unwrap_err().to_string();
    assert!(error.contains("missing field `cursor`"), "{error}");
    assert!(!error.contains("line 1"), "{error}");
}

#[test]
fn a_script_may_start_with_a_byte_order_mark() {
    let parsed = script::parse("s.keys", "\u{feff}space\nwait\n").unwrap();
    assert_eq!(parsed.commands.len(), 2);
}

#[test]
fn a_long_bad_script_line_is_cut_in_the_error() {
    let line = "x".repeat(10_000_000);
    let error = script::parse("s.keys", &line).unwrap_err().to_string();
    assert!(error.len() < 400, "{} bytes", error.len());
    assert!(error.contains("line 1") && error.contains('…'), "{error}");
}

#[test]
fn work_whose_memory_is_not_there_is_refused_before_it_starts() {
    // the abort: 125 GB asked for at once ("memory allocation failed", exit 134);
    // a limit on the address space makes the test hold on a machine of any size
    let dir = tempfile::tempdir().unwrap();
    let limited = |args: &[&str]| {
        let mut command = std::process::Command::new(assert_cmd::cargo::cargo_bin("scorelife-tui"));
        command.current_dir(dir.path()).args(args);
        // SAFETY: setrlimit is async-signal-safe, and only the child's limit changes.
        unsafe {
            std::os::unix::process::CommandExt::pre_exec(&mut command, || {
                let eight_gb = libc::rlimit {
                    rlim_cur: 8 << 30,
                    rlim_max: 8 << 30,
                };
                libc::setrlimit(libc::RLIMIT_AS, &eight_gb);
                Ok(())
            });
        }
        command.output().unwrap()
    };
    let huge = ["--samples", "10000000", "--horizon", "100000"];
    for args in [
        &["--figure", "quadratic", "--export", "o.svg"][..],
        &["--figure", "poly", "--export", "o.svg"],
        &["--steps", "500", "--export", "o.svg"],
        &["--json", "o.json"],
    ] {
        let all: Vec<&str> = huge.iter().chain(args).copied().collect();
        let out = limited(&all);
        let stderr = String::from_utf8(out.stderr).unwrap();
        assert_eq!(out.status.code(), Some(2), "{all:?}: {stderr}");
        assert!(
            stderr.starts_with(
                "error: --samples 10000000 --horizon 100000: the work needs about "
            ) && (stderr.contains(" 126.0 GB of memory and ") || stderr.contains(" 251.9 GB of memory and ")) && stderr.ends_with(" GB are available; expected fewer samples, a lower order or a shorter horizon\n"),
            "{all:?}: {stderr}"
        );
    }
    // a script and the explorer are refused before the replay or the terminal
    std::fs::write(dir.path().join("s.keys"), "space\n").unwrap();
    let all: Vec<&str> = huge
        .iter()
        .copied()
        .chain(["--script", "s.keys", "--snapshot", "o.txt"])
        .collect();
    let out = limited(&all);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        String::from_utf8(out.stderr)
            .unwrap()
            .contains("the work needs about 126.0 GB")
    );
    let out = limited(&huge);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        String::from_utf8(out.stderr)
            .unwrap()
            .contains("the work needs about 126.0 GB")
    );
    let mut names: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    names.sort();
    assert_eq!(names, ["s.keys"]);
}

#[test]
fn the_explorer_refuses_a_curve_whose_memory_is_not_there() {
    let mut app = App::new(
        Preset::ApproxPaper.params(),
        Theme::builtin("default").unwrap(),
        OPTIONS,
    );
    app.wait_idle();
    let before = app.latest().curve.as_ref().map(|(_, p)| p.samples);
    // 2^40 samples of 100,000 digits: the status line says so and no curve is asked for
    let mut params = app.params().clone();
    params.samples = 1 << 40;
    params.horizon = 100_000;
    let mut app = App::new(params, Theme::builtin("default").unwrap(), OPTIONS);
    assert!(app.status().is_error, "{:?}", app.status());
    assert!(
        app.status().text.contains("the work needs about"),
        "{}",
        app.status().text
    );
    assert!(!app.busy(), "nothing was started");
    app.wait_idle();
    assert!(app.latest().curve.is_none());
    assert!(before.is_some());
}

#[test]
fn the_explorer_names_heavy_steps_and_basin_maps_not_only_the_curve() {
    // the issue's --steps 500 --samples 1000000 --horizon 1000: 2.5 s a decision, no note
    let mut params = Preset::ApproxPaper.params();
    params.samples = 1_000_000;
    params.horizon = 1000;
    let mut app = App::new(params, Theme::builtin("default").unwrap(), OPTIONS);
    app.pre_step(500);
    let status = &app.status().text;
    assert!(
        status.starts_with("--steps 500: taking the first steps, which need about ")
            && status.contains(" rollout steps, "),
        "{status}"
    );
    drop(app);

    // b on a 200 × 200 grid: half an hour of episodes
    let mut app = App::new(
        Preset::ApproxPaper.params(),
        Theme::builtin("default").unwrap(),
        OPTIONS,
    );
    let mut grid = Grid::default();
    grid.x.cells = 200;
    grid.y.cells = 200;
    app.set_basin_setup(BasinSetup { grid, steps: 500 });
    app.update(Action::Basin);
    let status = &app.status().text;
    assert!(
        status.starts_with("needs about ")
            && status.contains(" · 200 × 200 initial states, both controllers, 500 steps at most"),
        "{status}"
    );
}

#[test]
fn the_explorer_refuses_a_figure_whose_memory_is_not_there() {
    // F's first figure with the parameters here (yours, the default): 2^40 samples of
    // 100,000 digits
    let mut params = Preset::ApproxPaper.params();
    params.samples = 1 << 40;
    params.horizon = 100_000;
    let mut app = App::new(params, Theme::builtin("default").unwrap(), OPTIONS);
    app.update(Action::NextFigure);
    let status = app.status();
    assert!(status.is_error, "{status:?}");
    assert!(
        status.text.contains("the work needs about"),
        "{}",
        status.text
    );
    assert!(!app.busy(), "nothing was started");
}
