//! The one way results leave the program (`--json`, `--export`, `--snapshot`, the `e` key):
//!
//! - a regular file (or a new path) is written through a temporary file in its folder and
//!   renamed into place, so it appears whole or not at all; it gets the mode a plain create
//!   gives (0666 less the umask), or keeps the mode (and, where allowed, the owner) of the
//!   file it replaces;
//! - a symlink is followed: its target is replaced, the link stays;
//! - anything else that exists (a FIFO, a character device, a terminal) is opened and
//!   written in place, never renamed over or removed;
//! - `-` is stdout; a closed stdout is an error, a reader that went away (`| head`) a quiet
//!   exit by SIGPIPE, as any Unix filter gives.
//!
//! Writers stream through a `&mut dyn Write`, so a large document is never held whole in
//! memory. Temporary files are removed on every way out, a fatal signal included.
//!
//! docs/design.md §12 sums these rules up.

use std::fs::{self, File, OpenOptions, Permissions};
use std::io::{self, BufWriter, Write};
use std::os::unix::ffi::OsStrExt;
use std::os::unix::fs::{MetadataExt, OpenOptionsExt, PermissionsExt};
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// Where a result goes.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Target {
    Stdout,
    /// A path as the user gave it (symlinks are resolved when it is written).
    File(PathBuf),
}

/// How many symlinks are followed before giving up (the kernel's own limit).
const MAX_LINKS: usize = 40;
/// Temporary files start with this, so a stray one is recognisable.
const TEMP_PREFIX: &str = ".scorelife-";
const TEMP_SUFFIX: &str = ".tmp";

impl Target {
    /// `-` is stdout; anything else a path, checked now (see [`check_path`]) so a bad one
    /// fails before any work.
    pub fn parse(
        flag: &str,
        text: impl AsRef<Path>,
        extension: Option<&str>,
    ) -> Result<Self, String> {
        if text.as_ref() == Path::new("-") {
            if stdout_was_closed() {
                return Err(format!("--{flag} -: stdout is closed"));
            }
            return Ok(Self::Stdout);
        }
        if text.as_ref().as_os_str().is_empty() {
            return Err(format!(
                "--{flag} '': expected a file path (or - for stdout)"
            ));
        }
        let path = text.as_ref().to_path_buf();
        check_path(flag, &path, extension)?;
        Ok(Self::File(path))
    }

    /// The path, for a file target.
    pub fn path(&self) -> Option<&Path> {
        match self {
            Target::Stdout => None,
            Target::File(path) => Some(path),
        }
    }

    /// Streams the result through `write` (buffered) to the target.
    pub fn write_with(
        &self,
        flag: &str,
        write: impl FnOnce(&mut dyn Write) -> io::Result<()>,
    ) -> Result<(), String> {
        match self {
            Target::Stdout => write_stdout(&format!("--{flag} -"), write),
            Target::File(path) => write_path(flag, path, write),
        }
    }

    pub fn write(&self, flag: &str, bytes: &[u8]) -> Result<(), String> {
        self.write_with(flag, |out| out.write_all(bytes))
    }
}

/// `path` with every symlink along its last component followed; a dangling link gives the
/// path it points to (a plain create would make that file).
pub fn resolve(path: &Path) -> io::Result<PathBuf> {
    let mut path = path.to_path_buf();
    for _ in 0..MAX_LINKS {
        match fs::symlink_metadata(&path) {
            Ok(meta) if meta.file_type().is_symlink() => {
                let target = fs::read_link(&path)?;
                path = folder_of(&path).join(target);
            }
            Ok(_) => return Ok(path),
            Err(e) if absent(&e) => return Ok(path),
            Err(e) => return Err(e),
        }
    }
    Err(io::Error::other("too many levels of symbolic links"))
}

/// Nothing is there (the folder check then says why, if the folder is the trouble).
fn absent(error: &io::Error) -> bool {
    matches!(
        error.kind(),
        io::ErrorKind::NotFound | io::ErrorKind::NotADirectory
    )
}

/// What writing to a path will do.
enum Place {
    /// A regular file, or nothing yet: temporary file and rename.
    Replace {
        path: PathBuf,
        old: Option<fs::Metadata>,
    },
    /// A FIFO, device or terminal: written in place.
    InPlace(PathBuf),
}

