//! Input that must not be lost or misread: presses of space while a step is computed are
//! queued (each one a step), and pasted text goes into the prompt line, never runs as keys.
//! The app is driven without polling between the keys, so what is in flight when a key
//! arrives is fixed by the test, not by the machine's speed.

use crate::common::{app, screen, small};
use crossterm::event::{Event, KeyCode, KeyEvent, KeyModifiers};
use ratatui::layout::Rect;
use scorelife::engine::params::Preset;
use scorelife::tui::terminal::handle;
use scorelife::tui::worker::Kind;
use scorelife::tui::{Action, App};

const AREA: Rect = Rect::new(0, 0, 120, 40);

fn key(app: &mut App, code: KeyCode) {
    handle(
        app,
        &Event::Key(KeyEvent::new(code, KeyModifiers::NONE)),
        AREA,
    );
}

fn ctrl(app: &mut App, c: char) {
    let event = Event::Key(KeyEvent::new(KeyCode::Char(c), KeyModifiers::CONTROL));
    handle(app, &event, AREA);
}

fn paste(app: &mut App, text: &str) {
    handle(app, &Event::Paste(text.into()), AREA);
}

#[test]
fn ten_quick_presses_of_space_make_ten_steps() {
    let mut app = app(small(Preset::ApproxPaper));
    // nothing is polled between the presses: the first step is in flight for all the others
    for _ in 0..10 {
        key(&mut app, KeyCode::Char(' '));
    }
    assert!(app.busy_with(Kind::Decide));
    assert_eq!(app.queued_steps(), 9);
    let shown = screen(&app, 120, 40);
    assert!(
        shown.contains("computing decision, 9 more steps queued"),
        "{shown}"
    );
    app.wait_idle();
    assert_eq!(app.episode().steps(), 10);
    assert_eq!(app.queued_steps(), 0);
    // the chart caught up with the state reached
    let (curve, _) = app.latest().curve.as_ref().expect("a curve");
    assert_eq!(curve.state, app.episode().state);
    // the same ten steps as ten presses each waited for
    let mut one_by_one = crate::common::app(small(Preset::ApproxPaper));
    crate::common::press(&mut one_by_one, &[Action::Step; 10]);
    assert_eq!(one_by_one.episode().state, app.episode().state);
}

#[test]
fn esc_or_r_clears_the_queue_and_esc_quits_only_without_one() {
    let mut app = app(small(Preset::ApproxPaper));
    for _ in 0..5 {
        key(&mut app, KeyCode::Char(' '));
    }
    assert_eq!(app.queued_steps(), 4);
    key(&mut app, KeyCode::Esc);
    assert!(!app.has_quit(), "Esc with steps queued clears them");
    assert_eq!(app.queued_steps(), 0);
    assert_eq!(app.status().text, "4 queued steps cleared");
    app.wait_idle();
    assert_eq!(app.episode().steps(), 1, "the step in flight still lands");

    // R: the queue and the step in flight go with the episode
    for _ in 0..3 {
        key(&mut app, KeyCode::Char(' '));
    }
    key(&mut app, KeyCode::Char('R'));
    assert_eq!(app.queued_steps(), 0);
    app.wait_idle();
    assert_eq!(app.episode().steps(), 0);

    // something open: Esc goes back first, then clears the queue, then quits
    key(&mut app, KeyCode::Char('?'));
    key(&mut app, KeyCode::Char(' '));
    key(&mut app, KeyCode::Char(' '));
    key(&mut app, KeyCode::Esc);
    assert!(!app.help_shown());
    assert_eq!(app.queued_steps(), 1);
    key(&mut app, KeyCode::Esc);
    assert_eq!(app.queued_steps(), 0);
    assert!(!app.has_quit());
    app.wait_idle();
    key(&mut app, KeyCode::Esc);
    assert!(app.has_quit());
}

