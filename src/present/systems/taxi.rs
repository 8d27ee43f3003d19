//! Taxi: its words, its one panel (the state's index) and its board, gymnasium's map with
//! its walls, the four stands, the passenger, the destination and the taxi.

use super::{BoardLook, Drawing, INDEX, Mark, Presentation, board_drawing};
use crate::engine::systems::SystemId;
use crate::engine::systems::taxi::{LOC_NAMES, decode};

/// pi*'s action on the board: the way it moves (south, north, east, west), then pickup and
/// dropoff.
const ARROWS: [char; 6] = ['↓', '↑', '→', '←', 'p', 'd'];

pub(super) static PRESENTATION: Presentation = Presentation {
    name: "taxi",
    action_sets: &[&[0.0, 1.0, 2.0, 3.0, 4.0, 5.0]],
    // south, north, east, west, pickup, dropoff
    action_letters: Some(&['S', 'N', 'E', 'W', 'P', 'D']),
    reward_rule: "-1 a step, -10 a wrong pickup or dropoff, +20 the delivery",
    action_verb: "",
    step_label: Some("step"),
    success: "deliver the passenger",
    quantities: &INDEX,
    drawing: |state| Drawing::Board(board_drawing(SystemId::Taxi, state)),
    action_names: None,
    board: Some(BoardLook {
        lines,
        others: |state| Some(others(state)),
    }),
};

fn lines(state: usize, policy: Option<&[u8]>) -> (Vec<Vec<(String, Mark)>>, String) {
    use crate::engine::systems::taxi::{LOCS, MAP, encode};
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
                        (super::arrow(&ARROWS, a).to_string(), Mark::Plain)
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
    (lines, words(pass, dest).join(" · "))
}

/// The passenger and the destination, in words: "passenger at B", "destination Y".
fn words(pass: usize, dest: usize) -> [String; 2] {
    let passenger = match LOC_NAMES.get(pass) {
        Some(stand) => format!("passenger at {stand}"),
        None => "passenger in the taxi".to_string(),
    };
    let destination = LOC_NAMES
        .get(dest)
        .map_or_else(String::new, |stand| format!("destination {stand}"));
    [passenger, destination]
}

/// What a state holds besides the taxi's cell: "passenger at B, destination Y".
fn others(state: usize) -> String {
    let (_, _, pass, dest) = decode(state);
    words(pass, dest).join(", ")
}
