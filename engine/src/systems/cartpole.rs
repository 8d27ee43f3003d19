//! gymnasium's CartPole-v1, operation for operation, so that every f64 agrees bit for bit;
//! its action set is a list of cart forces (gymnasium's own is -10 N, +10 N).
//!
//! The constants and rules: docs/design.md §9.

use crate::actions::{ActionRules, ActionSet, ActionsError};
use crate::coords::Coords;
use crate::cost::Cost;
use crate::life::MAX_BASE;
use crate::real::{Lanes, Real};
use crate::rng::{numpy_pcg64, uniform};
use crate::score::ScoreLife;
use crate::system::{Coordinate, Range, Spec, System};
use crate::systems::{BasinAxis, Descriptor, Layout, NodeCost, Success};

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

/// The cart-pole's action set: cart forces in newtons.
pub type Forces = ActionSet;

/// What the cart-pole's actions are: forces, |u| <= 100 N.
pub const FORCE_RULES: ActionRules = ActionRules {
    what: "forces in newtons",
    plural: "forces",
    unit: "N",
    bound: MAX_FORCE,
};

/// gymnasium's CartPole-v1: push left or right with 10 N.
pub const GYMNASIUM_FORCES: Forces = ActionSet::pair(-FORCE, FORCE);

/// The forces if they make a cart-pole action set.
pub fn forces(values: &[f64]) -> Result<Forces, ActionsError> {
    ActionSet::new(values, &FORCE_RULES)
}

/// The state's coordinates.
pub static SPEC: Spec = Spec {
    id: "CartPole-v1",
    coordinates: &[
        Coordinate {
            name: "x",
            short: "x",
            symbol: "x",
            unit: "m",
            limit: Some(X_LIMIT),
        },
        Coordinate {
            name: "x_dot",
            short: "xd",
            symbol: "ẋ",
            unit: "m/s",
            limit: None,
        },
        Coordinate {
            name: "theta",
            short: "th",
            symbol: "θ",
            unit: "rad",
            limit: Some(THETA_LIMIT),
        },
        Coordinate {
            name: "theta_dot",
            short: "thd",
            symbol: "θ̇",
            unit: "rad/s",
            limit: None,
        },
    ],
    tau: TAU,
};

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CartPole {
    forces: Forces,
    /// The force gymnasium computes for each action with force_mag = |u| and action
    /// u > 0: `force_mag if action == 1 else -force_mag`, which is u itself except that a
    /// zero force is -0.0.
    pushes: [f64; MAX_BASE as usize],
    /// The largest |push|, for [`euler_bound`].
    max_push: f64,
}

impl Default for CartPole {
    fn default() -> Self {
        Self::new(GYMNASIUM_FORCES)
    }
}

impl ScoreLife<CartPole> {
    /// S for gymnasium's cart-pole (forces -10 N and +10 N).
    pub fn new(cost: Cost, gamma: f64, horizon: usize) -> Self {
        Self::of(CartPole::default(), cost, gamma, horizon)
    }
}

impl CartPole {
    pub fn new(forces: Forces) -> Self {
        let mut pushes = [0.0; MAX_BASE as usize];
        for (push, &u) in pushes.iter_mut().zip(forces.as_slice()) {
            *push = if u > 0.0 { u.abs() } else { -u.abs() };
        }
        let max_push = pushes.iter().fold(0.0, |m: f64, p| m.max(p.abs()));
        Self {
            forces,
            pushes,
            max_push,
        }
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

/// [`euler`] on magnitudes: bounds on |x|, |x_dot|, |theta|, |theta_dot| after a step from
/// a state bounded by `bounds` with a force of magnitude at most `force`, each operation of
/// `euler` in its order on bounds of its operands. |sin|, |cos| <= 1 (libm's values too), a
/// difference is at most the sum of the magnitudes, the denominator is least where
/// cos^2 = 1, and a division by a constant becomes a product with a number just above its
/// reciprocal; since rounding is monotone, each rounded bound bounds the rounded value.
#[inline(always)]
fn euler_bound(bounds: [f64; 4], force: f64) -> [f64; 4] {
    // the least denominator, as `euler` rounds it
    let least = HALF_LENGTH * (4.0 / 3.0 - MASS_POLE * 1.0 / TOTAL_MASS);
    let over_total_mass = (1.0 / TOTAL_MASS).next_up();
    let over_least = (1.0 / least).next_up();
    let [x, x_dot, theta, theta_dot] = bounds.map(f64::abs);
    let temp = (force + POLEMASS_LENGTH * (theta_dot * theta_dot)) * over_total_mass;
    let theta_acc = (GRAVITY + temp) * over_least;
    let x_acc = temp + POLEMASS_LENGTH * theta_acc * over_total_mass;
    [
        x + TAU * x_dot,
        x_dot + TAU * x_acc,
        theta + TAU * theta_dot,
        theta_dot + TAU * theta_acc,
    ]
}

impl System for CartPole {
    type State = State;

    fn spec(&self) -> &'static Spec {
        &SPEC
    }

    #[inline]
    fn state(&self, coords: &Coords) -> State {
        coords.to_array()
    }

    /// +1 for every step, the terminating one included.
    #[inline]
    fn reward(&self, _: &State, _: u8, _: &State) -> f64 {
        1.0
    }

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

    /// Every reward is 1.
    #[inline]
    fn reward_bound(&self) -> Option<f64> {
        Some(1.0)
    }

    /// Every step is rewarded 1: it costs -1.
    fn least_reward_cost(&self) -> f64 {
        -1.0
    }

    #[inline]
    fn step_bound(&self, bounds: &State) -> Option<State> {
        Some(euler_bound(*bounds, self.max_push))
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

/// gymnasium's reset box: every coordinate uniform in [-0.05, 0.05).
static RESET_BOX: [Range; 4] = [RESET_RANGE; 4];
const RESET_RANGE: Range = Range {
    lo: -0.05,
    hi: 0.05,
    text: "-0.05..0.05",
};

/// What the engine knows of the cart-pole beyond its dynamics.
pub static DESCRIPTOR: Descriptor = Descriptor {
    spec: &SPEC,
    action_rules: FORCE_RULES,
    default_actions: || GYMNASIUM_FORCES,
    fixed_actions: None,
    default_q: crate::cost::PAPER_Q,
    state_bounds: &[],
    reset_box: &RESET_BOX,
    success: Success::LastsToCap,
    step_cost: 1.0,
    node_cost: NodeCost::Rollout,
    layout: Layout::Continuous {
        // the pole's angle against its rate, where the paper's claim is decided
        basin_axes: [
            BasinAxis {
                index: 2,
                lo: -0.2,
                hi: 0.2,
            },
            BasinAxis {
                index: 3,
                lo: -2.0,
                hi: 2.0,
            },
        ],
    },
    model: |actions, cost, gamma, horizon| {
        crate::systems::typed(CartPole::new(actions), cost, gamma, horizon)
    },
};
