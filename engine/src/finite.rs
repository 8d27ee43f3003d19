//! What the finite systems (CliffWalking-v1, Taxi-v4, FrozenLake-v1, ...) share: a state is
//! one index s in 0..N, written as the one coordinate `[s]`; an action's outcomes are a list
//! of table entries (the probability, the next state, the reward, whether the transition
//! terminates), built as gymnasium builds its `P` table, in its order with its duplicates.
//! On a deterministic table each list has one entry and a rollout step is one lookup.
//!
//! The rules as decided: docs/design.md §14.

use crate::coords::Coords;
use crate::system::{Coordinate, Spec, System};

/// The table's types, kept below [`System`] (whose finite paths read a table) and used
/// here to build and step the finite systems.
pub use crate::table::{FIXED_RULES, Outcome, Table};

/// The one coordinate of a finite system's state: its index.
pub const INDEX: Coordinate = Coordinate {
    name: "s",
    short: "s",
    symbol: "s",
    unit: "index",
    limit: None,
};

/// A finite system: its table, shared by every copy.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tabular {
    pub table: &'static Table,
}

/// A state's index (clamped into the table, so no coordinate can index past it).
#[inline]
pub fn index(state: &[f64; 1], states: usize) -> usize {
    (state[0] as usize).min(states - 1)
}

impl Tabular {
    #[inline]
    fn outcome(&self, state: &[f64; 1], action: u8) -> &Outcome {
        let t = self.table;
        let a = action.min(t.actions - 1);
        t.outcome(index(state, t.states()), a)
    }
}

impl System for Tabular {
    type State = [f64; 1];

    fn spec(&self) -> &'static Spec {
        self.table.spec
    }

    #[inline]
    fn state(&self, coords: &Coords) -> [f64; 1] {
        coords.to_array()
    }

    #[inline]
    fn actions(&self) -> u8 {
        self.table.actions
    }

    #[inline]
    fn step(&self, state: &[f64; 1], action: u8) -> [f64; 1] {
        [f64::from(self.outcome(state, action).next)]
    }

    /// A terminal state: one that some transition terminates into.
    #[inline]
    fn terminated(&self, state: &[f64; 1]) -> bool {
        self.table.terminal[index(state, self.table.states())]
    }

    /// gymnasium's reward for the transition from `state` under `action`.
    #[inline]
    fn reward(&self, state: &[f64; 1], action: u8, _: &[f64; 1]) -> f64 {
        self.outcome(state, action).reward
    }

    fn max_episode_steps(&self) -> usize {
        self.table.max_episode_steps
    }

    fn reset(&self, seed: u64) -> [f64; 1] {
        [self.table.reset(seed) as f64]
    }

    fn table(&self) -> Option<&'static Table> {
        Some(self.table)
    }

    /// The least -r in the table.
    fn least_reward_cost(&self) -> f64 {
        self.table
            .outcomes
            .iter()
            .fold(f64::INFINITY, |least, o| least.min(-o.reward))
    }

    fn action_label(&self, action: u8) -> String {
        self.table
            .labels
            .get(usize::from(action))
            .map_or_else(|| action.to_string(), |l| (*l).to_string())
    }
}
