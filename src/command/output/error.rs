//! Why a result was not written, as the one line the command prints: where (the flag and
//! what it was given, `--json out.json`) and why.

use std::io;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// A result that cannot be written, or whose target was refused before the work.
#[derive(Debug, thiserror::Error)]
pub enum OutputError {
    /// At a target, named as given: `--FLAG PATH`, `--FLAG -`, `--man`.
    #[error("{at}: {why}")]
    At { at: String, why: Why },
    /// The signals that remove the temporary files cannot be watched.
    #[error("cannot watch signals: {0}")]
    Signals(Arc<io::Error>),
}

/// What is wrong with a target.
#[derive(Debug, thiserror::Error)]
pub enum Why {
    #[error("stdout is closed")]
    StdoutClosed,
    #[error("expected a file path (or - for stdout)")]
    EmptyPath,
    /// The path cannot be looked at (its symlinks followed, its metadata read).
    #[error("{0}")]
    Unreadable(io::Error),
    #[error("is a directory, expected a file path")]
    Directory,
    #[error("names a folder (ends in /), expected a file path")]
    EndsInSlash,
    #[error("expected a file name ending in .{0}")]
    Extension(String),
    #[error("{} is not a folder", .0.display())]
    FolderIsNot(PathBuf),
    #[error("folder {} does not exist", .0.display())]
    NoFolder(PathBuf),
    #[error("cannot write in folder {}: {error}", .folder.display())]
    FolderUnwritable { folder: PathBuf, error: io::Error },
    /// `immutable` or `append-only`.
    #[error("the file is {0} (chattr), so it cannot be replaced; expected another path")]
    Attribute(&'static str),
    #[error(
        "the file is another user's in a sticky folder ({}), so it cannot be replaced; \
         expected a path of your own",
        .0.display()
    )]
    Sticky(PathBuf),
    #[error("is not a folder, expected an existing folder to write in")]
    NotAFolder,
    #[error("no such folder, expected an existing folder to write in")]
    NoSuchFolder,
    #[error("cannot write in this folder: {0}")]
    ThisFolderUnwritable(io::Error),
    /// An output that is an input (`verb` reads) or an earlier output (`verb` writes).
    #[error("is the file --{other} {verb} ({}); expected another path", .path.display())]
    SameFile {
        other: String,
        verb: &'static str,
        path: PathBuf,
    },
    #[error("cannot write: {0}")]
    Write(io::Error),
    #[error("cannot write to stdout: {0}")]
    WriteStdout(io::Error),
}

impl OutputError {
    /// `why` at the target `--flag path`.
    pub fn at(flag: &str, path: &Path, why: Why) -> Self {
        Self::At {
            at: format!("--{flag} {}", path.display()),
            why,
        }
    }
}

/// The one line, for the callers that report errors as text.
impl From<OutputError> for String {
    fn from(error: OutputError) -> Self {
        error.to_string()
    }
}
