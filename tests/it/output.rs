//! Where results go: regular files by temporary file and rename with the umask's mode (or
//! the replaced file's), symlinks followed, FIFOs written in place, `-` for stdout, a broken
//! or closed stdout. Everything happens inside temporary folders made here.

use crate::common::names;
use assert_cmd::cargo::cargo_bin;
use std::ffi::CString;
use std::fs;
use std::io::Read;
use std::os::unix::ffi::OsStrExt;
use std::os::unix::fs::{FileTypeExt, PermissionsExt};
use std::os::unix::process::ExitStatusExt;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

fn bin() -> Command {
    Command::new(cargo_bin("scorelife-tui"))
}

/// The binary run by `sh` after `setup` (a umask, a redirection), with `args`.
fn through_sh(setup: &str, args: &[&str]) -> Output {
    Command::new("sh")
        .arg("-c")
        .arg(format!("{setup}; exec \"$0\" \"$@\""))
        .arg(cargo_bin("scorelife-tui"))
        .args(args)
        .output()
        .expect("run sh")
}

const SMALL: [&str; 4] = ["--order", "3", "--samples", "10"];

fn small_json(path: &Path) -> Output {
    bin()
        .args(SMALL)
        .arg("--json")
        .arg(path)
        .output()
        .expect("run")
}

fn mode(path: &Path) -> u32 {
    fs::metadata(path).unwrap().permissions().mode() & 0o7777
}

fn is_json(bytes: &[u8]) -> bool {
    serde_json::from_slice::<serde_json::Value>(bytes).is_ok_and(|doc| doc["nodes"].is_array())
}

fn success(out: &Output) {
    assert!(
        out.status.success(),
        "{:?}: {}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn a_new_file_gets_the_mode_a_plain_create_gives_under_the_umask() {
    let dir = tempfile::tempdir().unwrap();
    for (umask, expected) in [("027", 0o640), ("022", 0o644), ("077", 0o600)] {
        let path = dir.path().join(format!("out-{umask}.json"));
        let out = through_sh(
            &format!("umask {umask}"),
            &[
                "--order",
                "3",
                "--samples",
                "10",
                "--json",
                path.to_str().unwrap(),
            ],
        );
        success(&out);
        assert_eq!(mode(&path), expected, "umask {umask}");
        assert!(is_json(&fs::read(&path).unwrap()));
    }
    assert_eq!(names(dir.path()).len(), 3, "{:?}", names(dir.path()));
}

#[test]
fn a_replaced_file_keeps_its_mode() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("out.json");
    fs::write(&path, "old").unwrap();
    fs::set_permissions(&path, fs::Permissions::from_mode(0o604)).unwrap();
    success(&small_json(&path));
    assert_eq!(mode(&path), 0o604);
    assert!(is_json(&fs::read(&path).unwrap()));
    assert_eq!(names(dir.path()), ["out.json"]);
}

#[test]
fn a_symlink_is_followed_and_stays_a_link() {
    let dir = tempfile::tempdir().unwrap();
    let data = dir.path().join("data");
    fs::create_dir(&data).unwrap();
    let target = data.join("real.json");
    fs::write(&target, "old").unwrap();
    fs::set_permissions(&target, fs::Permissions::from_mode(0o640)).unwrap();
    // a relative link, resolved against its own folder, and a link to that link
    let link = dir.path().join("link.json");
    std::os::unix::fs::symlink("data/real.json", &link).unwrap();
    let chain = dir.path().join("chain.json");
    std::os::unix::fs::symlink(&link, &chain).unwrap();
    for path in [&link, &chain] {
        fs::write(&target, "old").unwrap();
        success(&small_json(path));
        assert!(
            fs::symlink_metadata(&link)
                .unwrap()
                .file_type()
                .is_symlink()
        );
        assert!(
            fs::symlink_metadata(&chain)
                .unwrap()
                .file_type()
                .is_symlink()
        );
        assert!(is_json(&fs::read(&target).unwrap()));
        assert_eq!(mode(&target), 0o640);
    }
    // a dangling link makes its target, as a plain create does
    let dangling = dir.path().join("dangling.json");
    std::os::unix::fs::symlink("data/new.json", &dangling).unwrap();
    success(&small_json(&dangling));
    assert!(
        fs::symlink_metadata(&dangling)
            .unwrap()
            .file_type()
            .is_symlink()
    );
    assert!(is_json(&fs::read(data.join("new.json")).unwrap()));
    assert_eq!(names(&data), ["new.json", "real.json"]);
}

