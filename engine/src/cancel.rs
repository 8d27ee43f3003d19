//! The one way to stop work part-way: a [`Cancel`] token, a cheap handle on one flag that
//! whoever asked for the work sets ([`Cancel::cancel`]) and the work polls.
//!
//! Work that takes a token itself (a basin map between its cells) polls it directly. The
//! engine's own long loops (a batch of rollouts between its rayon chunks, the certified
//! search every 1,024 expansions, a finite system's node table between its blocks) poll
//! the token of the [`Cancel::watch`] they run in, so that the models, controllers and
//! figures above them need no parameter for it; a cancelled loop then leaves its whole
//! stack at once, back to `watch`, and nothing it computed is returned.

use std::cell::RefCell;
use std::panic::{self, AssertUnwindSafe};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

/// Whether the work it was given to should stop: set once by [`Cancel::cancel`], seen by
/// every clone. [`Cancel::NEVER`] (the default) is never set and costs nothing to poll.
#[derive(Debug, Clone, Default)]
pub struct Cancel(Option<Arc<AtomicBool>>);

thread_local! {
    /// The token of the [`Cancel::watch`] this thread runs in.
    static WATCHED: RefCell<Cancel> = const { RefCell::new(Cancel::NEVER) };
}

/// What a cancelled loop unwinds with, up to its [`Cancel::watch`].
struct Cancelled;

impl Cancel {
    /// A token nobody sets: the work runs to its end.
    pub const NEVER: Cancel = Cancel(None);

    /// A fresh token, not set.
    pub fn new() -> Self {
        Cancel(Some(Arc::new(AtomicBool::new(false))))
    }

    /// A token set already (work given it stops before it starts).
    pub fn cancelled() -> Self {
        let cancel = Cancel::new();
        cancel.cancel();
        cancel
    }

    /// Asks the work to stop (every clone sees it; a no-op on [`Cancel::NEVER`]).
    pub fn cancel(&self) {
        if let Some(flag) = &self.0 {
            flag.store(true, Ordering::Relaxed);
        }
    }

    /// Whether the work was asked to stop.
    #[inline]
    pub fn is_cancelled(&self) -> bool {
        self.0
            .as_ref()
            .is_some_and(|flag| flag.load(Ordering::Relaxed))
    }

    /// Runs `work` so that every engine loop it starts on this thread polls this token and
    /// gives up once it is set: `work` then ends at once with None. Work that ends on its
    /// own gives Some, even if the token was set meanwhile; a real panic stays a panic.
    pub fn watch<T>(&self, work: impl FnOnce() -> T) -> Option<T> {
        let previous = WATCHED.replace(self.clone());
        let result = panic::catch_unwind(AssertUnwindSafe(work));
        WATCHED.set(previous);
        match result {
            Ok(value) => Some(value),
            Err(payload) if payload.is::<Cancelled>() => None,
            Err(payload) => panic::resume_unwind(payload),
        }
    }

    /// The token of the [`Cancel::watch`] this thread runs in ([`Cancel::NEVER`] outside
    /// one), for a loop to poll from any of rayon's threads.
    pub(crate) fn watched() -> Cancel {
        WATCHED.with_borrow(Clone::clone)
    }

    /// Leaves the loop's stack if the token is set, back to its [`Cancel::watch`] (call it
    /// on the thread that `watch` runs on, where the loop began).
    pub(crate) fn give_up_if_cancelled(&self) {
        if self.is_cancelled() {
            // resume_unwind: no panic message, straight back to `watch`
            panic::resume_unwind(Box::new(Cancelled));
        }
    }
}
