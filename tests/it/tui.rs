//! The explorer without a terminal: keys in, state out, and the screen rendered on
//! ratatui's TestBackend (insta snapshots of the buffer as text). Here its screens, the
//! zoom and the cursor, themes and colours, the help and the keys, the spectrum panel and
//! the export prompt; `tui_params` has the parameters panel and the action sets,
//! `tui_steps` the stepping, `tui_figures` the figure and self-similarity views.

use crate::common::{app, assert_snapshot, press, screen, small};
use ratatui::Terminal;
use ratatui::backend::TestBackend;
use scorelife::engine::params::{ControllerKind, Preset};
use scorelife::present::theme::Theme;
use scorelife::tui::colors::Colors;
use scorelife::tui::{Action, App, Options, view};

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
        scorelife::tui::view::names::actions(&app.cursor_digits()[..4]),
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
        fn next(&mut self, _: Duration) -> Result<Option<Event>, scorelife::tui::ExplorerError> {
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
