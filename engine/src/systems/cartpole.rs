//! gymnasium's CartPole-v1, operation for operation, so that every f64 agrees bit for bit;
//! its action set is a list of cart forces (gymnasium's own is -10 N, +10 N).
//!
//! The constants and rules: docs/design.md §9.

use crate::life::MAX_BASE;
use crate::real::{Lanes, Real};
use crate::rng::{numpy_pcg64, uniform};
use crate::system::System;
use serde::{Serialize, Serializer};
use std::fmt;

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
/// The largest |force| an action may have, in newtons.
pub const MAX_FORCE: f64 = 100.0;

const TOTAL_MASS: f64 = MASS_POLE + MASS_CART;
const POLEMASS_LENGTH: f64 = MASS_POLE * HALF_LENGTH;

/// The action set U: 2..=16 distinct finite forces in newtons, |u| <= 100; action i (the
/// digit i of a life value) pushes with the i-th.
#[derive(Clone, Copy)]
pub struct Forces {
    values: [f64; MAX_BASE as usize],
    len: u8,
}

/// Why a list of forces is not an action set (the text says what is allowed).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("expected {0}")]
pub struct ForcesError(pub String);

/// What an action set may be, for error messages.
pub const FORCES_ALLOWED: &str =
    "2 to 16 distinct finite forces in newtons, each in -100..=100, separated by commas";

impl Forces {
    /// gymnasium's CartPole-v1: push left or right with 10 N.
    pub const GYMNASIUM: Forces = Forces::from_pair(-FORCE, FORCE);

    const fn from_pair(left: f64, right: f64) -> Self {
        let mut values = [0.0; MAX_BASE as usize];
        values[0] = left;
        values[1] = right;
        Self { values, len: 2 }
    }

    pub fn new(forces: &[f64]) -> Result<Self, ForcesError> {
        let allowed = || ForcesError(FORCES_ALLOWED.into());
        if !(2..=usize::from(MAX_BASE)).contains(&forces.len()) {
            return Err(allowed());
        }
        if forces
            .iter()
            .any(|u| !(u.is_finite() && u.abs() <= MAX_FORCE))
        {
            return Err(allowed());
        }
        if forces
            .iter()
            .enumerate()
            .any(|(i, u)| forces[..i].contains(u))
        {
            return Err(allowed());
        }
        let mut values = [0.0; MAX_BASE as usize];
        values[..forces.len()].copy_from_slice(forces);
        Ok(Self {
            values,
            len: forces.len() as u8,
        })
    }

    /// The forces, in action order.
    pub fn as_slice(&self) -> &[f64] {
        &self.values[..usize::from(self.len)]
    }

    /// M.
    pub fn len(&self) -> u8 {
        self.len
    }

    pub fn is_empty(&self) -> bool {
        self.len == 0
    }
}

impl Default for Forces {
    fn default() -> Self {
        Self::GYMNASIUM
    }
}

impl PartialEq for Forces {
    fn eq(&self, other: &Self) -> bool {
        self.as_slice() == other.as_slice()
    }
}

impl fmt::Debug for Forces {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_list().entries(self.as_slice()).finish()
    }
}

/// The forces joined by commas, as `--actions` takes them.
impl fmt::Display for Forces {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let parts: Vec<String> = self.as_slice().iter().map(ToString::to_string).collect();
        f.write_str(&parts.join(","))
    }
}

impl Serialize for Forces {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        self.as_slice().serialize(serializer)
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CartPole {
    forces: Forces,
    /// The force gymnasium computes for each action with force_mag = |u| and action
    /// u > 0: `force_mag if action == 1 else -force_mag`, which is u itself except that a
    /// zero force is -0.0.
    pushes: [f64; MAX_BASE as usize],
}

impl Default for CartPole {
    fn default() -> Self {
        Self::new(Forces::GYMNASIUM)
    }
}

impl CartPole {
    pub fn new(forces: Forces) -> Self {
        let mut pushes = [0.0; MAX_BASE as usize];
        for (push, &u) in pushes.iter_mut().zip(forces.as_slice()) {
            *push = if u > 0.0 { u.abs() } else { -u.abs() };
        }
        Self { forces, pushes }
    }

    pub fn forces(&self) -> Forces {
        self.forces
    }

    /// The state of `env.reset(seed=seed)`: four draws uniform in [-0.05, 0.05).
    pub fn reset(seed: u64) -> State {
        let mut rng = numpy_pcg64(seed, &[]);
        std::array::from_fn(|_| uniform(&mut rng, -0.05, 0.05))
    }
}

/// Explicit Euler with every product in gymnasium's order (no reassociation, no FMA), given
/// sin and cos of theta: for one state, or for lanes of states (the same operations in each).
#[inline(always)]
fn euler<T: Real>(state: [T; 4], force: T, sin_theta: T, cos_theta: T) -> [T; 4] {
    let c = T::splat;
    let [x, x_dot, theta, theta_dot] = state;
    let temp = (force + c(POLEMASS_LENGTH) * (theta_dot * theta_dot) * sin_theta) / c(TOTAL_MASS);
    let theta_acc = (c(GRAVITY) * sin_theta - cos_theta * temp)
        / (c(HALF_LENGTH)
            * (c(4.0 / 3.0) - c(MASS_POLE) * (cos_theta * cos_theta) / c(TOTAL_MASS)));
    let x_acc = temp - c(POLEMASS_LENGTH) * theta_acc * cos_theta / c(TOTAL_MASS);
    [
        x + c(TAU) * x_dot,
        x_dot + c(TAU) * x_acc,
        theta + c(TAU) * theta_dot,
        theta_dot + c(TAU) * theta_acc,
    ]
}

impl System for CartPole {
    type State = State;

    #[inline]
    fn actions(&self) -> u8 {
        self.forces.len()
    }

    #[inline]
    fn step(&self, state: &State, action: u8) -> State {
        let cos_theta = state[2].cos();
        let sin_theta = state[2].sin();
        euler(
            *state,
            self.pushes[usize::from(action) & (MAX_BASE as usize - 1)],
            sin_theta,
            cos_theta,
        )
    }

    /// The libm calls of all lanes first, then the arithmetic of all lanes at once.
    #[inline(always)]
    fn step_lanes<const L: usize>(&self, states: &mut [State; L], actions: &[u8; L]) {
        // a digit is below M <= 16, so the mask changes none (and spares bounds checks)
        let force = Lanes(actions.map(|a| self.pushes[usize::from(a) & (MAX_BASE as usize - 1)]));
        let cos_theta = Lanes(states.map(|s| s[2].cos()));
        let sin_theta = Lanes(states.map(|s| s[2].sin()));
        let coordinate = |c: usize| Lanes(states.map(|s| s[c]));
        let state = [coordinate(0), coordinate(1), coordinate(2), coordinate(3)];
        let next = euler(state, force, sin_theta, cos_theta);
        for (i, s) in states.iter_mut().enumerate() {
            *s = next.map(|c| c.0[i]);
        }
    }

    #[inline]
    fn terminated(&self, state: &State) -> bool {
        let [x, _, theta, _] = *state;
        !(-X_LIMIT..=X_LIMIT).contains(&x) || !(-THETA_LIMIT..=THETA_LIMIT).contains(&theta)
    }

    fn max_episode_steps(&self) -> usize {
        MAX_EPISODE_STEPS
    }

    fn reset(&self, seed: u64) -> State {
        CartPole::reset(seed)
    }

    fn action_label(&self, action: u8) -> String {
        self.forces.as_slice()[usize::from(action)].to_string()
    }
}
