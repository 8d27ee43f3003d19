//! The acrobot: its words, its panels (the two links' angles in degrees) and its drawing, the
//! two links under the goal line.

use super::{Drawing, Part, Presentation, Quantity, Sketch, short, stroke};
use crate::engine::coords::Coords;
use crate::engine::system::System;
use crate::engine::systems::acrobot::{self, Acrobot};
use crate::present::role::Role;

pub(super) static PRESENTATION: Presentation = Presentation {
    name: "acrobot",
    action_sets: &[&[-1.0, 0.0, 1.0]],
    action_letters: None,
    reward_rule: "-1 a step until the tip is above the line",
    action_verb: "torque",
    step_label: None,
    success: "swing the tip above the line",
    quantities: &QUANTITIES,
    drawing: |state| Drawing::Sketch(drawing(state)),
    action_names: None,
    board: None,
};

static QUANTITIES: [Quantity; 2] = [
    Quantity {
        title: "link 1 angle",
        name: "θ1",
        label: "θ1 (°)",
        role: Role::Angle,
        index: 0,
        velocity: "",
        velocity_role: Role::AngularVelocity,
        limit_name: "±180° (wrap)",
        limit: std::f64::consts::PI,
        scale: 180.0 / std::f64::consts::PI,
    },
    Quantity {
        title: "link 2 angle",
        name: "θ2",
        label: "θ2 (°)",
        role: Role::Position,
        index: 1,
        velocity: "",
        velocity_role: Role::AngularVelocity,
        limit_name: "±180° (wrap)",
        limit: std::f64::consts::PI,
        scale: 180.0 / std::f64::consts::PI,
    },
];

/// The acrobot: the line its tip must pass (one link length above the pivot), the two
/// links from the pivot (θ1 = θ2 = 0 hanging down, as gymnasium draws them).
pub fn drawing(state: &Coords) -> Sketch {
    let s: [f64; 4] = state.to_array();
    let l1 = acrobot::LINK_LENGTH_1;
    let l2 = acrobot::LINK_LENGTH_2;
    let p1 = [l1 * s[0].sin(), -l1 * s[0].cos()];
    let p2 = [
        p1[0] + l2 * (s[0] + s[1]).sin(),
        p1[1] - l2 * (s[0] + s[1]).cos(),
    ];
    let goal = acrobot::GOAL_HEIGHT;
    Sketch {
        x: [-2.2, 2.2],
        y: [-2.2, 2.2],
        strokes: vec![
            stroke(Part::Limit, vec![[-2.2, goal], [2.2, goal]], false),
            stroke(Part::Pole, vec![[0.0, 0.0], p1], true),
            stroke(Part::Pole, vec![p1, p2], true),
            stroke(Part::Cart, vec![[-0.06, 0.0], [0.06, 0.0]], true),
        ],
        labels: vec![([-2.1, goal + 0.25], "goal".into())],
        info: format!(
            "θ1 {}° · θ2 {}° · tip {}",
            short(s[0].to_degrees()),
            short(s[1].to_degrees()),
            short(Acrobot::height(&s))
        ),
        x_label: None,
        terminated: Acrobot.terminated(&s),
    }
}

