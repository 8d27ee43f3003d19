//! One kind of background work as the app keeps it, typed by its job (gitui's
//! `AsyncSingleJob` has the same shape: one slot per kind, a newer request superseding an
//! older one). A [`Slot`] holds the [`Cancel`] token of its latest request: a new request
//! sets the one before, as does [`Slot::supersede`], so the worker skips a stale job or
//! stops it part-way, and an answer whose token is set is dropped, never drawn. What the
//! screen shows of the work is kept beside the slot, by the screen that shows it.

use crate::engine::cancel::Cancel;
use std::marker::PhantomData;

/// One kind of work the worker does (`tui::jobs` has the explorer's).
pub trait Job: Send + 'static {
    /// What comes back of it.
    type Output: Send + 'static;
    /// Its name, for what is in flight and how its jobs were answered.
    const KIND: Kind;
    /// Does the work; None when it stopped part-way because `cancel` was set (work that
    /// runs on rayon's threads, where the engine's polling does not reach, polls it itself).
    fn run(self, cancel: &Cancel) -> Option<Self::Output>;
}

/// The kinds of work, by name: the status line says which are in flight, and tests ask
/// how each kind's jobs were answered.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Kind {
    Curve,
    Fine,
    Decide,
    SelfSim,
    Figure,
    Basin,
    /// The certified minimum of S at the curve's state.
    Search,
}

/// The requests of one kind of job: the token of the latest one.
pub struct Slot<J> {
    current: Cancel,
    job: PhantomData<fn() -> J>,
}

impl<J> Default for Slot<J> {
    fn default() -> Self {
        Self {
            current: Cancel::NEVER,
            job: PhantomData,
        }
    }
}

impl<J: Job> Slot<J> {
    /// A new request: the work of older ones is stale from now on; the token goes with the
    /// job.
    pub fn request(&mut self) -> Cancel {
        self.current.cancel();
        self.current = Cancel::new();
        self.current.clone()
    }

    /// Makes the work in flight stale without asking for new work.
    pub fn supersede(&mut self) {
        self.current.cancel();
    }
}

/// How the jobs of a kind were answered so far, for tests that check superseded work gives
/// way: skipped or stopped part-way (nothing came back), or run to the end only to be
/// dropped as stale.
#[derive(Debug, Default, Clone, Copy, PartialEq, Eq)]
pub struct Answers {
    pub stopped: u64,
    pub stale: u64,
}

/// The jobs of a kind not yet answered, and how the others were.
#[derive(Debug, Default, Clone, Copy, PartialEq, Eq)]
pub struct Tally {
    pub pending: usize,
    pub answers: Answers,
}

#[cfg(test)]
mod tests {
    use super::*;

    struct Probe;

    impl Job for Probe {
        type Output = ();
        const KIND: Kind = Kind::Curve;
        fn run(self, _: &Cancel) -> Option<()> {
            Some(())
        }
    }

    #[test]
    fn a_newer_request_supersedes_an_older_one() {
        let mut slot = Slot::<Probe>::default();
        let first = slot.request();
        let second = slot.request();
        assert!(
            first.is_cancelled(),
            "a later request makes the first stale"
        );
        assert!(!second.is_cancelled());
        // superseded without a new request: the work in flight is stale too
        slot.supersede();
        assert!(second.is_cancelled());
        let third = slot.request();
        assert!(!third.is_cancelled());
        // superseding with nothing asked for changes nothing
        let mut idle = Slot::<Probe>::default();
        idle.supersede();
        assert!(!idle.request().is_cancelled());
    }
}
