//! Why the explorer or a key script stopped without its result, or the view was not exported:
//! each one line (`main` prints the first two with exit status 2, the status line the third;
//! a key script's bad line names the file, the line and its text).

use crate::command::expected::Expected;
use crate::command::guard::MemoryError;
use crate::command::output::{NotWritten, OutputError};
use crate::present::svg::SvgError;
use crate::present::theme::ThemeError;
use std::path::PathBuf;

/// Why the explorer (or a replay) ended.
#[derive(Debug, thiserror::Error)]
pub enum ExplorerError {
    #[error("stdout is closed: the explorer draws its screen there; expected a terminal")]
    StdoutClosed,
    #[error("cannot watch signals: {0}")]
    Signals(std::io::Error),
    #[error("cannot open the terminal: {0}")]
    Open(std::io::Error),
    #[error("the terminal hung up")]
    HungUp,
    /// Reading events or drawing failed (the backend's own words).
    #[error("terminal: {0}")]
    Terminal(String),
    /// The replay's virtual terminal failed (never, in practice).
    #[error("--script: virtual terminal: {0}")]
    Virtual(String),
    #[error(transparent)]
    Memory(#[from] MemoryError),
    #[error(transparent)]
    Script(#[from] ScriptError),
    #[error(transparent)]
    Output(#[from] OutputError),
    #[error(transparent)]
    Theme(#[from] ThemeError),
}

/// Why a key script was not replayed: the file, or one of its lines.
#[derive(Debug, thiserror::Error)]
pub enum ScriptError {
    #[error("--script {}: is a directory, expected a file", .0.display())]
    Directory(PathBuf),
    #[error("--script {}: no such file", .0.display())]
    Missing(PathBuf),
    #[error("--script {}: cannot read: {error}", .path.display())]
    Unreadable {
        path: PathBuf,
        error: std::io::Error,
    },
    /// A bad line, shown shortened.
    #[error("--script {name}: line {number}: {line:?}: {problem}")]
    Line {
        name: String,
        number: usize,
        line: String,
        problem: LineError,
    },
}

/// What is wrong with one line of a key script.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum LineError {
    #[error("expected wait N with N a positive integer")]
    WaitCount,
    #[error("expected resize WxH")]
    ResizeSize,
    #[error(transparent)]
    Size(#[from] Expected),
    #[error("expected wheel up COL ROW or wheel down COL ROW")]
    Wheel,
    /// A cell outside the largest screen, or not two whole numbers.
    #[error(
        "expected a column and a row, whole numbers, the column 0..={} and the row 0..={} (click 40 12)",
        .columns - 1,
        .rows - 1
    )]
    Cell { columns: u16, rows: u16 },
    #[error(
        "expected a key (space, enter, esc, left, right, up, down, tab, backspace, ctrl-c, \
         or one character), wait, wait N, resize WxH, click COL ROW, or wheel up|down COL ROW"
    )]
    Unknown,
}

/// Why the view was not exported: the status line's (or the prompt's) words.
#[derive(Debug, thiserror::Error)]
pub enum ExportError {
    /// The prompt's path is no `.svg` file.
    #[error("expected a file name ending in .svg")]
    NotSvg,
    /// The figure shown, not built yet.
    #[error("export: figure {0} is not built yet")]
    NotBuilt(&'static str),
    #[error("export: no basin map")]
    NoBasin,
    #[error("export: no self-similarity result at this step")]
    NoSelfSim,
    #[error("export: no curve yet")]
    NoCurve,
    /// The view cannot be drawn.
    #[error("export: {0}")]
    Drawing(#[from] SvgError),
    #[error(transparent)]
    Output(#[from] OutputError),
    #[error(transparent)]
    NotWritten(#[from] NotWritten),
}