#[test]
fn a_queue_ends_with_the_episode() {
    let mut params = small(Preset::ApproxPaper);
    // two steps from the left edge, the pole falling: the episode is over before the queue
    params.state = Some(scorelife::engine::coords::Coords::of([
        -2.39, -2.0, 0.0, 0.0,
    ]));
    let mut app = app(params);
    for _ in 0..20 {
        key(&mut app, KeyCode::Char(' '));
    }
    app.wait_idle();
    assert!(app.episode().done());
    assert!(app.episode().steps() < 20);
    assert_eq!(app.queued_steps(), 0);
    assert!(
        app.status().text.starts_with("episode terminated after "),
        "{}",
        app.status().text
    );
}

#[test]
fn a_paste_goes_into_the_value_prompt_and_never_runs_as_keys() {
    let mut app = app(small(Preset::ApproxPaper));
    // the gamma row, Enter: the prompt with gamma's value; Ctrl-U empties it
    while app.selected_param() != scorelife::tui::app::Param::Gamma {
        key(&mut app, KeyCode::Down);
    }
    key(&mut app, KeyCode::Enter);
    ctrl(&mut app, 'u');
    // what the user pasted: a value, a line break, then q and another line break
    paste(&mut app, "0.95\nq\n");
    assert!(!app.has_quit(), "the q after the line break ran as a key");
    let prompt = app.prompt().expect("the prompt stays open");
    assert_eq!(prompt.input.value(), "0.95");
    assert_eq!(
        app.status().text,
        "pasted the first line only, the rest dropped · Esc cancels"
    );
    assert!((app.params().gamma - 0.8).abs() < 1e-12, "nothing set yet");
    key(&mut app, KeyCode::Enter);
    assert!(app.prompt().is_none());
    assert!((app.params().gamma - 0.95).abs() < 1e-12);
    assert!(!app.has_quit());
}

#[test]
fn a_pasted_path_lands_in_the_export_prompt_whole() {
    let dir = tempfile::tempdir().unwrap();
    let mut app = app(small(Preset::ApproxPaper));
    app.set_export_dir(dir.path());
    app.set_export_prompt(true);
    key(&mut app, KeyCode::Char('e'));
    ctrl(&mut app, 'u');
    let path = dir.path().join("my view, pasted.svg");
    // a path copied with its line's end, and a tab that is no part of a name
    paste(&mut app, &format!("{}\t\r\n", path.display()));
    assert_eq!(
        app.prompt().expect("prompt open").input.value(),
        path.display().to_string()
    );
    assert_eq!(app.status().text, "Enter writes the SVG · Esc cancels");
    key(&mut app, KeyCode::Enter);
    assert!(app.prompt().is_none());
    assert!(path.exists());
}

#[test]
fn a_paste_outside_a_prompt_is_ignored() {
    let mut app = app(small(Preset::ApproxPaper));
    let gamma = app.params().gamma;
    paste(&mut app, "gggq ");
    app.wait_idle();
    assert!(!app.has_quit());
    assert_eq!(app.params().gamma, gamma);
    assert_eq!(app.episode().steps(), 0);
    assert!(app.prompt().is_none());
    assert!(
        app.status().text.starts_with("paste ignored"),
        "{}",
        app.status().text
    );
}

#[test]
fn the_work_in_flight_and_the_message_read_as_two() {
    // a figure asked for: its work, then the message that names it
    let mut app = app(small(Preset::ApproxPaper));
    key(&mut app, KeyCode::Char('F'));
    let shown = screen(&app, 120, 40);
    assert!(shown.contains("computing figure · figure "), "{shown}");
    assert!(!shown.contains("computing figure figure"), "{shown}");
    app.wait_idle();

    // a basin map computing on a finite system, then the board's V* and pi* shown
    let mut params =
        Preset::ApproxPaper.params_on(scorelife::engine::systems::SystemId::CliffWalking);
    params.order = 4;
    params.samples = 20;
    let mut app = crate::common::app(params);
    key(&mut app, KeyCode::Char('b'));
    key(&mut app, KeyCode::Char('v'));
    let shown = screen(&app, 120, 40);
    assert!(
        shown.contains("computing basin map · board: π* in every cell"),
        "{shown}"
    );
}