fn place(flag: &str, path: &Path) -> Result<Place, String> {
    let shown = path.display();
    let resolved = resolve(path).map_err(|e| format!("--{flag} {shown}: {e}"))?;
    match fs::metadata(&resolved) {
        Ok(meta) if meta.is_dir() => Err(format!(
            "--{flag} {shown}: is a directory, expected a file path"
        )),
        Ok(meta) if meta.is_file() => Ok(Place::Replace {
            path: resolved,
            old: Some(meta),
        }),
        Ok(_) => Ok(Place::InPlace(resolved)),
        Err(e) if absent(&e) => Ok(Place::Replace {
            path: resolved,
            old: None,
        }),
        Err(e) => Err(format!("--{flag} {shown}: {e}")),
    }
}

/// A path a result can be written to, checked before any work: not a directory; for a
/// regular file or a new one, the right extension and an existing folder that a file can
/// be created in. A FIFO, device or terminal is taken as it is.
pub fn check_path(flag: &str, path: &Path, extension: Option<&str>) -> Result<(), String> {
    let shown = path.display();
    let Place::Replace {
        path: resolved,
        old,
    } = place(flag, path)?
    else {
        return Ok(());
    };
    // `out/` or `out/.` names a folder: the rename would fail after the work
    if path.as_os_str().as_bytes().ends_with(b"/") || resolved.file_name().is_none() {
        return Err(format!(
            "--{flag} {shown}: names a folder (ends in /), expected a file path"
        ));
    }
    if let Some(ext) = extension
        && path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase)
            .as_deref()
            != Some(ext)
    {
        return Err(format!(
            "--{flag} {shown}: expected a file name ending in .{ext}"
        ));
    }
    let folder = folder_of(&resolved);
    if folder.exists() && !folder.is_dir() {
        return Err(format!(
            "--{flag} {shown}: {} is not a folder",
            folder.display()
        ));
    }
    if !folder.is_dir() {
        return Err(format!(
            "--{flag} {shown}: folder {} does not exist",
            folder.display()
        ));
    }
    // a temporary file, removed at once: an unwritable folder fails now, not after the work
    Temporary::create(&folder).map(drop).map_err(|e| {
        format!(
            "--{flag} {shown}: cannot write in folder {}: {e}",
            folder.display()
        )
    })?;
    match old {
        Some(old) => check_replaceable(flag, path, &resolved, &folder, &old),
        None => Ok(()),
    }
}

/// The file's attribute flags that forbid a rename over it (chattr's `i` and `a`).
const FS_IMMUTABLE_FL: libc::c_long = 0x10;
const FS_APPEND_FL: libc::c_long = 0x20;

/// An existing file that a rename cannot replace, found before the work: one made
/// immutable or append-only (`chattr +i`, `+a`; even root cannot rename over it), or one
/// of another user in a sticky folder (`/tmp`) that is not the writer's either, which only
/// its owner, the folder's owner or root may rename over (a plain write could still change
/// it, but a result is never written half in place).
fn check_replaceable(
    flag: &str,
    path: &Path,
    resolved: &Path,
    folder: &Path,
    old: &fs::Metadata,
) -> Result<(), String> {
    let shown = path.display();
    if let Ok(file) = OpenOptions::new()
        .read(true)
        .custom_flags(libc::O_NONBLOCK)
        .open(resolved)
    {
        let mut attributes: libc::c_long = 0;
        // SAFETY: FS_IOC_GETFLAGS writes one long into `attributes`, which lives across the
        // call; the descriptor is open. A file system without attributes fails (ENOTTY).
        let read = unsafe {
            libc::ioctl(
                std::os::fd::AsRawFd::as_raw_fd(&file),
                libc::FS_IOC_GETFLAGS,
                &mut attributes,
            )
        };
        if read == 0 && attributes & (FS_IMMUTABLE_FL | FS_APPEND_FL) != 0 {
            let which = if attributes & FS_IMMUTABLE_FL != 0 {
                "immutable"
            } else {
                "append-only"
            };
            return Err(format!(
                "--{flag} {shown}: the file is {which} (chattr), so it cannot be replaced; \
                 expected another path"
            ));
        }
    }
    // SAFETY: geteuid cannot fail.
    let me = unsafe { libc::geteuid() };
    if let Ok(dir) = fs::metadata(folder)
        && dir.mode() & libc::S_ISVTX != 0
        && me != 0
        && old.uid() != me
        && dir.uid() != me
    {
        return Err(format!(
            "--{flag} {shown}: the file is another user's in a sticky folder ({}), so it \
             cannot be replaced; expected a path of your own",
            folder.display()
        ));
    }
    Ok(())
}

