//! How each system is shown, for any medium: its name, the quantities its trajectory panels
//! plot (with units, limits and the scale people read them in), the time a step stands for,
//! and its drawing. The explorer and the SVG figures ask here instead of holding a system's
//! constants, so a new system is shown by adding its arms below.

use crate::engine::coords::Coords;
use crate::engine::params::Params;
use crate::engine::system::System;
use crate::engine::systems::SystemId;
use crate::engine::systems::cartpole::{CartPole, HALF_LENGTH, THETA_LIMIT, X_LIMIT};
use crate::present::figure::Role;
use serde::Serialize;

/// A system's name for people (`cart-pole`).
pub fn name(system: SystemId) -> &'static str {
    match system {
        SystemId::CartPole => "cart-pole",
    }
}

/// "forces -10,-5,5,10 N" for an action set other than the system's own (gymnasium's for
/// the cart-pole); None for that one.
pub fn actions_label(params: &Params) -> Option<String> {
    let rules = params.system.action_rules();
    (params.actions != params.system.default_actions())
        .then(|| format!("{} {} {}", rules.plural, params.actions, rules.unit))
}

/// The action sets the explorer's `actions` row cycles through, gymnasium's first (the
/// cart-pole's: its two forces, three with a zero push, the paper's four of its §3).
pub fn action_sets(system: SystemId) -> &'static [&'static [f64]] {
    match system {
        SystemId::CartPole => &[
            &[-10.0, 10.0],
            &[-10.0, 0.0, 10.0],
            &[-10.0, -5.0, 5.0, 10.0],
        ],
    }
}

/// A letter for each action of the system's own action set, where people know them by
/// letters (the cart-pole's L and R: push left, push right).
pub fn action_letters(system: SystemId) -> Option<&'static [char]> {
    match system {
        SystemId::CartPole => Some(&['L', 'R']),
    }
}

/// What the environment rewards, in a few words (`+1 a step`).
pub fn reward_rule(system: SystemId) -> &'static str {
    match system {
        SystemId::CartPole => "+1 a step",
    }
}

/// The x axis of a plot over an episode's steps, with its unit of time:
/// `step (0.02 s each)`.
pub fn step_label(system: SystemId) -> String {
    format!("step ({} s each)", system.spec().tau)
}

/// One trajectory panel: a coordinate, the velocity beside it, its termination limit, and the
/// scale from the state's unit to the one plotted.
pub struct Quantity {
    pub title: &'static str,
    pub name: &'static str,
    pub label: &'static str,
    pub role: Role,
    /// The coordinate plotted; its velocity is the next one.
    pub index: usize,
    pub velocity: &'static str,
    pub velocity_role: Role,
    pub limit_name: &'static str,
    pub limit: f64,
    /// From the state's unit to the plotted one.
    pub scale: f64,
}

/// The two panels of a system's trajectory.
pub fn quantities(system: SystemId) -> [Quantity; 2] {
    match system {
        SystemId::CartPole => [
            Quantity {
                title: "cart position",
                name: "x",
                label: "x (m)",
                role: Role::Position,
                index: 0,
                velocity: "ẋ (m/s)",
                velocity_role: Role::Velocity,
                limit_name: "±2.4 m",
                limit: X_LIMIT,
                scale: 1.0,
            },
            Quantity {
                title: "pole angle",
                name: "θ",
                label: "θ (°)",
                role: Role::Angle,
                index: 2,
                velocity: "θ̇ (°/s)",
                velocity_role: Role::AngularVelocity,
                limit_name: "±12°",
                limit: THETA_LIMIT,
                scale: 180.0 / std::f64::consts::PI,
            },
        ],
    }
}

/// A system at a state, in its own units, for any medium to draw.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub enum Drawing {
    CartPole(CartPoleDrawing),
}

/// The drawing of `system` at `state`.
pub fn drawing(system: SystemId, state: &Coords) -> Drawing {
    match system {
        SystemId::CartPole => Drawing::CartPole(cartpole_drawing(state)),
    }
}

/// The cart-pole at a state, in metres, for any medium: the track along y = 0 with the
/// ±2.4 limits, the cart (gymnasium's proportions: 0.4 × 0.24 for a 4.8 m wide world) and
/// the pole (its full length 1 m) from the top of the cart, leaning right for θ > 0.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CartPoleDrawing {
    /// x from, x to of the track line.
    pub track: [f64; 2],
    /// x of the two termination limits.
    pub limits: [f64; 2],
    /// Lower-left corner and size of the cart.
    pub cart: [f64; 4],
    /// Pivot and tip of the pole.
    pub pole: [[f64; 2]; 2],
    /// Whether the state has terminated (outside a limit).
    pub terminated: bool,
}

pub const CART_WIDTH: f64 = 0.4;
pub const CART_HEIGHT: f64 = 0.24;
pub const POLE_LENGTH: f64 = 2.0 * HALF_LENGTH;

pub fn cartpole_drawing(state: &Coords) -> CartPoleDrawing {
    let [x, _, theta, _] = state.to_array();
    let pivot = [x, CART_HEIGHT];
    CartPoleDrawing {
        track: [-X_LIMIT - 0.3, X_LIMIT + 0.3],
        limits: [-X_LIMIT, X_LIMIT],
        cart: [x - CART_WIDTH / 2.0, 0.0, CART_WIDTH, CART_HEIGHT],
        pole: [
            pivot,
            [
                pivot[0] + POLE_LENGTH * theta.sin(),
                pivot[1] + POLE_LENGTH * theta.cos(),
            ],
        ],
        terminated: CartPole::default().terminated(&state.to_array()),
    }
}
