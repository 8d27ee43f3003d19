//! The explorer without a terminal: keys in, state out, and the screen rendered on
//! ratatui's TestBackend (insta snapshots of the buffer as text).

use crate::common::{OPTIONS, app, assert_snapshot, press, screen, small};
use ratatui::Terminal;
use ratatui::backend::TestBackend;
use scorelife::engine::params::{ControllerKind, Params, Preset};
use scorelife::present::theme::Theme;
use scorelife::tui::colors::Colors;
use scorelife::tui::{Action, App, Options, buffer_text, view};

#[test]
fn start_screen() {
    let app = app(small(Preset::ApproxPaper));
    assert_snapshot!(screen(&app, 120, 40));
}

#[test]
fn help_overlay() {
    let mut app = app(small(Preset::ApproxPaper));
    press(&mut app, &[Action::Help]);
    assert_snapshot!(screen(&app, 120, 40));
}

#[test]
fn approx_after_steps() {
    let mut app = app(small(Preset::ApproxPaper));
    press(
        &mut app,
        &[Action::Step, Action::Step, Action::Step, Action::Step],
    );
    assert_eq!(app.episode().steps(), 4);
    assert_snapshot!(screen(&app, 120, 40));
}

#[test]
fn exact_after_steps() {
    let mut app = app(small(Preset::ExactPaper));
    assert_eq!(app.params().controller, ControllerKind::Exact);
    press(
        &mut app,
        &[Action::Step, Action::Step, Action::Step, Action::Step],
    );
    assert_eq!(app.episode().steps(), 4);
    assert_snapshot!(screen(&app, 120, 40));
}

#[test]
fn tiny_terminal() {
    let app = app(small(Preset::ApproxPaper));
    assert_snapshot!(screen(&app, 60, 16));
}

#[test]
fn gamma_key_lowers_gamma_and_recomputes_the_curve() {
    let mut app = app(small(Preset::ApproxPaper));
    let before = app.latest().curve.clone().unwrap().0;
    press(&mut app, &[Action::GammaDown]);
    assert!((app.params().gamma - 0.75).abs() < 1e-12);
    let (curve, used) = app.latest().curve.clone().unwrap();
    assert!(
        (used.gamma - 0.75).abs() < 1e-12,
        "curve computed with the new gamma"
    );
    assert_ne!(curve.nodes, before.nodes);
    // the same curve the engine gives for those parameters
    let expected = app.params().curve(&app.episode().state).unwrap();
    assert_eq!(curve, expected);
    press(&mut app, &[Action::GammaUp]);
    assert!((app.params().gamma - 0.8).abs() < 1e-12);
}

#[test]
fn degree_order_horizon_keys() {
    let mut app = app(small(Preset::ApproxPaper));
    press(
        &mut app,
        &[Action::DegreeUp, Action::OrderDown, Action::HorizonUp],
    );
    assert_eq!(app.params().degree, 3);
    assert_eq!(app.params().order, 6);
    assert_eq!(app.params().horizon, 70);
    let (curve, used) = app.latest().curve.as_ref().unwrap();
    assert_eq!(curve.poly.degree, 3);
    assert_eq!(curve.nodes.len(), 65);
    assert_eq!(used.horizon, 70);
    // replan follows a smaller order down
    assert!(app.params().replan <= 6);
}

/// Presses `down` until the given row of the parameters panel is selected.
fn select(app: &mut App, param: scorelife::tui::app::Param) {
    while app.selected_param() != param {
        press(app, &[Action::SelectNext]);
    }
}

#[test]
fn replan_follows_the_order_back_up_to_the_replan_chosen() {
    use scorelife::tui::app::Param;
    // order 7: the presets' replanning (min(10, order)) reads as the presets' 10
    let mut app = app(small(Preset::ExactPaper));
    assert_eq!((app.params().order, app.params().replan), (7, 7));
    assert_eq!(app.replan_choice(), 10);
    press(&mut app, &[Action::OrderDown, Action::OrderDown]);
    assert_eq!((app.params().order, app.params().replan), (5, 5));
    press(&mut app, &[Action::OrderUp]);
    assert_eq!((app.params().order, app.params().replan), (6, 6));
    // said, not silent
    assert_eq!(app.status().text, "order 6  (65 nodes) · replan 6");
    press(&mut app, &[Action::OrderUp, Action::OrderUp]);
    assert_eq!((app.params().order, app.params().replan), (8, 8));
    // a replan set on its row is the one chosen from then on
    select(&mut app, Param::Replan);
    press(&mut app, &[Action::Decrease, Action::Decrease]);
    assert_eq!((app.params().replan, app.replan_choice()), (6, 6));
    press(
        &mut app,
        &[Action::OrderDown, Action::OrderDown, Action::OrderDown],
    );
    assert_eq!((app.params().order, app.params().replan), (5, 5));
    press(
        &mut app,
        &[Action::OrderUp, Action::OrderUp, Action::OrderUp],
    );
    assert_eq!((app.params().order, app.params().replan), (8, 6));
    // the order changing without moving the replan says only the order
    assert_eq!(app.status().text, "order 8  (257 nodes)");
    // a preset brings the presets' choice back
    press(&mut app, &[Action::NextPreset, Action::OrderDown]);
    assert_eq!(app.replan_choice(), 10);
    press(&mut app, &[Action::OrderUp]);
    assert_eq!((app.params().order, app.params().replan), (10, 10));
}

