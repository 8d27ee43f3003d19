//! No two modules of a crate import each other, directly or round a longer loop: the engine
//! (`engine/src`), the app (`src`) and the Python package (`python/src`) are each a graph of
//! files with no circle. A module and the modules inside it (`tui` and `tui::app`, a file
//! and its own `mod tests`) are one room and may name each other; between any two others
//! the imports go one way, and no loop of them comes back into the room it left. Every `crate::`, `super::` and `self::` path in the code counts
//! (groups `{a, b::c}` expanded), resolved to the deepest module it names; comments,
//! strings and character literals are not code.

use crate::layers::{code_only, is_ident, module_of, rust_files};
use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::Path;

type Module = Vec<String>;

/// The paths that start at `i` (just after `crate::`, `super::` or `self::`), each from
/// `prefix`: `a::{b, c::d}` gives `prefix::a::b` and `prefix::a::c::d`, `self` in a group
/// the group's own path.
fn paths_at(chars: &[char], mut i: usize, prefix: &Module) -> Vec<Module> {
    let mut path = prefix.clone();
    loop {
        while i < chars.len() && chars[i].is_whitespace() {
            i += 1;
        }
        if chars.get(i) == Some(&'{') {
            return group(chars, i, &path);
        }
        let start = i;
        while i < chars.len() && is_ident(chars[i]) {
            i += 1;
        }
        if start == i {
            return vec![path];
        }
        let word: String = chars[start..i].iter().collect();
        if word != "self" {
            path.push(word);
        }
        let mut j = i;
        while j < chars.len() && chars[j].is_whitespace() {
            j += 1;
        }
        if chars.get(j) == Some(&':') && chars.get(j + 1) == Some(&':') {
            i = j + 2;
        } else {
            return vec![path];
        }
    }
}

/// The items of the group opening at `open`, each a path from `prefix`.
fn group(chars: &[char], open: usize, prefix: &Module) -> Vec<Module> {
    let mut found = Vec::new();
    let mut depth = 0;
    let mut item = open + 1;
    for (k, &c) in chars.iter().enumerate().skip(open) {
        match c {
            '{' => depth += 1,
            '}' | ',' if depth == 1 => {
                found.extend(paths_at(chars, item, prefix));
                item = k + 1;
                if c == '}' {
                    break;
                }
            }
            '}' => depth -= 1,
            _ => {}
        }
    }
    found
}

/// The modules `text` (the file of `module`) names, each the deepest of `modules` its path
/// reaches.
fn imports(module: &Module, text: &str, modules: &BTreeSet<Module>) -> BTreeSet<Module> {
    let code = code_only(text);
    let chars: Vec<char> = code.chars().collect();
    let mut found = BTreeSet::new();
    let mut i = 0;
    while i < chars.len() {
        let starts_word = i == 0 || !(is_ident(chars[i - 1]) || chars[i - 1] == ':');
        if !starts_word || !is_ident(chars[i]) {
            i += 1;
            continue;
        }
        let end = (i..chars.len())
            .find(|&k| !is_ident(chars[k]))
            .unwrap_or(chars.len());
        let word: String = chars[i..end].iter().collect();
        let mut base = match word.as_str() {
            "crate" => Some(Vec::new()),
            "super" => Some(module[..module.len().saturating_sub(1)].to_vec()),
            "self" => Some(module.clone()),
            _ => None,
        };
        let mut at = end;
        // further `super::`s climb on
        while base.is_some() && chars.get(at) == Some(&':') && chars.get(at + 1) == Some(&':') {
            at += 2;
            let next_end = (at..chars.len())
                .find(|&k| !is_ident(chars[k]))
                .unwrap_or(chars.len());
            if chars[at..next_end].iter().collect::<String>() == "super" {
                if let Some(b) = base.as_mut() {
                    b.pop();
                }
                at = next_end;
                continue;
            }
            for path in paths_at(&chars, at, base.as_ref().expect("a base")) {
                if let Some(deepest) = (1..=path.len())
                    .rev()
                    .map(|n| path[..n].to_vec())
                    .find(|m| modules.contains(m))
                {
                    found.insert(deepest);
                }
            }
            base = None;
        }
        i = end.max(i + 1);
    }
    found
}

