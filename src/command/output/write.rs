//! Writing a whole result to a path: through a temporary file renamed into place (or in
//! place, for a FIFO or a device), or to a new file that never replaces anything.

use super::paths::{Place, place};
use super::temporary::{Temporary, folder_of};
use super::{OutputError, Why};
use std::fs::{self, OpenOptions};
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};

/// Why [`write_new_file`] wrote nothing.
#[derive(Debug, thiserror::Error)]
pub enum NotWritten {
    /// Something is at the path already (a file, a link, a folder).
    #[error("exists, and a file is never replaced")]
    Exists,
    /// The path's folder does not exist (or is not a folder).
    #[error("no folder {}", .0.display())]
    NoFolder(PathBuf),
    #[error("cannot write: {0}")]
    Failed(io::Error),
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

/// Writes `bytes` to `path` (see the module's rules).
pub fn write_file(flag: &str, path: &Path, bytes: &[u8]) -> Result<(), OutputError> {
    write_path(flag, path, |out| out.write_all(bytes))
}

/// Streams a result to `path` (see the module's rules).
pub fn write_path(
    flag: &str,
    path: &Path,
    write: impl FnOnce(&mut dyn Write) -> io::Result<()>,
) -> Result<(), OutputError> {
    let fail = |e: io::Error| OutputError::at(flag, path, Why::Write(e));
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
