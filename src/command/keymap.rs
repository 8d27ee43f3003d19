//! The explorer's keys: ONE table of (keys, action, description, scope). The explorer looks
//! key presses up in it (`tui::keymap`), and the help overlay, `--help`, the man page and
//! docs/keys.md are generated from it, so what the screen and the manual say is what the keys
//! do. Plain data: no terminal here (the command line's help needs it too).

/// Everything a key can ask the explorer to do.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Action {
    Quit,
    /// Close what is open over the live chart (the help, a figure, the basin map, the
    /// self-similarity view).
    Back,
    Help,
    Step,
    /// Drop the presses of space queued behind the step being computed.
    ClearQueue,
    RunPause,
    Reset,
    SwitchController,
    SwitchOptimizer,
    GammaDown,
    GammaUp,
    DegreeDown,
    DegreeUp,
    OrderDown,
    OrderUp,
    HorizonDown,
    HorizonUp,
    SelectPrev,
    SelectNext,
    Increase,
    Decrease,
    /// Open the prompt line to type a value for the selected parameter.
    EditParam,
    CursorLeft,
    CursorRight,
    ZoomIn,
    ZoomOut,
    NextPreset,
    NextActions,
    NextTheme,
    NextMarker,
    ToggleSpectrum,
    /// Dynamic programming's V* and pi* on a finite system's board.
    ToggleOptimum,
    SelfSimilarity,
    NextFigure,
    /// While a figure is shown: build it with the paper's parameters or the explorer's.
    FigureParams,
    Basin,
    Export,
    /// Put the l cursor on l*, the certified minimiser of S.
    CursorToMin,
    /// Run the certified search again with twice the budget.
    DeeperSearch,
}

/// A key as the table names it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Key {
    Char(char),
    Ctrl(char),
    Esc,
    Enter,
    Space,
    Up,
    Down,
    Left,
    Right,
}

impl Key {
    /// How the help overlay writes the key.
    pub fn label(self) -> String {
        match self {
            Key::Char(c) => c.to_string(),
            Key::Ctrl(c) => format!("Ctrl-{}", c.to_ascii_uppercase()),
            Key::Esc => "Esc".into(),
            Key::Enter => "Enter".into(),
            Key::Space => "space".into(),
            Key::Up => "↑".into(),
            Key::Down => "↓".into(),
            Key::Left => "←".into(),
            Key::Right => "→".into(),
        }
    }
}

/// Where a binding holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Scope {
    /// Everywhere (the help overlay lists these rows).
    Always,
    /// Only while something is open over the live chart (the help, a figure, the
    /// self-similarity view); there these rows are looked up before the others.
    Open,
    /// Only while a figure (`F`) is shown; there these rows are looked up first.
    Figure,
    /// Only while presses of space wait for the step being computed; looked up after
    /// [`Scope::Open`]'s rows, so Esc goes back first and never quits with steps queued.
    Queued,
}

/// One row of the keymap.
#[derive(Debug, Clone, Copy)]
pub struct Binding {
    pub keys: &'static [Key],
    pub action: Action,
    pub description: &'static str,
    pub scope: Scope,
}

const fn bind(keys: &'static [Key], action: Action, description: &'static str) -> Binding {
    Binding {
        keys,
        action,
        description,
        scope: Scope::Always,
    }
}

const fn bind_open(keys: &'static [Key], action: Action, description: &'static str) -> Binding {
    Binding {
        scope: Scope::Open,
        ..bind(keys, action, description)
    }
}

use Key::{Char, Ctrl};

