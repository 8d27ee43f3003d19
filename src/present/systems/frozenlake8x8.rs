//! FrozenLake8x8: the 4 × 4 lake's words and board on the 8 × 8 map.

use super::{BoardLook, Drawing, INDEX, Presentation, board_drawing};
use crate::engine::systems::SystemId;
use crate::engine::systems::frozenlake::MAP_8X8;

pub(super) static PRESENTATION: Presentation = Presentation {
    name: "frozen lake 8x8",
    action_sets: &[&[0.0, 1.0, 2.0, 3.0]],
    action_letters: Some(&['L', 'D', 'R', 'U']),
    reward_rule: "+1 at the far corner's goal of 8 × 8; a move slips to either side with 1/3 each",
    action_verb: "move",
    step_label: Some("step"),
    success: "reach the far goal, not a hole",
    quantities: &INDEX,
    drawing: |state| Drawing::Board(board_drawing(SystemId::FrozenLake8x8, state)),
    action_names: None,
    board: Some(BoardLook {
        lines: |state, policy| super::frozenlake::lake(&MAP_8X8, state, policy),
        others: |_| None,
    }),
};