#[test]
fn a_modified_preset_is_marked_until_a_preset_is_chosen() {
    use scorelife::tui::app::Param;
    let preset_row = |app: &App| Param::Preset.value(app.params());
    let mut app = app(Preset::ApproxPaper.params());
    assert_eq!(preset_row(&app), "approx-paper");
    assert!(parameter_rows(&screen(&app, 120, 40))[0].contains("preset      approx-paper "));
    // c: the controller is the preset's, so changing it modifies the preset
    press(&mut app, &[Action::SwitchController]);
    assert_eq!(preset_row(&app), "approx-paper*");
    assert!(parameter_rows(&screen(&app, 120, 40))[0].contains("preset      approx-paper*"));
    // back to the preset's value (through exact and bound): not modified any more
    press(
        &mut app,
        &[Action::SwitchController, Action::SwitchController],
    );
    assert_eq!(preset_row(&app), "approx-paper");
    // the seed is not a preset's
    select(&mut app, Param::Seed);
    press(&mut app, &[Action::Increase]);
    assert_eq!(preset_row(&app), "approx-paper");
    // gamma is; another preset clears the mark, and the status line names it as the row does
    press(&mut app, &[Action::GammaDown]);
    assert_eq!(preset_row(&app), "approx-paper*");
    press(&mut app, &[Action::NextPreset]);
    assert_eq!(preset_row(&app), "exact-paper");
    assert_eq!(app.status().text, "preset exact-paper");
    press(&mut app, &[Action::OrderDown]);
    select(&mut app, Param::Preset);
    press(&mut app, &[Action::Decrease, Action::Increase]);
    assert_eq!(app.status().text, "preset exact-paper");
    press(&mut app, &[Action::HorizonUp]);
    assert!(screen(&app, 120, 40).contains("preset      exact-paper*"));
}

#[test]
fn an_explicit_replan_is_kept_as_the_choice() {
    // --replan 5 at order 5 is a choice, not the presets' default
    let mut params = small(Preset::ExactPaper);
    params.order = 5;
    params.replan = 5;
    let mut app = app(params);
    app.set_replan_choice(5);
    press(&mut app, &[Action::OrderUp, Action::OrderUp]);
    assert_eq!((app.params().order, app.params().replan), (7, 5));
}

#[test]
fn limits_are_refused_with_a_reason() {
    let mut params = small(Preset::ApproxPaper);
    params.gamma = 0.05;
    let mut app = app(params);
    press(&mut app, &[Action::GammaDown]);
    assert!((app.params().gamma - 0.05).abs() < 1e-12);
    assert!(app.status().is_error);
    assert!(app.status().text.contains("gamma"), "{}", app.status().text);
}

#[test]
fn selected_parameter_changes_with_plus_minus() {
    let mut app = app(small(Preset::ApproxPaper));
    // preset, cost, gamma
    press(
        &mut app,
        &[Action::SelectNext, Action::SelectNext, Action::Increase],
    );
    assert!((app.params().gamma - 0.85).abs() < 1e-12);
    press(
        &mut app,
        &[Action::SelectPrev, Action::SelectPrev, Action::SelectPrev],
    );
    // (the last row: seed, after the search's tolerance and budget and the action set)
    assert_eq!(app.selected(), 13);
    press(&mut app, &[Action::Increase]);
    assert_eq!(app.params().seed, 1);
    assert_eq!(
        app.episode().initial,
        scorelife::engine::systems::cartpole::CartPole::reset(1)
    );
}

