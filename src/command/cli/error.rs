//! Why a command line asks for nothing that can run, as the one line `main` prints: a
//! parameter's value, a `--params` file, a theme, an output path, or flags that need
//! another beside them or cannot be combined.

use super::one_line::flag_error;
use super::params_file::ParamsFileError;
use super::sweep_flags::SweepFlagError;
use crate::analysis::basin::BadRange;
use crate::analysis::dp::NoTable;
use crate::analysis::feedback::NotStochastic;
use crate::command::output::OutputError;
use crate::engine::params::ParamError;
use crate::present::theme::ThemeError;
use std::path::PathBuf;

/// A command line refused.
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    /// A parameter's value, as its flag gave it.
    #[error("{}", flag_error(.0))]
    Param(ParamError),
    /// A parameter's value, as the `--params` file gave it.
    #[error("--params {}: {}", .path.display(), flag_error(.error))]
    ParamFromFile { path: PathBuf, error: ParamError },
    /// A value refused by its flag's parser, in clap's words made one line (a typed value).
    #[error("{0}")]
    Value(String),
    #[error("--params {}: {error}", .path.display())]
    ParamsFile {
        path: PathBuf,
        error: ParamsFileError,
    },
    #[error(transparent)]
    Theme(#[from] ThemeError),
    #[error(transparent)]
    Output(#[from] OutputError),
    #[error(transparent)]
    Sweep(#[from] SweepFlagError),
    #[error(transparent)]
    NoTable(#[from] NoTable),
    #[error(transparent)]
    NotStochastic(#[from] NotStochastic),
    #[error("--script {}: cannot be combined with {other}", .script.display())]
    ScriptBeside {
        script: PathBuf,
        other: &'static str,
    },
    #[error("--script {}: expected --snapshot FILE (or - for stdout) beside it", .0.display())]
    ScriptWithoutSnapshot(PathBuf),
    /// `--snapshot` or `--size` without `--script`.
    #[error("{0}: expected --script FILE beside it")]
    WithoutScript(&'static str),
    #[error(
        "--export-dir {}: cannot be combined with {other} (it is the folder of the \
         explorer's e key; --export takes the file's path)",
        .dir.display()
    )]
    ExportDirBeside { dir: PathBuf, other: &'static str },
    #[error("--figure basin: expected --export FILE.svg or --json FILE beside it")]
    BasinWithoutOutput,
    #[error(
        "--shard {k}/{n}: cannot be combined with --export {} (a shard holds some rows of \
         the map; --merge the shards' --json into --export)",
        .path.display()
    )]
    ShardExport { k: usize, n: usize, path: PathBuf },
    #[error(
        "--json {0}: cannot be combined with --figure (a figure has no single curve; write \
         the curve with --export FILE.svg --json FILE)"
    )]
    JsonBesideFigure(String),
    #[error("--figure {0}: expected --export FILE.svg beside it")]
    FigureWithoutExport(&'static str),
    /// Two outputs to stdout: `--second -` after `--first -`.
    #[error("--{second} -: expected a file, stdout (-) is --{first}'s already")]
    StdoutTwice {
        first: &'static str,
        second: &'static str,
    },
    /// A value of the basin pair's partner controller refused.
    #[error(
        "{} (for the {partner} beside --controller {controller}); expected a value both \
         controllers take",
        flag_error(.error)
    )]
    Partner {
        error: ParamError,
        partner: &'static str,
        controller: &'static str,
    },
    #[error(
        "--merge {first}: cannot be combined with --figure {figure} (--merge joins --figure \
         basin shards)"
    )]
    MergeBesideFigure { first: String, figure: &'static str },
    #[error("{}: expected another file than --merge {}", .output.display(), .merged.display())]
    MergeOverwritten { output: PathBuf, merged: PathBuf },
    /// A basin flag (`--basin-x`, `--cells`) on a finite system.
    #[error(
        "{flag}: expected no grid on {system} (its basin map is every cell of the \
         board{beside})"
    )]
    GridOnBoard {
        flag: String,
        system: &'static str,
        beside: &'static str,
    },
    #[error("--{flag} {text}: {error}")]
    Range {
        flag: &'static str,
        text: String,
        error: BadRange,
    },
    #[error("{0}: expected --figure basin beside it")]
    GridWithoutBasin(String),
    #[error("--basin-y {0}: expected another variable than --basin-x's")]
    SameAxes(&'static str),
}

/// The one line, for the callers that report errors as text.
impl From<CliError> for String {
    fn from(error: CliError) -> Self {
        error.to_string()
    }
}
