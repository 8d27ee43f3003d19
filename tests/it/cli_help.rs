//! What the command line says about itself: `--help` and `--version`, the long help's
//! examples, keys, key scripts and environment, each system in its own words, the shell
//! completions and the man page.

use crate::common::{bin, stderr_of};
use predicates::prelude::*;

#[test]
fn help_and_version_exit_0() {
    bin()
        .arg("--help")
        .assert()
        .success()
        .stdout(predicate::str::contains("--gamma"));
    bin().arg("--version").assert().success();
}

#[test]
fn long_help_has_examples_keys_key_scripts_and_the_environment() {
    let out = bin().arg("--help").output().expect("run");
    assert!(out.status.success());
    let help = String::from_utf8(out.stdout).expect("utf-8");
    for want in [
        "Examples:",
        "scorelife-tui --figure faber --export faber.svg",
        "scorelife-tui --completions bash",
        "Keys:",
        "q Esc Ctrl-C",
        "Key scripts:",
        "resize WxH",
        "Environment:",
        "NO_COLOR",
        "Exit status:",
    ] {
        assert!(help.contains(want), "{want:?} not in --help");
    }
    // every row of the keymap, from the table itself (wrapped to the width)
    let flat = help.split_whitespace().collect::<Vec<_>>().join(" ");
    for binding in scorelife::command::keymap::KEYMAP {
        assert!(
            flat.contains(binding.description),
            "{}",
            binding.description
        );
    }
    for line in help.lines().skip_while(|l| !l.starts_with("Examples:")) {
        assert!(
            line.chars().count() <= 80,
            "wider than 80 columns: {line:?}"
        );
    }
    // the short help points at the long one
    let short = bin().arg("-h").output().expect("run");
    let short = String::from_utf8(short.stdout).expect("utf-8");
    assert!(short.contains("NO_COLOR: --help"), "{short}");
    assert!(!short.contains("Key scripts:"), "{short}");
}

#[test]
fn completions_for_every_shell_and_a_man_page() {
    for shell in ["bash", "zsh", "fish", "elvish", "powershell"] {
        let out = bin().args(["--completions", shell]).output().expect("run");
        assert!(out.status.success(), "{shell}");
        let script = String::from_utf8(out.stdout).expect("utf-8");
        assert!(script.contains("scorelife-tui"), "{shell}: {script}");
        assert!(
            script.contains("gamma") && script.contains("export"),
            "{shell}"
        );
    }
    // zsh splits an option's spec at bare colons: a value name's are escaped
    let out = bin().args(["--completions", "zsh"]).output().expect("run");
    let zsh = String::from_utf8(out.stdout).expect("utf-8");
    for flag in ["--basin-x", "--basin-y"] {
        let spec = zsh
            .lines()
            .find(|l| l.starts_with(&format!("'{flag}=")))
            .unwrap_or_else(|| panic!("no {flag} in the zsh script"));
        assert!(spec.ends_with(r":VAR\:LO\:HI:_default' \"), "{spec}");
    }
    let out = bin().arg("--man").output().expect("run");
    assert!(out.status.success());
    let man = String::from_utf8(out.stdout).expect("utf-8");
    for want in [
        ".TH scorelife-tui 1",
        ".SH NAME",
        ".SH SYNOPSIS",
        ".SH OPTIONS",
        "\\-\\-gamma",
        ".SH EXAMPLES",
        ".SH KEYS",
        "export the view as SVG",
        ".SH \"KEY SCRIPTS\"",
        ".SH ENVIRONMENT",
        "NO_COLOR",
    ] {
        assert!(man.contains(want), "{want:?} not in the man page");
    }
    // each stands alone
    let stderr = stderr_of(&["--completions", "bash", "--gamma", "0.5"]);
    assert!(stderr.contains("cannot be used with"), "{stderr}");
}

/// `--help` says what each system's flags take, from the system itself: its id, its
/// coordinates in `--state`'s order with their names and units, its actions; `-h` a line a
/// system. The value names belong to no one system.
#[test]
fn help_describes_every_system_in_its_own_words() {
    use scorelife::engine::systems::SystemId;
    let run = |flag: &str| {
        let out = bin().arg(flag).output().expect("run");
        assert!(out.status.success(), "{flag}");
        String::from_utf8(out.stdout).expect("utf-8")
    };
    let (long, short) = (run("--help"), run("-h"));
    let man = run("--man");
    assert!(man.contains(".SH SYSTEMS"), "no Systems in the man page");
    let systems = long
        .split("\nSystems:\n")
        .nth(1)
        .and_then(|rest| rest.split("\n\n").next())
        .expect("a Systems section in --help");
    let flat = systems.split_whitespace().collect::<Vec<_>>().join(" ");
    for system in SystemId::ALL {
        let id = system.id();
        assert!(flat.contains(&format!("{id} The ")), "{id} in\n{systems}");
        let line = short
            .lines()
            .find(|l| l.trim_start().starts_with(&format!("{id} ")))
            .unwrap_or_else(|| panic!("no line for {id} in -h:\n{short}"));
        if system.is_finite() {
            assert!(line.contains("--state s (one index"), "{line}");
        } else {
            let shorts = system.spec().shorts();
            assert!(line.contains(&format!("--state {shorts} ")), "{line}");
            assert!(flat.contains(&shorts), "{id}: {shorts}");
            for c in system.spec().coordinates {
                assert!(
                    flat.contains(&format!("{} ({})", c.name, c.unit)),
                    "{id}: {}",
                    c.name
                );
            }
        }
        match system.fixed_actions() {
            Some(fixed) => assert!(flat.contains(fixed), "{id}: {fixed}"),
            None => assert!(line.contains("--actions"), "{line}"),
        }
    }
    for (flag, name) in [
        ("--state", "STATE"),
        ("--q", "WEIGHTS"),
        ("--actions", "VALUES"),
    ] {
        assert!(long.contains(&format!("{flag} <{name}>")), "{flag}");
    }
    // with --system before it, the value names are that system's own
    for system in SystemId::ALL {
        let out = bin()
            .args(["--system", system.id(), "--help"])
            .output()
            .expect("run");
        let help = String::from_utf8(out.stdout).expect("utf-8");
        let state = if system.is_finite() {
            "s".to_string()
        } else {
            system.spec().shorts()
        };
        assert!(
            help.contains(&format!("--state <{state}>")),
            "{}: --state <{state}>",
            system.id()
        );
    }
    let out = bin()
        .args(["--system=Pendulum-v1", "--state"])
        .output()
        .expect("run");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("'--state <th,thd>'"), "{stderr}");
    for cart_pole_words in ["x1,x2", "u0,u1", "w1,w2", "x, x_dot, theta, theta_dot)"] {
        let flags = long.split("\nExamples:\n").next().unwrap_or_default();
        assert!(!flags.contains(cart_pole_words), "{cart_pole_words}");
    }
}
