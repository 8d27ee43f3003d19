//! Why a sweep was refused before its work (its flags), or wrote nothing more (its runs, a
//! merge of its shards), as the one line the command prints.

use super::SWEPT;
use crate::command::cli::{CliError, flag_error};
use crate::command::output::OutputError;
use crate::engine::params::ParamError;
use crate::engine::poly::FitError;
use std::path::PathBuf;

/// Sweep and merge flags refused before any work: flags that need another beside them or
/// cannot be combined, a swept value, a grid point's parameters.
#[derive(Debug, thiserror::Error)]
pub enum SweepFlagError {
    #[error("--shard {k}/{n}: expected --sweep, --seeds or --figure basin beside it")]
    ShardAlone { k: usize, n: usize },
    /// A sweep flag, as given, without `--jsonl`.
    #[error("{0}: expected --jsonl FILE (or - for stdout) beside it")]
    NoJsonl(String),
    #[error("--shard {k}/{n}: cannot be combined with --merge (which joins the shards)")]
    ShardMerge { k: usize, n: usize },
    #[error("--merge {}: expected a file a shard wrote", .0.display())]
    NotAFile(PathBuf),
    #[error(
        "--merge {first}: cannot write --jsonl and {other} at once (sweep shards are joined \
         into --jsonl, basin shards into --json or --export)"
    )]
    JsonlBeside { first: String, other: &'static str },
    #[error("--jsonl {target}: expected another file than --merge {}", .merged.display())]
    MergeOverwritten { target: String, merged: PathBuf },
    #[error(
        "{0}: cannot be combined with --merge of basin documents (--json or --export); sweep \
         shards are joined into --jsonl"
    )]
    SweepBesideBasinMerge(String),
    #[error(
        "--merge {0}: expected --jsonl FILE (sweep shards) or --json/--export (basin shards) \
         beside it"
    )]
    MergeWithoutOutput(String),
    /// A flag of one run beside a sweep flag: why it has no place.
    #[error("{flag}: cannot be combined with {other} ({why})")]
    Beside {
        flag: String,
        other: &'static str,
        why: &'static str,
    },
    #[error("--sweep {text}: expected NAME=v1,v2,... with NAME one of {}", SWEPT.join(", "))]
    UnknownName { text: String },
    #[error("--sweep {text}: expected at least one value after {name}=")]
    NoValues { text: String, name: String },
    #[error("--sweep {text}: {name} is swept twice")]
    Twice { text: String, name: String },
    #[error("--sweep {text}: --{name} is given as a flag too; expected one of them")]
    AlsoFlag { text: String, name: String },
    /// A swept value its flag refuses: the flag's one line.
    #[error("--sweep {text}: {reason}")]
    Value { text: String, reason: String },
    #[error("--seeds {0}: expected A-B with integers A <= B, or a comma list of seeds")]
    Seeds(String),
    #[error("{}", flag_error(.0))]
    Param(ParamError),
    /// A grid point refused, at its swept values (`gamma=0.5 order=4`).
    #[error("--sweep {at}: {error}")]
    Point { at: String, error: Box<CliError> },
    /// The flags beside the sweep refused as any command line's.
    #[error(transparent)]
    Flags(Box<CliError>),
}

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

impl From<SweepFlagError> for String {
    fn from(error: SweepFlagError) -> Self {
        error.to_string()
    }
}