fn mkfifo(path: &Path) {
    let name = CString::new(path.as_os_str().as_bytes()).unwrap();
    // SAFETY: a valid NUL-terminated path and a mode.
    let status = unsafe { libc::mkfifo(name.as_ptr(), 0o600) };
    assert_eq!(status, 0, "mkfifo {}", path.display());
}

#[test]
fn a_fifo_is_written_in_place_and_stays_a_fifo() {
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("pipe.json");
    mkfifo(&fifo);
    let reader = {
        let fifo = fifo.clone();
        std::thread::spawn(move || {
            let mut bytes = Vec::new();
            fs::File::open(&fifo)
                .unwrap()
                .read_to_end(&mut bytes)
                .unwrap();
            bytes
        })
    };
    success(&small_json(&fifo));
    let bytes = reader.join().unwrap();
    assert!(is_json(&bytes), "{}", String::from_utf8_lossy(&bytes));
    assert!(fs::metadata(&fifo).unwrap().file_type().is_fifo());
    assert_eq!(names(dir.path()), ["pipe.json"]);
}

#[test]
fn dash_is_stdout_for_json_export_and_snapshot() {
    let out = bin().args(SMALL).args(["--json", "-"]).output().unwrap();
    success(&out);
    assert!(is_json(&out.stdout));

    let out = bin().args(SMALL).args(["--export", "-"]).output().unwrap();
    success(&out);
    let svg = String::from_utf8(out.stdout).unwrap();
    assert!(roxmltree::Document::parse(&svg).is_ok() && svg.contains("<svg"));

    let dir = tempfile::tempdir().unwrap();
    let script = dir.path().join("s.keys");
    fs::write(&script, "space\n").unwrap();
    let out = bin()
        .args(SMALL)
        .arg("--script")
        .arg(&script)
        .args(["--snapshot", "-", "--size", "60x20"])
        .output()
        .unwrap();
    success(&out);
    assert_eq!(String::from_utf8(out.stdout).unwrap().lines().count(), 20);
}

/// The binary run with stdout closed (`>&-`): its status and stderr.
fn with_stdout_closed(args: &[&str]) -> (Option<i32>, String) {
    let out = Command::new("sh")
        .arg("-c")
        .arg("exec \"$0\" \"$@\" >&-")
        .arg(cargo_bin("scorelife-tui"))
        .args(args)
        .stdin(Stdio::null())
        .output()
        .unwrap();
    (out.status.code(), String::from_utf8(out.stderr).unwrap())
}

#[test]
fn help_version_completions_and_the_explorer_refuse_a_closed_stdout() {
    for (args, line) in [
        (&["--help"][..], "error: --help: stdout is closed\n"),
        (&["-h"], "error: --help: stdout is closed\n"),
        (&["--version"], "error: --version: stdout is closed\n"),
        (
            &["--completions", "bash"],
            "error: --completions bash: stdout is closed\n",
        ),
        (&["--man"], "error: --man: stdout is closed\n"),
        // the explorer draws there: it stops before it looks for a terminal
        (
            &[],
            "error: stdout is closed: the explorer draws its screen there; expected a terminal\n",
        ),
    ] {
        assert_eq!(
            with_stdout_closed(args),
            (Some(2), line.to_string()),
            "{args:?}"
        );
    }
}

