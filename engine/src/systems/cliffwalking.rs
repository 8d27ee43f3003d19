//! gymnasium's CliffWalking-v1 (its default, `is_slippery=False`): a 4 × 12 grid, the state
//! the index row * 12 + col, the start (3, 0) = 36, the goal (3, 11) = 47 and the cliff
//! (3, 1..=10) between them. Every step costs a reward of -1; stepping into the cliff gives
//! -100 and puts the agent back at the start (without terminating); reaching the goal
//! terminates. gymnasium sets no time limit; episodes here stop after 500 steps.
//!
//! The table is built as gymnasium's `_calculate_transition_prob` builds it.

use super::finite::{INDEX, Outcome, Table, Tabular};
use crate::system::Spec;
use crate::systems::{Board, Descriptor, Layout, NodeCost, Success};
use std::sync::LazyLock;

pub const ROWS: usize = 4;
pub const COLS: usize = 12;
pub const START: usize = 36;
pub const GOAL: usize = 47;
/// Episodes are cut off after this many steps (gymnasium has no limit for CliffWalking).
pub const MAX_EPISODE_STEPS: usize = 500;
/// up, right, down, left: gymnasium's action numbers.
pub const LABELS: &[&str] = &["up", "right", "down", "left"];
/// gymnasium's POSITION_MAPPING: (row, col) deltas of each action.
const DELTAS: [[i64; 2]; 4] = [[-1, 0], [0, 1], [1, 0], [0, -1]];

pub static SPEC: Spec = Spec {
    id: "CliffWalking-v1",
    coordinates: &[INDEX],
    tau: 1.0,
};

/// Whether (row, col) is a cliff cell.
pub fn cliff(row: usize, col: usize) -> bool {
    row == ROWS - 1 && (1..COLS - 1).contains(&col)
}

/// The outcome of `action` at `state`, as `_calculate_transition_prob` computes it.
fn outcome(state: usize, action: u8) -> Outcome {
    moved(state, action, 1.0)
}

/// The outcome of a move in direction `action` from `state`, of probability `p`.
fn moved(state: usize, action: u8, p: f64) -> Outcome {
    let (row, col) = ((state / COLS) as i64, (state % COLS) as i64);
    let [dr, dc] = DELTAS[usize::from(action)];
    let row = (row + dr).clamp(0, ROWS as i64 - 1) as usize;
    let col = (col + dc).clamp(0, COLS as i64 - 1) as usize;
    if cliff(row, col) {
        Outcome {
            p,
            next: START as u32,
            reward: -100.0,
            terminated: false,
        }
    } else {
        let next = row * COLS + col;
        Outcome {
            p,
            next: next as u32,
            reward: -1.0,
            terminated: next == GOAL,
        }
    }
}

/// gymnasium's table; it always starts at 36.
pub static TABLE: LazyLock<Table> = LazyLock::new(|| {
    let mut initial = vec![0.0; ROWS * COLS];
    initial[START] = 1.0;
    Table::build(
        &SPEC,
        ROWS * COLS,
        LABELS,
        outcome,
        initial,
        MAX_EPISODE_STEPS,
    )
});

/// The system.
pub fn system() -> Tabular {
    Tabular { table: &TABLE }
}

/// What the engine knows of CliffWalking beyond its table.
pub static DESCRIPTOR: Descriptor = Descriptor {
    spec: &SPEC,
    action_rules: super::finite::FIXED_RULES,
    default_actions: || TABLE.action_set(),
    fixed_actions: Some("0 up, 1 right, 2 down, 3 left"),
    default_q: crate::coords::Coords::of([0.0]),
    state_bounds: &[],
    reset_box: &[],
    success: Success::Terminates,
    step_cost: 0.25,
    node_cost: NodeCost::TableWalk,
    layout: Layout::Board(Board {
        table: &TABLE,
        rows: ROWS,
        cols: COLS,
        at_cell: |_, row, col| row * COLS + col,
        cell_of: |state| (state / COLS, state % COLS),
    }),
    model: |_, cost, gamma, horizon| crate::systems::typed(system(), cost, gamma, horizon),
};

/// CliffWalkingSlippery-v1 (`is_slippery=True`): each action moves in its direction or to
/// either side of it, (a - 1) mod 4, a, (a + 1) mod 4 in that order, each with 1/3.
pub static SLIPPERY_SPEC: Spec = Spec {
    id: "CliffWalkingSlippery-v1",
    coordinates: &[INDEX],
    tau: 1.0,
};

/// The slippery list `P[s][a]`, as `_calculate_transition_prob` computes it.
fn slippery(state: usize, action: u8) -> Vec<Outcome> {
    let p = 1.0 / 3.0;
    [(action + 3) % 4, action, (action + 1) % 4]
        .into_iter()
        .map(|b| moved(state, b, p))
        .collect()
}

/// gymnasium's slippery table; it always starts at 36.
pub static SLIPPERY_TABLE: LazyLock<Table> = LazyLock::new(|| {
    let mut initial = vec![0.0; ROWS * COLS];
    initial[START] = 1.0;
    Table::build_lists(
        &SLIPPERY_SPEC,
        ROWS * COLS,
        LABELS,
        slippery,
        initial,
        MAX_EPISODE_STEPS,
    )
});

/// What the engine knows of CliffWalkingSlippery beyond its table.
pub static SLIPPERY_DESCRIPTOR: Descriptor = Descriptor {
    spec: &SLIPPERY_SPEC,
    action_rules: super::finite::FIXED_RULES,
    default_actions: || SLIPPERY_TABLE.action_set(),
    fixed_actions: Some("0 up, 1 right, 2 down, 3 left"),
    default_q: crate::coords::Coords::of([0.0]),
    state_bounds: &[],
    reset_box: &[],
    success: Success::Terminates,
    step_cost: 8.0,
    node_cost: NodeCost::Rollout,
    layout: Layout::Board(Board {
        table: &SLIPPERY_TABLE,
        rows: ROWS,
        cols: COLS,
        at_cell: |_, row, col| row * COLS + col,
        cell_of: |state| (state / COLS, state % COLS),
    }),
    model: |_, cost, gamma, horizon| {
        super::stochastic::model(&SLIPPERY_TABLE, cost, gamma, horizon)
    },
};
