//! How every computation crosses the boundary: on a rayon pool's thread with the GIL
//! released, the calling thread waking every [`SIGNAL_CHECK`] to let Python handle a
//! signal (Ctrl-C stops the work and raises KeyboardInterrupt), and a Rust panic arriving
//! as RuntimeError (PyO3's own PanicException derives from BaseException, which `except
//! Exception` would not catch).

use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use rayon::ThreadPool;
use scorelife::engine::cancel::Cancel;
use std::any::Any;
use std::collections::HashMap;
use std::panic::{self, AssertUnwindSafe};
use std::sync::mpsc::{self, Receiver, RecvTimeoutError};
use std::sync::{Arc, Mutex, OnceLock};
use std::time::Duration;

/// How often the waiting thread looks for a signal.
pub const SIGNAL_CHECK: Duration = Duration::from_millis(50);

/// Why the work gave no result.
#[derive(Debug)]
pub enum Failure {
    /// A value the command line would refuse: its one-line message (ValueError).
    Value(String),
    /// Anything else (RuntimeError).
    Runtime(String),
}

impl From<Failure> for PyErr {
    fn from(failure: Failure) -> Self {
        match failure {
            Failure::Value(message) => PyValueError::new_err(message),
            Failure::Runtime(message) => PyRuntimeError::new_err(message),
        }
    }
}

/// The pool of `threads` threads (None: rayon's default, one a core or
/// `RAYON_NUM_THREADS`), made on first use and kept: the command line runs its work on
/// such a pool too, so that the serial parts take one of its threads.
fn pool(threads: Option<usize>) -> PyResult<Arc<ThreadPool>> {
    static POOLS: OnceLock<Mutex<HashMap<usize, Arc<ThreadPool>>>> = OnceLock::new();
    let wanted = threads.unwrap_or(0);
    let mut pools = POOLS
        .get_or_init(Default::default)
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner());
    if let Some(pool) = pools.get(&wanted) {
        return Ok(pool.clone());
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(wanted)
        .thread_name(|i| format!("scorelife-{i}"))
        .build()
        .map(Arc::new)
        .map_err(|e| PyRuntimeError::new_err(format!("cannot start worker threads: {e}")))?;
    pools.insert(wanted, pool.clone());
    Ok(pool)
}

/// What a panic said, as text.
pub fn panic_message(payload: &(dyn Any + Send)) -> String {
    let what = payload
        .downcast_ref::<&str>()
        .map(|s| (*s).to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "no message".into());
    format!("scorelife: internal error (a Rust panic): {what}")
}

/// Runs `f` on the calling thread with a panic turned into RuntimeError: for the code
/// that converts arguments and results.
pub fn guarded<T>(f: impl FnOnce() -> PyResult<T>) -> PyResult<T> {
    panic::catch_unwind(AssertUnwindSafe(f))
        .unwrap_or_else(|payload| Err(PyRuntimeError::new_err(panic_message(payload.as_ref()))))
}

type Outcome<T> = std::thread::Result<Option<Result<T, Failure>>>;

/// Runs `work` on the pool of `threads` threads (None: one a core) with the GIL released;
/// the calling thread checks for signals every [`SIGNAL_CHECK`]. On a signal it cancels the
/// work's token (its batches look between their chunks, a basin map between cells), the
/// call waits for it to end and raises what the signal handler raised (KeyboardInterrupt
/// for Ctrl-C). A panic in the work is RuntimeError.
pub fn run<T, F>(py: Python<'_>, threads: Option<usize>, work: F) -> PyResult<T>
where
    T: Send + 'static,
    F: FnOnce(&Cancel) -> Result<T, Failure> + Send + 'static,
{
    let pool = pool(threads)?;
    // set by this thread on a signal, polled by the work
    let cancel = Cancel::new();
    let (sender, receiver) = mpsc::sync_channel::<Outcome<T>>(1);
    let watched = cancel.clone();
    pool.spawn(move || {
        let outcome = panic::catch_unwind(AssertUnwindSafe(|| watched.watch(|| work(&watched))));
        // the caller waits for this send; it fails only if the caller is gone
        let _ = sender.send(outcome);
    });
    let mut receiver = receiver;
    loop {
        let (received, back) = wait(py, receiver, Some(SIGNAL_CHECK));
        receiver = back;
        match received {
            Ok(outcome) => return result(outcome),
            Err(RecvTimeoutError::Timeout) => {
                if let Err(signalled) = py.check_signals() {
                    cancel.cancel();
                    // the work stops soon: wait for it, so no thread goes on computing
                    let _ = wait(py, receiver, None);
                    return Err(signalled);
                }
            }
            Err(RecvTimeoutError::Disconnected) => {
                return Err(PyRuntimeError::new_err(
                    "scorelife: internal error: the computation ended without a result",
                ));
            }
        }
    }
}

/// Waits with the GIL released (`None`: until the work ends); the receiver comes back.
fn wait<T: Send>(
    py: Python<'_>,
    receiver: Receiver<T>,
    timeout: Option<Duration>,
) -> (Result<T, RecvTimeoutError>, Receiver<T>) {
    py.detach(move || {
        let received = match timeout {
            Some(timeout) => receiver.recv_timeout(timeout),
            None => receiver.recv().map_err(|_| RecvTimeoutError::Disconnected),
        };
        (received, receiver)
    })
}

fn result<T>(outcome: Outcome<T>) -> PyResult<T> {
    match outcome {
        Ok(Some(Ok(value))) => Ok(value),
        Ok(Some(Err(failure))) => Err(failure.into()),
        Ok(None) => Err(PyRuntimeError::new_err(
            "scorelife: the computation was stopped",
        )),
        Err(payload) => Err(PyRuntimeError::new_err(panic_message(payload.as_ref()))),
    }
}