/// A folder results are written into (`--export-dir`), checked before any work: it exists,
/// is a folder, and a file can be created in it.
pub fn check_folder(flag: &str, folder: &Path) -> Result<(), String> {
    let shown = folder.display();
    match fs::metadata(folder) {
        Ok(meta) if meta.is_dir() => {}
        Ok(_) => {
            return Err(format!(
                "--{flag} {shown}: is not a folder, expected an existing folder to write in"
            ));
        }
        Err(e) if absent(&e) => {
            return Err(format!(
                "--{flag} {shown}: no such folder, expected an existing folder to write in"
            ));
        }
        Err(e) => return Err(format!("--{flag} {shown}: {e}")),
    }
    Temporary::create(folder)
        .map(drop)
        .map_err(|e| format!("--{flag} {shown}: cannot write in this folder: {e}"))
}

/// Why [`write_new_file`] wrote nothing.
#[derive(Debug)]
pub enum NotWritten {
    /// Something is at the path already (a file, a link, a folder).
    Exists,
    /// The path's folder does not exist (or is not a folder).
    NoFolder(PathBuf),
    Failed(io::Error),
}

impl std::fmt::Display for NotWritten {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            NotWritten::Exists => write!(f, "exists, and a file is never replaced"),
            NotWritten::NoFolder(folder) => write!(f, "no folder {}", folder.display()),
            NotWritten::Failed(e) => write!(f, "cannot write: {e}"),
        }
    }
}

/// Writes `bytes` to a new file at `path`, never replacing anything: not what is there
/// now, nor a file that appears while it is written (the temporary file takes the name
/// only if it is still free). The file gets the mode a plain create gives.
pub fn write_new_file(path: &Path, bytes: &[u8]) -> Result<(), NotWritten> {
    if fs::symlink_metadata(path).is_ok() {
        return Err(NotWritten::Exists);
    }
    let folder = folder_of(path);
    if !folder.is_dir() {
        return Err(NotWritten::NoFolder(folder));
    }
    let temp = Temporary::create(&folder).map_err(NotWritten::Failed)?;
    let mut out = BufWriter::new(temp.file());
    out.write_all(bytes)
        .and_then(|()| out.flush())
        .and_then(|()| temp.file().sync_all())
        .map_err(NotWritten::Failed)?;
    drop(out);
    temp.persist_new(path).map_err(|e| match e.kind() {
        io::ErrorKind::AlreadyExists => NotWritten::Exists,
        _ => NotWritten::Failed(e),
    })
}

/// What a path names, to tell whether two paths are the same file: an existing file by its
/// device and inode (so links and `..` do not hide it), a new one by its canonical folder
/// and name. None for a stream (FIFO, device), which two flags may share.
fn identity(path: &Path) -> Option<(u64, u64, PathBuf)> {
    match fs::metadata(path) {
        Ok(meta) if meta.is_file() => Some((meta.dev(), meta.ino(), PathBuf::new())),
        Ok(_) => None,
        Err(_) => {
            let resolved = resolve(path).ok()?;
            let folder = fs::canonicalize(folder_of(&resolved)).ok()?;
            Some((0, 0, folder.join(resolved.file_name()?)))
        }
    }
}

/// Whether two paths name the same file (an existing one, or the same new name).
pub fn same_file(a: &Path, b: &Path) -> bool {
    identity(a).is_some_and(|id| identity(b) == Some(id))
}

/// Fails if an output is the same file as an input (`--snapshot s.keys` beside
/// `--script s.keys`) or as an earlier output; flags without the leading `--`.
pub fn check_distinct(
    inputs: &[(&str, PathBuf)],
    outputs: &[(&str, PathBuf)],
) -> Result<(), String> {
    for (i, (flag, path)) in outputs.iter().enumerate() {
        let Some(id) = identity(path) else {
            continue;
        };
        let clash = inputs
            .iter()
            .map(|(other, p)| (other, p, "reads"))
            .chain(outputs[..i].iter().map(|(other, p)| (other, p, "writes")))
            .find(|(_, p, _)| identity(p).as_ref() == Some(&id));
        if let Some((other, other_path, verb)) = clash {
            return Err(format!(
                "--{flag} {}: is the file --{other} {verb} ({}); expected another path",
                path.display(),
                other_path.display()
            ));
        }
    }
    Ok(())
}

fn folder_of(path: &Path) -> PathBuf {
    match path.parent() {
        Some(parent) if !parent.as_os_str().is_empty() => parent.to_path_buf(),
        _ => PathBuf::from("."),
    }
}