/// The default keymap, in the order the help lists it.
pub const KEYMAP: &[Binding] = &[
    bind(&[Char('q'), Key::Esc, Ctrl('c')], Action::Quit, "quit"),
    bind_open(
        &[Key::Esc],
        Action::Back,
        "back from the help, a figure, the basin map, Theorem 2",
    ),
    bind(&[Char('?')], Action::Help, "show / hide this help"),
    bind(
        &[Key::Space],
        Action::Step,
        "one controller step (queued if one is computing)",
    ),
    Binding {
        scope: Scope::Queued,
        ..bind(
            &[Key::Esc],
            Action::ClearQueue,
            "clear the queued steps (while any are queued)",
        )
    },
    bind(&[Char('r')], Action::RunPause, "run / pause stepping"),
    bind(
        &[Char('R')],
        Action::Reset,
        "reset the episode and the queued steps",
    ),
    bind(&[Char('c')], Action::SwitchController, "switch controller"),
    bind(&[Char('o')], Action::SwitchOptimizer, "switch optimizer"),
    bind(&[Char('g')], Action::GammaDown, "gamma - 0.05"),
    bind(&[Char('G')], Action::GammaUp, "gamma + 0.05"),
    bind(&[Char('d')], Action::DegreeDown, "polynomial degree - 1"),
    bind(&[Char('D')], Action::DegreeUp, "polynomial degree + 1"),
    bind(&[Char('n')], Action::OrderDown, "Faber–Schauder order - 1"),
    bind(&[Char('N')], Action::OrderUp, "Faber–Schauder order + 1"),
    bind(&[Char('h')], Action::HorizonDown, "horizon - 10"),
    bind(&[Char('H')], Action::HorizonUp, "horizon + 10"),
    bind(
        &[Key::Up],
        Action::SelectPrev,
        "select the previous parameter",
    ),
    bind(
        &[Key::Down],
        Action::SelectNext,
        "select the next parameter",
    ),
    bind(
        &[Char('+')],
        Action::Increase,
        "increase the selected parameter",
    ),
    bind(
        &[Char('-')],
        Action::Decrease,
        "decrease the selected parameter",
    ),
    bind(
        &[Key::Enter],
        Action::EditParam,
        "type the selected parameter's value",
    ),
    bind(&[Key::Left], Action::CursorLeft, "move the l cursor left"),
    bind(
        &[Key::Right],
        Action::CursorRight,
        "move the l cursor right",
    ),
    bind(&[Char('z')], Action::ZoomIn, "zoom in around the cursor"),
    bind(&[Char('Z')], Action::ZoomOut, "zoom out"),
    bind(&[Char('p')], Action::NextPreset, "next preset (resets)"),
    bind(
        &[Char('a')],
        Action::NextActions,
        "next action set (resets)",
    ),
    bind(&[Char('t')], Action::NextTheme, "next theme"),
    bind(
        &[Char('m')],
        Action::NextMarker,
        "marker: braille, dot, half-block",
    ),
    bind(
        &[Char('f')],
        Action::ToggleSpectrum,
        "spectrum panel on / off",
    ),
    bind(
        &[Char('v')],
        Action::ToggleOptimum,
        "DP's V* and π* on the board",
    ),
    bind(
        &[Char('s')],
        Action::SelfSimilarity,
        "Theorem 2 self-similarity view",
    ),
    bind(
        &[Char('F')],
        Action::NextFigure,
        "next paper figure (Esc: back)",
    ),
    bind(
        &[Char('P')],
        Action::FigureParams,
        "in a figure: yours / the paper's",
    ),
    bind(&[Char('b')], Action::Basin, "basin map of both controllers"),
    bind(&[Char('e')], Action::Export, "export the view as SVG"),
    bind(
        &[Char('l')],
        Action::CursorToMin,
        "move the l cursor to l*, the argmin of S",
    ),
    bind(
        &[Char('B')],
        Action::DeeperSearch,
        "search min S again, twice the budget",
    ),
];

/// What the mouse does, as the table's listings (the overlay, docs/keys.md, --help) end:
/// no key, so no binding (`terminal::handle` maps clicks and the wheel through the view).
pub const MOUSE: (&str, &str) = (
    "mouse",
    "click: l cursor or parameter · wheel: zoom, scroll parameters",
);

/// The rows the help overlay lists: every row (Esc's going back among them, its description
/// saying when it holds).
pub fn help_rows() -> Vec<&'static Binding> {
    KEYMAP.iter().collect()
}

/// The keys of a binding as one label, e.g. "q Esc Ctrl-C".
pub fn keys_label(binding: &Binding) -> String {
    binding
        .keys
        .iter()
        .map(|k| k.label())
        .collect::<Vec<_>>()
        .join(" ")
}

/// The keymap as a markdown table, the mouse's row last (docs/keys.md is this text).
pub fn markdown() -> String {
    let mut text = String::from("| key | action |\n|---|---|\n");
    for binding in KEYMAP {
        let keys: Vec<String> = binding
            .keys
            .iter()
            .map(|k| format!("`{}`", k.label()))
            .collect();
        text.push_str(&format!(
            "| {} | {} |\n",
            keys.join(" "),
            binding.description
        ));
    }
    let (mouse, description) = MOUSE;
    text.push_str(&format!("| {mouse} | {description} |\n"));
    text
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_action_has_exactly_one_row() {
        for (i, a) in KEYMAP.iter().enumerate() {
            for b in &KEYMAP[i + 1..] {
                assert_ne!(a.action, b.action);
            }
        }
    }
}
