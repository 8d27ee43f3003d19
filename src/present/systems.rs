//! How each system is shown, for any medium: its name, the quantities its trajectory panels
//! plot (with units, limits and the scale people read them in), the time a step stands for,
//! and its drawing. The explorer and the SVG figures ask here instead of holding a system's
//! constants, so a new system is shown by adding its arms below.

use crate::engine::coords::Coords;
use crate::engine::params::Params;
use crate::engine::system::System;
use crate::engine::systems::SystemId;
use crate::engine::systems::acrobot::{self, Acrobot};
use crate::engine::systems::cartpole::{CartPole, HALF_LENGTH, THETA_LIMIT, X_LIMIT};
use crate::engine::systems::mountaincar::{self, MountainCar};
use crate::engine::systems::pendulum;
use crate::present::figure::Role;
use serde::Serialize;

/// How one system is shown: its words and marks. Each system has one (its arm in
/// [`presentation`], which names every system), so nothing here decides by a default.
pub struct Presentation {
    /// Its name for people (`cart-pole`).
    pub name: &'static str,
    /// The action sets the explorer's `actions` row cycles through, gymnasium's first.
    pub action_sets: &'static [&'static [f64]],
    /// A letter for each action of its own action set, where people know them by letters.
    pub action_letters: Option<&'static [char]>,
    /// What the environment rewards, in a few words.
    pub reward_rule: &'static str,
    /// The verb before an action's value in a title ("push" -10 N, "torque" 2 N·m); empty
    /// where the action's own name says it (a taxi's "pickup").
    pub action_verb: &'static str,
    /// The x axis of a plot over an episode's steps; None: `step (τ s each)`.
    pub step_label: Option<&'static str>,
    /// What a basin map's cells that succeed did, `{cap}` standing for the cap.
    pub success: &'static str,
    /// A finite system's board and the arrow of each action on it (None: no board).
    pub board: Option<BoardLook>,
}

/// A board as lines of marked pieces of text, then a line saying what it shows.
pub type BoardLines = (Vec<Vec<(String, Mark)>>, String);

/// How a finite system's board is drawn.
pub struct BoardLook {
    /// The board at a state, pi* in its cells where given.
    pub lines: fn(usize, Option<&[u8]>) -> BoardLines,
    /// pi*'s action as one character: the direction it moves, or Taxi's p and d.
    pub arrows: &'static [char],
}

/// The system's presentation.
pub fn presentation(system: SystemId) -> &'static Presentation {
    match system {
        SystemId::CartPole => &CARTPOLE,
        SystemId::Pendulum => &PENDULUM,
        SystemId::MountainCar => &MOUNTAINCAR,
        SystemId::Acrobot => &ACROBOT,
        SystemId::CliffWalking => &CLIFFWALKING,
        SystemId::Taxi => &TAXI,
        SystemId::FrozenLake => &FROZENLAKE,
        SystemId::FrozenLake8x8 => &FROZENLAKE8X8,
        SystemId::CliffWalkingSlippery => &CLIFFWALKING_SLIPPERY,
    }
}

static CARTPOLE: Presentation = Presentation {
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
    board: None,
};

static PENDULUM: Presentation = Presentation {
    name: "pendulum",
    action_sets: &[&[-2.0, 2.0], &[-2.0, 0.0, 2.0], &[-2.0, -1.0, 1.0, 2.0]],
    action_letters: None,
    reward_rule: "-(θ² + 0.1 θ̇² + 0.001 u²) a step",
    action_verb: "torque",
    step_label: None,
    success: "end held upright",
    board: None,
};

static MOUNTAINCAR: Presentation = Presentation {
    name: "mountain car",
    // fixed actions: the one set
    action_sets: &[&[0.0, 1.0, 2.0]],
    action_letters: Some(&['L', 'N', 'R']),
    reward_rule: "-1 a step until the flag",
    action_verb: "push",
    // gymnasium gives the car no time step; it renders 30 frames a second
    step_label: Some("step (1/30 s each)"),
    success: "reach the flag",
    board: None,
};

static ACROBOT: Presentation = Presentation {
    name: "acrobot",
    action_sets: &[&[-1.0, 0.0, 1.0]],
    action_letters: None,
    reward_rule: "-1 a step until the tip is above the line",
    action_verb: "torque",
    step_label: None,
    success: "swing the tip above the line",
    board: None,
};

