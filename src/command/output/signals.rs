//! Fatal signals in the headless modes: the temporary files removed (a line file's lines
//! kept) before the process ends as the signal would end it.

use super::OutputError;
use super::lines::persist_line_files;
use super::temporary::remove_temporaries;
use std::io;
use std::sync::Arc;

/// From now on SIGINT, SIGTERM, SIGHUP and SIGQUIT remove the temporary files before ending the
/// process as the signal would (a signal the process was started ignoring stays ignored,
/// so `nohup` still works). For the headless modes; the explorer handles signals itself.
pub fn remove_temporaries_on_signal() -> Result<(), OutputError> {
    static WATCHING: std::sync::OnceLock<Result<(), Arc<io::Error>>> = std::sync::OnceLock::new();
    WATCHING
        .get_or_init(|| watch_signals().map_err(Arc::new))
        .clone()
        .map_err(OutputError::Signals)
}

fn watch_signals() -> io::Result<()> {
    use signal_hook::consts::{SIGHUP, SIGINT, SIGQUIT, SIGTERM};
    let wanted: Vec<i32> = [SIGINT, SIGTERM, SIGHUP, SIGQUIT]
        .into_iter()
        .filter(|&signal| !ignored(signal))
        .collect();
    let mut signals = signal_hook::iterator::Signals::new(&wanted)?;
    std::thread::Builder::new()
        .name("scorelife-signals".into())
        .spawn(move || {
            if let Some(signal) = signals.forever().next() {
                persist_line_files();
                remove_temporaries();
                let _ = signal_hook::low_level::emulate_default_handler(signal);
                std::process::exit(128 + signal);
            }
        })
        .map(drop)
}

/// Whether `signal` is ignored (as `nohup` leaves SIGHUP).
pub fn ignored(signal: i32) -> bool {
    // SAFETY: sigaction with a null new action only reads the current one.
    unsafe {
        let mut old: libc::sigaction = std::mem::zeroed();
        libc::sigaction(signal, std::ptr::null(), &mut old) == 0
            && old.sa_sigaction == libc::SIG_IGN
    }
}
