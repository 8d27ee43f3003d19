//! What the test modules share: the program to run, the explorer on a virtual terminal,
//! files in a folder, the snapshot macro.

use assert_cmd::Command;
use ratatui::Terminal;
use ratatui::backend::TestBackend;
use ratatui::buffer::Buffer;
use resvg::usvg;
use scorelife::engine::params::{Params, Preset};
use scorelife::present::theme::Theme;
use scorelife::tui::colors::Colors;
use scorelife::tui::{Action, App, Options, buffer_text, view};
use std::path::Path;
use std::time::Duration;

// ---- the program

/// `scorelife-tui`, as users run it.
pub fn bin() -> Command {
    Command::cargo_bin("scorelife-tui").expect("binary")
}

/// The `--json -` document of a run with `args`, which must succeed.
pub fn json(args: &[&str]) -> serde_json::Value {
    let out = bin()
        .args(args)
        .args(["--json", "-"])
        .output()
        .expect("run");
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("json")
}

/// The stderr of a run with `args`, which must exit with status 2 and print nothing on
/// stdout.
pub fn stderr_of(args: &[&str]) -> String {
    let assert = bin().args(args).assert().code(2).stdout("");
    String::from_utf8(assert.get_output().stderr.clone()).expect("utf-8")
}

/// Fails the test with the program's stderr unless it exited 0.
pub fn assert_success(out: &std::process::Output) {
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// `scorelife-tui`, stopped (and the test failed) if it runs two minutes.
pub fn bin_with_timeout() -> Command {
    let mut cmd = bin();
    cmd.timeout(Duration::from_secs(120));
    cmd
}

/// Names in `dir`, sorted (temporary files would show up here).
pub fn names(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

// ---- the explorer

/// A worker that answers in order, true colour.
pub const OPTIONS: Options = Options {
    deterministic: true,
    colors: Colors::TrueColor,
};

/// Small, fast settings (order 7 = 129 nodes, 60 samples).
pub fn small(preset: Preset) -> Params {
    let mut params = preset.params();
    params.order = 7;
    params.replan = params.replan.min(7);
    params.samples = 60;
    params.horizon = params.horizon.min(60);
    params
}

/// The explorer on `params` in the default theme, its first work done.
pub fn app(params: Params) -> App {
    let mut app = App::new(params, Theme::builtin("default").unwrap(), OPTIONS);
    app.wait_idle();
    app
}

/// The app drawn on a virtual terminal of `width` × `height`.
pub fn buffer(app: &App, width: u16, height: u16) -> Buffer {
    let mut terminal = Terminal::new(TestBackend::new(width, height)).unwrap();
    terminal.draw(|frame| view::render(app, frame)).unwrap();
    terminal.backend().buffer().clone()
}

/// The app drawn on a virtual terminal of `width` × `height`, as text.
pub fn screen(app: &App, width: u16, height: u16) -> String {
    buffer_text(&buffer(app, width, height))
}

/// `actions` one after another, each one's command performed and its work done.
pub fn press(app: &mut App, actions: &[Action]) {
    for &action in actions {
        if let Some(command) = app.update(action) {
            scorelife::tui::terminal::perform(app, command);
        }
        app.wait_idle();
    }
}

// ---- SVG

/// The built-in light theme.
pub fn light() -> Theme {
    Theme::builtin("light").expect("light theme")
}

/// The fonts to render with: DejaVu Sans, where it is installed.
pub fn fontdb() -> usvg::fontdb::Database {
    let mut db = usvg::fontdb::Database::new();
    for file in ["DejaVuSans.ttf", "DejaVuSans-Bold.ttf"] {
        let path = Path::new("/usr/share/fonts/truetype/dejavu").join(file);
        if let Ok(data) = std::fs::read(path) {
            db.load_font_data(data);
        }
    }
    db.set_sans_serif_family("DejaVu Sans");
    db
}

/// Whether a tool a test drives (rsvg-convert, tmux) or a font it measures with is here. A
/// missing one is said on stderr, and fails the test where `SCORELIFE_REQUIRE_TOOLS` is
/// set (CI installs them all), so a check that did not run is never silent.
pub fn present(what: &str, here: bool) -> bool {
    if !here {
        assert!(
            std::env::var_os("SCORELIFE_REQUIRE_TOOLS").is_none(),
            "{what} is missing, and SCORELIFE_REQUIRE_TOOLS asks for every tool"
        );
        eprintln!("not checked: {what} is not on this machine");
    }
    here
}

/// Whether a program runs here (`--version` answers).
pub fn runs(program: &str) -> bool {
    std::process::Command::new(program)
        .arg("--version")
        .output()
        .is_ok_and(|out| out.status.success())
}

// ---- snapshots

/// `insta::assert_snapshot!`, with the snapshot files these tests had when each file was a
/// binary of its own: `tests/snapshots/<module>__<name>.snap`, `<module>` the file's module
/// (`tui`, `script`) and `<name>` the name given or else the test function's, as insta
/// derives it. (insta's own would be `it__<module>__<name>.snap` in `tests/it/snapshots/`:
/// it names a snapshot after the module path, now `it::<module>`, and looks for it beside
/// the source file.)
macro_rules! assert_snapshot {
    ($value:expr $(,)?) => {
        $crate::common::assert_snapshot!(
            {
                fn f() {}
                $crate::common::function_name(std::any::type_name_of_val(&f))
            },
            $value
        )
    };
    ($name:expr, $value:expr $(,)?) => {
        $crate::common::snapshot_settings().bind(|| {
            insta::assert_snapshot!(
                format!(
                    "{}__{}",
                    $crate::common::last_segment(module_path!()),
                    $name
                ),
                $value,
                stringify!($value)
            )
        })
    };
}
pub(crate) use assert_snapshot;

/// Snapshots in `tests/snapshots/`, named without the module path (the macro above puts
/// the file's module in the name).
pub fn snapshot_settings() -> insta::Settings {
    let mut settings = insta::Settings::clone_current();
    settings.set_snapshot_path(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/snapshots"));
    settings.set_prepend_module_to_snapshot(false);
    settings
}

/// The last segment of a path (`it::tui` gives `tui`).
pub fn last_segment(path: &str) -> &str {
    path.rsplit("::").next().unwrap_or(path)
}

/// The test function's name from the type name of a function defined in it
/// (`it::tui::start_screen::f`, or with `::{{closure}}`s), less a `test_` prefix: the name
/// insta gives a snapshot that is not named.
pub fn function_name(type_name: &'static str) -> &'static str {
    let mut name = type_name.strip_suffix("::f").unwrap_or(type_name);
    while let Some(outer) = name.strip_suffix("::{{closure}}") {
        name = outer;
    }
    let name = last_segment(name);
    name.strip_prefix("test_").unwrap_or(name)
}

/// `scorelife-tui` with each argument list, all of them started before any is waited for
/// (shards side by side, as a job array runs them); their outputs in the same order.
pub fn run_side_by_side(runs: &[Vec<std::ffi::OsString>]) -> Vec<std::process::Output> {
    let children: Vec<std::process::Child> = runs
        .iter()
        .map(|args| {
            std::process::Command::new(assert_cmd::cargo::cargo_bin("scorelife-tui"))
                .args(args)
                .stdin(std::process::Stdio::null())
                .stdout(std::process::Stdio::piped())
                .stderr(std::process::Stdio::piped())
                .spawn()
                .expect("started")
        })
        .collect();
    children
        .into_iter()
        .map(|child| child.wait_with_output().expect("finished"))
        .collect()
}
