//! The mountain car: its words, its panels (position and velocity) and its drawing, the car
//! on its hill with the flag.

use super::{Drawing, Part, Presentation, Quantity, Sketch, short, stroke};
use crate::engine::coords::Coords;
use crate::engine::system::System;
use crate::engine::systems::mountaincar::{self, MountainCar};
use crate::present::role::Role;

pub(super) static PRESENTATION: Presentation = Presentation {
    name: "mountain car",
    // fixed actions: the one set
    action_sets: &[&[0.0, 1.0, 2.0]],
    action_letters: Some(&['L', 'N', 'R']),
    reward_rule: "-1 a step until the flag",
    action_verb: "push",
    // gymnasium gives the car no time step; it renders 30 frames a second
    step_label: Some("step (1/30 s each)"),
    success: "reach the flag",
    quantities: &QUANTITIES,
    drawing: |state| Drawing::Sketch(drawing(state)),
    action_names: None,
    board: None,
};

static QUANTITIES: [Quantity; 2] = [
    Quantity {
        title: "car position",
        name: "x",
        label: "x (m)",
        role: Role::Position,
        index: 0,
        velocity: "",
        velocity_role: Role::Velocity,
        limit_name: "flag 0.5 m",
        limit: mountaincar::GOAL_POSITION,
        scale: 1.0,
    },
    Quantity {
        title: "car velocity",
        name: "v",
        label: "v (m/step)",
        role: Role::Velocity,
        index: 1,
        velocity: "",
        velocity_role: Role::Velocity,
        limit_name: "±0.07 (clip)",
        limit: mountaincar::MAX_SPEED,
        scale: 1.0,
    },
];

/// The hill's height at a position, as gymnasium draws it: sin(3x) · 0.45 + 0.55.
pub fn hill(x: f64) -> f64 {
    (3.0 * x).sin() * 0.45 + 0.55
}

/// The mountain car: the hill from the wall to the right end, the flag at 0.5, the car a
/// box on the slope.
pub fn drawing(state: &Coords) -> Sketch {
    let [position, velocity] = state.to_array();
    let (lo, hi) = (mountaincar::MIN_POSITION, mountaincar::MAX_POSITION);
    let ground = (0..=90)
        .map(|i| {
            let x = lo + (hi - lo) * f64::from(i) / 90.0;
            [x, hill(x)]
        })
        .collect();
    let flag_x = mountaincar::GOAL_POSITION;
    let flag_y = hill(flag_x);
    let slope = (3.0 * position).cos() * 1.35;
    let (along, up) = {
        let n = (1.0 + slope * slope).sqrt();
        ([1.0 / n, slope / n], [-slope / n, 1.0 / n])
    };
    let base = [position, hill(position)];
    let corner = |a: f64, u: f64| {
        [
            base[0] + a * along[0] + u * up[0],
            base[1] + a * along[1] + u * up[1],
        ]
    };
    let (w, h) = (0.06, 0.05);
    let body = vec![
        corner(-w, 0.01),
        corner(w, 0.01),
        corner(w, h),
        corner(-w, h),
        corner(-w, 0.01),
    ];
    let terminated = MountainCar.terminated(&[position, velocity]);
    Sketch {
        x: [lo - 0.05, hi + 0.05],
        y: [0.0, 1.15],
        strokes: vec![
            stroke(Part::Track, ground, false),
            stroke(Part::Track, vec![[lo, hill(lo)], [lo, 1.1]], false),
            stroke(
                Part::Limit,
                vec![[flag_x, flag_y], [flag_x, flag_y + 0.15]],
                false,
            ),
            stroke(
                Part::Limit,
                vec![
                    [flag_x, flag_y + 0.15],
                    [flag_x + 0.08, flag_y + 0.125],
                    [flag_x, flag_y + 0.1],
                ],
                false,
            ),
            stroke(Part::Cart, body, true),
        ],
        labels: vec![([flag_x - 0.12, flag_y + 0.22], "flag".into())],
        info: format!("x {} m · v {}", short(position), short(velocity)),
        x_label: Some("x (m)"),
        terminated,
    }
}

