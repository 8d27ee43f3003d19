//! The cart-pole, the paper's system: its words, its two panels (x in metres, θ in degrees)
//! and its drawing, the cart on its track with the pole.

use super::{Drawing, Presentation, Quantity};
use crate::engine::coords::Coords;
use crate::engine::system::System;
use crate::engine::systems::cartpole::{CartPole, HALF_LENGTH, THETA_LIMIT, X_LIMIT};
use crate::present::role::Role;
use serde::Serialize;

pub(super) static PRESENTATION: Presentation = Presentation {
    name: "cart-pole",
    // its two forces, three with a zero push, the paper's four of its §3
    action_sets: &[
        &[-10.0, 10.0],
        &[-10.0, 0.0, 10.0],
        &[-10.0, -5.0, 5.0, 10.0],
    ],
    // push left, push right
    action_letters: Some(&['L', 'R']),
    reward_rule: "+1 a step",
    action_verb: "push",
    step_label: None,
    success: "reach {cap}",
    quantities: &QUANTITIES,
    drawing: |state| Drawing::CartPole(drawing(state)),
    action_names: Some(&["push left", "push right"]),
    board: None,
};

static QUANTITIES: [Quantity; 2] = [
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
];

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

pub fn drawing(state: &Coords) -> CartPoleDrawing {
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

