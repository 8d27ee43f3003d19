//! The layers of `src/` only look down. The order is the list in `src/lib.rs`'s doc (bottom
//! up, one `//! - [`name`]` line per layer); every `crate::` path in the code of `src/` (and
//! every `super::` chain that climbs to the crate's root) must name its own layer or one
//! listed before it. Comments, strings and character literals are not code: a doc link or a
//! message may name any module. `super::` chains are counted from the file's module (an
//! inline `mod` inside a file is not followed).
//!
//! The engine is its own crate: Cargo already keeps it from naming anything above it.

use std::fs;
use std::path::{Path, PathBuf};

/// A path that names a layer above its file's.
#[derive(Debug, Clone, PartialEq, Eq)]
struct Upward {
    /// The file, from the repository's root (`src/present/svg.rs`).
    file: String,
    /// From 1.
    line: usize,
    /// As written, from `crate` or the first `super` (`crate::tui::keymap`).
    path: String,
    from: String,
    to: String,
}

impl std::fmt::Display for Upward {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        write!(
            f,
            "{}:{}: `{}` looks up: {} is below {} (the layers bottom up are src/lib.rs's list)",
            self.file, self.line, self.path, self.from, self.to
        )
    }
}

/// The layers bottom up, from `src/lib.rs`'s doc: its `//! - [`name`]` lines, in order.
fn layer_order(lib_rs: &str) -> Vec<String> {
    lib_rs
        .lines()
        .filter_map(|line| line.trim_start().strip_prefix("//! - [`"))
        .filter_map(|rest| rest.split_once("`]").map(|(name, _)| name.to_string()))
        .collect()
}

/// The modules `src/lib.rs` declares (`pub mod x;`) or re-exports as one (`pub use y as x;`).
fn lib_modules(lib_rs: &str) -> Vec<String> {
    lib_rs
        .lines()
        .filter_map(|line| {
            let line = line.trim();
            if let Some(name) = line.strip_prefix("pub mod ") {
                return Some(name.trim_end_matches(';').trim().to_string());
            }
            let rest = line.strip_prefix("pub use ")?;
            let (_, name) = rest.split_once(" as ")?;
            Some(name.trim_end_matches(';').trim().to_string())
        })
        .collect()
}

pub(crate) fn is_ident(c: char) -> bool {
    c.is_alphanumeric() || c == '_'
}

/// `text` with comments, string literals and character literals blanked out (newlines kept,
/// so lines and columns stay where they were).
pub(crate) fn code_only(text: &str) -> String {
    let chars: Vec<char> = text.chars().collect();
    let mut out = String::with_capacity(text.len());
    let blank = |c: char| if c == '\n' { '\n' } else { ' ' };
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        let next = chars.get(i + 1).copied();
        let after_ident = i > 0 && is_ident(chars[i - 1]);
        if c == '/' && next == Some('/') {
            while i < chars.len() && chars[i] != '\n' {
                out.push(' ');
                i += 1;
            }
        } else if c == '/' && next == Some('*') {
            let mut depth = 0;
            while i < chars.len() {
                if chars[i] == '/' && chars.get(i + 1) == Some(&'*') {
                    depth += 1;
                    out.push_str("  ");
                    i += 2;
                } else if chars[i] == '*' && chars.get(i + 1) == Some(&'/') {
                    depth -= 1;
                    out.push_str("  ");
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    out.push(blank(chars[i]));
                    i += 1;
                }
            }
        } else if (c == 'r' || (c == 'b' && next == Some('r'))) && !after_ident && {
            // a raw string: r"..", r#".."#, br".."
            let start = if c == 'b' { i + 2 } else { i + 1 };
            let hashes = chars[start..].iter().take_while(|&&h| h == '#').count();
            chars.get(start + hashes) == Some(&'"')
        } {
            let start = if c == 'b' { i + 2 } else { i + 1 };
            let hashes = chars[start..].iter().take_while(|&&h| h == '#').count();
            let body = start + hashes + 1;
            let mut end = body;
            while end < chars.len()
                && !(chars[end] == '"'
                    && chars[end + 1..]
                        .iter()
                        .take(hashes)
                        .filter(|&&h| h == '#')
                        .count()
                        == hashes)
            {
                end += 1;
            }
            let end = (end + 1 + hashes).min(chars.len());
            out.extend(chars[i..end].iter().map(|&c| blank(c)));
            i = end;
        } else if c == '"' {
            out.push(' ');
            i += 1;
            while i < chars.len() && chars[i] != '"' {
                if chars[i] == '\\' {
                    out.push(' ');
                    i += 1;
                }
                if i < chars.len() {
                    out.push(blank(chars[i]));
                    i += 1;
                }
            }
            out.push(' ');
            i += 1;
        } else if c == '\'' && next == Some('\\') {
            // an escaped character: '\n', '\'', '\u{1F600}'
            let mut end = i + 3;
            while end < chars.len() && chars[end] != '\'' {
                end += 1;
            }
            out.extend(
                chars[i..=end.min(chars.len() - 1)]
                    .iter()
                    .map(|&c| blank(c)),
            );
            i = end + 1;
        } else if c == '\'' && chars.get(i + 2) == Some(&'\'') {
            out.push_str("   ");
            i += 3;
        } else {
            // code, a lifetime's quote included
            out.push(c);
            i += 1;
        }
    }
    out
}

