//! Heavy work off the UI thread. A [`Job`] is one kind of work with its own output type;
//! the app asks for one through its kind's typed [`Slot`] (`tui::slot`), whose [`Cancel`]
//! token goes with it, and says what to do with the output once it is back. One
//! std::thread runs the jobs in turn: a job whose token is set before it starts is skipped,
//! and a running one stops between chunks of its rollouts (the engine polls the token the
//! job is watched by, [`Cancel::watch`]), so a superseded order-24 curve gives way in a
//! fraction of a second. An answer whose token is set by the time it is taken in is
//! dropped, so a stale result is never drawn.

use crate::engine::cancel::Cancel;
use crate::tui::slot::{Answers, Slot, Tally};
pub use crate::tui::slot::{Job, Kind};
use std::collections::HashMap;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{self, Receiver, RecvTimeoutError, Sender, TryRecvError};
use std::sync::{Arc, Mutex, PoisonError};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

/// What the app does with an output that came back.
type Landing<T> = Box<dyn FnOnce(&mut T) + Send>;

/// A job's work as the worker thread runs it: the landing of its output, or None if it
/// stopped part-way.
type Work<T> = Box<dyn FnOnce(&Cancel) -> Option<Landing<T>> + Send>;

/// A job as the worker thread sees it: its kind, its token, and the work, which gives
/// the landing of its output (None: stopped part-way).
struct Task<T> {
    kind: Kind,
    cancel: Cancel,
    work: Work<T>,
}

/// A job's answer: its output to land, or nothing (skipped, or stopped part-way).
struct Answer<T> {
    kind: Kind,
    cancel: Cancel,
    landing: Option<Landing<T>>,
}

/// An answer taken in: what it changes in the app (nothing if it was skipped, stopped or
/// stale).
pub struct Reply<T>(Option<Landing<T>>);

impl<T> Reply<T> {
    /// Lands the output in the app.
    pub fn apply(self, app: &mut T) {
        if let Some(landing) = self.0 {
            landing(app);
        }
    }
}

/// The worker thread, its two channels and the count of each kind's jobs in flight. The
/// app it answers is `T`. Dropping it stops the current job and ends the thread, without
/// waiting past a moment for it (the program is ending).
pub struct Worker<T> {
    tasks: Option<Sender<Task<T>>>,
    answers: Receiver<Answer<T>>,
    thread: Option<JoinHandle<()>>,
    shared: Arc<Shared>,
    tallies: HashMap<Kind, Tally>,
}

/// What the app and the worker thread both see besides the jobs' tokens.
#[derive(Default)]
struct Shared {
    /// Set when the worker is dropped: everything stops.
    closing: AtomicBool,
    /// The token of the job in hand, which closing sets.
    running: Mutex<Cancel>,
}

/// How long dropping the worker waits for its thread to end.
const CLOSING_WAIT: Duration = Duration::from_millis(500);

impl<T: 'static> Default for Worker<T> {
    fn default() -> Self {
        Self::spawn()
    }
}

impl<T: 'static> Worker<T> {
    pub fn spawn() -> Self {
        let (task_tx, task_rx) = mpsc::channel::<Task<T>>();
        let (answer_tx, answer_rx) = mpsc::channel::<Answer<T>>();
        let shared = Arc::new(Shared::default());
        let thread = {
            let shared = Arc::clone(&shared);
            std::thread::Builder::new()
                .name("scorelife-worker".into())
                .spawn(move || serve(&task_rx, &answer_tx, &shared))
                .expect("cannot start the worker thread")
        };
        Self {
            tasks: Some(task_tx),
            answers: answer_rx,
            thread: Some(thread),
            shared,
            tallies: HashMap::new(),
        }
    }

    /// Asks for `job` through its slot (older jobs of the slot are stale from now on);
    /// `land` takes its output into the app when it comes back current.
    pub fn submit<J: Job>(
        &mut self,
        slot: &mut Slot<J>,
        job: J,
        land: impl FnOnce(&mut T, J::Output) + Send + 'static,
    ) {
        let cancel = slot.request();
        self.tallies.entry(J::KIND).or_default().pending += 1;
        let work = move |cancel: &Cancel| {
            let output = job.run(cancel)?;
            Some(Box::new(move |app: &mut T| land(app, output)) as Landing<T>)
        };
        if let Some(tasks) = &self.tasks {
            // a closed channel means the worker is gone (it panicked); the app then
            // sees no answer and reports the work as lost through `recv`
            let _ = tasks.send(Task {
                kind: J::KIND,
                cancel,
                work: Box::new(work),
            });
        }
    }
}