/// Writes `bytes` to `path` (see the module's rules).
pub fn write_file(flag: &str, path: &Path, bytes: &[u8]) -> Result<(), String> {
    write_path(flag, path, |out| out.write_all(bytes))
}

/// Streams a result to `path` (see the module's rules).
pub fn write_path(
    flag: &str,
    path: &Path,
    write: impl FnOnce(&mut dyn Write) -> io::Result<()>,
) -> Result<(), String> {
    let shown = path.display();
    let fail = |e: io::Error| format!("--{flag} {shown}: cannot write: {e}");
    match place(flag, path)? {
        Place::InPlace(resolved) => {
            let file = OpenOptions::new()
                .write(true)
                .open(&resolved)
                .map_err(fail)?;
            let mut out = BufWriter::new(file);
            write(&mut out).and_then(|()| out.flush()).map_err(fail)
        }
        Place::Replace {
            path: resolved,
            old,
        } => {
            let temp = Temporary::replacing(&resolved, old.as_ref()).map_err(fail)?;
            let mut out = BufWriter::new(temp.file());
            write(&mut out)
                .and_then(|()| out.flush())
                .and_then(|()| temp.file().sync_all())
                .map_err(fail)?;
            drop(out);
            temp.persist(&resolved).map_err(fail)
        }
    }
}

/// Gives the temporary file that replaces `old` its owner and mode. The owner first: a
/// change of owner clears setuid and setgid, so the mode is set after it. As root the owner
/// and group come back; otherwise the file is the writer's (as for any editor that saves by
/// rename), and its setuid (setgid) bit is kept only if its owner (group) is the old one.
fn take_over(file: &File, old: &fs::Metadata) -> io::Result<()> {
    let _ = std::os::unix::fs::fchown(file, Some(old.uid()), Some(old.gid()));
    let now = file.metadata()?;
    let mut mode = old.mode() & 0o7777;
    if now.uid() != old.uid() {
        mode &= !libc::S_ISUID;
    }
    if now.gid() != old.gid() {
        mode &= !libc::S_ISGID;
    }
    file.set_permissions(Permissions::from_mode(mode))
}

/// A result written a line at a time, each line flushed as it comes (a sweep's rows): to a
/// regular file through a temporary one, renamed into place at the end or, on a fatal
/// signal, with the complete lines written so far (never a partial one: a line is written
/// under the lock the signal's handler takes).
pub struct Lines {
    shown: String,
    sink: LineSink,
}

enum LineSink {
    Stdout,
    InPlace(File),
    Replace { temp: Temporary, target: PathBuf },
}

/// The line files open now: their temporary file and where it goes.
static LINE_FILES: Mutex<Vec<(PathBuf, PathBuf)>> = Mutex::new(Vec::new());

fn line_files() -> std::sync::MutexGuard<'static, Vec<(PathBuf, PathBuf)>> {
    LINE_FILES
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner())
}

/// On a fatal signal: every line file renamed into place with the lines it holds. The lock
/// is kept, so no line is begun after it.
fn persist_line_files() {
    let files = line_files();
    for (temp, target) in files.iter() {
        if fs::rename(temp, target).is_ok() {
            temporaries().retain(|p| p != temp);
        }
    }
    std::mem::forget(files);
}

impl Target {
    /// Opens the target for [`Lines`]; `flag` names it in errors.
    pub fn lines(&self, flag: &str) -> Result<Lines, String> {
        let shown = match self {
            Target::Stdout => format!("--{flag} -"),
            Target::File(path) => format!("--{flag} {}", path.display()),
        };
        let fail = |e: io::Error| format!("{shown}: cannot write: {e}");
        let sink = match self {
            Target::Stdout if stdout_was_closed() => {
                return Err(format!("{shown}: stdout is closed"));
            }
            Target::Stdout => LineSink::Stdout,
            Target::File(path) => match place(flag, path)? {
                Place::InPlace(resolved) => LineSink::InPlace(
                    OpenOptions::new()
                        .write(true)
                        .open(&resolved)
                        .map_err(fail)?,
                ),
                Place::Replace {
                    path: resolved,
                    old,
                } => {
                    let temp = Temporary::replacing(&resolved, old.as_ref()).map_err(fail)?;
                    line_files().push((temp.path.clone(), resolved.clone()));
                    LineSink::Replace {
                        temp,
                        target: resolved,
                    }
                }
            },
        };
        Ok(Lines { shown, sink })
    }
}