/// The identifier starting at `i` (after blanks), and where it ends.
fn ident_at(chars: &[char], i: usize) -> Option<(String, usize)> {
    let start = skip_blanks(chars, i);
    let end = start + chars[start..].iter().take_while(|&&c| is_ident(c)).count();
    (end > start).then(|| (chars[start..end].iter().collect(), end))
}

fn skip_blanks(chars: &[char], mut i: usize) -> usize {
    while i < chars.len() && chars[i].is_whitespace() {
        i += 1;
    }
    i
}

/// Past `::` (blanks allowed around it) at `i`, if it is there.
fn past_colons(chars: &[char], i: usize) -> Option<usize> {
    let i = skip_blanks(chars, i);
    (chars.get(i) == Some(&':') && chars.get(i + 1) == Some(&':'))
        .then(|| skip_blanks(chars, i + 2))
}

/// The path text from `i` on: identifiers and `::`.
fn path_text(chars: &[char], i: usize) -> String {
    let end = i + chars[i..]
        .iter()
        .take_while(|&&c| is_ident(c) || c == ':')
        .count();
    chars[i..end]
        .iter()
        .collect::<String>()
        .trim_end_matches(':')
        .to_string()
}

/// The top-level modules a path names once it has reached the crate's root at `i` (just
/// after `crate::` or the last `super::`): (module, where its name starts). A group
/// `{a::x, b}` names each of its items' first modules; `self` names none.
fn root_modules(chars: &[char], i: usize) -> Vec<(String, usize)> {
    if chars.get(i) == Some(&'{') {
        let mut found = Vec::new();
        let mut depth = 0;
        let mut item_start = true;
        let mut j = i;
        while j < chars.len() {
            match chars[j] {
                '{' => {
                    depth += 1;
                    if depth == 1 {
                        item_start = true;
                    }
                }
                '}' => {
                    depth -= 1;
                    if depth == 0 {
                        break;
                    }
                }
                ',' if depth == 1 => item_start = true,
                c if item_start && depth == 1 && is_ident(c) => {
                    item_start = false;
                    if let Some((name, _)) = ident_at(chars, j)
                        && name != "self"
                    {
                        found.push((name, j));
                    }
                }
                _ => {}
            }
            j += 1;
        }
        found
    } else {
        ident_at(chars, i)
            .map(|(name, _)| vec![(name, skip_blanks(chars, i))])
            .unwrap_or_default()
    }
}

/// Every path in `text` (a file of module `module`, e.g. `["tui", "app"]` for
/// `src/tui/app/mod.rs`) that names a layer above the file's, as (line, path, layer).
fn upward_paths(module: &[String], text: &str, order: &[String]) -> Vec<(usize, String, String)> {
    let Some(own) = module
        .first()
        .and_then(|m| order.iter().position(|l| l == m))
    else {
        return Vec::new();
    };
    let code = code_only(text);
    let chars: Vec<char> = code.chars().collect();
    let line_of = |at: usize| 1 + chars[..at].iter().filter(|&&c| c == '\n').count();
    let mut found = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let starts_word = i == 0 || !(is_ident(chars[i - 1]) || chars[i - 1] == '$');
        // the `crate` of `a::crate` is no path's start (a field's `name: crate::x` is)
        let before = chars[..i].iter().rposition(|c| !c.is_whitespace());
        let after_path = before.is_some_and(|k| k > 0 && chars[k] == ':' && chars[k - 1] == ':');
        if !starts_word || after_path || !is_ident(chars[i]) {
            i += 1;
            continue;
        }
        let Some((word, end)) = ident_at(&chars, i) else {
            i += 1;
            continue;
        };
        // where the path reaches the crate's root, if it does
        let root = match word.as_str() {
            "crate" => past_colons(&chars, end),
            "super" => {
                let (mut supers, mut at) = (1, past_colons(&chars, end));
                while let Some((next, next_end)) = at.and_then(|a| ident_at(&chars, a)) {
                    if next != "super" {
                        break;
                    }
                    supers += 1;
                    at = past_colons(&chars, next_end);
                }
                at.filter(|_| supers == module.len())
            }
            _ => None,
        };
        if let Some(root) = root {
            for (name, at) in root_modules(&chars, root) {
                let Some(layer) = order.iter().position(|l| *l == name) else {
                    continue;
                };
                if layer > own {
                    // `crate` or `super::super`, then the item's path
                    let head: String = chars[i..root]
                        .iter()
                        .filter(|c| !c.is_whitespace())
                        .collect();
                    let path = format!("{}::{}", head.trim_end_matches(':'), path_text(&chars, at));
                    found.push((line_of(at), path, order[layer].clone()));
                }
            }
        }
        i = end;
    }
    found
}