static CLIFFWALKING: Presentation = Presentation {
    name: "cliff walk",
    // fixed: the one set of digits
    action_sets: &[&[0.0, 1.0, 2.0, 3.0]],
    // up, right, down, left
    action_letters: Some(&['U', 'R', 'D', 'L']),
    reward_rule: "-1 a step, -100 into the cliff",
    action_verb: "move",
    // a finite system's steps stand for no time
    step_label: Some("step"),
    success: "reach the goal",
    board: Some(BoardLook {
        lines: cliff_board,
        arrows: &['↑', '→', '↓', '←'],
    }),
};

static CLIFFWALKING_SLIPPERY: Presentation = Presentation {
    name: "slippery cliff walk",
    action_sets: &[&[0.0, 1.0, 2.0, 3.0]],
    action_letters: Some(&['U', 'R', 'D', 'L']),
    reward_rule: "-1 a step, -100 into the cliff; a move slips to either side with 1/3 each",
    action_verb: "move",
    step_label: Some("step"),
    success: "reach the goal",
    board: Some(BoardLook {
        lines: cliff_board,
        arrows: &['↑', '→', '↓', '←'],
    }),
};

static FROZENLAKE: Presentation = Presentation {
    name: "frozen lake",
    action_sets: &[&[0.0, 1.0, 2.0, 3.0]],
    // left, down, right, up
    action_letters: Some(&['L', 'D', 'R', 'U']),
    reward_rule: "+1 at the goal; a move slips to either side with 1/3 each",
    action_verb: "move",
    step_label: Some("step"),
    success: "reach the goal",
    board: Some(BoardLook {
        lines: lake_board_4x4,
        arrows: &['←', '↓', '→', '↑'],
    }),
};

static FROZENLAKE8X8: Presentation = Presentation {
    name: "frozen lake 8x8",
    action_sets: &[&[0.0, 1.0, 2.0, 3.0]],
    action_letters: Some(&['L', 'D', 'R', 'U']),
    reward_rule: "+1 at the goal; a move slips to either side with 1/3 each",
    action_verb: "move",
    step_label: Some("step"),
    success: "reach the goal",
    board: Some(BoardLook {
        lines: lake_board_8x8,
        arrows: &['←', '↓', '→', '↑'],
    }),
};

static TAXI: Presentation = Presentation {
    name: "taxi",
    action_sets: &[&[0.0, 1.0, 2.0, 3.0, 4.0, 5.0]],
    // south, north, east, west, pickup, dropoff
    action_letters: Some(&['S', 'N', 'E', 'W', 'P', 'D']),
    reward_rule: "-1 a step, -10 a wrong pickup or dropoff, +20 the delivery",
    action_verb: "",
    step_label: Some("step"),
    success: "deliver the passenger",
    board: Some(BoardLook {
        lines: taxi_board,
        arrows: &['↓', '↑', '→', '←', 'p', 'd'],
    }),
};

/// An action in words, for a figure's title: its verb, its label (the engine's), its unit,
/// those that are there (`push -10 N`, `torque 2 N·m`, `move up`, `pickup`).
pub fn action_words(system: SystemId, label: &str) -> String {
    let unit = system.action_rules().unit;
    [presentation(system).action_verb, label, unit]
        .into_iter()
        .filter(|w| !w.is_empty())
        .collect::<Vec<_>>()
        .join(" ")
}

/// A system's name for people (`cart-pole`).
pub fn name(system: SystemId) -> &'static str {
    presentation(system).name
}

/// "forces -10,-5,5,10 N" for an action set other than the system's own (gymnasium's for
/// the cart-pole); None for that one.
pub fn actions_label(params: &Params) -> Option<String> {
    let rules = params.system.action_rules();
    (params.actions != params.system.default_actions())
        .then(|| format!("{} {} {}", rules.plural, params.actions, rules.unit))
}

/// The action sets the explorer's `actions` row cycles through, gymnasium's first.
pub fn action_sets(system: SystemId) -> &'static [&'static [f64]] {
    presentation(system).action_sets
}

/// A letter for each action of the system's own action set, where people know them by
/// letters (the cart-pole's L and R: push left, push right).
pub fn action_letters(system: SystemId) -> Option<&'static [char]> {
    presentation(system).action_letters
}

/// What the environment rewards, in a few words (`+1 a step`).
pub fn reward_rule(system: SystemId) -> &'static str {
    presentation(system).reward_rule
}

/// What the cells of a basin map that succeed did, by the task's rule, with `cap` steps at
/// most: "reach 500", "reach the flag".
pub fn success_words(system: SystemId, cap: usize) -> String {
    presentation(system)
        .success
        .replace("{cap}", &cap.to_string())
}

