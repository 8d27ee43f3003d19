//! Key presses looked up in the explorer's key table ([`crate::command::keymap`]): which
//! crossterm key event is which [`Key`] of the table, and the action of a press given what is
//! open over the live chart.

use crate::command::keymap::{Action, Binding, KEYMAP, Key, Scope};
use crossterm::event::{KeyCode, KeyEvent, KeyEventKind, KeyModifiers};

/// Whether `event` is a press of `key`.
fn matches(key: Key, event: &KeyEvent) -> bool {
    let ctrl = event.modifiers.contains(KeyModifiers::CONTROL);
    match (key, event.code) {
        (Key::Ctrl(c), KeyCode::Char(k)) => ctrl && k.eq_ignore_ascii_case(&c),
        // shifted characters arrive as themselves ('G', '+', '?'); Shift is not a modifier
        // the table cares about, Ctrl and Alt are
        (Key::Char(c), KeyCode::Char(k)) => {
            !ctrl && !event.modifiers.contains(KeyModifiers::ALT) && k == c
        }
        (Key::Space, KeyCode::Char(' ')) => !ctrl,
        (Key::Esc, KeyCode::Esc) => true,
        (Key::Enter, KeyCode::Enter) => true,
        (Key::Up, KeyCode::Up) => true,
        (Key::Down, KeyCode::Down) => true,
        (Key::Left, KeyCode::Left) => true,
        (Key::Right, KeyCode::Right) => true,
        _ => false,
    }
}

/// The action of a key press on the live chart with nothing open over it (releases are
/// ignored).
pub fn action_for(event: &KeyEvent) -> Option<Action> {
    action_in(event, &[])
}

/// The action of a key press; `open`: the scopes that hold besides [`Scope::Always`]
/// (what is open over the live chart), whose rows come first, in that order.
pub fn action_in(event: &KeyEvent, open: &[Scope]) -> Option<Action> {
    if event.kind == KeyEventKind::Release {
        return None;
    }
    let matching = |b: &&Binding| b.keys.iter().any(|&k| matches(k, event));
    let open_rows = open
        .iter()
        .flat_map(|&scope| KEYMAP.iter().filter(move |b| b.scope == scope));
    let rows = KEYMAP.iter().filter(|b| b.scope == Scope::Always);
    open_rows.chain(rows).find(matching).map(|b| b.action)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::command::keymap::help_rows;

    fn press(code: KeyCode, modifiers: KeyModifiers) -> KeyEvent {
        KeyEvent::new(code, modifiers)
    }

    #[test]
    fn keys_resolve() {
        let none = KeyModifiers::NONE;
        let shift = KeyModifiers::SHIFT;
        assert_eq!(
            action_for(&press(KeyCode::Char('q'), none)),
            Some(Action::Quit)
        );
        assert_eq!(
            action_for(&press(KeyCode::Char('c'), KeyModifiers::CONTROL)),
            Some(Action::Quit)
        );
        assert_eq!(
            action_for(&press(KeyCode::Char('c'), none)),
            Some(Action::SwitchController)
        );
        assert_eq!(
            action_for(&press(KeyCode::Char('G'), shift)),
            Some(Action::GammaUp)
        );
        assert_eq!(
            action_for(&press(KeyCode::Char('g'), none)),
            Some(Action::GammaDown)
        );
        assert_eq!(
            action_for(&press(KeyCode::Char('R'), shift)),
            Some(Action::Reset)
        );
        assert_eq!(
            action_for(&press(KeyCode::Char(' '), none)),
            Some(Action::Step)
        );
        assert_eq!(action_for(&press(KeyCode::Esc, none)), Some(Action::Quit));
        assert_eq!(
            action_for(&press(KeyCode::Char('+'), shift)),
            Some(Action::Increase)
        );
        assert_eq!(action_for(&press(KeyCode::Char('x'), none)), None);
    }

    #[test]
    fn esc_goes_back_while_something_is_open() {
        let esc = press(KeyCode::Esc, KeyModifiers::NONE);
        assert_eq!(action_in(&esc, &[Scope::Open]), Some(Action::Back));
        assert_eq!(action_in(&esc, &[]), Some(Action::Quit));
        // q and Ctrl-C quit wherever they are pressed
        let q = press(KeyCode::Char('q'), KeyModifiers::NONE);
        assert_eq!(action_in(&q, &[Scope::Open]), Some(Action::Quit));
        let ctrl_c = press(KeyCode::Char('c'), KeyModifiers::CONTROL);
        assert_eq!(action_in(&ctrl_c, &[Scope::Open]), Some(Action::Quit));
        // the help lists it, and says when it holds
        assert!(help_rows().iter().any(|b| b.action == Action::Back));
    }

    #[test]
    fn a_figure_s_keys_hold_everywhere_and_say_so_outside_a_figure() {
        // P outside a figure reaches the app, which says what it is for
        let p = press(KeyCode::Char('P'), KeyModifiers::SHIFT);
        assert_eq!(action_for(&p), Some(Action::FigureParams));
        assert_eq!(action_in(&p, &[Scope::Open]), Some(Action::FigureParams));
        let figure = [Scope::Figure, Scope::Open];
        assert_eq!(action_in(&p, &figure), Some(Action::FigureParams));
        // Esc still goes back from a figure
        let esc = press(KeyCode::Esc, KeyModifiers::NONE);
        assert_eq!(action_in(&esc, &figure), Some(Action::Back));
        // the help lists it
        assert!(help_rows().iter().any(|b| b.action == Action::FigureParams));
    }
}