/// Whether one module holds the other (or they are the same).
fn one_room(a: &Module, b: &Module) -> bool {
    a.starts_with(b) || b.starts_with(a)
}

/// Every loop of imports among the modules under `src` (a crate's source folder), each as
/// its modules and the imports between them; empty when there is none.
fn circles(src: &Path) -> Vec<String> {
    let files: Vec<(Module, String)> = rust_files(src)
        .into_iter()
        .map(|file| {
            let relative = file.strip_prefix(src).expect("under src");
            (
                module_of(relative),
                fs::read_to_string(&file).expect("read a source file"),
            )
        })
        .collect();
    let modules: BTreeSet<Module> = files.iter().map(|(m, _)| m.clone()).collect();
    let mut edges: BTreeMap<Module, BTreeSet<Module>> = BTreeMap::new();
    for (module, text) in &files {
        for to in imports(module, text, &modules) {
            if !module.is_empty() && !one_room(module, &to) {
                edges.entry(module.clone()).or_default().insert(to);
            }
        }
    }
    let reaches = |from: &Module| {
        let mut seen = BTreeSet::new();
        let mut todo = vec![from.clone()];
        while let Some(m) = todo.pop() {
            for next in edges.get(&m).into_iter().flatten() {
                if seen.insert(next.clone()) {
                    todo.push(next.clone());
                }
            }
        }
        seen
    };
    let name = |m: &Module| m.join("::");
    let mut reported = BTreeSet::new();
    let mut loops = Vec::new();
    for (from, tos) in &edges {
        for to in tos {
            // back into `from`'s room: itself, a module inside it or one holding it
            let back = reaches(to).iter().any(|m| one_room(m, from));
            if back && reported.insert((from.clone(), to.clone())) {
                loops.push(format!(
                    "{}: {} -> {} and back",
                    src.display(),
                    name(from),
                    name(to)
                ));
            }
        }
    }
    loops
}

#[test]
fn no_two_modules_import_each_other() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let loops: Vec<String> = ["engine/src", "src", "python/src"]
        .iter()
        .flat_map(|crate_src| circles(&root.join(crate_src)))
        .collect();
    assert!(
        loops.is_empty(),
        "imports in a circle:\n{}",
        loops.join("\n")
    );
}

#[test]
fn a_circle_planted_in_a_copy_is_found() {
    let dir = tempfile::tempdir().expect("tempdir");
    let src = dir.path().join("src");
    fs::create_dir_all(src.join("a")).expect("mkdir");
    let write = |file: &str, text: &str| fs::write(src.join(file), text).expect("write");
    write("lib.rs", "pub mod a;\npub mod b;\npub mod c;\n");
    write(
        "a/mod.rs",
        "pub mod inner;\nuse crate::b::{self, X};\nuse inner::W;\n",
    );
    // a module's own inner module may name it back: one room
    write("a/inner.rs", "use super::Y;\nuse crate::a::Z;\n");
    write(
        "b.rs",
        "// crate::a in a comment is no import\nuse crate::c;\n",
    );
    write("c.rs", "fn f() { let s = \"crate::b\"; crate::a::g(); }\n");
    let loops = circles(&src);
    assert_eq!(loops.len(), 3, "{loops:?}");
    for (from, to) in [("a", "b"), ("b", "c"), ("c", "a")] {
        assert!(
            loops
                .iter()
                .any(|l| l.ends_with(&format!(": {from} -> {to} and back"))),
            "{from} -> {to} in {loops:?}"
        );
    }
    // into the room, by a module inside it, is back too
    write("c.rs", "fn f() { super::a::inner::g(); }\n");
    assert_eq!(circles(&src).len(), 1, "a -> b -> c -> a::inner");
    // the comment and the string name nothing: without c's call there is no loop
    write("c.rs", "fn f() { let s = \"crate::b\"; }\n");
    assert!(circles(&src).is_empty(), "{:?}", circles(&src));
}
