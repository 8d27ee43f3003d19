//! gymnasium's Taxi-v4 (its defaults, `is_rainy=False`, `fickle_passenger=False`): a 5 × 5
//! map with walls, four stands R (0,0), G (0,4), Y (4,0), B (4,3); the state
//! ((row * 5 + col) * 5 + passenger) * 4 + destination, the passenger 0..3 at a stand or 4
//! in the taxi. Rewards: -1 a step, -10 a pickup or dropoff where there is none to make,
//! +20 the delivery, which terminates. Episodes stop after 200 steps.
//!
//! The table is built as gymnasium's `_build_dry_transitions` builds it, the initial
//! distribution as its constructor does (uniform over the 300 states with the passenger at
//! a stand other than the destination).

use super::finite::{INDEX, Outcome, Table, Tabular};
use crate::system::Spec;
use crate::systems::{Board, Descriptor, Layout, NodeCost, Success};
use std::sync::LazyLock;

pub const ROWS: usize = 5;
pub const COLS: usize = 5;
pub const STATES: usize = 500;
/// gymnasium's TimeLimit for Taxi-v4.
pub const MAX_EPISODE_STEPS: usize = 200;
/// south, north, east, west, pickup, dropoff: gymnasium's action numbers.
pub const LABELS: &[&str] = &["south", "north", "east", "west", "pickup", "dropoff"];
/// The four stands R, G, Y, B as (row, col).
pub const LOCS: [(usize, usize); 4] = [(0, 0), (0, 4), (4, 0), (4, 3)];
/// The stands' letters.
pub const LOC_NAMES: [char; 4] = ['R', 'G', 'Y', 'B'];
/// gymnasium's map: `|` is a wall, `:` none.
pub const MAP: [&str; 7] = [
    "+---------+",
    "|R: | : :G|",
    "| : | : : |",
    "| : : : : |",
    "| | : | : |",
    "|Y| : |B: |",
    "+---------+",
];

pub static SPEC: Spec = Spec {
    id: "Taxi-v4",
    coordinates: &[INDEX],
    tau: 1.0,
};

/// gymnasium's `encode`.
pub fn encode(row: usize, col: usize, passenger: usize, destination: usize) -> usize {
    ((row * 5 + col) * 5 + passenger) * 4 + destination
}

/// gymnasium's `decode`: (row, col, passenger, destination).
pub fn decode(state: usize) -> (usize, usize, usize, usize) {
    (state / 100, state / 20 % 5, state / 4 % 5, state % 4)
}

/// The map's character at (line, column) of `MAP`.
fn map(line: usize, column: usize) -> u8 {
    MAP[line].as_bytes()[column]
}

/// Whether the taxi at (row, col) may move east (no wall to its right).
pub fn open_east(row: usize, col: usize) -> bool {
    map(1 + row, 2 * col + 2) == b':'
}

/// Whether the taxi at (row, col) may move west (no wall to its left).
pub fn open_west(row: usize, col: usize) -> bool {
    map(1 + row, 2 * col) == b':'
}

/// The outcome of `action` at `state`, as `_build_dry_transitions` computes it.
fn outcome(state: usize, action: u8) -> Outcome {
    let (row, col, pass, dest) = decode(state);
    let taxi = (row, col);
    let (mut new_row, mut new_col, mut new_pass) = (row, col, pass);
    let mut reward = -1.0;
    let mut terminated = false;
    if action == 0 {
        new_row = (row + 1).min(ROWS - 1);
    } else if action == 1 {
        new_row = row.saturating_sub(1);
    }
    if action == 2 && open_east(row, col) {
        new_col = (col + 1).min(COLS - 1);
    } else if action == 3 && open_west(row, col) {
        new_col = col.saturating_sub(1);
    } else if action == 4 {
        // _pickup
        if pass < 4 && taxi == LOCS[pass] {
            new_pass = 4;
        } else {
            reward = -10.0;
        }
    } else if action == 5 {
        // _dropoff
        if taxi == LOCS[dest] && pass == 4 {
            new_pass = dest;
            terminated = true;
            reward = 20.0;
        } else if let (Some(stand), 4) = (LOCS.iter().position(|&l| l == taxi), pass) {
            new_pass = stand;
        } else {
            reward = -10.0;
        }
    }
    Outcome {
        p: 1.0,
        next: encode(new_row, new_col, new_pass, dest) as u32,
        reward,
        terminated,
    }
}

/// gymnasium's `initial_state_distrib`: 1 at every state with the passenger at a stand
/// other than the destination, divided by their sum (300).
fn initial() -> Vec<f64> {
    let mut counts = vec![0.0; STATES];
    for (s, count) in counts.iter_mut().enumerate() {
        let (_, _, pass, dest) = decode(s);
        if pass < 4 && pass != dest {
            *count += 1.0;
        }
    }
    let sum: f64 = counts.iter().sum();
    counts.iter().map(|c| c / sum).collect()
}

/// gymnasium's table.
pub static TABLE: LazyLock<Table> =
    LazyLock::new(|| Table::build(&SPEC, STATES, LABELS, outcome, initial(), MAX_EPISODE_STEPS));

/// The system.
pub fn system() -> Tabular {
    Tabular { table: &TABLE }
}

/// What the engine knows of Taxi beyond its table.
pub static DESCRIPTOR: Descriptor = Descriptor {
    spec: &SPEC,
    action_rules: super::finite::FIXED_RULES,
    default_actions: || TABLE.action_set(),
    fixed_actions: Some("0 south, 1 north, 2 east, 3 west, 4 pickup, 5 dropoff"),
    default_q: crate::coords::Coords::of([0.0]),
    state_bounds: &[],
    reset_box: &[],
    // the only terminating transition is the delivery
    success: Success::Terminates,
    step_cost: 0.35,
    node_cost: NodeCost::TableWalk,
    layout: Layout::Board(Board {
        table: &TABLE,
        rows: ROWS,
        cols: COLS,
        at_cell: |base, row, col| {
            let (_, _, passenger, destination) = decode(base);
            encode(row, col, passenger, destination)
        },
        cell_of: |state| {
            let (row, col, _, _) = decode(state);
            (row, col)
        },
    }),
    model: |_, cost, gamma, horizon| crate::systems::typed(system(), cost, gamma, horizon),
};
