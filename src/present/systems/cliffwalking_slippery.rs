//! CliffWalkingSlippery: the cliff walk's board and panel, its moves slipping to either
//! side.

use super::{BoardLook, Drawing, INDEX, Presentation, board_drawing};
use crate::engine::systems::SystemId;

pub(super) static PRESENTATION: Presentation = Presentation {
    name: "slippery cliff walk",
    action_sets: &[&[0.0, 1.0, 2.0, 3.0]],
    // up, right, down, left
    action_letters: Some(&['U', 'R', 'D', 'L']),
    reward_rule: "-1 a step, -100 into the cliff; a move slips to either side with 1/3 each",
    action_verb: "move",
    step_label: Some("step"),
    success: "reach the goal through the slips",
    quantities: &INDEX,
    drawing: |state| Drawing::Board(board_drawing(SystemId::CliffWalkingSlippery, state)),
    action_names: None,
    board: Some(BoardLook {
        lines: super::cliffwalking::lines,
        others: |_| None,
    }),
};
