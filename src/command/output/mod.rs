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

mod error;
mod lines;
mod paths;
mod signals;
mod stdout;
mod temporary;
mod write;

pub use error::{OutputError, Why};
pub use lines::Lines;
pub use paths::{check_distinct, check_folder, check_path, expand_home, resolve, same_file};
pub use signals::{ignored, remove_temporaries_on_signal};
pub use stdout::{stdout_was_closed, write_to_stdout};
pub use temporary::remove_temporaries;
pub use write::{NotWritten, write_file, write_new_file, write_path};

use std::io::{self, Write};
use std::path::{Path, PathBuf};
use stdout::write_stdout;

/// Where a result goes.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Target {
    Stdout,
    /// A path as the user gave it (symlinks are resolved when it is written).
    File(PathBuf),
}

impl Target {
    /// `-` is stdout; anything else a path, checked now (see [`check_path`]) so a bad one
    /// fails before any work.
    pub fn parse(
        flag: &str,
        text: impl AsRef<Path>,
        extension: Option<&str>,
    ) -> Result<Self, OutputError> {
        if text.as_ref() == Path::new("-") {
            if stdout_was_closed() {
                return Err(OutputError::at(flag, text.as_ref(), Why::StdoutClosed));
            }
            return Ok(Self::Stdout);
        }
        if text.as_ref().as_os_str().is_empty() {
            return Err(OutputError::at(flag, Path::new("''"), Why::EmptyPath));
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
    ) -> Result<(), OutputError> {
        match self {
            Target::Stdout => write_stdout(&format!("--{flag} -"), write),
            Target::File(path) => write_path(flag, path, write),
        }
    }

    pub fn write(&self, flag: &str, bytes: &[u8]) -> Result<(), OutputError> {
        self.write_with(flag, |out| out.write_all(bytes))
    }
}
