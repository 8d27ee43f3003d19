//! gymnasium's Acrobot-v1 ("book" dynamics, one RK4 step of 0.2 s), operation for
//! operation, so that every f64 of its internal state (θ1, θ2, θ̇1, θ̇2) agrees bit for bit.
//! Its three actions are fixed: torques -1, 0, +1 N·m on the joint between the links.
//!
//! The constants and rules: docs/design.md §15.

use crate::actions::{ActionRules, ActionSet};
use crate::coords::Coords;
use crate::real::numpy_square;
use crate::rng::{numpy_pcg64, uniform};
use crate::system::{Coordinate, Range, Spec, System};
use crate::systems::{BasinAxis, Descriptor, Layout, NodeCost, Success};
use std::f64::consts::PI;

/// (theta1, theta2, dtheta1, dtheta2).
pub type State = [f64; 4];

pub const LINK_LENGTH_1: f64 = 1.0;
pub const LINK_LENGTH_2: f64 = 1.0;
pub const LINK_MASS_1: f64 = 1.0;
pub const LINK_MASS_2: f64 = 1.0;
pub const LINK_COM_POS_1: f64 = 0.5;
pub const LINK_COM_POS_2: f64 = 0.5;
pub const LINK_MOI: f64 = 1.0;
pub const G: f64 = 9.8;
pub const DT: f64 = 0.2;
/// |dtheta1| is bounded to 4π, |dtheta2| to 9π.
pub const MAX_VEL_1: f64 = 4.0 * PI;
pub const MAX_VEL_2: f64 = 9.0 * PI;
/// gymnasium's TimeLimit for Acrobot-v1.
pub const MAX_EPISODE_STEPS: usize = 500;
/// The tip's height above the pivot beyond which the episode ends (in link lengths).
pub const GOAL_HEIGHT: f64 = 1.0;

/// gymnasium's AVAIL_TORQUE.
pub const TORQUES: [f64; 3] = [-1.0, 0.0, 1.0];

/// The action values are the torques -1, 0, 1 N·m (fixed).
pub const ACTION_RULES: ActionRules = ActionRules {
    what: "torques in newton-metres",
    plural: "torques",
    unit: "N·m",
    bound: 1.0,
};

/// -1, 0, +1 N·m.
pub fn actions() -> ActionSet {
    ActionSet::new(&TORQUES, &ACTION_RULES).unwrap_or(ActionSet::pair(-1.0, 1.0))
}

/// A state given by hand: angles as gymnasium wraps them, speeds within its bounds.
pub static BOUNDS: [Option<Range>; 4] = [
    Some(Range {
        lo: -PI,
        hi: PI,
        text: "-π..=π",
    }),
    Some(Range {
        lo: -PI,
        hi: PI,
        text: "-π..=π",
    }),
    Some(Range {
        lo: -MAX_VEL_1,
        hi: MAX_VEL_1,
        text: "-4π..=4π",
    }),
    Some(Range {
        lo: -MAX_VEL_2,
        hi: MAX_VEL_2,
        text: "-9π..=9π",
    }),
];

pub static SPEC: Spec = Spec {
    id: "Acrobot-v1",
    coordinates: &[
        Coordinate {
            name: "theta1",
            short: "th1",
            symbol: "θ1",
            unit: "rad",
            limit: None,
        },
        Coordinate {
            name: "theta2",
            short: "th2",
            symbol: "θ2",
            unit: "rad",
            limit: None,
        },
        Coordinate {
            name: "dtheta1",
            short: "dth1",
            symbol: "θ̇1",
            unit: "rad/s",
            limit: None,
        },
        Coordinate {
            name: "dtheta2",
            short: "dth2",
            symbol: "θ̇2",
            unit: "rad/s",
            limit: None,
        },
    ],
    tau: DT,
};

#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Acrobot;

/// The libm values `_dsdt` takes of a state: cos θ2, sin θ2, cos(θ1 + θ2 - π/2),
/// cos(θ1 - π/2).
#[inline(always)]
fn trig(s: &[f64; 4]) -> [f64; 4] {
    let [theta1, theta2, _, _] = *s;
    [
        theta2.cos(),
        theta2.sin(),
        (theta1 + theta2 - PI / 2.0).cos(),
        (theta1 - PI / 2.0).cos(),
    ]
}

