//! gymnasium's CartPole-v1, operation for operation, so that every f64 agrees bit for bit.

use crate::rng::{numpy_pcg64, uniform};
use crate::system::System;

/// (x, x_dot, theta, theta_dot).
pub type State = [f64; 4];

pub const GRAVITY: f64 = 9.8;
pub const MASS_CART: f64 = 1.0;
pub const MASS_POLE: f64 = 0.1;
pub const HALF_LENGTH: f64 = 0.5;
pub const FORCE: f64 = 10.0;
pub const TAU: f64 = 0.02;
/// |x| beyond this terminates the episode.
pub const X_LIMIT: f64 = 2.4;
/// |theta| beyond this (12 degrees) terminates the episode.
pub const THETA_LIMIT: f64 = 12.0 * 2.0 * std::f64::consts::PI / 360.0;
/// gymnasium's TimeLimit for CartPole-v1.
pub const MAX_EPISODE_STEPS: usize = 500;

const TOTAL_MASS: f64 = MASS_POLE + MASS_CART;
const POLEMASS_LENGTH: f64 = MASS_POLE * HALF_LENGTH;

#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct CartPole;

impl CartPole {
    /// The state of `env.reset(seed=seed)`: four draws uniform in [-0.05, 0.05).
    pub fn reset(seed: u64) -> State {
        let mut rng = numpy_pcg64(seed, &[]);
        std::array::from_fn(|_| uniform(&mut rng, -0.05, 0.05))
    }
}

impl System for CartPole {
    type State = State;
    const ACTIONS: u8 = 2;

    /// Explicit Euler with every product in gymnasium's order (no reassociation, no FMA).
    #[inline]
    fn step(&self, state: &State, action: u8) -> State {
        let [x, x_dot, theta, theta_dot] = *state;
        let force = if action == 1 { FORCE } else { -FORCE };
        let cos_theta = theta.cos();
        let sin_theta = theta.sin();
        let temp = (force + POLEMASS_LENGTH * (theta_dot * theta_dot) * sin_theta) / TOTAL_MASS;
        let theta_acc = (GRAVITY * sin_theta - cos_theta * temp)
            / (HALF_LENGTH * (4.0 / 3.0 - MASS_POLE * (cos_theta * cos_theta) / TOTAL_MASS));
        let x_acc = temp - POLEMASS_LENGTH * theta_acc * cos_theta / TOTAL_MASS;
        [
            x + TAU * x_dot,
            x_dot + TAU * x_acc,
            theta + TAU * theta_dot,
            theta_dot + TAU * theta_acc,
        ]
    }

    #[inline]
    fn terminated(&self, state: &State) -> bool {
        let [x, _, theta, _] = *state;
        !(-X_LIMIT..=X_LIMIT).contains(&x) || !(-THETA_LIMIT..=THETA_LIMIT).contains(&theta)
    }
}