impl Lines {
    /// Writes one complete line (its newline included) and flushes it.
    pub fn write_line(&mut self, line: &[u8]) -> Result<(), String> {
        let result = match &mut self.sink {
            LineSink::Stdout => {
                let mut out = io::stdout().lock();
                out.write_all(line).and_then(|()| out.flush())
            }
            LineSink::InPlace(file) => file.write_all(line),
            LineSink::Replace { temp, .. } => {
                let _lock = line_files();
                temp.file().write_all(line)
            }
        };
        result.map_err(|e| self.failed(e))
    }

    fn failed(&self, e: io::Error) -> String {
        if matches!(self.sink, LineSink::Stdout) && e.kind() == io::ErrorKind::BrokenPipe {
            exit_by_sigpipe();
        }
        format!("{}: cannot write: {e}", self.shown)
    }

    /// Every line written: a regular file is synced and renamed into place.
    pub fn finish(mut self) -> Result<(), String> {
        match std::mem::replace(&mut self.sink, LineSink::Stdout) {
            LineSink::Replace { temp, target } => {
                let path = temp.path.clone();
                let done = temp.file().sync_all().and_then(|()| {
                    let mut files = line_files();
                    files.retain(|(p, _)| p != &path);
                    temp.persist(&target)
                });
                done.map_err(|e| self.failed(e))
            }
            _ => Ok(()),
        }
    }
}

impl Drop for Lines {
    /// An unfinished file (an error) leaves nothing: its temporary file is removed.
    fn drop(&mut self) {
        if let LineSink::Replace { temp, .. } = &self.sink {
            line_files().retain(|(p, _)| p != &temp.path);
        }
    }
}

/// Writes `bytes` to stdout for `what` (`--completions bash`, `--man`), which the errors
/// name: a closed stdout is an error, a reader gone a quiet exit (as for `-` targets).
pub fn write_to_stdout(what: &str, bytes: &[u8]) -> Result<(), String> {
    write_stdout(what, |out| out.write_all(bytes))
}

fn write_stdout(
    what: &str,
    write: impl FnOnce(&mut dyn Write) -> io::Result<()>,
) -> Result<(), String> {
    let fail = |e: io::Error| {
        if e.kind() == io::ErrorKind::BrokenPipe {
            exit_by_sigpipe();
        }
        format!("{what}: cannot write to stdout: {e}")
    };
    if stdout_was_closed() {
        return Err(format!("{what}: stdout is closed"));
    }
    let mut out = BufWriter::new(io::stdout().lock());
    write(&mut out).and_then(|()| out.flush()).map_err(fail)
}

/// Whether stdout was closed when the process started (`>&-`). Rust's runtime opens the
/// null device in place of a closed standard stream before `main`, so output would vanish
/// silently; this is seen earlier, by a constructor the loader runs before the runtime.
pub fn stdout_was_closed() -> bool {
    STDOUT_CLOSED_AT_START.load(std::sync::atomic::Ordering::Relaxed)
}

static STDOUT_CLOSED_AT_START: std::sync::atomic::AtomicBool =
    std::sync::atomic::AtomicBool::new(false);

/// Run by the dynamic loader from `.init_array`, before Rust's runtime starts.
#[cfg(target_os = "linux")]
#[used]
#[unsafe(link_section = ".init_array")]
static SEE_STDOUT_AT_START: extern "C" fn() = {
    extern "C" fn see_stdout() {
        // SAFETY: F_GETFD only asks whether the descriptor is open.
        let closed = unsafe { libc::fcntl(libc::STDOUT_FILENO, libc::F_GETFD) } == -1;
        STDOUT_CLOSED_AT_START.store(closed, std::sync::atomic::Ordering::Relaxed);
    }
    see_stdout
};

/// The reader of stdout went away: end as a filter killed by SIGPIPE does, silently
/// (Rust ignores SIGPIPE, so the write failed with EPIPE instead).
fn exit_by_sigpipe() -> ! {
    remove_temporaries();
    // SAFETY: restoring the default action and raising the signal ends the process.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
        libc::raise(libc::SIGPIPE);
    }
    std::process::exit(141)
}

/// The temporary files alive now, so a fatal signal can remove them; a file is created and
/// entered under the lock, so none escapes the list.
static TEMPORARIES: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

fn temporaries() -> std::sync::MutexGuard<'static, Vec<PathBuf>> {
    TEMPORARIES
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner())
}

/// A temporary file in the target's folder, created with mode 0666 (the umask applies, as
/// for a plain create), removed unless persisted.
struct Temporary {
    file: Option<tempfile::NamedTempFile>,
    path: PathBuf,
}