/// The x axis of a plot over an episode's steps, with its unit of time:
/// `step (0.02 s each)`.
pub fn step_label(system: SystemId) -> String {
    match presentation(system).step_label {
        Some(label) => label.into(),
        None => format!("step ({} s each)", system.spec().tau),
    }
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
    /// The velocity's name; empty where the next coordinate is not this one's velocity.
    pub velocity: &'static str,
    pub velocity_role: Role,
    /// The limit's name: one starting with ± has lines at ±limit, any other the one line
    /// at +limit (the mountain car's flag).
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
        SystemId::Pendulum => [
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
        ],
        SystemId::MountainCar => [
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
        ],
        SystemId::Acrobot => [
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
        ],
        SystemId::CliffWalking
        | SystemId::Taxi
        | SystemId::FrozenLake
        | SystemId::FrozenLake8x8
        | SystemId::CliffWalkingSlippery => finite_quantities(system),
    }
}

/// A finite system's panels: the state index (no velocity beside it), then the same index.
fn finite_quantities(system: SystemId) -> [Quantity; 2] {
    let last = system.table().map_or(0, |t| t.states() - 1) as f64;
    let index = |title| Quantity {
        title,
        name: "s",
        label: "s (index)",
        role: Role::Position,
        index: 0,
        velocity: "",
        velocity_role: Role::Velocity,
        limit_name: "",
        limit: last,
        scale: 1.0,
    };
    [index("state index"), index("state index")]
}

/// A system at a state, in its own units, for any medium to draw.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub enum Drawing {
    CartPole(CartPoleDrawing),
    /// The classic-control systems: strokes in the system's own plane.
    Sketch(Sketch),
    Board(BoardDrawing),
}

/// The drawing of `system` at `state`.
pub fn drawing(system: SystemId, state: &Coords) -> Drawing {
    match system {
        SystemId::CartPole => Drawing::CartPole(cartpole_drawing(state)),
        SystemId::Pendulum => Drawing::Sketch(pendulum_drawing(state)),
        SystemId::MountainCar => Drawing::Sketch(mountaincar_drawing(state)),
        SystemId::Acrobot => Drawing::Sketch(acrobot_drawing(state)),
        SystemId::CliffWalking
        | SystemId::Taxi
        | SystemId::FrozenLake
        | SystemId::FrozenLake8x8
        | SystemId::CliffWalkingSlippery => Drawing::Board(board_drawing(system, state)),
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

/// A part of a sketch, drawn in the theme's colour of the same name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum Part {
    /// The ground, the hill, the pendulum's circle.
    Track,
    /// A goal or a bound (the flag, the line the acrobot's tip must pass).
    Limit,
    /// The body moved (the car, a pivot).
    Cart,
    /// A rod or a link.
    Pole,
}

/// One polyline of a sketch.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Stroke {
    pub part: Part,
    pub points: Vec<[f64; 2]>,
    /// A stroke drawn thick (a rod, a link).
    pub thick: bool,
}

/// A system drawn as strokes in its own plane, with equal scales on both axes, for any
/// medium: the pendulum, the mountain car on its hill, the acrobot's two links.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Sketch {
    /// The x and y ranges the sketch must show.
    pub x: [f64; 2],
    pub y: [f64; 2],
    /// Strokes, back to front.
    pub strokes: Vec<Stroke>,
    /// Words at places: the flag's, the goal line's.
    pub labels: Vec<([f64; 2], String)>,
    /// The state in people's units (`θ 12.3° · θ̇ 1.2 rad/s`).
    pub info: String,
    /// The axis under the sketch, if it means something (`x (m)`).
    pub x_label: Option<&'static str>,
    pub terminated: bool,
}

fn stroke(part: Part, points: Vec<[f64; 2]>, thick: bool) -> Stroke {
    Stroke {
        part,
        points,
        thick,
    }
}

fn short(v: f64) -> String {
    crate::present::format::number(v, 3, crate::present::format::SCREEN)
}