/// Every `.rs` file under `dir`, sorted.
pub(crate) fn rust_files(dir: &Path) -> Vec<PathBuf> {
    let mut files = Vec::new();
    let mut dirs = vec![dir.to_path_buf()];
    while let Some(d) = dirs.pop() {
        for entry in fs::read_dir(&d).expect("read src") {
            let path = entry.expect("entry").path();
            if path.is_dir() {
                dirs.push(path);
            } else if path.extension().is_some_and(|e| e == "rs") {
                files.push(path);
            }
        }
    }
    files.sort();
    files
}

/// The module of a file under `src/`: `src/tui/app/mod.rs` is `["tui", "app"]`, `src/lib.rs`
/// and `src/main.rs` are no layer's (`[]`).
pub(crate) fn module_of(relative: &Path) -> Vec<String> {
    let mut parts: Vec<String> = relative
        .with_extension("")
        .components()
        .map(|c| c.as_os_str().to_string_lossy().into_owned())
        .collect();
    if parts.last().is_some_and(|p| p == "mod") {
        parts.pop();
    }
    if parts.len() == 1 && (parts[0] == "lib" || parts[0] == "main") {
        parts.clear();
    }
    parts
}

/// Checks the crate at `root` (its `src/`): the layers of its `src/lib.rs`, then every file.
/// Errors: the order unreadable, a module of `src/` that is no layer, or the upward paths.
fn check(root: &Path) -> Result<(), Vec<String>> {
    let src = root.join("src");
    let lib = fs::read_to_string(src.join("lib.rs")).expect("read src/lib.rs");
    let order = layer_order(&lib);
    let mut errors = Vec::new();
    if order.is_empty() {
        errors.push("src/lib.rs lists no layers (`//! - [`name`]: ...` lines)".to_string());
    }
    for module in lib_modules(&lib) {
        if !order.contains(&module) {
            errors.push(format!(
                "src/lib.rs: module `{module}` is in no layer: add it to the doc's list, \
                 bottom up"
            ));
        }
    }
    for file in rust_files(&src) {
        let relative = file.strip_prefix(&src).expect("under src");
        let module = module_of(relative);
        let name = format!("src/{}", relative.display());
        if let Some(top) = module.first()
            && !order.contains(top)
        {
            errors.push(format!(
                "{name}: module `{top}` is in no layer of src/lib.rs"
            ));
            continue;
        }
        let text = fs::read_to_string(&file).expect("read a source file");
        for (line, path, to) in upward_paths(&module, &text, &order) {
            let upward = Upward {
                file: name.clone(),
                line,
                path,
                from: module[0].clone(),
                to,
            };
            errors.push(upward.to_string());
        }
    }
    if errors.is_empty() {
        Ok(())
    } else {
        Err(errors)
    }
}

#[test]
fn src_only_looks_down() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    if let Err(errors) = check(root) {
        panic!("layers that look up:\n{}", errors.join("\n"));
    }
}

#[test]
fn the_order_is_src_lib_rs_list() {
    let lib = fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("src/lib.rs"))
        .expect("read src/lib.rs");
    assert_eq!(
        layer_order(&lib),
        ["engine", "present", "analysis", "command", "tui"]
    );
}

/// Copies `from` into `to`, folders and files.
fn copy_tree(from: &Path, to: &Path) {
    fs::create_dir_all(to).expect("mkdir");
    for entry in fs::read_dir(from).expect("read") {
        let path = entry.expect("entry").path();
        let target = to.join(path.file_name().expect("name"));
        if path.is_dir() {
            copy_tree(&path, &target);
        } else {
            fs::copy(&path, &target).expect("copy");
        }
    }
}

