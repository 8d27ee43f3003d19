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

/// `_dsdt` of the state and the torque a: (θ̇1, θ̇2, θ̈1, θ̈2), every product in
/// gymnasium's order (Python's left to right, `x**2` of a numpy scalar as libm's pow).
#[inline(always)]
fn dsdt(s: &[f64; 4], a: f64) -> [f64; 4] {
    let (m1, m2) = (LINK_MASS_1, LINK_MASS_2);
    let l1 = LINK_LENGTH_1;
    let (lc1, lc2) = (LINK_COM_POS_1, LINK_COM_POS_2);
    let (i1, i2) = (LINK_MOI, LINK_MOI);
    let g = G;
    let [theta1, theta2, dtheta1, dtheta2] = *s;
    let cos2 = theta2.cos();
    let sin2 = theta2.sin();
    // lc1**2 and the like are Python floats squared exactly (0.25, 1.0)
    let d1 = m1 * (lc1 * lc1) + m2 * (l1 * l1 + lc2 * lc2 + 2.0 * l1 * lc2 * cos2) + i1 + i2;
    let d2 = m2 * (lc2 * lc2 + l1 * lc2 * cos2) + i2;
    let phi2 = m2 * lc2 * g * (theta1 + theta2 - PI / 2.0).cos();
    let phi1 = -m2 * l1 * lc2 * numpy_square(dtheta2) * sin2
        - 2.0 * m2 * l1 * lc2 * dtheta2 * dtheta1 * sin2
        + (m1 * lc1 + m2 * l1) * g * (theta1 - PI / 2.0).cos()
        + phi2;
    let ddtheta2 = (a + d2 / d1 * phi1 - m2 * l1 * lc2 * numpy_square(dtheta1) * sin2 - phi2)
        / (m2 * (lc2 * lc2) + i2 - numpy_square(d2) / d1);
    let ddtheta1 = -(d2 * ddtheta2 + phi1) / d1;
    [dtheta1, dtheta2, ddtheta1, ddtheta2]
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
        let dt = DT - 0.0;
        let dt2 = dt / 2.0;
        let y0 = *s;
        let k1 = dsdt(&y0, a);
        let k2 = dsdt(&std::array::from_fn(|i| y0[i] + dt2 * k1[i]), a + dt2 * 0.0);
        let k3 = dsdt(&std::array::from_fn(|i| y0[i] + dt2 * k2[i]), a + dt2 * 0.0);
        let k4 = dsdt(&std::array::from_fn(|i| y0[i] + dt * k3[i]), a + dt * 0.0);
        std::array::from_fn(|i| y0[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]))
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
        let ns = Acrobot::rk4(state, torque);
        [
            wrap(ns[0], -PI, PI),
            wrap(ns[1], -PI, PI),
            bound(ns[2], -MAX_VEL_1, MAX_VEL_1),
            bound(ns[3], -MAX_VEL_2, MAX_VEL_2),
        ]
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
