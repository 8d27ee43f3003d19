//! How each system is shown, for any medium: its name, its actions and reward in words, the
//! quantities its trajectory panels plot (with units, limits and the scale people read them
//! in), the time a step stands for, and its drawing. The explorer and the SVG figures ask
//! here instead of holding a system's constants.
//!
//! Each system has its presentation in a file of this folder named as its engine module
//! (`cartpole.rs`: `PRESENTATION`), and the table below is made from the engine's registry
//! ([`every_system!`](crate::engine::every_system)), so a new system is shown by its file
//! here and nothing else; no code here decides by a system's name.

use crate::engine::coords::Coords;
use crate::engine::params::Params;
use crate::engine::systems::SystemId;
use crate::present::role::Role;
use serde::Serialize;

pub use cartpole::{CART_HEIGHT, CART_WIDTH, CartPoleDrawing, POLE_LENGTH};

/// How one system is shown: its words and marks. Each system has one, so nothing here
/// decides by a default.
pub struct Presentation {
    /// Its name for people (`cart-pole`).
    pub name: &'static str,
    /// The action sets the explorer's `actions` row cycles through, gymnasium's first.
    pub action_sets: &'static [&'static [f64]],
    /// A letter for each action of its own action set, where people know them by letters.
    pub action_letters: Option<&'static [char]>,
    /// Each action of a two-action set in words, where people say them so ("push left");
    /// None: the verb, the value and the unit ([`action_words`]).
    pub action_names: Option<&'static [&'static str]>,
    /// What the environment rewards, in a few words.
    pub reward_rule: &'static str,
    /// The verb before an action's value in a title ("push" -10 N, "torque" 2 N·m); empty
    /// where the action's own name says it (a taxi's "pickup").
    pub action_verb: &'static str,
    /// The x axis of a plot over an episode's steps; None: `step (τ s each)`.
    pub step_label: Option<&'static str>,
    /// What a basin map's cells that succeed did, `{cap}` standing for the cap.
    pub success: &'static str,
    /// Its trajectory panels, one a quantity.
    pub quantities: &'static [Quantity],
    /// The system at a state, for any medium to draw.
    pub drawing: fn(&Coords) -> Drawing,
    /// A finite system's board (None: no board).
    pub board: Option<BoardLook>,
}

/// A board as lines of marked pieces of text, then a line saying what it shows.
pub type BoardLines = (Vec<Vec<(String, Mark)>>, String);

/// How a finite system's board is drawn.
pub struct BoardLook {
    /// The board at a state, pi* in its cells where given.
    pub lines: fn(usize, Option<&[u8]>) -> BoardLines,
    /// What a state holds besides the agent's cell, in words (Taxi's passenger and
    /// destination); None where the cell is the whole state.
    pub others: fn(usize) -> Option<String>,
}

/// The front end's table: each system's presentation module and its entry.
macro_rules! presentations {
    ($($(#[$doc:meta])* $variant:ident => $module:ident,)*) => {
        $(pub mod $module;)*

        /// The system's presentation.
        pub fn presentation(system: SystemId) -> &'static Presentation {
            match system {
                $(SystemId::$variant => &$module::PRESENTATION,)*
            }
        }
    };
}

crate::engine::every_system!(presentations);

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

/// The panels of a system's trajectory, one a quantity (a finite system has one, its
/// state's index).
pub fn quantities(system: SystemId) -> &'static [Quantity] {
    presentation(system).quantities
}

/// A finite system's one panel: the state's index (no velocity beside it, no limit).
static INDEX: [Quantity; 1] = [Quantity {
    title: "state index",
    name: "s",
    label: "s (index)",
    role: Role::Position,
    index: 0,
    velocity: "",
    velocity_role: Role::Velocity,
    limit_name: "",
    limit: 0.0,
    scale: 1.0,
}];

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
    (presentation(system).drawing)(state)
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
    /// CliffWalking's cliff.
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

/// How many of a finite system's board rows are open ground, not a frame of walls (None: a
/// system without one), so that a screen can give the board the height it takes.
pub fn board_open_rows(system: SystemId) -> Option<u16> {
    let look = presentation(system).board.as_ref()?;
    let (rows, _) = (look.lines)(0, None);
    let open = rows
        .iter()
        .filter(|r| r.iter().any(|(_, m)| *m != Mark::Wall))
        .count();
    Some(u16::try_from(open).unwrap_or(u16::MAX))
}

/// How many characters wide a finite system's board is drawn (None: a system without one),
/// so that a screen can give it the room it takes.
pub fn board_width(system: SystemId) -> Option<u16> {
    let look = presentation(system).board.as_ref()?;
    let (rows, _) = (look.lines)(0, None);
    let width = |row: &Vec<(String, Mark)>| row.iter().map(|(t, _)| t.chars().count()).sum();
    rows.iter()
        .map(width)
        .max()
        .map(|w: usize| u16::try_from(w).unwrap_or(u16::MAX))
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

/// pi*'s action as one character of a board's `arrows`: the way it moves, or Taxi's
/// pickup and dropoff.
fn arrow(arrows: &[char], action: u8) -> char {
    arrows.get(usize::from(action)).copied().unwrap_or('?')
}

/// What a finite system's state holds besides the agent's cell, in words ("passenger at
/// B, destination Y"); None on a system without a board or where the cell is the state.
pub fn others(system: SystemId, state: usize) -> Option<String> {
    presentation(system)
        .board
        .as_ref()
        .and_then(|b| (b.others)(state))
}

/// An action of the system's own set in words, for a figure's title: its name where the
/// system names them ("push left"), else [`action_words`] of its label.
pub fn action_title(
    system: SystemId,
    actions_are_its_own: bool,
    action: u8,
    label: &str,
) -> String {
    presentation(system)
        .action_names
        .filter(|_| actions_are_its_own)
        .and_then(|names| names.get(usize::from(action)))
        .map_or_else(|| action_words(system, label), |name| (*name).to_string())
}
/// The shades of the occupancy key, lowest first.
pub const SHADES: [char; 4] = ['░', '▒', '▓', '█'];

/// The shade of each open cell of a board by `occupancy` (one value a state, a cell a
/// state): its share of the largest occupancy in quarters, 1..=4 (None where it is 0 or the
/// cell is no open ground); and the caption with the key.
pub fn shade_occupancy(
    rows: &[Vec<(String, Mark)>],
    occupancy: &[f64],
    caption: &str,
) -> (Vec<Vec<Option<usize>>>, String) {
    let top = occupancy.iter().fold(0.0f64, |m, &o| m.max(o));
    let cols = rows.first().map_or(0, Vec::len);
    let shades = rows
        .iter()
        .enumerate()
        .map(|(r, row)| {
            row.iter()
                .enumerate()
                .map(|(c, (_, mark))| {
                    let o = *occupancy.get(r * cols + c)?;
                    if top <= 0.0 || o <= 0.0 || !matches!(mark, Mark::Plain | Mark::Start) {
                        return None;
                    }
                    let level = ((o / top) * SHADES.len() as f64).ceil() as usize;
                    Some(level.clamp(1, SHADES.len()))
                })
                .collect()
        })
        .collect();
    (shades, format!("occupancy Σγᵏdₖ ░▒▓█ · {caption}"))
}