#[test]
fn an_upward_import_planted_in_a_copy_fails_naming_file_line_and_path() {
    let scratch = tempfile::tempdir().expect("temporary folder");
    copy_tree(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("src"),
        &scratch.path().join("src"),
    );
    assert_eq!(
        check(scratch.path()),
        Ok(()),
        "the copy is as clean as src/"
    );

    let planted = scratch.path().join("src/present/figure.rs");
    let mut text = fs::read_to_string(&planted).expect("read");
    assert!(text.ends_with('\n'));
    let line = text.lines().count() + 1;
    text.push_str("use crate::tui::keymap::action_for;\n");
    fs::write(&planted, text).expect("plant");
    let errors = check(scratch.path()).expect_err("the planted import is found");
    assert_eq!(
        errors,
        [format!(
            "src/present/figure.rs:{line}: `crate::tui::keymap::action_for` looks up: present \
             is below tui (the layers bottom up are src/lib.rs's list)"
        )]
    );

    // a module of src/ that is in no layer is refused too
    fs::write(scratch.path().join("src/extra.rs"), "").expect("write");
    let errors = check(scratch.path()).expect_err("the stray module is found");
    assert!(
        errors.contains(&"src/extra.rs: module `extra` is in no layer of src/lib.rs".to_string()),
        "{errors:?}"
    );
}

fn order() -> Vec<String> {
    ["engine", "present", "analysis", "command", "tui"]
        .map(String::from)
        .to_vec()
}

fn module(path: &str) -> Vec<String> {
    path.split("::").map(String::from).collect()
}

#[test]
fn the_checker_reads_paths_as_rust_does() {
    let order = order();
    let found = |m: &str, text: &str| upward_paths(&module(m), text, &order);
    let up = |line: usize, path: &str, to: &str| (line, path.to_string(), to.to_string());

    // plain paths, in a `use` and inline, and the layers below or the same one
    let text = "use crate::engine::params::Params;\nuse crate::analysis::Sheet;\n\
                fn f() { crate::tui::run(); crate::present::svg::render(); }\n\
                let s = S { field: crate::command::mode::f(), other: x::crate_like };\n";
    assert_eq!(
        found("present::svg", text),
        [
            up(2, "crate::analysis::Sheet", "analysis"),
            up(3, "crate::tui::run", "tui"),
            up(4, "crate::command::mode::f", "command")
        ]
    );
    assert_eq!(found("tui::view", text), []);

    // groups name each item's layer, over several lines; `self` names none
    let text = "use crate::{\n    self,\n    engine::coords::Coords,\n    command::{mode, help},\n    tui::App,\n};\n";
    assert_eq!(
        found("analysis::paper", text),
        [
            up(4, "crate::command", "command"),
            up(5, "crate::tui::App", "tui")
        ]
    );

    // super chains that climb to the root, from a file and from a folder's mod.rs
    let text = "use super::super::tui::keymap;\nuse super::mode::Start;\n";
    assert_eq!(
        found("command::help", text),
        [up(1, "super::super::tui::keymap", "tui")]
    );
    assert_eq!(
        found("command", "use super::tui::App;\n"),
        [up(1, "super::tui::App", "tui")]
    );
    assert_eq!(found("tui::app", "use super::super::command::mode;\n"), []);

    // comments, doc links, strings, raw strings and characters are not code; macros'
    // `$crate` is not this crate; lifetimes are code
    let text = "// use crate::tui::App;\n/// [`crate::tui::App`]\n/* crate::tui /* nested */ crate::tui */\n\
                let s = \"crate::tui::App\"; let r = r#\"crate::tui \"quoted\"\"#; let c = '\"';\n\
                macro_rules! m { () => { $crate::tui::App } }\n\
                fn g<'a>(x: &'a str) -> &'a str { crate::tui::name(x) }\n";
    assert_eq!(found("analysis", text), [up(6, "crate::tui::name", "tui")]);

    // a file of no layer (lib.rs, main.rs) is not checked
    assert_eq!(found("", "use crate::tui::App;\n"), []);
}

#[test]
fn the_order_and_the_modules_come_from_lib_rs() {
    let lib = "//! Layers:\n//! - [`engine`]: the core;\n//!   more words\n//! - [`tui`]: the explorer.\n\
               pub use scorelife_engine as engine;\npub mod tui;\nmod private;\n";
    assert_eq!(layer_order(lib), ["engine", "tui"]);
    assert_eq!(lib_modules(lib), ["engine", "tui"]);
    assert_eq!(module_of(Path::new("tui/app/mod.rs")), ["tui", "app"]);
    assert_eq!(module_of(Path::new("present/svg.rs")), ["present", "svg"]);
    assert!(module_of(Path::new("lib.rs")).is_empty());
}