impl<T> Worker<T> {
    /// An answer if one is ready; Err when the worker has died.
    pub fn try_recv(&mut self) -> Result<Option<Reply<T>>, String> {
        match self.answers.try_recv() {
            Ok(answer) => Ok(Some(self.take(answer))),
            Err(TryRecvError::Empty) => Ok(None),
            Err(TryRecvError::Disconnected) => Err("the worker thread stopped".into()),
        }
    }

    /// Waits up to `timeout` for an answer; Err when the worker has died.
    pub fn recv_timeout(&mut self, timeout: Duration) -> Result<Option<Reply<T>>, String> {
        match self.answers.recv_timeout(timeout) {
            Ok(answer) => Ok(Some(self.take(answer))),
            Err(RecvTimeoutError::Timeout) => Ok(None),
            Err(RecvTimeoutError::Disconnected) => Err("the worker thread stopped".into()),
        }
    }

    /// An answer counted (one job of its kind fewer pending), and its landing kept only if
    /// the job is still current.
    fn take(&mut self, answer: Answer<T>) -> Reply<T> {
        let tally = self.tallies.entry(answer.kind).or_default();
        tally.pending = tally.pending.saturating_sub(1);
        match answer.landing {
            None => {
                tally.answers.stopped += 1;
                Reply(None)
            }
            Some(_) if answer.cancel.is_cancelled() => {
                tally.answers.stale += 1;
                Reply(None)
            }
            landing => Reply(landing),
        }
    }

    /// Whether jobs of `kind` are pending, stale ones included.
    pub fn busy_with(&self, kind: Kind) -> bool {
        self.tallies.get(&kind).is_some_and(|t| t.pending > 0)
    }

    /// Whether any job is pending.
    pub fn busy(&self) -> bool {
        self.tallies.values().any(|t| t.pending > 0)
    }

    /// How the jobs of `kind` were answered so far.
    pub fn answers(&self, kind: Kind) -> Answers {
        self.tallies
            .get(&kind)
            .map(|t| t.answers)
            .unwrap_or_default()
    }

    /// The worker is gone: nothing pending will be answered.
    pub fn abandon(&mut self) {
        for tally in self.tallies.values_mut() {
            tally.pending = 0;
        }
    }

    /// Asks the job in hand to stop and waits up to `CLOSING_WAIT` for the thread to end:
    /// whether it ended (the job stopped at its next chunk). A part that does not check (a
    /// sequential step of a figure) is not waited for: the thread ends with the process.
    pub fn close(&mut self) -> bool {
        self.close_within(CLOSING_WAIT)
    }

    /// [`Worker::close`], waiting up to `wait` (a test on a loaded machine waits longer
    /// than a user quitting would).
    pub fn close_within(&mut self, wait: Duration) -> bool {
        self.shared.closing.store(true, Ordering::Relaxed);
        self.shared.running().cancel();
        self.tasks.take();
        let Some(thread) = self.thread.take() else {
            return true;
        };
        let start = Instant::now();
        while !thread.is_finished() && start.elapsed() < wait {
            std::thread::sleep(Duration::from_millis(2));
        }
        let ended = thread.is_finished();
        if ended {
            let _ = thread.join();
        }
        ended
    }
}

impl<T> Drop for Worker<T> {
    fn drop(&mut self) {
        self.close();
    }
}

impl Shared {
    fn running(&self) -> std::sync::MutexGuard<'_, Cancel> {
        self.running.lock().unwrap_or_else(PoisonError::into_inner)
    }

    fn closing(&self) -> bool {
        self.closing.load(Ordering::Relaxed)
    }
}

fn serve<T>(tasks: &Receiver<Task<T>>, answers: &Sender<Answer<T>>, shared: &Shared) {
    while let Ok(Task { kind, cancel, work }) = tasks.recv() {
        // the job in hand is the one closing stops; closing sets the flag first and then
        // this token, so a job taken in meanwhile sees one or the other
        *shared.running() = cancel.clone();
        let landing = if shared.closing() || cancel.is_cancelled() {
            None
        } else {
            cancel.watch(|| work(&cancel)).flatten()
        };
        if answers
            .send(Answer {
                kind,
                cancel,
                landing,
            })
            .is_err()
        {
            return;
        }
    }
}
