//! What the Score-life machinery needs of a controlled system.

/// A deterministic system with M actions, numbered 0..M-1 (κ is the identity).
pub trait System: Sync {
    type State: Copy + Send + Sync;
    /// The number of actions, M: the base of the life-value digits.
    const ACTIONS: u8;
    /// x_{k+1} = f(x_k, u_k).
    fn step(&self, state: &Self::State, action: u8) -> Self::State;
    /// Whether the episode ends in this state.
    fn terminated(&self, state: &Self::State) -> bool;
}
