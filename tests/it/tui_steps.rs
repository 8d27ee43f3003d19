//! The explorer's episode: steps as the headless mode takes them, `--steps` taken first
//! (and stopped by the episode's end, a change or `q`), running on ticks, and results
//! that a later change superseded dropped.

use crate::common::{OPTIONS, app, press, screen, small};
use ratatui::Terminal;
use ratatui::backend::TestBackend;
use scorelife::engine::params::{Params, Preset};
use scorelife::present::theme::Theme;
use scorelife::tui::{Action, App, buffer_text};

#[test]
fn steps_match_the_headless_episode() {
    let params = small(Preset::ApproxPaper);
    let mut app = app(params.clone());
    press(&mut app, &[Action::Step; 5]);
    let (episode, _) = scorelife::command::headless::run_episode(&params, 5).unwrap();
    assert_eq!(app.episode().trajectory, episode.trajectory);
}

/// The explorer as the command line starts it, `--steps` steps first.
fn started(params: Params, steps: usize) -> App {
    let start = scorelife::command::mode::Start {
        steps,
        ..scorelife::command::mode::Start::at(params)
    };
    App::start(&start, Theme::builtin("default").unwrap(), OPTIONS)
}

#[test]
fn steps_flag_pre_steps_the_explorer_as_headless_does() {
    let params = small(Preset::ApproxPaper);
    let mut app = started(params.clone(), 5);
    assert!(app.pre_stepping());
    assert!(
        app.status().text.starts_with("--steps 5:"),
        "{}",
        app.status().text
    );
    app.wait_idle();
    assert!(!app.pre_stepping());
    let (episode, _) = scorelife::command::headless::run_episode(&params, 5).unwrap();
    assert_eq!(app.episode().trajectory, episode.trajectory);
    // the curve of the state reached, and the status line free again
    let (curve, _) = app.latest().curve.clone().unwrap();
    let expected = params.curve(&app.episode().state).unwrap();
    assert_eq!(curve, expected);
    assert_eq!(app.status().text, "");
    // the same screen as five steps taken by hand
    let mut by_hand = self::app(params);
    press(&mut by_hand, &[Action::Step; 5]);
    assert_eq!(screen(&app, 120, 40), screen(&by_hand, 120, 40));
}

#[test]
fn steps_flag_stops_where_the_episode_ends_or_at_a_change() {
    // the exact-paper controller lets the pole fall long before 400 steps
    let mut app = started(small(Preset::ExactPaper), 400);
    app.wait_idle();
    assert!(app.episode().terminated);
    assert!(app.episode().steps() < 400);
    assert!(app.status().text.starts_with("episode terminated after"));
    // a change while they are taken stops them; the chart follows the state reached
    let mut app = started(small(Preset::ApproxPaper), 400);
    press(&mut app, &[Action::GammaDown]);
    assert!(!app.pre_stepping());
    assert!(app.episode().steps() < 400);
    let (curve, used) = app.latest().curve.clone().unwrap();
    assert_eq!(used.gamma, 0.75);
    let expected = app.params().curve(&app.episode().state).unwrap();
    assert_eq!(curve, expected);
}

#[test]
fn q_quits_while_the_first_steps_are_taken() {
    use crossterm::event::{Event, KeyCode, KeyEvent, KeyModifiers};
    use scorelife::tui::terminal::{Events, event_loop};
    use std::time::Duration;
    struct Keys(Vec<Event>);
    impl Events for Keys {
        fn next(&mut self, _: Duration) -> Result<Option<Event>, scorelife::tui::ExplorerError> {
            Ok((!self.0.is_empty()).then(|| self.0.remove(0)))
        }
    }
    // 500 steps at the presets' order 10: far more than the loop waits for
    let mut app = started(Preset::ApproxPaper.params(), 500);
    let mut terminal = Terminal::new(TestBackend::new(120, 40)).unwrap();
    let mut events = Keys(vec![Event::Key(KeyEvent::new(
        KeyCode::Char('q'),
        KeyModifiers::NONE,
    ))]);
    event_loop(&mut terminal, &mut app, &mut events).unwrap();
    assert!(app.has_quit());
    assert!(app.pre_stepping(), "quit before the steps were all taken");
    assert!(app.episode().steps() < 500);
    // the first screen said what is going on
    assert!(buffer_text(terminal.backend().buffer()).contains("--steps 500:"));
}

#[test]
fn run_pause_steps_on_ticks() {
    let mut app = app(small(Preset::ApproxPaper));
    // `r` takes the first step at once, each tick the next one
    press(&mut app, &[Action::RunPause]);
    assert!(app.is_running());
    assert_eq!(app.episode().steps(), 1);
    for _ in 0..3 {
        app.tick();
        app.wait_idle();
    }
    assert_eq!(app.episode().steps(), 4);
    press(&mut app, &[Action::RunPause]);
    assert!(!app.is_running());
    app.tick();
    app.wait_idle();
    assert_eq!(app.episode().steps(), 4);
}

#[test]
fn a_superseded_result_is_dropped() {
    let mut app = App::new(
        small(Preset::ApproxPaper),
        Theme::builtin("default").unwrap(),
        OPTIONS,
    );
    // three changes before anything comes back: only the last curve may be drawn
    app.update(Action::GammaDown);
    app.update(Action::GammaDown);
    app.update(Action::GammaDown);
    app.wait_idle();
    let (_, used) = app.latest().curve.as_ref().unwrap();
    assert!((used.gamma - 0.65).abs() < 1e-12);
    // a step asked for, then a reset: the step never lands
    app.update(Action::Step);
    app.update(Action::Reset);
    app.wait_idle();
    assert_eq!(app.episode().steps(), 0);
}
