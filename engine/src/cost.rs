//! Stage costs g(x_k, u_k); both depend on the action through x_{k+1} = f(x_k, u_k).
//!
//! The two costs as decided: docs/design.md §2.

use crate::coords::{Coords, MAX_DIM};
use crate::system::System;
use serde::Serialize;

#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Cost {
    /// x_{k+1}^T diag(q) x_{k+1}, one weight per coordinate of the system's state (the
    /// parameters check the count); never stops early.
    Quadratic { q: Coords },
    /// -1 for every step taken (the terminating one included); a terminated state is
    /// absorbing with cost 0, so rollouts stop there.
    Alive,
    /// -r, the negative of the reward the environment gives for the transition (the
    /// terminating one included); a terminated state is absorbing with cost 0.
    Reward,
}

/// The paper's weights on the cart-pole's (x, x_dot, theta, theta_dot).
pub const PAPER_Q: Coords = Coords::of([2.0, 1.0, 8.0, 1.0]);

impl Cost {
    /// g for the step `state --action--> next` of `system` (the weights apply to the
    /// coordinates of `next` in order, summed left to right).
    #[inline]
    pub fn stage<S: System>(
        &self,
        system: &S,
        state: &S::State,
        action: u8,
        next: &S::State,
    ) -> f64 {
        match self {
            Cost::Quadratic { q } => {
                let next = next.as_ref();
                Self::quadratic(&q.to_array::<MAX_DIM>()[..next.len()], next)
            }
            Cost::Alive => Self::ALIVE,
            Cost::Reward => -system.reward(state, action, next),
        }
    }

    /// The alive cost's stage cost.
    pub const ALIVE: f64 = -1.0;

    /// x^T diag(q) x, the terms summed left to right; `q` has a weight for each
    /// coordinate of `next`.
    #[inline]
    pub fn quadratic(q: &[f64], next: &[f64]) -> f64 {
        debug_assert_eq!(q.len(), next.len(), "a weight for every coordinate");
        match (q, next) {
            ([p, q, r, s], [a, b, c, d]) => p * a * a + q * b * b + r * c * c + s * d * d,
            _ => {
                let mut terms = q.iter().zip(next).map(|(w, x)| w * x * x);
                let first = terms.next().unwrap_or(0.0);
                terms.fold(first, |sum, term| sum + term)
            }
        }
    }

    /// Whether a terminated state ends the rollout (cost 0 from there on).
    #[inline]
    pub fn stops_at_termination(&self) -> bool {
        matches!(self, Cost::Alive | Cost::Reward)
    }

    pub fn name(&self) -> &'static str {
        match self {
            Cost::Quadratic { .. } => "quadratic",
            Cost::Alive => "alive",
            Cost::Reward => "reward",
        }
    }
}
