//! The paths results go to, checked before any work: where a path leads (its symlinks
//! followed), whether a result can be written there, whether two paths are one file.

use super::temporary::{Temporary, folder_of};
use super::{OutputError, Why};
use std::fs::{self, OpenOptions};
use std::io;
use std::os::unix::ffi::OsStrExt;
use std::os::unix::fs::{MetadataExt, OpenOptionsExt};
use std::path::{Path, PathBuf};

/// How many symlinks are followed before giving up (the kernel's own limit).
const MAX_LINKS: usize = 40;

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
pub(super) fn absent(error: &io::Error) -> bool {
    matches!(
        error.kind(),
        io::ErrorKind::NotFound | io::ErrorKind::NotADirectory
    )
}

/// What writing to a path will do.
pub(super) enum Place {
    /// A regular file, or nothing yet: temporary file and rename.
    Replace {
        path: PathBuf,
        old: Option<fs::Metadata>,
    },
    /// A FIFO, device or terminal: written in place.
    InPlace(PathBuf),
}

pub(super) fn place(flag: &str, path: &Path) -> Result<Place, OutputError> {
    let fail = |why| OutputError::at(flag, path, why);
    let resolved = resolve(path).map_err(|e| fail(Why::Unreadable(e)))?;
    match fs::metadata(&resolved) {
        Ok(meta) if meta.is_dir() => Err(fail(Why::Directory)),
        Ok(meta) if meta.is_file() => Ok(Place::Replace {
            path: resolved,
            old: Some(meta),
        }),
        Ok(_) => Ok(Place::InPlace(resolved)),
        Err(e) if absent(&e) => Ok(Place::Replace {
            path: resolved,
            old: None,
        }),
        Err(e) => Err(fail(Why::Unreadable(e))),
    }
}

/// A path a result can be written to, checked before any work: not a directory; for a
/// regular file or a new one, the right extension and an existing folder that a file can
/// be created in. A FIFO, device or terminal is taken as it is.
pub fn check_path(flag: &str, path: &Path, extension: Option<&str>) -> Result<(), OutputError> {
    let fail = |why| OutputError::at(flag, path, why);
    let Place::Replace {
        path: resolved,
        old,
    } = place(flag, path)?
    else {
        return Ok(());
    };
    // `out/` or `out/.` names a folder: the rename would fail after the work
    if path.as_os_str().as_bytes().ends_with(b"/") || resolved.file_name().is_none() {
        return Err(fail(Why::EndsInSlash));
    }
    if let Some(ext) = extension
        && path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase)
            .as_deref()
            != Some(ext)
    {
        return Err(fail(Why::Extension(ext.to_string())));
    }
    let folder = folder_of(&resolved);
    if folder.exists() && !folder.is_dir() {
        return Err(fail(Why::FolderIsNot(folder)));
    }
    if !folder.is_dir() {
        return Err(fail(Why::NoFolder(folder)));
    }
    // a temporary file, removed at once: an unwritable folder fails now, not after the work
    if let Err(error) = Temporary::create(&folder) {
        return Err(fail(Why::FolderUnwritable { folder, error }));
    }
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
) -> Result<(), OutputError> {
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
            return Err(OutputError::at(flag, path, Why::Attribute(which)));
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
        return Err(OutputError::at(
            flag,
            path,
            Why::Sticky(folder.to_path_buf()),
        ));
    }
    Ok(())
}

/// A folder results are written into (`--export-dir`), checked before any work: it exists,
/// is a folder, and a file can be created in it.
pub fn check_folder(flag: &str, folder: &Path) -> Result<(), OutputError> {
    let fail = |why| OutputError::at(flag, folder, why);
    match fs::metadata(folder) {
        Ok(meta) if meta.is_dir() => {}
        Ok(_) => return Err(fail(Why::NotAFolder)),
        Err(e) if absent(&e) => return Err(fail(Why::NoSuchFolder)),
        Err(e) => return Err(fail(Why::Unreadable(e))),
    }
    Temporary::create(folder)
        .map(drop)
        .map_err(|e| fail(Why::ThisFolderUnwritable(e)))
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
) -> Result<(), OutputError> {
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
            return Err(OutputError::at(
                flag,
                path,
                Why::SameFile {
                    other: other.to_string(),
                    verb,
                    path: other_path.clone(),
                },
            ));
        }
    }
    Ok(())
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
