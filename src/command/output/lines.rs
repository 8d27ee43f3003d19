//! Results written a line at a time (a sweep's rows), each complete line kept even on a
//! fatal signal.

use super::paths::{Place, place};
use super::stdout::{exit_by_sigpipe, stdout_was_closed};
use super::temporary::{Temporary, temporaries};
use super::{OutputError, Target, Why};
use std::fs::{self, File, OpenOptions};
use std::io::{self, Write};
use std::path::PathBuf;
use std::sync::Mutex;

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
pub(super) fn persist_line_files() {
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
    pub fn lines(&self, flag: &str) -> Result<Lines, OutputError> {
        let shown = match self {
            Target::Stdout => format!("--{flag} -"),
            Target::File(path) => format!("--{flag} {}", path.display()),
        };
        let fail = |e: io::Error| OutputError::At {
            at: shown.clone(),
            why: Why::Write(e),
        };
        let sink = match self {
            Target::Stdout if stdout_was_closed() => {
                return Err(OutputError::At {
                    at: shown,
                    why: Why::StdoutClosed,
                });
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
    pub fn write_line(&mut self, line: &[u8]) -> Result<(), OutputError> {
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

    fn failed(&self, e: io::Error) -> OutputError {
        if matches!(self.sink, LineSink::Stdout) && e.kind() == io::ErrorKind::BrokenPipe {
            exit_by_sigpipe();
        }
        OutputError::At {
            at: self.shown.clone(),
            why: Why::Write(e),
        }
    }

    /// Every line written: a regular file is synced and renamed into place.
    pub fn finish(mut self) -> Result<(), OutputError> {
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
