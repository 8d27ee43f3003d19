//! What the Score-life machinery needs of a controlled system.
//!
//! Everything above this trait (`ScoreLife`, the controllers, `Episode`) is generic over it
//! and monomorphised, so a rollout step of a concrete system is a direct, inlinable call.

use serde::Serialize;
use std::fmt::Debug;

/// A deterministic system whose M actions are numbered 0..M-1 (κ is the identity), so an
/// action is a base-M digit of a life value.
pub trait System: Copy + Debug + PartialEq + Send + Sync {
    /// A state; its coordinates are what a quadratic stage cost weighs.
    type State: Copy + Debug + PartialEq + Send + Sync + Serialize + AsRef<[f64]>;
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
    /// Whether the episode ends in this state.
    fn terminated(&self, state: &Self::State) -> bool;
    /// The steps after which an episode is cut off without terminating.
    fn max_episode_steps(&self) -> usize;
    /// The initial state an episode with this seed starts from.
    fn reset(&self, seed: u64) -> Self::State;
    /// A short name for an action, for people (the cart-pole's force in newtons).
    fn action_label(&self, action: u8) -> String;
}