#[test]
fn controller_switch_and_reset() {
    let mut app = app(small(Preset::ApproxPaper));
    press(&mut app, &[Action::Step, Action::Step]);
    assert_eq!(app.episode().steps(), 2);
    press(&mut app, &[Action::SwitchController]);
    assert_eq!(app.params().controller, ControllerKind::Exact);
    // the episode goes on under the new controller
    press(&mut app, &[Action::Step]);
    assert_eq!(app.episode().steps(), 3);
    press(&mut app, &[Action::Reset]);
    assert_eq!(app.episode().steps(), 0);
    assert_eq!(app.episode().state, app.params().initial_state());
}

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
        fn next(&mut self, _: Duration) -> Result<Option<Event>, String> {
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

#[test]
fn zoom_dives_into_finer_nodes() {
    let mut app = app(small(Preset::ApproxPaper));
    press(&mut app, &[Action::ZoomIn, Action::ZoomIn]);
    assert_eq!(app.lens().zoom, 2);
    assert!((app.lens().window.hi - app.lens().window.lo - 0.25).abs() < 1e-15);
    assert!(app.lens().window.contains(app.lens().cursor));
    let fine = app.latest().fine.as_ref().unwrap();
    assert_eq!(fine.order, 9);
    // 2^7 intervals inside a window a quarter wide, at level 9
    assert_eq!(fine.nodes.len(), 129);
    let model = app.params().model();
    for node in fine.nodes.iter().step_by(16) {
        let k = (node[0] * 512.0).round() as u64;
        let life = scorelife::engine::life::Life::node(2, k, 9);
        assert_eq!(node[1], model.score(&life, &app.episode().state));
    }
    press(&mut app, &[Action::ZoomOut, Action::ZoomOut]);
    assert_eq!(app.lens().zoom, 0);
    assert!(app.latest().fine.is_none());
    assert_eq!((app.lens().window.lo, app.lens().window.hi), (0.0, 1.0));
}

#[test]
fn zoomed_screen() {
    let mut app = app(small(Preset::ApproxPaper));
    press(&mut app, &[Action::CursorRight; 8]);
    press(&mut app, &[Action::ZoomIn, Action::ZoomIn, Action::ZoomIn]);
    assert_snapshot!(screen(&app, 120, 40));
}

#[test]
fn cursor_shows_l_digits_and_value() {
    let mut app = app(small(Preset::ApproxPaper));
    // 0.5 + 16/64 = 0.75: digits 1, 1, 0, 0...
    press(&mut app, &[Action::CursorRight; 16]);
    assert_eq!(app.lens().cursor, 0.75);
    assert_eq!(
        scorelife::tui::app::actions(&app.cursor_digits()[..4]),
        "RRLL"
    );
    let (value, order) = app.cursor_value().unwrap();
    assert_eq!(order, 7);
    let (curve, _) = app.latest().curve.as_ref().unwrap();
    // 0.75 is node 96 of 128
    assert_eq!(value, curve.nodes[96][1]);
}

#[test]
fn themes_markers_help_quit() {
    let mut app = app(small(Preset::ApproxPaper));
    assert_eq!(app.theme().name, "default");
    press(&mut app, &[Action::NextTheme]);
    assert_eq!(app.theme().name, "light");
    press(&mut app, &[Action::NextMarker]);
    assert_eq!(app.marker().name(), "dot");
    press(&mut app, &[Action::Help, Action::Help]);
    assert!(!app.help_shown());
    let dir = tempfile::tempdir().unwrap();
    app.set_export_dir(dir.path().to_path_buf());
    press(&mut app, &[Action::Export, Action::Export]);
    assert!(!app.status().is_error, "{}", app.status().text);
    let svg = std::fs::read_to_string(dir.path().join("scorelife-step0.svg")).unwrap();
    assert!(svg.starts_with("<svg") || svg.contains("<svg"));
    assert!(
        dir.path().join("scorelife-step0-2.svg").exists(),
        "never overwrites"
    );
    press(&mut app, &[Action::Quit]);
    assert!(app.has_quit());
}

#[test]
fn light_theme_and_no_color_render() {
    let mut app = app(small(Preset::ApproxPaper));
    press(&mut app, &[Action::NextTheme, Action::NextMarker]);
    let _ = screen(&app, 200, 60);
    let plain = App::new(
        small(Preset::ApproxPaper),
        Theme::builtin("ansi").unwrap(),
        Options {
            deterministic: true,
            colors: Colors::None,
        },
    );
    let mut plain = plain;
    plain.wait_idle();
    let mut terminal = Terminal::new(TestBackend::new(120, 40)).unwrap();
    terminal.draw(|frame| view::render(&plain, frame)).unwrap();
    let buffer = terminal.backend().buffer();
    for cell in buffer.content() {
        assert_eq!(cell.fg, ratatui::style::Color::Reset);
        assert_eq!(cell.bg, ratatui::style::Color::Reset);
    }
}

/// The colours of every cell of a rendered explorer (with the basin map, the heat scale too).
fn colours_at(colors: Colors) -> Vec<ratatui::style::Color> {
    let mut app = App::new(
        small(Preset::ApproxPaper),
        Theme::builtin("default").unwrap(),
        Options {
            deterministic: true,
            colors,
        },
    );
    app.wait_idle();
    let mut terminal = Terminal::new(TestBackend::new(120, 40)).unwrap();
    terminal.draw(|frame| view::render(&app, frame)).unwrap();
    let buffer = terminal.backend().buffer();
    buffer.content().iter().flat_map(|c| [c.fg, c.bg]).collect()
}

#[test]
fn the_default_theme_falls_back_to_256_and_16_colours() {
    use ratatui::style::Color;
    let is_named = |c: &Color| !matches!(c, Color::Rgb(..) | Color::Indexed(_));
    let full = colours_at(Colors::TrueColor);
    assert!(full.iter().any(|c| matches!(c, Color::Rgb(..))));
    let indexed = colours_at(Colors::Ansi256);
    assert!(indexed.iter().all(|c| !matches!(c, Color::Rgb(..))));
    assert!(
        indexed
            .iter()
            .any(|c| matches!(c, Color::Indexed(i) if *i >= 16))
    );
    let basic = colours_at(Colors::Ansi16);
    assert!(basic.iter().all(is_named), "16 colours: only named ones");
    // the background stays a background and the text stays readable on it
    assert!(basic.contains(&Color::Black));
    assert!(basic.iter().filter(|c| **c != Color::Black).count() > 0);
    // the same cells are coloured at every depth: only the colour values change
    let coloured = |v: &[Color]| v.iter().filter(|c| **c != Color::Reset).count();
    assert_eq!(coloured(&full), coloured(&indexed));
    assert_eq!(coloured(&full), coloured(&basic));
}

#[test]
fn a_rejected_change_is_said_in_the_explorers_words() {
    let mut params = small(Preset::ApproxPaper);
    params.samples = 4;
    params.degree = 3;
    let mut app = app(params);
    press(&mut app, &[Action::DegreeUp]);
    let status = &app.status().text;
    assert!(app.status().is_error);
    assert_eq!(app.params().degree, 3, "the change is refused");
    assert!(
        status.starts_with("degree not changed: samples 4: expected more samples"),
        "{status}"
    );
    assert!(
        !status.contains("--"),
        "no flag syntax in the explorer: {status}"
    );
}

#[test]
fn keymap_doc_is_current() {
    let doc =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/keys.md")).unwrap();
    assert!(
        doc.contains(&scorelife::command::keymap::markdown()),
        "docs/keys.md is out of date: paste in the table of `cargo run --example keymap`"
    );
}

#[test]
fn event_loop_runs_on_a_test_backend() {
    use crossterm::event::{Event, KeyCode, KeyEvent, KeyModifiers};
    use scorelife::tui::terminal::{Events, event_loop};
    use std::time::Duration;
    struct Script(Vec<Event>);
    impl Events for Script {
        fn next(&mut self, _: Duration) -> Result<Option<Event>, String> {
            Ok(if self.0.is_empty() {
                None
            } else {
                Some(self.0.remove(0))
            })
        }
    }
    let key = |c| Event::Key(KeyEvent::new(KeyCode::Char(c), KeyModifiers::NONE));
    let mut app = app(small(Preset::ApproxPaper));
    let mut terminal = Terminal::new(TestBackend::new(100, 30)).unwrap();
    let mut events = Script(vec![
        key('?'),
        Event::Key(KeyEvent::new(KeyCode::Esc, KeyModifiers::NONE)),
        key('g'),
        key('q'),
    ]);
    event_loop(&mut terminal, &mut app, &mut events).unwrap();
    assert!(app.has_quit());
    assert!(!app.help_shown(), "Esc closed the help first");
    assert!((app.params().gamma - 0.75).abs() < 1e-12);
}

#[test]
fn smallest_layout_with_help() {
    let mut app = app(small(Preset::ExactPaper));
    press(&mut app, &[Action::Step, Action::Help]);
    assert_snapshot!(screen(&app, 80, 24));
}

#[test]
fn every_key_of_the_help_is_in_sight_at_80x24() {
    use scorelife::command::keymap::{help_rows, keys_label};
    let mut app = app(small(Preset::ApproxPaper));
    press(&mut app, &[Action::Help]);
    let text = screen(&app, 80, 24);
    for binding in help_rows() {
        // the key and the start of what it does, side by side (a cut description ends in …)
        let start: String = binding.description.chars().take(4).collect();
        let row = format!(" {}  {start}", keys_label(binding));
        assert!(text.contains(&row), "{row:?} is not in sight:\n{text}");
    }
}

#[test]
fn spectrum_arrives_with_the_curve_and_f_toggles_its_panel() {
    let mut app = app(small(Preset::ExactPaper));
    let (curve, params) = app.latest().curve.clone().unwrap();
    let spectrum = app
        .latest()
        .spectrum
        .clone()
        .expect("spectrum with the curve");
    // the same spectrum the paper's figure computes from this curve's coefficients
    assert_eq!(
        spectrum,
        scorelife::analysis::Spectrum::of(&curve.faber, params.gamma)
    );
    assert_eq!(spectrum.levels.len(), 7);
    assert!((spectrum.holder - 1.0).abs() < 1e-12, "log2(1/0.5) = 1");
    assert!(app.spectrum_shown(), "shown by default");
    assert!(screen(&app, 120, 40).contains("spectrum ━ log₁₀max|α_ij|"));
    press(&mut app, &[Action::ToggleSpectrum]);
    assert!(!app.spectrum_shown());
    assert!(!screen(&app, 120, 40).contains("spectrum ━"));
    // a new curve brings its own spectrum
    press(&mut app, &[Action::ToggleSpectrum, Action::GammaUp]);
    let spectrum = app.latest().spectrum.as_ref().unwrap();
    assert!((spectrum.holder - (1.0f64 / 0.55).log2()).abs() < 1e-12);
    // too narrow for it: not drawn, the trajectories keep the bottom row
    assert!(!screen(&app, 90, 30).contains("spectrum ━"));
}

/// Figures at a small order (the paper's parameters otherwise), episodes cut to 60 steps.
fn quick_figure(name: scorelife::analysis::FigureName) -> (Params, usize) {
    let params = Params {
        order: 6,
        replan: 6,
        samples: 60,
        ..name.defaults()
    };
    (params, name.default_steps().min(60))
}

#[test]
fn selfsim_view_follows_the_episode_and_theorem_2_holds() {
    let mut params = small(Preset::ExactPaper);
    params.order = 6;
    params.replan = 6;
    let mut app = app(params);
    press(&mut app, &[Action::SelfSimilarity]);
    assert!(app.screen().selfsim_open());
    // N = 0: nothing to compare yet, and the screen says so
    let view = app.latest().selfsim.clone().expect("a result for N = 0");
    assert_eq!(view.steps, 0);
    assert!(view.result.is_none());
    assert!(screen(&app, 120, 40).contains("N = 0: no step taken yet"));
    press(&mut app, &[Action::Step, Action::Step, Action::Step]);
    let view = app.latest().selfsim.clone().unwrap();
    assert_eq!(view.steps, 3);
    let sim = view.result.expect("0 < N < H");
    assert_eq!(sim.steps, 3);
    assert!(sim.max_difference < 1e-12, "{}", sim.max_difference);
    assert_eq!(sim.direct.len(), 65);
    let expected = scorelife::analysis::SelfSimilarity::compute(
        app.params().model().as_ref(),
        app.episode(),
        6,
    )
    .unwrap();
    assert_eq!(sim, expected);
    // the window starts at the life value of the actions taken
    assert!((0.0..1.0).contains(&sim.phi));
    // e exports the view shown: the two series as a sheet
    let dir = tempfile::tempdir().unwrap();
    app.set_export_dir(dir.path().to_path_buf());
    press(&mut app, &[Action::Export]);
    assert!(!app.status().is_error, "{}", app.status().text);
    let svg = std::fs::read_to_string(dir.path().join("scorelife-selfsim-step3.svg")).unwrap();
    assert!(svg.contains("S(l, x_N) directly"));
    press(&mut app, &[Action::SelfSimilarity]);
    assert!(!app.screen().selfsim_open());
    assert!(app.latest().selfsim.is_none());
}

#[test]
fn selfsim_results_of_earlier_steps_are_dropped() {
    let mut params = small(Preset::ExactPaper);
    params.order = 6;
    params.replan = 6;
    let mut app = app(params);
    press(&mut app, &[Action::SelfSimilarity]);
    // steps asked for while earlier results are still in flight: only the latest is kept
    for _ in 0..4 {
        app.update(Action::Step);
        while app.busy_with(scorelife::tui::worker::Kind::Decide) {
            app.poll();
        }
    }
    app.wait_idle();
    assert_eq!(app.episode().steps(), 4);
    assert_eq!(app.latest().selfsim.as_ref().unwrap().steps, 4);
}

#[test]
fn selfsim_at_the_horizon_says_so() {
    let mut params = small(Preset::ExactPaper);
    params.order = 6;
    params.replan = 2;
    params.horizon = 2;
    let mut app = app(params);
    press(
        &mut app,
        &[Action::SelfSimilarity, Action::Step, Action::Step],
    );
    let view = app.latest().selfsim.clone().unwrap();
    assert_eq!((view.steps, view.horizon), (2, 2));
    assert!(view.result.is_none());
    assert!(screen(&app, 120, 40).contains("N = 2 ≥ H = 2: no horizon left"));
}

#[test]
fn selfsim_screen() {
    let mut params = small(Preset::ExactPaper);
    params.order = 6;
    params.replan = 6;
    let mut app = app(params);
    press(
        &mut app,
        &[
            Action::SelfSimilarity,
            Action::Step,
            Action::Step,
            Action::Step,
        ],
    );
    assert_snapshot!(screen(&app, 120, 40));
}

#[test]
fn figures_cycle_and_export() {
    use scorelife::analysis::{FIGURES, FigureName};
    use scorelife::tui::app::FigureParams;
    let mut app = app(small(Preset::ApproxPaper));
    app.set_figure_setup(quick_figure);
    press(&mut app, &[Action::NextFigure]);
    assert_eq!(app.screen().figure(), Some(FigureName::Origin));
    // with the explorer's parameters, at its state
    assert_eq!(app.figure_params(), FigureParams::Yours);
    let sheet = app.shown_sheet().expect("origin built").clone();
    let yours = FigureName::Origin.yours(app.params(), app.episode().state);
    assert_eq!(yours.order, 7);
    assert_eq!(
        sheet,
        scorelife::analysis::build(FigureName::Origin, &yours, 0).unwrap()
    );
    assert!(screen(&app, 120, 40).contains("your parameters · P the paper's"));
    // P: the paper's parameters (the figure setup's)
    press(&mut app, &[Action::FigureParams]);
    assert_eq!(app.figure_params(), FigureParams::Paper);
    let sheet = app.shown_sheet().expect("origin built").clone();
    let (params, steps) = quick_figure(FigureName::Origin);
    assert_eq!(
        sheet,
        scorelife::analysis::build(FigureName::Origin, &params, steps).unwrap()
    );
    assert_snapshot!("figure_origin", screen(&app, 120, 40));
    // e exports the figure shown, as a sheet
    let dir = tempfile::tempdir().unwrap();
    app.set_export_dir(dir.path().to_path_buf());
    press(&mut app, &[Action::Export]);
    assert!(!app.status().is_error, "{}", app.status().text);
    let svg = std::fs::read_to_string(dir.path().join("scorelife-figure-origin.svg")).unwrap();
    assert!(svg.contains("f(x, 0) (push left)"));
    assert!(svg.contains("the paper&apos;s parameters") || svg.contains("the paper's parameters"));
    // each F the next figure; past the last, the live chart again
    for (_, name) in &FIGURES[1..] {
        press(&mut app, &[Action::NextFigure]);
        assert_eq!(app.screen().figure(), Some(*name));
        assert!(app.shown_sheet().is_some(), "{} built", name.name());
        assert!(!app.status().is_error, "{}", app.status().text);
    }
    press(&mut app, &[Action::NextFigure]);
    assert_eq!(app.screen().figure(), None);
    assert!(app.latest().sheet.is_none());
    assert!(screen(&app, 120, 40).contains("Score-life S(l, x)"));
}

#[test]
fn a_figure_with_your_parameters_follows_them_and_p_switches() {
    use scorelife::analysis::FigureName;
    use scorelife::tui::app::FigureParams;
    let mut app = app(small(Preset::ApproxPaper));
    app.set_figure_setup(quick_figure);
    press(&mut app, &[Action::Step, Action::Step]);
    press(&mut app, &[Action::NextFigure, Action::NextFigure]);
    assert_eq!(app.screen().figure(), Some(FigureName::Faber));
    // at the current state (two steps in), with the explorer's model
    let at = app.episode().state;
    let built = |app: &App| app.shown_sheet().expect("built").clone();
    let faber = |params: &Params| scorelife::analysis::build(FigureName::Faber, params, 0).unwrap();
    assert_eq!(
        built(&app),
        faber(&FigureName::Faber.yours(app.params(), at))
    );
    assert!(built(&app).title.contains("γ 0.8"), "{}", built(&app).title);
    // a parameter changed: built again with it
    press(&mut app, &[Action::GammaDown]);
    assert!(
        built(&app).title.contains("γ 0.75"),
        "{}",
        built(&app).title
    );
    assert_eq!(
        built(&app),
        faber(&FigureName::Faber.yours(app.params(), at))
    );
    // P: the paper's (γ 0.5 at the origin), which a parameter change leaves alone
    press(&mut app, &[Action::FigureParams]);
    assert_eq!(app.figure_params(), FigureParams::Paper);
    let paper = faber(&quick_figure(FigureName::Faber).0);
    assert_eq!(built(&app), paper);
    press(&mut app, &[Action::HorizonDown]);
    assert_eq!(built(&app), paper);
    // the choice stays for the next figure; P again is yours
    press(&mut app, &[Action::NextFigure]);
    assert!(screen(&app, 120, 40).contains("the paper's parameters · P yours"));
    press(&mut app, &[Action::FigureParams]);
    assert_eq!(app.figure_params(), FigureParams::Yours);
    assert_eq!(
        built(&app),
        scorelife::analysis::build(
            FigureName::Poly,
            &FigureName::Poly.yours(app.params(), at),
            0
        )
        .unwrap()
    );
    // P without a figure shown says what it is for
    press(&mut app, &[Action::NextFigure]);
    while app.screen().figure().is_some() {
        press(&mut app, &[Action::NextFigure]);
    }
    press(&mut app, &[Action::FigureParams]);
    assert!(app.status().is_error && app.status().text.contains("F shows one"));
}

#[test]
fn figures_of_yours_keep_what_defines_them() {
    use scorelife::analysis::FigureName;
    let params = Params {
        degree: 4,
        gamma: 0.7,
        ..small(Preset::ApproxPaper)
    };
    let at: scorelife::engine::coords::Coords = [0.01, 0.0, -0.02, 0.1].into();
    let quadratic = FigureName::Quadratic.yours(&params, at);
    assert_eq!((quadratic.degree, quadratic.gamma), (2, 0.7));
    assert_eq!(quadratic.state, Some(at));
    let poly = FigureName::Poly.yours(&params, at);
    assert_eq!((poly.degree, poly.samples, poly.state), (4, 60, Some(at)));
    // the episode figures start where the explorer's episode did
    assert_eq!(FigureName::Episodes.yours(&params, at), params);
    assert_eq!(FigureName::Selfsim.yours(&params, at), params);
}

#[test]
fn esc_closes_a_figure_then_the_selfsim_view_then_quits() {
    use crossterm::event::{Event, KeyCode, KeyEvent, KeyModifiers};
    use scorelife::tui::terminal::handle;
    let esc = Event::Key(KeyEvent::new(KeyCode::Esc, KeyModifiers::NONE));
    let key = |c| Event::Key(KeyEvent::new(KeyCode::Char(c), KeyModifiers::NONE));
    // a terminal's area: keys do not depend on it
    let area = ratatui::layout::Rect::new(0, 0, 120, 40);
    let mut app = app(small(Preset::ApproxPaper));
    app.set_figure_setup(quick_figure);
    handle(&mut app, &key('s'), area);
    handle(&mut app, &key('F'), area);
    app.wait_idle();
    assert!(app.screen().selfsim_open());
    assert!(app.screen().figure().is_some());
    handle(&mut app, &esc, area);
    assert!(app.screen().figure().is_none() && !app.has_quit());
    handle(&mut app, &esc, area);
    assert!(!app.screen().selfsim_open() && !app.has_quit());
    handle(&mut app, &esc, area);
    assert!(app.has_quit());
    // f toggles the spectrum, s and F their views
    let mut app2 = self::app(small(Preset::ApproxPaper));
    handle(&mut app2, &key('f'), area);
    assert!(!app2.spectrum_shown());
}

/// The parameters panel's rows as the screen shows them (the side column's first box).
fn parameter_rows(screen: &str) -> Vec<String> {
    screen
        .lines()
        .skip_while(|l| !l.contains(" parameters "))
        .skip(1)
        .take_while(|l| !l.contains('╰'))
        .map(|l| {
            let start = l.rfind("││").map_or(0, |i| i + "││".len());
            l[start..].to_string()
        })
        .collect()
}

#[test]
fn every_parameter_is_reachable_and_visible_at_80x24() {
    use scorelife::tui::app::PARAMS;
    let mut app = app(small(Preset::ApproxPaper));
    // down through all of them, then back up: the selected row is always on screen
    let downs = (0..PARAMS.len()).map(|_| Action::SelectNext);
    let ups = (0..PARAMS.len()).map(|_| Action::SelectPrev);
    for (i, action) in std::iter::once(None)
        .chain(downs.chain(ups).map(Some))
        .enumerate()
    {
        if let Some(action) = action {
            press(&mut app, &[action]);
        }
        let text = screen(&app, 80, 24);
        let rows = parameter_rows(&text);
        let name = app.selected_param().name();
        let selected: Vec<&String> = rows.iter().filter(|r| r.contains('▶')).collect();
        assert_eq!(selected.len(), 1, "step {i}: {rows:?}");
        assert!(selected[0].contains(name), "step {i}: {name} in {rows:?}");
        assert!(rows.len() < PARAMS.len(), "80x24 shows a part of the list");
    }
    assert_snapshot!("params_80x24_last", {
        press(&mut app, &[Action::SelectPrev]);
        screen(&app, 80, 24)
    });
}

#[test]
fn a_changed_parameter_is_the_one_shown_at_80x24() {
    // the case: select horizon at 80x24 and press +; the row shows the new value
    let mut app = app(small(Preset::ApproxPaper));
    press(&mut app, &[Action::SelectNext; 3]);
    assert_eq!(app.selected_param().name(), "horizon");
    press(&mut app, &[Action::Increase]);
    let rows = parameter_rows(&screen(&app, 80, 24));
    let row = rows.iter().find(|r| r.contains('▶')).expect("selected row");
    assert!(row.contains("horizon") && row.contains("70"), "{row}");
}

#[test]
fn cut_titles_end_in_an_ellipsis_at_80x24() {
    let mut app = app(small(Preset::ExactPaper));
    press(&mut app, &[Action::NextFigure]);
    let text = screen(&app, 80, 24);
    let top = text.lines().next().expect("a first row");
    assert!(top.contains("figure origin"), "{top}");
    assert!(
        top.contains('…'),
        "the figure's long title is cut with …: {top}"
    );
    // and one help hint, not two
    assert_eq!(text.matches("? help").count(), 1, "{text}");
    assert!(!text.contains("? for help"), "{text}");
}

#[test]
fn the_a_key_cycles_the_action_sets_and_the_order_follows() {
    let mut app = app(small(Preset::ApproxPaper));
    press(&mut app, &[Action::Step]);
    assert_eq!(app.episode().steps(), 1);
    let mut seen = Vec::new();
    for _ in 0..3 {
        press(&mut app, &[Action::NextActions]);
        let params = app.params();
        seen.push((
            params.actions.as_slice().to_vec(),
            params.order,
            params.replan,
        ));
        // a new action set starts the episode again (its digits were of the old M)
        assert_eq!(app.episode().steps(), 0);
        assert!(
            app.status()
                .text
                .contains(&format!("actions {} N", params.actions)),
            "{}",
            app.status().text
        );
        // the curve arrives with M^order + 1 nodes
        let (curve, _) = app.latest().curve.as_ref().expect("curve");
        assert_eq!(
            curve.nodes.len() as u64,
            u64::from(params.base()).pow(params.order) + 1
        );
    }
    assert_eq!(
        seen,
        [
            (vec![-10.0, 0.0, 10.0], 6, 6),
            (vec![-10.0, -5.0, 5.0, 10.0], 5, 5),
            (vec![-10.0, 10.0], 10, 10),
        ]
    );
}

#[test]
fn plus_and_minus_on_the_actions_row() {
    let mut app = app(small(Preset::ApproxPaper));
    // from the top, up twice: past seed to the actions row
    press(&mut app, &[Action::SelectPrev, Action::SelectPrev]);
    assert_eq!(app.selected(), 12);
    press(&mut app, &[Action::Decrease]);
    assert_eq!(app.params().actions.as_slice(), [-10.0, -5.0, 5.0, 10.0]);
    press(&mut app, &[Action::Increase]);
    assert_eq!(app.params().actions.as_slice(), [-10.0, 10.0]);
    press(&mut app, &[Action::Increase]);
    assert_eq!(app.params().actions.as_slice(), [-10.0, 0.0, 10.0]);
}

#[test]
fn m_ary_actions_read_as_forces_and_digits() {
    let mut app = app(small(Preset::ApproxPaper));
    assert_eq!(app.digits_text(&[0, 1, 1]), "LRR");
    assert_eq!(app.action_name(1), "R");
    press(&mut app, &[Action::NextActions, Action::Step]);
    assert_eq!(app.action_name(0), "-10");
    assert_eq!(app.action_name(1), "0");
    assert_eq!(app.digits_text(&[0, 1, 2]), "012");
    let decision = app.last_decision().expect("a decision");
    let scorelife::engine::control::Diagnostics::Approx { q } = &decision.diagnostics else {
        panic!("approx");
    };
    assert_eq!(q.len(), 3);
    assert!(decision.action < 3);
    // the cursor starts at 0.5, which is 0.111... in base 3
    assert_eq!(app.cursor_digits(), vec![1; 6]);
    let text = screen(&app, 120, 40);
    assert!(text.contains("actions     -10,0,10 N"), "{text}");
    assert!(text.contains("Q(0)"), "{text}");
    assert!(text.contains("order       6  (730 nodes)"), "{text}");
}

#[test]
fn zoom_magnifies_by_m_for_m_actions() {
    let mut app = app(small(Preset::ApproxPaper));
    press(&mut app, &[Action::NextActions, Action::NextActions]);
    assert_eq!(app.params().base(), 4);
    press(&mut app, &[Action::ZoomIn]);
    assert_eq!(app.magnification(), 4);
    assert_eq!(app.fine_order(), 6);
    let window = app.lens().window;
    assert!((window.hi - window.lo - 0.25).abs() < 1e-15);
    let fine = app.latest().fine.as_ref().expect("finer nodes");
    // the window a quarter wide holds 4^6 / 4 + 1 nodes of level 6
    assert_eq!(fine.nodes.len(), 1025);
    let model = app.params().model();
    for node in fine.nodes.iter().step_by(64) {
        let k = (node[0] * 4096.0).round() as u64;
        let life = scorelife::engine::life::Life::node(4, k, 6);
        assert_eq!(node[1], model.score(&life, &app.episode().state));
    }
}

#[test]
fn e_asks_for_the_path_and_never_overwrites_a_file() {
    use crossterm::event::{Event, KeyCode, KeyEvent, KeyModifiers};
    use scorelife::tui::terminal::handle;
    let area = ratatui::layout::Rect::new(0, 0, 120, 40);
    let key = |code| Event::Key(KeyEvent::new(code, KeyModifiers::NONE));
    let ctrl = |c| Event::Key(KeyEvent::new(KeyCode::Char(c), KeyModifiers::CONTROL));
    let type_in = |app: &mut App, text: &str| {
        for c in text.chars() {
            handle(app, &key(KeyCode::Char(c)), area);
        }
    };
    let dir = tempfile::tempdir().unwrap();
    let mut app = app(small(Preset::ApproxPaper));
    app.set_export_dir(dir.path());
    app.set_export_prompt(true);
    // the default name is taken: the prompt offers the next free one
    std::fs::write(dir.path().join("scorelife-step0.svg"), "old").unwrap();
    handle(&mut app, &key(KeyCode::Char('e')), area);
    let value = |app: &App| app.prompt().expect("prompt open").input.value().to_string();
    let default = dir.path().join("scorelife-step0-2.svg");
    assert_eq!(value(&app), default.display().to_string());
    let shown = screen(&app, 120, 40);
    assert!(
        shown.contains(&format!("export to {}", default.display())),
        "{shown}"
    );
    assert!(
        shown.contains("Enter writes the SVG · Esc cancels"),
        "{shown}"
    );
    // keys go to the prompt, not to the keymap: q types a q
    type_in(&mut app, "q");
    assert!(!app.has_quit());
    assert!(value(&app).ends_with(".svgq"));
    handle(&mut app, &key(KeyCode::Backspace), area);
    // an existing file is refused, said, and the prompt stays open
    handle(&mut app, &ctrl('u'), area);
    let old = dir.path().join("scorelife-step0.svg");
    type_in(&mut app, &old.display().to_string());
    handle(&mut app, &key(KeyCode::Enter), area);
    assert!(app.prompt().is_some());
    assert!(app.status().is_error);
    assert!(
        app.status().text.contains("exists"),
        "{}",
        app.status().text
    );
    assert_eq!(std::fs::read_to_string(&old).unwrap(), "old");
    // a folder that is not there, a name that is not .svg: the same, no panic
    for bad in ["no/such/folder/view.svg", "view.png"] {
        handle(&mut app, &ctrl('u'), area);
        type_in(&mut app, &dir.path().join(bad).display().to_string());
        handle(&mut app, &key(KeyCode::Enter), area);
        assert!(app.prompt().is_some(), "{bad}");
        assert!(app.status().is_error, "{bad}: {}", app.status().text);
    }
    // a new path in the folder: written, the prompt closed
    handle(&mut app, &ctrl('u'), area);
    let mine = dir.path().join("mine.svg");
    type_in(&mut app, &mine.display().to_string());
    handle(&mut app, &key(KeyCode::Enter), area);
    assert!(app.prompt().is_none());
    assert_eq!(app.status().text, format!("exported {}", mine.display()));
    let svg = std::fs::read_to_string(&mine).unwrap();
    assert!(roxmltree::Document::parse(&svg).is_ok());
    // Esc cancels; keys are the keymap's again
    handle(&mut app, &key(KeyCode::Char('e')), area);
    assert!(app.prompt().is_some());
    handle(&mut app, &key(KeyCode::Esc), area);
    assert!(app.prompt().is_none() && !app.has_quit());
    assert_eq!(app.status().text, "export cancelled");
    let mut names: Vec<String> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(names, ["mine.svg", "scorelife-step0.svg"]);
    // Ctrl-C still quits from the prompt
    handle(&mut app, &key(KeyCode::Char('e')), area);
    handle(&mut app, &ctrl('c'), area);
    assert!(app.has_quit());
}

#[test]
fn export_prompt_screen() {
    use crossterm::event::{Event, KeyCode, KeyEvent, KeyModifiers};
    use scorelife::tui::terminal::handle;
    let area = ratatui::layout::Rect::new(0, 0, 80, 24);
    let mut app = app(small(Preset::ApproxPaper));
    // a folder that is not there: the prompt only shows the path (nothing is written)
    app.set_export_dir("figures");
    app.set_export_prompt(true);
    let e = Event::Key(KeyEvent::new(KeyCode::Char('e'), KeyModifiers::NONE));
    handle(&mut app, &e, area);
    assert_snapshot!(screen(&app, 80, 24));
    handle(&mut app, &Event::Key(KeyEvent::from(KeyCode::Enter)), area);
    assert_eq!(app.status().text, "no folder figures");
    assert_snapshot!("export_prompt_refused", screen(&app, 80, 24));
}
