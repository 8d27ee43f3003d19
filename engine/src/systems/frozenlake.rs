//! gymnasium's FrozenLake-v1 (the 4 × 4 map) and FrozenLake8x8-v1 (the 8 × 8 one), both
//! slippery as gymnasium makes them: the state the index row * ncol + col, the start S at
//! 0, holes H and the goal G at the far corner, which end the episode (the goal with reward
//! 1, everything else 0). An action moves in its direction with probability 1/3 and to
//! either side of it with (1 - 1/3) / 2 each: gymnasium's `P[s][a]` lists the three
//! outcomes (a - 1) mod 4, a, (a + 1) mod 4 in that order, duplicates kept (a move into the
//! wall stays), and a hole's or the goal's list is its one absorbing entry.
//!
//! The tables are built as gymnasium's constructor builds them.

use super::finite::{INDEX, Outcome, Table, Tabular};
use crate::system::Spec;
use crate::systems::{Board, Descriptor, Layout, NodeCost, Success};
use std::sync::LazyLock;

/// gymnasium's 4 × 4 map.
pub const MAP_4X4: [&str; 4] = ["SFFF", "FHFH", "FFFH", "HFFG"];
/// gymnasium's 8 × 8 map.
pub const MAP_8X8: [&str; 8] = [
    "SFFFFFFF", "FFFFFFFF", "FFFHFFFF", "FFFFFHFF", "FFFHFFFF", "FHHFFFHF", "FHFFHFHF", "FFFHFFFG",
];
/// left, down, right, up: gymnasium's action numbers.
pub const LABELS: &[&str] = &["left", "down", "right", "up"];
/// gymnasium's default `success_rate`: the intended move's probability.
pub const SUCCESS_RATE: f64 = 1.0 / 3.0;

pub static SPEC: Spec = Spec {
    id: "FrozenLake-v1",
    coordinates: &[INDEX],
    tau: 1.0,
};

pub static SPEC_8X8: Spec = Spec {
    id: "FrozenLake8x8-v1",
    coordinates: &[INDEX],
    tau: 1.0,
};

/// The letter of the map at (row, col): S, F, H or G.
pub fn letter(map: &[&str], row: usize, col: usize) -> u8 {
    map[row].as_bytes()[col]
}

/// gymnasium's `inc`: the cell a move in direction `a` reaches (walls stop it).
fn inc(rows: usize, cols: usize, row: usize, col: usize, a: u8) -> (usize, usize) {
    match a {
        0 => (row, col.saturating_sub(1)),
        1 => ((row + 1).min(rows - 1), col),
        2 => (row, (col + 1).min(cols - 1)),
        _ => (row.saturating_sub(1), col),
    }
}

/// gymnasium's `P[s][a]` on `map`.
fn list(map: &[&str], s: usize, a: u8) -> Vec<Outcome> {
    let (rows, cols) = (map.len(), map[0].len());
    let (row, col) = (s / cols, s % cols);
    if matches!(letter(map, row, col), b'G' | b'H') {
        return vec![Outcome {
            p: 1.0,
            next: s as u32,
            reward: 0.0,
            terminated: true,
        }];
    }
    let fail_rate = (1.0 - SUCCESS_RATE) / 2.0;
    [(a + 3) % 4, a, (a + 1) % 4]
        .into_iter()
        .map(|b| {
            let (r, c) = inc(rows, cols, row, col, b);
            let l = letter(map, r, c);
            Outcome {
                p: if b == a { SUCCESS_RATE } else { fail_rate },
                next: (r * cols + c) as u32,
                reward: if l == b'G' { 1.0 } else { 0.0 },
                terminated: matches!(l, b'G' | b'H'),
            }
        })
        .collect()
}

/// gymnasium's table of `map`: the start S with probability 1 (its `desc == "S"` divided by
/// its sum).
fn table(spec: &'static Spec, map: &'static [&'static str], cap: usize) -> Table {
    let (rows, cols) = (map.len(), map[0].len());
    let initial = (0..rows * cols)
        .map(|s| f64::from(u8::from(letter(map, s / cols, s % cols) == b'S')))
        .collect();
    Table::build_lists(
        spec,
        rows * cols,
        LABELS,
        |s, a| list(map, s, a),
        initial,
        cap,
    )
}

/// FrozenLake-v1's table; its TimeLimit is 100 steps.
pub static TABLE: LazyLock<Table> = LazyLock::new(|| table(&SPEC, &MAP_4X4, 100));
/// FrozenLake8x8-v1's table; its TimeLimit is 200 steps.
pub static TABLE_8X8: LazyLock<Table> = LazyLock::new(|| table(&SPEC_8X8, &MAP_8X8, 200));

/// The board of a map.
const fn board(table: &'static LazyLock<Table>, side: usize) -> Board {
    Board {
        table,
        rows: side,
        cols: side,
        at_cell: if side == 4 {
            |_, row, col| row * 4 + col
        } else {
            |_, row, col| row * 8 + col
        },
        cell_of: if side == 4 {
            |state| (state / 4, state % 4)
        } else {
            |state| (state / 8, state % 8)
        },
    }
}

/// The map of a FrozenLake table (None for another table).
pub fn map_of(table: &Table) -> Option<&'static [&'static str]> {
    match table.spec.id {
        "FrozenLake-v1" => Some(&MAP_4X4),
        "FrozenLake8x8-v1" => Some(&MAP_8X8),
        _ => None,
    }
}

/// What the engine knows of FrozenLake-v1 beyond its table.
pub static DESCRIPTOR: Descriptor = Descriptor {
    spec: &SPEC,
    action_rules: super::finite::FIXED_RULES,
    default_actions: || TABLE.action_set(),
    fixed_actions: Some("0 left, 1 down, 2 right, 3 up"),
    default_q: crate::coords::Coords::of([0.0]),
    state_bounds: &[],
    reset_box: &[],
    success: Success::RewardOne,
    step_cost: 3.0,
    node_cost: NodeCost::TailStep(0.075),
    layout: Layout::Board(board(&TABLE, 4)),
    model: |_, cost, gamma, horizon| super::stochastic::model(&TABLE, cost, gamma, horizon),
};

/// What the engine knows of FrozenLake8x8-v1 beyond its table.
pub static DESCRIPTOR_8X8: Descriptor = Descriptor {
    spec: &SPEC_8X8,
    action_rules: super::finite::FIXED_RULES,
    default_actions: || TABLE_8X8.action_set(),
    fixed_actions: Some("0 left, 1 down, 2 right, 3 up"),
    default_q: crate::coords::Coords::of([0.0]),
    state_bounds: &[],
    reset_box: &[],
    success: Success::RewardOne,
    step_cost: 9.6,
    node_cost: NodeCost::TailStep(0.7),
    layout: Layout::Board(board(&TABLE_8X8, 8)),
    model: |_, cost, gamma, horizon| super::stochastic::model(&TABLE_8X8, cost, gamma, horizon),
};

/// The systems themselves (a rollout of one life value follows one draw of the outcomes;
/// S is computed on distributions: [`super::stochastic`]).
pub fn system() -> Tabular {
    Tabular { table: &TABLE }
}