/// `_dsdt` of the state and the torque a, given its [`trig`] values: (θ̇1, θ̇2, θ̈1, θ̈2),
/// every product in gymnasium's order (Python's left to right, `x**2` of a numpy scalar as
/// libm's pow).
#[inline(always)]
fn dsdt(s: &[f64; 4], a: f64, trig: [f64; 4]) -> [f64; 4] {
    let (m1, m2) = (LINK_MASS_1, LINK_MASS_2);
    let l1 = LINK_LENGTH_1;
    let (lc1, lc2) = (LINK_COM_POS_1, LINK_COM_POS_2);
    let (i1, i2) = (LINK_MOI, LINK_MOI);
    let g = G;
    let [_, _, dtheta1, dtheta2] = *s;
    let [cos2, sin2, cos12, cos1] = trig;
    // lc1**2 and the like are Python floats squared exactly (0.25, 1.0)
    let d1 = m1 * (lc1 * lc1) + m2 * (l1 * l1 + lc2 * lc2 + 2.0 * l1 * lc2 * cos2) + i1 + i2;
    let d2 = m2 * (lc2 * lc2 + l1 * lc2 * cos2) + i2;
    let phi2 = m2 * lc2 * g * cos12;
    let phi1 = -m2 * l1 * lc2 * numpy_square(dtheta2) * sin2
        - 2.0 * m2 * l1 * lc2 * dtheta2 * dtheta1 * sin2
        + (m1 * lc1 + m2 * l1) * g * cos1
        + phi2;
    let ddtheta2 = (a + d2 / d1 * phi1 - m2 * l1 * lc2 * numpy_square(dtheta1) * sin2 - phi2)
        / (m2 * (lc2 * lc2) + i2 - numpy_square(d2) / d1);
    let ddtheta1 = -(d2 * ddtheta2 + phi1) / d1;
    [dtheta1, dtheta2, ddtheta1, ddtheta2]
}

/// `_dsdt` of `L` states side by side: the libm calls of all lanes first (independent, so
/// they overlap), then the arithmetic of each.
#[inline(always)]
fn dsdt_lanes<const L: usize>(s: &[[f64; 4]; L], a: &[f64; L]) -> [[f64; 4]; L] {
    let trig = s.map(|s| trig(&s));
    std::array::from_fn(|i| dsdt(&s[i], a[i], trig[i]))
}

/// gymnasium's `rk4` over t = [0, dt] for `L` states side by side (one state is one lane).
#[inline(always)]
fn rk4_lanes<const L: usize>(s: &[State; L], a: &[f64; L]) -> [State; L] {
    let dt = DT - 0.0;
    let dt2 = dt / 2.0;
    let y0 = *s;
    let along = |k: &[[f64; 4]; L], h: f64| -> [[f64; 4]; L] {
        std::array::from_fn(|j| std::array::from_fn(|i| y0[j][i] + h * k[j][i]))
    };
    // the torque rides along as a fifth coordinate whose derivative is 0
    let a_along = |h: f64| a.map(|a| a + h * 0.0);
    let k1 = dsdt_lanes(&y0, a);
    let k2 = dsdt_lanes(&along(&k1, dt2), &a_along(dt2));
    let k3 = dsdt_lanes(&along(&k2, dt2), &a_along(dt2));
    let k4 = dsdt_lanes(&along(&k3, dt), &a_along(dt));
    std::array::from_fn(|j| {
        std::array::from_fn(|i| {
            y0[j][i] + dt / 6.0 * (k1[j][i] + 2.0 * k2[j][i] + 2.0 * k3[j][i] + k4[j][i])
        })
    })
}

/// gymnasium's `wrap(x, m, M)`.
#[inline(always)]
fn wrap(mut x: f64, m: f64, big_m: f64) -> f64 {
    let diff = big_m - m;
    while x > big_m {
        x -= diff;
    }
    while x < m {
        x += diff;
    }
    x
}

/// gymnasium's `bound(x, m, M)`: Python's `min(max(x, m), M)`.
#[inline(always)]
fn bound(x: f64, m: f64, big_m: f64) -> f64 {
    let x = if m > x { m } else { x };
    if big_m < x { big_m } else { x }
}

impl Acrobot {
    /// The state of `env.reset(seed=seed)`: four draws uniform in [-0.1, 0.1), cast to
    /// float32 as gymnasium casts them (f64 from the first step on).
    pub fn reset(seed: u64) -> State {
        let mut rng = numpy_pcg64(seed, &[]);
        std::array::from_fn(|_| f64::from(uniform(&mut rng, -0.1, 0.1) as f32))
    }

    /// One RK4 step of `dt` = 0.2 s from `s` under torque `a`, as gymnasium's `rk4` over
    /// t = [0, dt] (the torque rides along as a fifth coordinate whose derivative is 0).
    #[inline]
    pub fn rk4(s: &State, a: f64) -> State {
        rk4_lanes(&[*s], &[a])[0]
    }