/// The pendulum: its circle, the rod from the pivot to the tip (θ = 0 upright, positive
/// counter-clockwise, as gymnasium draws it) and the pivot.
pub fn pendulum_drawing(state: &Coords) -> Sketch {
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

/// The hill's height at a position, as gymnasium draws it: sin(3x) · 0.45 + 0.55.
pub fn hill(x: f64) -> f64 {
    (3.0 * x).sin() * 0.45 + 0.55
}

/// The mountain car: the hill from the wall to the right end, the flag at 0.5, the car a
/// box on the slope.
pub fn mountaincar_drawing(state: &Coords) -> Sketch {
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

/// The acrobot: the line its tip must pass (one link length above the pivot), the two
/// links from the pivot (θ1 = θ2 = 0 hanging down, as gymnasium draws them).
pub fn acrobot_drawing(state: &Coords) -> Sketch {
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

/// A finite system's board at a state: which system, the state's index, whether it is
/// terminal. [`board`] lays it out as marked text for any medium.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BoardDrawing {
    pub system: SystemId,
    pub state: usize,
    pub terminated: bool,
}

pub fn board_drawing(system: SystemId, state: &Coords) -> BoardDrawing {
    let states = system.table().map_or(1, |t| t.states());
    let s = crate::engine::systems::finite::index(&state.to_array(), states);
    BoardDrawing {
        system,
        state: s,
        terminated: system.table().is_some_and(|t| t.terminal[s]),
    }
}

/// What a piece of a board is, for its colour.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum Mark {
    /// Open ground.
    Plain,
    /// A wall or the board's frame.
    Wall,
    /// CliffWalking's cliff, FrozenLake's holes.
    Cliff,
    /// CliffWalking's start.
    Start,
    /// CliffWalking's goal, Taxi's destination.
    Goal,
    /// Taxi's passenger waiting at a stand.
    Passenger,
    /// The agent: the walker, the taxi.
    Agent,
}

/// A board as lines of marked pieces of text, the same width each (one character a piece's
/// column on a terminal, a fixed-width font elsewhere), then a line saying what it shows.
pub fn board(drawing: &BoardDrawing) -> (Vec<Vec<(String, Mark)>>, String) {
    board_with(drawing, None)
}

/// Dynamic programming's optimum drawn on a board: pi*(s) as an arrow (or Taxi's p and d)
/// in every open cell, V* and pi* at the agent in the caption.
pub struct BoardOptimum<'a> {
    pub value: &'a [f64],
    pub policy: &'a [u8],
}

/// [`board`], with pi* in its cells where an optimum is given.
pub fn board_with(
    drawing: &BoardDrawing,
    optimum: Option<&BoardOptimum>,
) -> (Vec<Vec<(String, Mark)>>, String) {
    match &presentation(drawing.system).board {
        Some(look) => (look.lines)(drawing.state, optimum.map(|o| o.policy)),
        None => (Vec::new(), String::new()),
    }
}

/// The shades of the occupancy key, lowest first.
pub const SHADES: [char; 4] = ['░', '▒', '▓', '█'];

/// Shades a board's open cells by `occupancy` (one value a state, a cell a state, cells of
/// three characters): the cell's two outer characters become the shade of its share of the
/// largest occupancy (none where it is 0); returns the caption with the key.
pub fn shade_occupancy(
    rows: &mut [Vec<(String, Mark)>],
    occupancy: &[f64],
    caption: &str,
) -> String {
    let top = occupancy.iter().fold(0.0f64, |m, &o| m.max(o));
    let cols = rows.first().map_or(0, Vec::len);
    for (r, row) in rows.iter_mut().enumerate() {
        for (c, (text, mark)) in row.iter_mut().enumerate() {
            let Some(&o) = occupancy.get(r * cols + c) else {
                continue;
            };
            if top <= 0.0 || o <= 0.0 || !matches!(mark, Mark::Plain | Mark::Start) {
                continue;
            }
            let level = ((o / top) * SHADES.len() as f64).ceil() as usize;
            let shade = SHADES[level.clamp(1, SHADES.len()) - 1];
            let middle: String = text.chars().nth(1).into_iter().collect();
            *text = format!("{shade}{middle}{shade}");
        }
    }
    format!("occupancy Σγᵏdₖ ░▒▓█ · {caption}")
}

/// V* and pi* at the agent's state, for people: `V* 4.725 · π* up`.
pub fn optimum_here(drawing: &BoardDrawing, optimum: &BoardOptimum) -> Option<String> {
    let s = drawing.state;
    let labels = drawing.system.table().map_or(&[][..], |t| t.labels);
    let (v, a) = (optimum.value.get(s)?, optimum.policy.get(s)?);
    Some(format!(
        "V* {} · π* {}",
        crate::present::format::number(*v, 4, crate::present::format::SCREEN),
        labels.get(usize::from(*a)).copied().unwrap_or("?")
    ))
}

/// pi*'s action as one character: the direction it moves, or Taxi's pickup and dropoff.
fn policy_arrow(system: SystemId, action: u8) -> char {
    let arrows = presentation(system)
        .board
        .as_ref()
        .map_or(&[][..], |b| b.arrows);
    arrows.get(usize::from(action)).copied().unwrap_or('?')
}

