//! Results written to stdout (`-`): a stdout closed from the start is an error, a reader
//! that went away a quiet exit by SIGPIPE.

use super::temporary::remove_temporaries;
use super::{OutputError, Why};
use std::io::{self, BufWriter, Write};

/// Writes `bytes` to stdout for `what` (`--completions bash`, `--man`), which the errors
/// name: a closed stdout is an error, a reader gone a quiet exit (as for `-` targets).
pub fn write_to_stdout(what: &str, bytes: &[u8]) -> Result<(), OutputError> {
    write_stdout(what, |out| out.write_all(bytes))
}

pub(super) fn write_stdout(
    what: &str,
    write: impl FnOnce(&mut dyn Write) -> io::Result<()>,
) -> Result<(), OutputError> {
    let at = || what.to_string();
    let fail = |e: io::Error| {
        if e.kind() == io::ErrorKind::BrokenPipe {
            exit_by_sigpipe();
        }
        OutputError::At {
            at: at(),
            why: Why::WriteStdout(e),
        }
    };
    if stdout_was_closed() {
        return Err(OutputError::At {
            at: at(),
            why: Why::StdoutClosed,
        });
    }
    let mut out = BufWriter::new(io::stdout().lock());
    write(&mut out).and_then(|()| out.flush()).map_err(fail)
}

/// Whether stdout was closed when the process started (`>&-`). Rust's runtime opens the
/// null device in place of a closed standard stream before `main`, so output would vanish
/// silently; this is seen earlier, by a constructor the loader runs before the runtime.
pub fn stdout_was_closed() -> bool {
    STDOUT_CLOSED_AT_START.load(std::sync::atomic::Ordering::Relaxed)
}

static STDOUT_CLOSED_AT_START: std::sync::atomic::AtomicBool =
    std::sync::atomic::AtomicBool::new(false);

/// Run by the dynamic loader from `.init_array`, before Rust's runtime starts.
#[cfg(target_os = "linux")]
#[used]
#[unsafe(link_section = ".init_array")]
static SEE_STDOUT_AT_START: extern "C" fn() = {
    extern "C" fn see_stdout() {
        // SAFETY: F_GETFD only asks whether the descriptor is open.
        let closed = unsafe { libc::fcntl(libc::STDOUT_FILENO, libc::F_GETFD) } == -1;
        STDOUT_CLOSED_AT_START.store(closed, std::sync::atomic::Ordering::Relaxed);
    }
    see_stdout
};

/// The reader of stdout went away: end as a filter killed by SIGPIPE does, silently
/// (Rust ignores SIGPIPE, so the write failed with EPIPE instead).
pub(super) fn exit_by_sigpipe() -> ! {
    remove_temporaries();
    // SAFETY: restoring the default action and raising the signal ends the process.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
        libc::raise(libc::SIGPIPE);
    }
    std::process::exit(141)
}