#[test]
fn a_closed_stdout_is_an_error_line_and_exit_2() {
    let out = Command::new("sh")
        .arg("-c")
        .arg("exec \"$0\" \"$@\" >&-")
        .arg(cargo_bin("scorelife-tui"))
        .args(SMALL)
        .args(["--json", "-"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2), "{:?}", out.status);
    let stderr = String::from_utf8(out.stderr).unwrap();
    assert_eq!(stderr, "error: --json -: stdout is closed\n");

    // a stdout opened read-write (as Python's DEVNULL is) is open, not closed
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("out.json");
    let out = Command::new("sh")
        .arg("-c")
        .arg("exec \"$0\" \"$@\" 1<>\"$OUT\"")
        .arg(cargo_bin("scorelife-tui"))
        .args(SMALL)
        .args(["--json", "-"])
        .env("OUT", &file)
        .output()
        .unwrap();
    success(&out);
    assert!(is_json(&fs::read(&file).unwrap()));
}

#[test]
fn a_reader_that_goes_away_ends_the_program_quietly() {
    // a document of megabytes, far more than a pipe holds
    let mut child = bin()
        .args(["--preset", "exact-paper", "--order", "16", "--horizon", "5"])
        .args(["--json", "-"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut stdout = child.stdout.take().unwrap();
    let mut head = [0u8; 10];
    stdout.read_exact(&mut head).unwrap();
    assert_eq!(&head[..2], b"{\"");
    drop(stdout);
    let out = child.wait_with_output().unwrap();
    assert_eq!(out.status.signal(), Some(libc::SIGPIPE), "{:?}", out.status);
    assert_eq!(String::from_utf8_lossy(&out.stderr), "");
}

#[test]
fn a_signal_during_a_large_write_leaves_no_temporary_file() {
    signal_during_a_large_write(libc::SIGTERM);
}

/// `signal` while a large `--json` file is written: the process ends by it and its
/// temporary file is gone. Whether the signal lands during the write depends on how the
/// machine shares its cores, so an attempt where it did not (the child finished first, or
/// the signal came after the rename) is made again; every attempt checks that no
/// temporary file is left, and one at least must have been ended mid-write.
fn signal_during_a_large_write(signal: i32) {
    const ATTEMPTS: usize = 20;
    for _ in 0..ATTEMPTS {
        if signalled_mid_write(signal) {
            return;
        }
    }
    panic!("in {ATTEMPTS} attempts the signal never came while the file was written");
}

/// One attempt of [`signal_during_a_large_write`]: whether the signal ended the write.
fn signalled_mid_write(signal: i32) -> bool {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("big.json");
    let mut command = bin();
    // order 22 at horizon 2: seconds of writing (4M nodes and coefficients) after a
    // fraction of a second of work, a window no scheduler closes
    command
        .args(["--preset", "exact-paper", "--order", "22", "--horizon", "2"])
        .arg("--json")
        .arg(&path)
        .stderr(Stdio::piped());
    // no core file from SIGQUIT's default action, here or anywhere; the child runs only
    // when nothing else wants the core (SCHED_IDLE), so on a loaded machine its write is
    // slowed down page by page and this thread sees it, where it would otherwise be over
    // between two looks
    // SAFETY: setrlimit and sched_setscheduler are plain system calls, async-signal-safe,
    // and change only the child.
    unsafe {
        std::os::unix::process::CommandExt::pre_exec(&mut command, || {
            let none = libc::rlimit {
                rlim_cur: 0,
                rlim_max: 0,
            };
            libc::setrlimit(libc::RLIMIT_CORE, &none);
            let idle = libc::sched_param { sched_priority: 0 };
            libc::sched_setscheduler(0, libc::SCHED_IDLE, &idle);
            Ok(())
        });
    }
    let mut child = command.spawn().unwrap();
    // the check before the work makes and removes an empty temporary file; the write's own
    // one grows, and the signal comes while it does
    let temporary = |dir: &Path| -> Option<PathBuf> {
        fs::read_dir(dir).ok()?.find_map(|e| {
            let e = e.ok()?;
            let name = e.file_name().to_string_lossy().into_owned();
            let size = e.metadata().ok()?.len();
            (name.starts_with(".scorelife-") && size > 0).then(|| e.path())
        })
    };
    let seen = loop {
        if let Some(seen) = temporary(dir.path()) {
            break Some(seen);
        }
        if child.try_wait().unwrap().is_some() {
            break None;
        }
        std::thread::yield_now();
    };
    // SAFETY: a signal to our own child (if it has ended, the call does nothing).
    unsafe { libc::kill(child.id() as i32, signal) };
    let status = child.wait().unwrap();
    let Some(seen) = seen else {
        // the write was done before it was seen
        assert!(status.success(), "{status:?}");
        return false;
    };
    assert!(!seen.exists(), "{} left behind", seen.display());
    if status.signal() != Some(signal) || path.exists() {
        // the write ended (the file in place) before the signal came
        return false;
    }
    assert_eq!(names(dir.path()), Vec::<String>::new());
    true
}

#[test]
fn a_new_file_never_replaces_anything() {
    use scorelife::command::output::{NotWritten, write_new_file};
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("view.svg");
    write_new_file(&path, b"first").unwrap();
    assert_eq!(fs::read(&path).unwrap(), b"first");
    // a plain create's mode: 0666 less this process's umask, read back by creating a file
    let plain = dir.path().join("plain");
    fs::File::create(&plain).unwrap();
    assert_eq!(mode(&path), mode(&plain));
    // the file, a link to it, a dangling link, a folder: all refused, all left as they were
    let link = dir.path().join("link.svg");
    std::os::unix::fs::symlink(&path, &link).unwrap();
    let dangling = dir.path().join("dangling.svg");
    std::os::unix::fs::symlink(dir.path().join("nowhere"), &dangling).unwrap();
    let folder = dir.path().join("folder.svg");
    fs::create_dir(&folder).unwrap();
    for taken in [&path, &link, &dangling, &folder] {
        let error = write_new_file(taken, b"second").unwrap_err();
        assert!(matches!(error, NotWritten::Exists), "{taken:?}: {error}");
    }
    assert_eq!(fs::read(&path).unwrap(), b"first");
    assert!(!dir.path().join("nowhere").exists());
    // no folder: said, nothing made
    let error = write_new_file(&dir.path().join("no/view.svg"), b"x").unwrap_err();
    assert_eq!(
        error.to_string(),
        format!("no folder {}", dir.path().join("no").display())
    );
    // and no temporary file left behind by any of it
    let mut names: Vec<String> = fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(
        names,
        [
            "dangling.svg",
            "folder.svg",
            "link.svg",
            "plain",
            "view.svg"
        ]
    );
}

/// The run's one line on stderr and its status; nothing written beside `keep`.
fn refused(args: &[&str], dir: &Path) -> String {
    let out = bin()
        .current_dir(dir)
        .args(SMALL)
        .args(args)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2), "{args:?}: {:?}", out.status);
    let stderr = String::from_utf8(out.stderr).unwrap();
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
    stderr
}