    /// gymnasium's step after its rk4: the angles wrapped, the speeds bounded.
    #[inline(always)]
    fn wrap_and_bound(ns: &State) -> State {
        [
            wrap(ns[0], -PI, PI),
            wrap(ns[1], -PI, PI),
            bound(ns[2], -MAX_VEL_1, MAX_VEL_1),
            bound(ns[3], -MAX_VEL_2, MAX_VEL_2),
        ]
    }

    /// The tip's height above the pivot, -cos θ1 - cos(θ2 + θ1), in link lengths.
    #[inline]
    pub fn height(s: &State) -> f64 {
        -s[0].cos() - (s[1] + s[0]).cos()
    }
}

impl System for Acrobot {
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
        let torque = TORQUES[usize::from(action.min(2))];
        Acrobot::wrap_and_bound(&Acrobot::rk4(state, torque))
    }

    /// The RK4 stages of all lanes together.
    #[inline(always)]
    fn step_lanes<const L: usize>(&self, states: &mut [State; L], actions: &[u8; L]) {
        let torques = actions.map(|a| TORQUES[usize::from(a.min(2))]);
        *states = rk4_lanes(states, &torques).map(|ns| Acrobot::wrap_and_bound(&ns));
    }

    /// The step, and the tip's height once for both the termination and the reward.
    #[inline(always)]
    fn transition_lanes<const L: usize>(
        &self,
        states: &mut [State; L],
        actions: &[u8; L],
    ) -> ([f64; L], [bool; L]) {
        self.step_lanes(states, actions);
        let ended = states.map(|s| Acrobot::height(&s) > GOAL_HEIGHT);
        (ended.map(|e| if e { 0.0 } else { -1.0 }), ended)
    }

    /// From its start the line is many swings away, and random torques seldom reach it.
    #[inline]
    fn seldom_terminates(&self) -> bool {
        true
    }

    /// The tip above the line one link length over the pivot.
    #[inline]
    fn terminated(&self, state: &State) -> bool {
        Acrobot::height(state) > GOAL_HEIGHT
    }

    /// -1 a step, 0 on the step that ends the episode.
    #[inline]
    fn reward(&self, _: &State, _: u8, next: &State) -> f64 {
        if self.terminated(next) { 0.0 } else { -1.0 }
    }

    /// Every reward is -1 or 0.
    #[inline]
    fn reward_bound(&self) -> Option<f64> {
        Some(1.0)
    }

    /// A step is rewarded -1, or 0 on the step that reaches the goal: it costs 0 or 1.
    fn least_reward_cost(&self) -> f64 {
        0.0
    }

    /// The angles are wrapped into [-π, π] and the speeds clipped, from a state already so
    /// (whose step is finite: its denominators stay above 1/2). A state outside, such as a
    /// rollout's start, has none: huge speeds can give a NaN, which wrapping keeps.
    #[inline]
    fn step_bound(&self, bounds: &State) -> Option<State> {
        const BOX: State = [PI, PI, MAX_VEL_1, MAX_VEL_2];
        let inside = bounds.iter().zip(BOX).all(|(b, m)| b.abs() <= m);
        inside.then_some(BOX)
    }

    fn max_episode_steps(&self) -> usize {
        MAX_EPISODE_STEPS
    }

    fn reset(&self, seed: u64) -> State {
        Acrobot::reset(seed)
    }

    fn action_label(&self, action: u8) -> String {
        match action {
            0 => "-1".into(),
            1 => "0".into(),
            _ => "+1".into(),
        }
    }
}

/// gymnasium's reset: every coordinate uniform in [-0.1, 0.1).
static RESET_BOX: [Range; 4] = [RESET_RANGE; 4];
const RESET_RANGE: Range = Range {
    lo: -0.1,
    hi: 0.1,
    text: "-0.1..0.1",
};

/// What the engine knows of the acrobot beyond its dynamics.
pub static DESCRIPTOR: Descriptor = Descriptor {
    spec: &SPEC,
    action_rules: ACTION_RULES,
    default_actions: actions,
    fixed_actions: Some("torques -1, 0, +1 N·m"),
    default_q: crate::coords::Coords::of([1.0; 4]),
    state_bounds: &BOUNDS,
    reset_box: &RESET_BOX,
    success: Success::Terminates,
    // one rk4 step evaluates the book's equations four times (benches/estimates.sh measured
    // it at 8 cart-pole steps)
    step_cost: 8.0,
    node_cost: NodeCost::Rollout,
    layout: Layout::Continuous {
        // the two angles, each over its wrap
        basin_axes: [
            BasinAxis {
                index: 0,
                lo: -PI,
                hi: PI,
            },
            BasinAxis {
                index: 1,
                lo: -PI,
                hi: PI,
            },
        ],
    },
    model: |_, cost, gamma, horizon| crate::systems::typed(Acrobot, cost, gamma, horizon),
};