fn cliff_board(state: usize, policy: Option<&[u8]>) -> (Vec<Vec<(String, Mark)>>, String) {
    use crate::engine::systems::cliffwalking::{COLS, GOAL, ROWS, START, cliff};
    let lines = (0..ROWS)
        .map(|row| {
            (0..COLS)
                .map(|col| {
                    let s = row * COLS + col;
                    let (text, mark) = if s == state {
                        ("[@]", Mark::Agent)
                    } else if cliff(row, col) {
                        ("~~~", Mark::Cliff)
                    } else if s == GOAL {
                        (" G ", Mark::Goal)
                    } else if let Some(&a) = policy.and_then(|p| p.get(s)) {
                        let arrow = policy_arrow(SystemId::CliffWalking, a);
                        let mark = if s == START { Mark::Start } else { Mark::Plain };
                        return (format!(" {arrow} "), mark);
                    } else if s == START {
                        (" S ", Mark::Start)
                    } else {
                        (" · ", Mark::Plain)
                    };
                    (text.to_string(), mark)
                })
                .collect()
        })
        .collect();
    let (row, col) = (state / COLS, state % COLS);
    (lines, format!("row {row}, column {col}"))
}

fn lake_board_4x4(state: usize, policy: Option<&[u8]>) -> BoardLines {
    lake_board(&crate::engine::systems::frozenlake::MAP_4X4, state, policy)
}

fn lake_board_8x8(state: usize, policy: Option<&[u8]>) -> BoardLines {
    lake_board(&crate::engine::systems::frozenlake::MAP_8X8, state, policy)
}

/// A frozen lake: its start S, its holes, its goal G, the agent, pi* on the ice.
fn lake_board(map: &[&str], state: usize, policy: Option<&[u8]>) -> BoardLines {
    let cols = map[0].len();
    let lines = map
        .iter()
        .enumerate()
        .map(|(row, text)| {
            text.bytes()
                .enumerate()
                .map(|(col, letter)| {
                    let s = row * cols + col;
                    let (text, mark) = if s == state {
                        ("[@]", Mark::Agent)
                    } else if letter == b'H' {
                        ("~~~", Mark::Cliff)
                    } else if letter == b'G' {
                        (" G ", Mark::Goal)
                    } else if let Some(&a) = policy.and_then(|p| p.get(s)) {
                        let arrow = policy_arrow(SystemId::FrozenLake, a);
                        let mark = if letter == b'S' {
                            Mark::Start
                        } else {
                            Mark::Plain
                        };
                        return (format!(" {arrow} "), mark);
                    } else if letter == b'S' {
                        (" S ", Mark::Start)
                    } else {
                        (" · ", Mark::Plain)
                    };
                    (text.to_string(), mark)
                })
                .collect()
        })
        .collect();
    let (row, col) = (state / cols, state % cols);
    (lines, format!("row {row}, column {col} · ~~~ a hole"))
}

fn taxi_board(state: usize, policy: Option<&[u8]>) -> (Vec<Vec<(String, Mark)>>, String) {
    use crate::engine::systems::taxi::{LOC_NAMES, LOCS, MAP, decode, encode};
    let (row, col, pass, dest) = decode(state);
    let lines = MAP
        .iter()
        .enumerate()
        .map(|(line, text)| {
            text.chars()
                .enumerate()
                .map(|(column, c)| {
                    let cell = (line >= 1 && column % 2 == 1)
                        .then(|| (line - 1, (column - 1) / 2))
                        .filter(|&(r, c)| r < 5 && c < 5);
                    let stand = cell.and_then(|at| LOCS.iter().position(|&l| l == at));
                    let (text, mark) = if cell == Some((row, col)) {
                        // the taxi: @ with the passenger aboard, o without
                        (if pass == 4 { "@" } else { "o" }.to_string(), Mark::Agent)
                    } else if let Some(stand) = stand {
                        let mark = if stand == dest {
                            Mark::Goal
                        } else if stand == pass {
                            Mark::Passenger
                        } else {
                            Mark::Plain
                        };
                        (LOC_NAMES[stand].to_string(), mark)
                    } else if let (Some((r, c)), Some(policy)) = (cell, policy) {
                        // pi* with the taxi here, the passenger and destination as they are
                        let a = policy.get(encode(r, c, pass, dest)).copied().unwrap_or(0);
                        (policy_arrow(SystemId::Taxi, a).to_string(), Mark::Plain)
                    } else if c == ':' || c == ' ' {
                        (c.to_string(), Mark::Plain)
                    } else {
                        (c.to_string(), Mark::Wall)
                    };
                    (text, mark)
                })
                .collect()
        })
        .collect();
    let passenger = if pass == 4 {
        "in the taxi".to_string()
    } else {
        format!("at {}", LOC_NAMES[pass])
    };
    (
        lines,
        format!("passenger {passenger} · destination {}", LOC_NAMES[dest]),
    )
}