#[test]
fn a_target_that_names_a_folder_or_nothing_is_refused_before_the_work() {
    let dir = tempfile::tempdir().unwrap();
    assert_eq!(
        refused(&["--json", "nonexist/"], dir.path()),
        "error: --json nonexist/: names a folder (ends in /), expected a file path\n"
    );
    assert_eq!(
        refused(&["--export", "x.svg/"], dir.path()),
        "error: --export x.svg/: names a folder (ends in /), expected a file path\n"
    );
    assert_eq!(
        refused(&["--json", ""], dir.path()),
        "error: --json '': expected a file path (or - for stdout)\n"
    );
    assert_eq!(names(dir.path()), Vec::<String>::new());
}

/// Runs `chattr` on `path`; false if this file system or container cannot.
fn chattr(flag: &str, path: &Path) -> bool {
    Command::new("chattr")
        .arg(flag)
        .arg(path)
        .stderr(Stdio::null())
        .status()
        .is_ok_and(|s| s.success())
}

#[test]
fn an_immutable_file_is_refused_before_the_work() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("kept.json");
    fs::write(&path, "old").unwrap();
    if !chattr("+i", &path) {
        eprintln!("skipped: chattr +i does not work here (no CAP_LINUX_IMMUTABLE or no support)");
        return;
    }
    let stderr = refused(&["--json", "kept.json"], dir.path());
    let append_only = {
        chattr("-i", &path);
        chattr("+a", &path)
    };
    let stderr_a = append_only.then(|| refused(&["--json", "kept.json"], dir.path()));
    chattr("-a", &path);
    assert_eq!(
        stderr,
        "error: --json kept.json: the file is immutable (chattr), so it cannot be replaced; \
         expected another path\n"
    );
    if let Some(stderr) = stderr_a {
        assert!(
            stderr.contains("the file is append-only (chattr)"),
            "{stderr}"
        );
    }
    assert_eq!(fs::read(&path).unwrap(), b"old");
    assert_eq!(names(dir.path()), ["kept.json"]);
}

