//! Why a sweep wrote nothing more (its runs, a merge of its shards), as the one line the
//! command prints.

use crate::command::output::OutputError;
use crate::engine::poly::FitError;
use std::path::PathBuf;

/// Why a sweep's runs or a merge of its shards wrote nothing (more).
#[derive(Debug, thiserror::Error)]
pub enum SweepError {
    #[error("--jsonl: run {index}: {error}")]
    Run { index: usize, error: FitError },
    #[error("--jsonl: cannot encode: {0}")]
    Encode(serde_json::Error),
    /// The work's memory is not there.
    #[error(transparent)]
    Memory(#[from] crate::command::guard::MemoryError),
    #[error(transparent)]
    Output(#[from] OutputError),
    #[error("--merge {}: cannot read: {error}", .path.display())]
    Unreadable {
        path: PathBuf,
        error: std::io::Error,
    },
    #[error("--merge {}: its last line is not complete; expected a shard's JSONL", .0.display())]
    Incomplete(PathBuf),
    #[error("--merge {}: line {line}: expected a sweep's JSON row", .path.display())]
    NotRow { path: PathBuf, line: usize },
    #[error(
        "--merge {}: line {line}: expected a sweep's JSON row (with its index)",
        .path.display()
    )]
    NoIndex { path: PathBuf, line: usize },
    #[error("--merge {}: line {line}: {why}", .path.display())]
    NotThisSweep {
        path: PathBuf,
        line: usize,
        why: RowMismatch,
    },
    #[error(
        "--merge {}: row {index} is in --merge {} too; expected each shard once",
        .path.display(),
        .other.display()
    )]
    RowTwice {
        path: PathBuf,
        index: usize,
        other: PathBuf,
    },
    #[error(
        "--merge {}: no file holds row {missing}; expected every shard of the sweep",
        .first.display()
    )]
    Missing { first: PathBuf, missing: usize },
    /// What the caller's row sink refused ([`super::run_rows`]), in its words.
    #[error("{0}")]
    Sink(String),
}

/// A merged row that is not the sweep's own.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum RowMismatch {
    #[error("row {index} is beyond this sweep's {runs} runs; expected shards of this sweep")]
    Beyond { index: usize, runs: usize },
    #[error("row {0} has other parameters than this sweep's; expected shards of this sweep")]
    OtherParams(usize),
}

impl From<String> for SweepError {
    fn from(message: String) -> Self {
        Self::Sink(message)
    }
}

impl From<&str> for SweepError {
    fn from(message: &str) -> Self {
        Self::Sink(message.to_string())
    }
}

/// The one line, for the callers that report errors as text.
impl From<SweepError> for String {
    fn from(error: SweepError) -> Self {
        error.to_string()
    }
}
