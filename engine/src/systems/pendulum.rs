//! gymnasium's Pendulum-v1, operation for operation, so that every f64 of its internal
//! state (θ, θ̇) agrees bit for bit; its action set is a list of torques in [-2, 2] N·m
//! (digit d applies the d-th as `np.array([u_d])`), by default -2 and 2.
//!
//! The constants and rules: docs/design.md §15.

use crate::actions::{ActionRules, ActionSet, ActionsError};
use crate::coords::Coords;
use crate::life::MAX_BASE;
use crate::real::{fmod_positive, numpy_clip, numpy_square};
use crate::rng::{numpy_pcg64, uniform};
use crate::system::{Coordinate, Range, Spec, System};
use crate::systems::{BasinAxis, Descriptor, Layout, NodeCost, Success};
use std::f64::consts::PI;

/// (theta, theta_dot): the angle from upright (not wrapped) and its rate.
pub type State = [f64; 2];

pub const GRAVITY: f64 = 10.0;
pub const MASS: f64 = 1.0;
pub const LENGTH: f64 = 1.0;
pub const DT: f64 = 0.05;
/// |theta_dot| is clipped to this after every step.
pub const MAX_SPEED: f64 = 8.0;
/// The largest |torque|.
pub const MAX_TORQUE: f64 = 2.0;
/// Above every cost of a step from a state that a step reached: the normalised angle is in
/// [-π, π), |θ̇| <= 8 and |u| <= 2, so the cost is at most π² + 6.4 + 0.004 = 16.2736...
/// (with room for its roundings).
pub const COST_BOUND: f64 = 16.3;
/// gymnasium's TimeLimit for Pendulum-v1.
pub const MAX_EPISODE_STEPS: usize = 200;

/// What the pendulum's actions are: torques, |u| <= 2 N·m.
pub const TORQUE_RULES: ActionRules = ActionRules {
    what: "torques in newton-metres",
    plural: "torques",
    unit: "N·m",
    bound: MAX_TORQUE,
};

/// The two extreme torques, the default set.
pub const EXTREME_TORQUES: ActionSet = ActionSet::pair(-MAX_TORQUE, MAX_TORQUE);

/// The torques if they make a pendulum action set.
pub fn torques(values: &[f64]) -> Result<ActionSet, ActionsError> {
    ActionSet::new(values, &TORQUE_RULES)
}

/// A state given by hand: any angle, a speed within the clip.
pub static BOUNDS: [Option<Range>; 2] = [
    None,
    Some(Range {
        lo: -MAX_SPEED,
        hi: MAX_SPEED,
        text: "-8..=8",
    }),
];

pub static SPEC: Spec = Spec {
    id: "Pendulum-v1",
    coordinates: &[
        Coordinate {
            name: "theta",
            short: "th",
            symbol: "θ",
            unit: "rad",
            limit: None,
        },
        Coordinate {
            name: "theta_dot",
            short: "thd",
            symbol: "θ̇",
            unit: "rad/s",
            limit: None,
        },
    ],
    tau: DT,
};

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pendulum {
    torques: ActionSet,
    /// The torque of each digit (the set's values, clipped to ±2 as gymnasium clips them).
    applied: [f64; MAX_BASE as usize],
    /// `u ** 2` of each, as the cost squares it: once here, not at every step.
    applied_squared: [f64; MAX_BASE as usize],
}

impl Default for Pendulum {
    fn default() -> Self {
        Self::new(EXTREME_TORQUES)
    }
}

/// gymnasium's `angle_normalize`: `((x + pi) % (2 * pi)) - pi`, numpy's `%` being Python's
/// (fmod, moved to the sign of the divisor; an exact zero is +0).
#[inline]
pub fn angle_normalize(x: f64) -> f64 {
    let b = 2.0 * PI;
    let mut r = fmod_positive(x + PI, b);
    if r != 0.0 {
        if (b < 0.0) != (r < 0.0) {
            r += b;
        }
    } else {
        r = 0.0f64.copysign(b);
    }
    r - PI
}

impl Pendulum {
    pub fn new(torques: ActionSet) -> Self {
        let mut applied = [0.0; MAX_BASE as usize];
        for (a, &u) in applied.iter_mut().zip(torques.as_slice()) {
            *a = numpy_clip(u, -MAX_TORQUE, MAX_TORQUE);
        }
        Self {
            torques,
            applied,
            applied_squared: applied.map(numpy_square),
        }
    }

    pub fn torques(&self) -> ActionSet {
        self.torques
    }

    #[inline]
    fn torque(&self, action: u8) -> f64 {
        self.applied[usize::from(action) & (MAX_BASE as usize - 1)]
    }

    /// The state of `env.reset(seed=seed)`: uniform in [-π, π) × [-1, 1).
    pub fn reset(seed: u64) -> State {
        let mut rng = numpy_pcg64(seed, &[]);
        let theta = uniform(&mut rng, -PI, PI);
        let theta_dot = uniform(&mut rng, -1.0, 1.0);
        [theta, theta_dot]
    }

    /// gymnasium's `costs`: θ_n² + 0.1 θ̇² + 0.001 u² (the reward is its negative).
    #[inline]
    pub fn costs(state: &State, u: f64) -> f64 {
        Self::costs_squared(state, numpy_square(u))
    }

    /// [`Pendulum::costs`] given u² (`u ** 2`).
    #[inline(always)]
    fn costs_squared(state: &State, u_squared: f64) -> f64 {
        let [th, thdot] = *state;
        numpy_square(angle_normalize(th)) + 0.1 * numpy_square(thdot) + 0.001 * u_squared
    }