#[test]
fn another_user_s_file_in_a_sticky_folder_is_refused_before_the_work() {
    // root may rename over anything: the run is made as nobody (65534), which needs root
    if unsafe { libc::geteuid() } != 0 {
        eprintln!("skipped: making another user's file and running as nobody needs root");
        return;
    }
    use std::os::unix::process::CommandExt;
    let dir = tempfile::tempdir().unwrap();
    fs::set_permissions(dir.path(), fs::Permissions::from_mode(0o755)).unwrap();
    let sticky = dir.path().join("shared");
    fs::create_dir(&sticky).unwrap();
    fs::set_permissions(&sticky, fs::Permissions::from_mode(0o1777)).unwrap();
    // root's file, writable by all: a plain write could change it, a rename cannot replace it
    let path = sticky.join("theirs.json");
    fs::write(&path, "old").unwrap();
    fs::set_permissions(&path, fs::Permissions::from_mode(0o666)).unwrap();
    // nobody runs a copy of the program in the test's own folder: the checkout may live
    // in a folder only root can enter (a home folder of mode 0700)
    let program = dir.path().join("scorelife-tui");
    fs::copy(cargo_bin("scorelife-tui"), &program).unwrap();
    fs::set_permissions(&program, fs::Permissions::from_mode(0o755)).unwrap();
    // a copy just written may still be open for writing in a child that another test
    // thread forked meanwhile (until that child execs): exec then fails with ETXTBSY for a
    // moment, so the run is retried while it does
    let nobody = |args: &[&std::ffi::OsStr]| loop {
        match std::process::Command::new(&program)
            .uid(65534)
            .gid(65534)
            .args(args)
            .output()
        {
            Err(e) if e.raw_os_error() == Some(libc::ETXTBSY) => {
                std::thread::sleep(std::time::Duration::from_millis(10));
            }
            result => break result.unwrap(),
        }
    };
    let mut args: Vec<&std::ffi::OsStr> = SMALL.iter().map(std::ffi::OsStr::new).collect();
    args.extend([std::ffi::OsStr::new("--json"), path.as_os_str()]);
    let out = nobody(&args);
    let stderr = String::from_utf8(out.stderr).unwrap();
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert_eq!(
        stderr,
        format!(
            "error: --json {}: the file is another user's in a sticky folder ({}), so it \
             cannot be replaced; expected a path of your own\n",
            path.display(),
            sticky.display()
        )
    );
    assert_eq!(fs::read(&path).unwrap(), b"old");
    assert_eq!(names(&sticky), ["theirs.json"]);
    // the same user's own file there is replaced as usual
    let own = sticky.join("own.json");
    fs::write(&own, "old").unwrap();
    std::os::unix::fs::chown(&own, Some(65534), Some(65534)).unwrap();
    let mut args: Vec<&std::ffi::OsStr> = SMALL.iter().map(std::ffi::OsStr::new).collect();
    args.extend([std::ffi::OsStr::new("--json"), own.as_os_str()]);
    let out = nobody(&args);
    success(&out);
    assert!(is_json(&fs::read(&own).unwrap()));
}

#[test]
fn a_replaced_file_keeps_its_setuid_and_setgid_bits_with_its_owner() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("out.json");
    fs::write(&path, "old").unwrap();
    fs::set_permissions(&path, fs::Permissions::from_mode(0o6755)).unwrap();
    success(&small_json(&path));
    // the writer's own file: owner and group are kept, and so are both bits
    assert_eq!(mode(&path), 0o6755);
    assert!(is_json(&fs::read(&path).unwrap()));
}

#[test]
fn sigquit_during_a_large_write_leaves_no_temporary_file() {
    signal_during_a_large_write(libc::SIGQUIT);
}