impl Temporary {
    fn create(folder: &Path) -> io::Result<Self> {
        let mut live = temporaries();
        let file = tempfile::Builder::new()
            .prefix(TEMP_PREFIX)
            .suffix(TEMP_SUFFIX)
            .permissions(Permissions::from_mode(0o666))
            .tempfile_in(folder)?;
        let path = file.path().to_path_buf();
        live.push(path.clone());
        Ok(Self {
            file: Some(file),
            path,
        })
    }

    /// A temporary file beside `path` that will replace it, taking over the mode (and the
    /// owner's bits) of the file it replaces, if any.
    fn replacing(path: &Path, old: Option<&fs::Metadata>) -> io::Result<Self> {
        let temp = Self::create(&folder_of(path))?;
        if let Some(old) = old {
            take_over(temp.file(), old)?;
        }
        Ok(temp)
    }

    fn file(&self) -> &File {
        self.file
            .as_ref()
            .expect("present until persisted")
            .as_file()
    }

    /// Takes the name `target` only if nothing is there (no rename over a file).
    fn persist_new(mut self, target: &Path) -> io::Result<()> {
        let mut live = temporaries();
        let file = self.file.take().expect("present until persisted");
        live.retain(|p| p != &self.path);
        file.persist_noclobber(target)
            .map(drop)
            .map_err(|e| e.error)
    }

    fn persist(mut self, target: &Path) -> io::Result<()> {
        let mut live = temporaries();
        let file = self.file.take().expect("present until persisted");
        live.retain(|p| p != &self.path);
        file.persist(target).map(drop).map_err(|e| e.error)
    }
}

impl Drop for Temporary {
    fn drop(&mut self) {
        if let Some(file) = self.file.take() {
            let mut live = temporaries();
            drop(file);
            live.retain(|p| p != &self.path);
        }
    }
}

/// Removes every temporary file alive now (on a fatal signal or a forced exit).
pub fn remove_temporaries() {
    for path in temporaries().drain(..) {
        let _ = fs::remove_file(path);
    }
}

/// From now on SIGINT, SIGTERM, SIGHUP and SIGQUIT remove the temporary files before ending the
/// process as the signal would (a signal the process was started ignoring stays ignored,
/// so `nohup` still works). For the headless modes; the explorer handles signals itself.
pub fn remove_temporaries_on_signal() -> Result<(), String> {
    static WATCHING: std::sync::OnceLock<Result<(), String>> = std::sync::OnceLock::new();
    WATCHING.get_or_init(watch_signals).clone()
}

fn watch_signals() -> Result<(), String> {
    use signal_hook::consts::{SIGHUP, SIGINT, SIGQUIT, SIGTERM};
    let wanted: Vec<i32> = [SIGINT, SIGTERM, SIGHUP, SIGQUIT]
        .into_iter()
        .filter(|&signal| !ignored(signal))
        .collect();
    let mut signals = signal_hook::iterator::Signals::new(&wanted)
        .map_err(|e| format!("cannot watch signals: {e}"))?;
    std::thread::Builder::new()
        .name("scorelife-signals".into())
        .spawn(move || {
            if let Some(signal) = signals.forever().next() {
                persist_line_files();
                remove_temporaries();
                let _ = signal_hook::low_level::emulate_default_handler(signal);
                std::process::exit(128 + signal);
            }
        })
        .map(drop)
        .map_err(|e| format!("cannot watch signals: {e}"))
}

/// Whether `signal` is ignored (as `nohup` leaves SIGHUP).
pub fn ignored(signal: i32) -> bool {
    // SAFETY: sigaction with a null new action only reads the current one.
    unsafe {
        let mut old: libc::sigaction = std::mem::zeroed();
        libc::sigaction(signal, std::ptr::null(), &mut old) == 0
            && old.sa_sigaction == libc::SIG_IGN
    }
}

/// A path with a leading `~` (alone or before a `/`) read as the home folder, as a shell
/// reads it: for the paths no shell expanded (`--export-dir=~/figures`, the export prompt).
/// Any other path, or no `HOME`, is returned as it is.
pub fn expand_home(path: &Path) -> PathBuf {
    let rest = match path.strip_prefix("~") {
        Ok(rest) => rest,
        Err(_) => return path.to_path_buf(),
    };
    match std::env::var_os("HOME").filter(|home| !home.is_empty()) {
        Some(home) => PathBuf::from(home).join(rest),
        None => path.to_path_buf(),
    }
}
