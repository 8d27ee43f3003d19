//! The temporary files results are written through, each removed unless it is renamed
//! into place, a fatal signal included.

use std::fs::{self, File, Permissions};
use std::io;
use std::os::unix::fs::{MetadataExt, PermissionsExt};
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// Temporary files start with this, so a stray one is recognisable.
const TEMP_PREFIX: &str = ".scorelife-";
const TEMP_SUFFIX: &str = ".tmp";

/// The temporary files alive now, so a fatal signal can remove them; a file is created and
/// entered under the lock, so none escapes the list.
static TEMPORARIES: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

pub(super) fn temporaries() -> std::sync::MutexGuard<'static, Vec<PathBuf>> {
    TEMPORARIES
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner())
}

/// A temporary file in the target's folder, created with mode 0666 (the umask applies, as
/// for a plain create), removed unless persisted.
pub(super) struct Temporary {
    file: Option<tempfile::NamedTempFile>,
    pub(super) path: PathBuf,
}

impl Temporary {
    pub(super) fn create(folder: &Path) -> io::Result<Self> {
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
    pub(super) fn replacing(path: &Path, old: Option<&fs::Metadata>) -> io::Result<Self> {
        let temp = Self::create(&folder_of(path))?;
        if let Some(old) = old {
            take_over(temp.file(), old)?;
        }
        Ok(temp)
    }

    pub(super) fn file(&self) -> &File {
        self.file
            .as_ref()
            .expect("present until persisted")
            .as_file()
    }

    /// Takes the name `target` only if nothing is there (no rename over a file).
    pub(super) fn persist_new(mut self, target: &Path) -> io::Result<()> {
        let mut live = temporaries();
        let file = self.file.take().expect("present until persisted");
        live.retain(|p| p != &self.path);
        file.persist_noclobber(target)
            .map(drop)
            .map_err(|e| e.error)
    }

    pub(super) fn persist(mut self, target: &Path) -> io::Result<()> {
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

/// The folder `path` is in (`.` for a bare name).
pub(super) fn folder_of(path: &Path) -> PathBuf {
    match path.parent() {
        Some(parent) if !parent.as_os_str().is_empty() => parent.to_path_buf(),
        _ => PathBuf::from("."),
    }
}

/// Gives the temporary file that replaces `old` its owner and mode. The owner first: a
/// change of owner clears setuid and setgid, so the mode is set after it. As root the owner
/// and group come back; otherwise the file is the writer's (as for any editor that saves by
/// rename), and its setuid (setgid) bit is kept only if its owner (group) is the old one.
pub(super) fn take_over(file: &File, old: &fs::Metadata) -> io::Result<()> {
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
