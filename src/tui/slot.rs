//! One kind of background work as the app keeps it (gitui's `AsyncSingleJob` has the same
//! shape: one slot per kind of work, its latest result kept in it). A [`Slot`] holds the
//! kind's current generation, how many of its jobs are still to be answered, and its latest
//! result. A request takes a new generation and gives the job a [`Ticket`]: the worker asks
//! the ticket whether a later request (or a superseding change) has made the job stale, to
//! skip it or to stop it between chunks, and the app keeps an answer only if it is of the
//! current generation, so a stale result is never drawn.

use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};

/// What a job carries of its slot: the generation it was asked for in, and the slot's
/// current generation to compare it with.
#[derive(Debug, Clone)]
pub struct Ticket {
    generation: u64,
    current: Arc<AtomicU64>,
}

impl Ticket {
    /// The generation the job was asked for in (its outcome carries it back).
    pub fn generation(&self) -> u64 {
        self.generation
    }

    /// Whether the slot has moved on since (a later request, or the work superseded).
    pub fn is_stale(&self) -> bool {
        self.current.load(Ordering::Relaxed) != self.generation
    }
}

/// One kind of work: its current generation (shared with its jobs' tickets), the jobs not
/// yet answered, and the latest result of the current generation.
#[derive(Debug, Default)]
pub struct Slot<T> {
    current: Arc<AtomicU64>,
    pending: usize,
    latest: T,
    answers: Answers,
}

/// How the jobs of a slot were answered so far, for tests that check superseded work gives
/// way: skipped or stopped part-way (nothing came back), or run to the end only to be
/// dropped as stale.
#[derive(Debug, Default, Clone, Copy, PartialEq, Eq)]
pub struct Answers {
    pub stopped: u64,
    pub stale: u64,
}

impl<T> Slot<T> {
    /// A new request: a new generation (the jobs of older ones are stale from now on) and
    /// one job more pending; the ticket goes with the job.
    pub fn request(&mut self) -> Ticket {
        let generation = self.advance();
        self.pending += 1;
        Ticket {
            generation,
            current: Arc::clone(&self.current),
        }
    }

    /// Makes the work in flight stale without asking for new work.
    pub fn supersede(&mut self) {
        self.advance();
    }

    fn advance(&mut self) -> u64 {
        let generation = self.generation() + 1;
        self.current.store(generation, Ordering::Relaxed);
        generation
    }

    /// The current generation (0 before the first request).
    pub fn generation(&self) -> u64 {
        self.current.load(Ordering::Relaxed)
    }

    /// The jobs asked for and not yet answered, stale ones included.
    pub fn pending(&self) -> usize {
        self.pending
    }

    /// Whether a job is pending.
    pub fn busy(&self) -> bool {
        self.pending > 0
    }

    /// An answer of `generation` came back: one job fewer pending, and the latest result
    /// to update if the answer is current; None if it is stale (and so dropped).
    pub fn land(&mut self, generation: u64) -> Option<&mut T> {
        self.pending = self.pending.saturating_sub(1);
        let current = generation == self.generation();
        if !current {
            self.answers.stale += 1;
        }
        current.then_some(&mut self.latest)
    }

    /// An answer that brings nothing (a job skipped or stopped): one job fewer pending.
    pub fn skipped(&mut self) {
        self.pending = self.pending.saturating_sub(1);
        self.answers.stopped += 1;
    }

    /// How its jobs were answered so far.
    pub fn answers(&self) -> Answers {
        self.answers
    }

    /// Nothing pending will be answered (the worker is gone).
    pub fn abandon(&mut self) {
        self.pending = 0;
    }

    /// The latest result kept.
    pub fn latest(&self) -> &T {
        &self.latest
    }

    /// The latest result, to change without an answer (a map started).
    pub fn latest_mut(&mut self) -> &mut T {
        &mut self.latest
    }
}

impl<T: Default> Slot<T> {
    /// Forgets the latest result (a view closed, its parameters changed).
    pub fn clear(&mut self) {
        self.latest = T::default();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_stale_generation_is_dropped() {
        let mut slot = Slot::<Option<&str>>::default();
        let first = slot.request();
        let second = slot.request();
        assert!(first.is_stale(), "a later request makes the first stale");
        assert!(!second.is_stale());
        assert!(slot.land(first.generation()).is_none(), "stale: dropped");
        assert_eq!(*slot.latest(), None);
        *slot.land(second.generation()).expect("current") = Some("second");
        assert_eq!(*slot.latest(), Some("second"));
        // superseded without a new request: the answer in flight is stale too
        let third = slot.request();
        slot.supersede();
        assert!(third.is_stale());
        assert!(slot.land(third.generation()).is_none());
        assert_eq!(slot.generation(), 4);
    }

    #[test]
    fn the_pending_count_returns_to_zero() {
        let mut slot = Slot::<Option<u32>>::default();
        assert!(!slot.busy());
        let tickets: Vec<Ticket> = (0..3).map(|_| slot.request()).collect();
        assert_eq!(slot.pending(), 3);
        // every answer counts, stale or current, a result or nothing
        slot.land(tickets[0].generation());
        slot.skipped();
        assert!(slot.busy());
        slot.land(tickets[2].generation());
        assert_eq!(slot.pending(), 0);
        assert!(!slot.busy());
        // an answer too many (after abandon) does not wrap around
        slot.request();
        slot.abandon();
        assert_eq!(slot.pending(), 0);
        slot.skipped();
        assert_eq!(slot.pending(), 0);
    }

    #[test]
    fn the_latest_result_is_kept() {
        let mut slot = Slot::<Option<u32>>::default();
        let one = slot.request();
        *slot.land(one.generation()).expect("current") = Some(1);
        // a new request does not clear what is shown meanwhile, and its stale
        // predecessor's late answer does not replace it
        let two = slot.request();
        let three = slot.request();
        assert_eq!(*slot.latest(), Some(1));
        assert!(slot.land(two.generation()).is_none());
        assert_eq!(*slot.latest(), Some(1));
        *slot.land(three.generation()).expect("current") = Some(3);
        assert_eq!(*slot.latest(), Some(3));
        // superseding makes work stale but keeps the result until it is cleared
        slot.supersede();
        assert_eq!(*slot.latest(), Some(3));
        slot.clear();
        assert_eq!(*slot.latest(), None);
    }
}
