//! What the Score-life machinery needs of a controlled system, and what people need to
//! know of it (its coordinates, their units and limits, its time step).
//!
//! The rollouts (`ScoreLife`, its lanes, the controllers' inner loops) are generic over
//! [`System`] and monomorphised, so a step of a concrete system is a direct, inlinable
//! call. Above them a system chosen at run time is one [`crate::model::Model`].

use crate::coords::Coords;
use crate::table::Table;
use serde::Serialize;
use std::fmt::Debug;

pub use crate::spec::{Coordinate, Range, Spec};

/// A deterministic system whose M actions are numbered 0..M-1 (κ is the identity), so an
/// action is a base-M digit of a life value.
pub trait System: Copy + Debug + PartialEq + Send + Sync + 'static {
    /// A state; its coordinates are what a quadratic stage cost weighs.
    type State: Copy + Debug + PartialEq + Send + Sync + Serialize + AsRef<[f64]>;
    /// Its id, coordinates and time step.
    fn spec(&self) -> &'static Spec;
    /// The typed state of these coordinates (as many as the spec has).
    fn state(&self, coords: &Coords) -> Self::State;
    /// M, the number of actions (2..=16): the base of the life-value digits.
    fn actions(&self) -> u8;
    /// x_{k+1} = f(x_k, u_k).
    fn step(&self, state: &Self::State, action: u8) -> Self::State;
    /// `L` independent steps, `states[i] = step(states[i], actions[i])` to the bit. A system
    /// may compute the lanes side by side (the CPU then overlaps their latencies and packs
    /// their arithmetic into vector registers); this default takes them one by one.
    #[inline]
    fn step_lanes<const L: usize>(&self, states: &mut [Self::State; L], actions: &[u8; L]) {
        for (state, &action) in states.iter_mut().zip(actions) {
            *state = self.step(state, action);
        }
    }
    /// `L` independent transitions: [`System::step_lanes`], with each one's reward and
    /// whether the state it reaches ends the episode, to the bit what [`System::reward`] and
    /// [`System::terminated`] give. A system whose reward needs its termination (or whose
    /// libm calls lanes overlap) computes them once here.
    #[inline]
    fn transition_lanes<const L: usize>(
        &self,
        states: &mut [Self::State; L],
        actions: &[u8; L],
    ) -> ([f64; L], [bool; L]) {
        let before = *states;
        self.step_lanes(states, actions);
        let rewards = std::array::from_fn(|i| self.reward(&before[i], actions[i], &states[i]));
        (rewards, states.map(|s| self.terminated(&s)))
    }
    /// Whether the episode ends in this state.
    fn terminated(&self, state: &Self::State) -> bool;
    /// Whether any state ends the episode. Rollouts of a system that never terminates all
    /// run to the horizon, so they step in full lanes whatever the cost.
    #[inline]
    fn can_terminate(&self) -> bool {
        true
    }
    /// Whether its rollouts seldom end before the horizon (a goal far away), so that more of
    /// them side by side pay for their bookkeeping.
    #[inline]
    fn seldom_terminates(&self) -> bool {
        false
    }
    /// The reward the environment gives for the transition `state --action--> next`.
    fn reward(&self, state: &Self::State, action: u8, next: &Self::State) -> f64;
    /// A bound on |reward| of every step from a state some step reached (the first step of a
    /// rollout may start anywhere), where the system has one: a rollout then stops once its
    /// later terms can no longer change its total, with the same bits (`settle::settled`).
    #[inline]
    fn reward_bound(&self) -> Option<f64> {
        None
    }
    /// A lower bound on the cost -r of every step taken (the reward negated), which the
    /// certified search continues a prefix's cost with ([`crate::bound`]): each system
    /// states its own, so no system borrows another's.
    fn least_reward_cost(&self) -> f64;
    /// Bounds on the magnitudes of the coordinates after one step, with any action, from any
    /// state whose coordinates are at most those of `bounds` in magnitude, where the system
    /// gives them. Each is the step's own floating-point formula evaluated on magnitudes
    /// (a difference becomes a sum, sin and cos become 1), so it bounds the computed step:
    /// rounding is monotone. Carried to the horizon they bound a quadratic cost's later
    /// terms, and a rollout under that cost stops once none of them can change its total
    /// (`settle::settled_under`), with the same bits.
    #[inline]
    fn step_bound(&self, bounds: &Self::State) -> Option<Self::State> {
        let _ = bounds;
        None
    }
    /// The steps after which an episode is cut off without terminating.
    fn max_episode_steps(&self) -> usize;
    /// The initial state an episode with this seed starts from.
    fn reset(&self, seed: u64) -> Self::State;
    /// A short name for an action, for people (the cart-pole's force in newtons).
    fn action_label(&self, action: u8) -> String;
    /// The table of a finite system, whose states are its indices (node values then
    /// step each state's tail once: `tables.rs`); None for a continuous one.
    fn table(&self) -> Option<&'static Table> {
        None
    }
    /// The table whose value-iteration sweeps V_n bound every n-step tail of S from below
    /// (the certified search's tails): a finite system's own, on indices or on distributions.
    fn tail_table(&self) -> Option<&'static Table> {
        self.table()
    }
    /// A tail bound at this state from one sweep's values: V(s) at an index state, sum_s d(s)
    /// V(s) on a distribution.
    #[inline]
    fn weigh(&self, state: &Self::State, values: &[f64]) -> f64 {
        values[(state.as_ref()[0] as usize).min(values.len() - 1)]
    }
    /// How many times a lone rollout's rounding margin this system's rollouts need (the
    /// sums over a distribution's entries round more than one table lookup).
    fn rounding_scale(&self) -> f64 {
        1.0
    }
}