    /// The step from (θ, θ̇) given sin θ and the torque.
    #[inline(always)]
    fn step_given(state: &State, sin_th: f64, u: f64) -> State {
        let [th, thdot] = *state;
        let newthdot = thdot
            + (3.0 * GRAVITY / (2.0 * LENGTH) * sin_th + 3.0 / (MASS * (LENGTH * LENGTH)) * u) * DT;
        let newthdot = numpy_clip(newthdot, -MAX_SPEED, MAX_SPEED);
        let newth = th + newthdot * DT;
        [newth, newthdot]
    }
}

impl System for Pendulum {
    type State = State;

    fn spec(&self) -> &'static Spec {
        &SPEC
    }

    #[inline]
    fn state(&self, coords: &Coords) -> State {
        coords.to_array()
    }

    #[inline]
    fn actions(&self) -> u8 {
        self.torques.len()
    }

    #[inline]
    fn step(&self, state: &State, action: u8) -> State {
        Self::step_given(state, state[0].sin(), self.torque(action))
    }

    /// The libm calls of all lanes first (independent, so they overlap), then the rest.
    #[inline(always)]
    fn step_lanes<const L: usize>(&self, states: &mut [State; L], actions: &[u8; L]) {
        // plain loops: a closure through `map` or `from_fn` may stay a call of its own
        let mut sin_th = [0.0; L];
        for i in 0..L {
            sin_th[i] = states[i][0].sin();
        }
        for i in 0..L {
            states[i] = Self::step_given(&states[i], sin_th[i], self.torque(actions[i]));
        }
    }

    /// The rewards from the states before the step, then the step.
    #[inline(always)]
    fn transition_lanes<const L: usize>(
        &self,
        states: &mut [State; L],
        actions: &[u8; L],
    ) -> ([f64; L], [bool; L]) {
        let mut rewards = [0.0; L];
        for i in 0..L {
            let u_squared = self.applied_squared[usize::from(actions[i]) & (MAX_BASE as usize - 1)];
            rewards[i] = -Self::costs_squared(&states[i], u_squared);
        }
        self.step_lanes(states, actions);
        (rewards, [false; L])
    }

    /// Never: the episode ends at its time limit.
    #[inline]
    fn terminated(&self, _: &State) -> bool {
        false
    }

    #[inline]
    fn can_terminate(&self) -> bool {
        false
    }

    /// -(θ_n² + 0.1 θ̇² + 0.001 u²) of the state the step starts from.
    #[inline]
    fn reward(&self, state: &State, action: u8, _: &State) -> f64 {
        let u_squared = self.applied_squared[usize::from(action) & (MAX_BASE as usize - 1)];
        -Self::costs_squared(state, u_squared)
    }

    /// After a step |θ̇| <= 8, so the cost is at most π² + 0.1·8² + 0.001·2².
    #[inline]
    fn reward_bound(&self) -> Option<f64> {
        Some(COST_BOUND)
    }

    /// The reward is minus a sum of squares: a step costs at least 0.
    fn least_reward_cost(&self) -> f64 {
        0.0
    }

    /// θ̇ is clipped to ±8, and θ moves by the clipped θ̇ times dt.
    #[inline]
    fn step_bound(&self, bounds: &State) -> Option<State> {
        Some([bounds[0].abs() + MAX_SPEED * DT, MAX_SPEED])
    }

    fn max_episode_steps(&self) -> usize {
        MAX_EPISODE_STEPS
    }

    fn reset(&self, seed: u64) -> State {
        Pendulum::reset(seed)
    }

    fn action_label(&self, action: u8) -> String {
        self.torques.as_slice()[usize::from(action)].to_string()
    }
}

/// gymnasium's reset: θ uniform in [-π, π), θ̇ in [-1, 1).
static RESET_BOX: [Range; 2] = [
    Range {
        lo: -PI,
        hi: PI,
        text: "-π..π",
    },
    Range {
        lo: -1.0,
        hi: 1.0,
        text: "-1..1",
    },
];

/// The pendulum counts as upright within this angle (rad) of it, about 11.5°.
pub const HELD_ANGLE: f64 = 0.2;
/// The pendulum's last states that must all be upright for it to count as held (2.5 s).
pub const HELD_STATES: usize = 50;

/// What the engine knows of the pendulum beyond its dynamics.
pub static DESCRIPTOR: Descriptor = Descriptor {
    spec: &SPEC,
    action_rules: TORQUE_RULES,
    default_actions: || EXTREME_TORQUES,
    fixed_actions: None,
    default_q: crate::coords::Coords::of([1.0, 1.0]),
    state_bounds: &BOUNDS,
    reset_box: &RESET_BOX,
    success: Success::HeldUpright {
        angle: HELD_ANGLE,
        states: HELD_STATES,
    },
    step_cost: 1.0,
    node_cost: NodeCost::Rollout,
    layout: Layout::Continuous {
        // its free angle over one turn, its speed over the clip
        basin_axes: [
            BasinAxis {
                index: 0,
                lo: -PI,
                hi: PI,
            },
            BasinAxis {
                index: 1,
                lo: -MAX_SPEED,
                hi: MAX_SPEED,
            },
        ],
    },
    model: |actions, cost, gamma, horizon| {
        crate::systems::typed(Pendulum::new(actions), cost, gamma, horizon)
    },
};
