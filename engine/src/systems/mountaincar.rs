//! gymnasium's MountainCar-v0, operation for operation, so that every f64 of its internal
//! state (position, velocity) agrees bit for bit. Its three actions are fixed: 0 pushes
//! left, 1 does not push, 2 pushes right.
//!
//! The constants and rules: docs/design.md §15.

use crate::actions::{ActionRules, ActionSet};
use crate::coords::Coords;
use crate::real::numpy_clip;
use crate::rng::{numpy_pcg64, uniform};
use crate::system::{Coordinate, Range, Spec, System};
use crate::systems::{BasinAxis, Descriptor, Layout, NodeCost, Success};

/// (position, velocity).
pub type State = [f64; 2];

pub const MIN_POSITION: f64 = -1.2;
pub const MAX_POSITION: f64 = 0.6;
pub const MAX_SPEED: f64 = 0.07;
/// The flag: reaching it (at a velocity >= 0) ends the episode.
pub const GOAL_POSITION: f64 = 0.5;
pub const GOAL_VELOCITY: f64 = 0.0;
pub const FORCE: f64 = 0.001;
pub const GRAVITY: f64 = 0.0025;
/// gymnasium's TimeLimit for MountainCar-v0.
pub const MAX_EPISODE_STEPS: usize = 200;
/// gymnasium has no time step; a step is one frame of its 30 frames a second.
pub const FRAME: f64 = 1.0 / 30.0;

/// The action values are gymnasium's action numbers, 0, 1, 2 (fixed).
pub const ACTION_RULES: ActionRules = ActionRules {
    what: "action numbers",
    plural: "actions",
    unit: "",
    bound: 2.0,
};

/// 0 left, 1 none, 2 right.
pub fn actions() -> ActionSet {
    ActionSet::new(&[0.0, 1.0, 2.0], &ACTION_RULES).unwrap_or(ActionSet::pair(0.0, 1.0))
}

/// The actions in words, in digit order.
pub const ACTION_NAMES: [&str; 3] = ["left", "none", "right"];

/// A state given by hand: on the track, within the speed clip.
pub static BOUNDS: [Option<Range>; 2] = [
    Some(Range {
        lo: MIN_POSITION,
        hi: MAX_POSITION,
        text: "-1.2..=0.6",
    }),
    Some(Range {
        lo: -MAX_SPEED,
        hi: MAX_SPEED,
        text: "-0.07..=0.07",
    }),
];

pub static SPEC: Spec = Spec {
    id: "MountainCar-v0",
    coordinates: &[
        Coordinate {
            name: "position",
            short: "pos",
            symbol: "x",
            unit: "m",
            limit: None,
        },
        Coordinate {
            name: "velocity",
            short: "vel",
            symbol: "v",
            unit: "m/step",
            limit: None,
        },
    ],
    tau: FRAME,
};

#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct MountainCar;

/// gymnasium's step given cos(3 · position).
#[inline(always)]
fn step_given(state: &State, action: u8, cos_3_position: f64) -> State {
    let [position, velocity] = *state;
    // (action - 1) * force, an integer times a float: -0.001, 0.0 or 0.001
    let push = f64::from(i32::from(action.min(2)) - 1) * FORCE;
    let velocity = velocity + (push + cos_3_position * (-GRAVITY));
    let velocity = numpy_clip(velocity, -MAX_SPEED, MAX_SPEED);
    let position = position + velocity;
    let position = numpy_clip(position, MIN_POSITION, MAX_POSITION);
    // the wall: hitting the left end stops the car
    let velocity = if position == MIN_POSITION && velocity < 0.0 {
        0.0
    } else {
        velocity
    };
    [position, velocity]
}

impl MountainCar {
    /// The state of `env.reset(seed=seed)`: the position uniform in [-0.6, -0.4), at rest.
    pub fn reset(seed: u64) -> State {
        let mut rng = numpy_pcg64(seed, &[]);
        [uniform(&mut rng, -0.6, -0.4), 0.0]
    }
}

impl System for MountainCar {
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
        3
    }

    #[inline]
    fn step(&self, state: &State, action: u8) -> State {
        step_given(state, action, (3.0 * state[0]).cos())
    }

    /// The libm calls of all lanes first (independent, so they overlap), then the rest.
    #[inline(always)]
    fn step_lanes<const L: usize>(&self, states: &mut [State; L], actions: &[u8; L]) {
        let cos = states.map(|s| (3.0 * s[0]).cos());
        for ((s, &a), cos) in states.iter_mut().zip(actions).zip(cos) {
            *s = step_given(s, a, cos);
        }
    }

    /// From its start the flag is 15 steps away at the least, and random pushes seldom
    /// reach it.
    #[inline]
    fn seldom_terminates(&self) -> bool {
        true
    }

    /// At the flag, not moving back.
    #[inline]
    fn terminated(&self, state: &State) -> bool {
        state[0] >= GOAL_POSITION && state[1] >= GOAL_VELOCITY
    }

    /// -1 for every step, the one reaching the flag included.
    #[inline]
    fn reward(&self, _: &State, _: u8, _: &State) -> f64 {
        -1.0
    }

    /// Every reward is -1.
    #[inline]
    fn reward_bound(&self) -> Option<f64> {
        Some(1.0)
    }

    /// Every step is rewarded -1, the one reaching the flag included: it costs 1.
    fn least_reward_cost(&self) -> f64 {
        1.0
    }

    /// Both coordinates are clipped, from any state (a NaN clips to the lower end).
    #[inline]
    fn step_bound(&self, _: &State) -> Option<State> {
        Some([-MIN_POSITION, MAX_SPEED])
    }

    fn max_episode_steps(&self) -> usize {
        MAX_EPISODE_STEPS
    }

    fn reset(&self, seed: u64) -> State {
        MountainCar::reset(seed)
    }

    fn action_label(&self, action: u8) -> String {
        ACTION_NAMES
            .get(usize::from(action))
            .map_or_else(|| action.to_string(), |n| (*n).to_string())
    }
}

/// gymnasium's reset: the position uniform in [-0.6, -0.4), at rest.
static RESET_BOX: [Range; 2] = [
    Range {
        lo: -0.6,
        hi: -0.4,
        text: "-0.6..-0.4",
    },
    Range {
        lo: 0.0,
        hi: 0.0,
        text: "0",
    },
];

/// What the engine knows of the mountain car beyond its dynamics.
pub static DESCRIPTOR: Descriptor = Descriptor {
    spec: &SPEC,
    action_rules: ACTION_RULES,
    default_actions: actions,
    fixed_actions: Some("0 push left, 1 no push, 2 push right"),
    default_q: crate::coords::Coords::of([1.0, 1.0]),
    state_bounds: &BOUNDS,
    reset_box: &RESET_BOX,
    success: Success::Terminates,
    // one cosine a step against the cart-pole's sine and cosine (benches/estimates.sh)
    step_cost: 0.4,
    node_cost: NodeCost::Rollout,
    layout: Layout::Continuous {
        // the whole track against the whole speed range
        basin_axes: [
            BasinAxis {
                index: 0,
                lo: MIN_POSITION,
                hi: MAX_POSITION,
            },
            BasinAxis {
                index: 1,
                lo: -MAX_SPEED,
                hi: MAX_SPEED,
            },
        ],
    },
    model: |_, cost, gamma, horizon| crate::systems::typed(MountainCar, cost, gamma, horizon),
};
