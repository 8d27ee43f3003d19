//! FrozenLake (4 × 4): its words, its one panel (the state's index) and its board, the lake
//! with its start, holes and goal.

use super::{BoardLines, BoardLook, Drawing, INDEX, Mark, Presentation, board_drawing};
use crate::engine::systems::SystemId;
use crate::engine::systems::frozenlake::MAP_4X4;

/// pi*'s action on the board: the way it moves (left, down, right, up).
const ARROWS: [char; 4] = ['←', '↓', '→', '↑'];

pub(super) static PRESENTATION: Presentation = Presentation {
    name: "frozen lake",
    action_sets: &[&[0.0, 1.0, 2.0, 3.0]],
    // left, down, right, up
    action_letters: Some(&['L', 'D', 'R', 'U']),
    reward_rule: "+1 at the goal; a move slips to either side with 1/3 each",
    action_verb: "move",
    step_label: Some("step"),
    success: "reach the goal, not a hole",
    quantities: &INDEX,
    drawing: |state| Drawing::Board(board_drawing(SystemId::FrozenLake, state)),
    action_names: None,
    board: Some(BoardLook {
        lines: |state, policy| lake(&MAP_4X4, state, policy),
        others: |_| None,
    }),
};

/// A frozen lake: its start S, its holes (the cliff's mark), its goal G, the agent, pi* on
/// the ice.
pub(super) fn lake(map: &[&str], state: usize, policy: Option<&[u8]>) -> BoardLines {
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
                        let arrow = super::arrow(&ARROWS, a);
                        let mark = if letter == b'S' { Mark::Start } else { Mark::Plain };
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
