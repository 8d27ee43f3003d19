//! The pendulum: its words, its panels (θ in degrees, θ̇ in rad/s) and its drawing, the rod
//! on its circle.

use super::{Drawing, Part, Presentation, Quantity, Sketch, short, stroke};
use crate::engine::coords::Coords;
use crate::engine::systems::pendulum;
use crate::present::role::Role;

pub(super) static PRESENTATION: Presentation = Presentation {
    name: "pendulum",
    action_sets: &[&[-2.0, 2.0], &[-2.0, 0.0, 2.0], &[-2.0, -1.0, 1.0, 2.0]],
    action_letters: None,
    reward_rule: "-(θ² + 0.1 θ̇² + 0.001 u²) a step",
    action_verb: "torque",
    step_label: None,
    success: "end held upright",
    quantities: &QUANTITIES,
    drawing: |state| Drawing::Sketch(drawing(state)),
    action_names: None,
    board: None,
};

static QUANTITIES: [Quantity; 2] = [
    Quantity {
        title: "pendulum angle",
        name: "θ",
        label: "θ (°)",
        role: Role::Angle,
        index: 0,
        velocity: "θ̇ (°/s)",
        velocity_role: Role::AngularVelocity,
        limit_name: "±180° (hanging)",
        limit: std::f64::consts::PI,
        scale: 180.0 / std::f64::consts::PI,
    },
    Quantity {
        title: "angular velocity",
        name: "θ̇",
        label: "θ̇ (rad/s)",
        role: Role::AngularVelocity,
        index: 1,
        velocity: "",
        velocity_role: Role::AngularVelocity,
        limit_name: "±8 rad/s (clip)",
        limit: pendulum::MAX_SPEED,
        scale: 1.0,
    },
];

/// The pendulum: its circle, the rod from the pivot to the tip (θ = 0 upright, positive
/// counter-clockwise, as gymnasium draws it) and the pivot.
pub fn drawing(state: &Coords) -> Sketch {
    let [theta, theta_dot] = state.to_array();
    let circle = (0..=48)
        .map(|i| {
            let a = f64::from(i) * std::f64::consts::TAU / 48.0;
            [a.cos(), a.sin()]
        })
        .collect();
    let tip = [-theta.sin(), theta.cos()];
    let upright = pendulum::angle_normalize(theta);
    Sketch {
        x: [-1.3, 1.3],
        y: [-1.3, 1.3],
        strokes: vec![
            stroke(Part::Track, circle, false),
            stroke(Part::Limit, vec![[0.0, 1.0], [0.0, 1.25]], false),
            stroke(Part::Pole, vec![[0.0, 0.0], tip], true),
            stroke(Part::Cart, vec![[-0.06, 0.0], [0.06, 0.0]], true),
        ],
        labels: vec![([0.08, 1.2], "up".into())],
        info: format!(
            "θ {}° · θ̇ {} rad/s",
            short(upright.to_degrees()),
            short(theta_dot)
        ),
        x_label: None,
        terminated: false,
    }
}

