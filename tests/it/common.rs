//! What the test modules share.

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
