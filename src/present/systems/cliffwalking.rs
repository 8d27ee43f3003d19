//! CliffWalking: its words, its one panel (the state's index) and its board, the grid with
//! its cliff, start and goal.

use super::{BoardLook, Drawing, INDEX, Mark, Presentation, board_drawing};
use crate::engine::systems::SystemId;

/// pi*'s action on the board: the way it moves (up, right, down, left).
const ARROWS: [char; 4] = ['↑', '→', '↓', '←'];

pub(super) static PRESENTATION: Presentation = Presentation {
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
    quantities: &INDEX,
    drawing: |state| Drawing::Board(board_drawing(SystemId::CliffWalking, state)),
    action_names: None,
    board: Some(BoardLook {
        lines,
        others: |_| None,
    }),
};

fn lines(state: usize, policy: Option<&[u8]>) -> (Vec<Vec<(String, Mark)>>, String) {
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
                        let arrow = super::arrow(&ARROWS, a);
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

