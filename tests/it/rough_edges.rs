//! Rough edges of the explorer: a value typed for a parameter (Enter on its row), `P` outside
//! a figure, the wheel over the parameters, the too-small screen, the 80x24 layout.

use crate::common::{app, assert_snapshot, press, screen, small};
use crossterm::event::{Event, KeyCode, KeyEvent, KeyModifiers, MouseEvent, MouseEventKind};
use ratatui::layout::Rect;
use scorelife::command::keymap::Action;
use scorelife::engine::params::Preset;
use scorelife::tui::App;
use scorelife::tui::app::{PARAMS, Param};
use scorelife::tui::terminal::handle;

const SMALL: Rect = Rect::new(0, 0, 80, 24);

fn key(app: &mut App, code: KeyCode) {
    handle(
        app,
        &Event::Key(KeyEvent::new(code, KeyModifiers::NONE)),
        SMALL,
    );
    app.wait_idle();
}

/// Selects `param`, opens its prompt, replaces the value with `text` and presses Enter.
fn type_value(app: &mut App, param: Param, text: &str) {
    let index = PARAMS.iter().position(|p| *p == param).expect("a row");
    app.select_param(index);
    key(app, KeyCode::Enter);
    assert!(app.prompt().is_some(), "Enter opens the prompt");
    for _ in 0..40 {
        key(app, KeyCode::Backspace);
    }
    for c in text.chars() {
        key(app, KeyCode::Char(c));
    }
    key(app, KeyCode::Enter);
}

#[test]
fn enter_on_a_parameter_row_types_a_value_as_its_flag_takes_it() {
    let mut app = app(small(Preset::ApproxPaper));
    // past where the keys stop (0.95)
    type_value(&mut app, Param::Gamma, "0.97");
    assert_eq!(app.params().gamma, 0.97);
    assert!(app.prompt().is_none(), "taken: the prompt closes");
    assert_eq!(app.status().text, "gamma 0.97");
    // the flag's own check, in the explorer's words; the prompt stays open
    type_value(&mut app, Param::Gamma, "1.5");
    assert_eq!(app.params().gamma, 0.97);
    assert!(app.prompt().is_some());
    assert!(app.status().is_error);
    assert_eq!(
        app.status().text,
        "gamma not changed: gamma 1.5: expected a number in (0, 1)"
    );
    key(&mut app, KeyCode::Esc);
    assert!(app.prompt().is_none(), "Esc cancels");
    assert!(!app.has_quit());
    // the checks beside the other parameters too: samples above the degree
    type_value(&mut app, Param::Samples, "2");
    assert!(app.status().is_error, "{}", app.status().text);
    assert!(
        app.status().text.starts_with("samples not changed: "),
        "{}",
        app.status().text
    );
    key(&mut app, KeyCode::Esc);
    // a name from its list, and a list of numbers
    type_value(&mut app, Param::Controller, "exact");
    assert_eq!(app.params().controller.name(), "exact");
    type_value(&mut app, Param::Actions, "-10,0,10");
    assert_eq!(app.params().actions.as_slice(), &[-10.0, 0.0, 10.0]);
    type_value(&mut app, Param::Order, "4");
    assert_eq!(app.params().order, 4);
    assert!(app.params().replan <= 4);
    type_value(&mut app, Param::Controller, "exakt");
    assert!(
        app.status().text.contains("expected one of approx, exact"),
        "{}",
        app.status().text
    );
}

#[test]
fn the_prompt_opens_with_the_value_as_its_flag_writes_it() {
    let mut app = app(small(Preset::ApproxPaper));
    let index = PARAMS
        .iter()
        .position(|p| *p == Param::Actions)
        .expect("a row");
    app.select_param(index);
    press(&mut app, &[Action::EditParam]);
    assert_eq!(app.prompt().expect("open").input.value(), "-10,10");
    let text = screen(&app, 80, 24);
    assert!(text.contains("actions -10,10"), "{text}");
}

#[test]
fn p_outside_a_figure_says_what_it_is_for() {
    let mut app = app(small(Preset::ApproxPaper));
    key(&mut app, KeyCode::Char('P'));
    assert!(app.status().is_error);
    assert!(
        app.status().text.contains("F shows one"),
        "{}",
        app.status().text
    );
}

#[test]
fn the_wheel_over_the_parameters_scrolls_them() {
    let mut app = app(small(Preset::ApproxPaper));
    let text = screen(&app, 80, 24);
    // a cell of the parameters panel: the row of its first parameter
    let (y, line) = text
        .lines()
        .enumerate()
        .find(|(_, l)| l.contains("▶ preset"))
        .expect("the preset row");
    let x = line[..line.find("▶ preset").expect("row")].chars().count() as u16 + 2;
    let wheel = |kind| {
        Event::Mouse(MouseEvent {
            kind,
            column: x,
            row: y as u16,
            modifiers: KeyModifiers::NONE,
        })
    };
    let lens = *app.lens();
    for _ in 0..PARAMS.len() + 3 {
        handle(&mut app, &wheel(MouseEventKind::ScrollDown), SMALL);
    }
    assert_eq!(
        app.selected(),
        PARAMS.len() - 1,
        "down to the last row, and no further"
    );
    let text = screen(&app, 80, 24);
    assert!(text.contains("▶ seed"), "the last row in sight:\n{text}");
    assert!(
        !text.contains("  preset  "),
        "the first scrolled away:\n{text}"
    );
    handle(&mut app, &wheel(MouseEventKind::ScrollUp), SMALL);
    assert_eq!(app.selected(), PARAMS.len() - 2);
    assert_eq!(*app.lens(), lens, "the chart did not zoom");
}

#[test]
fn the_too_small_screen_keeps_press_q() {
    let app = app(small(Preset::ApproxPaper));
    for (w, h) in [(30, 10), (20, 10), (79, 23)] {
        let text = screen(&app, w, h);
        let flat = text.split_whitespace().collect::<Vec<_>>().join(" ");
        assert!(flat.contains("press q to quit."), "{w}x{h}:\n{text}");
        assert!(flat.contains("Terminal too small"), "{w}x{h}:\n{text}");
    }
}

#[test]
fn at_80x24_the_pole_titles_and_decisions_are_in_sight() {
    let mut params = small(Preset::ExactPaper);
    params.order = 6;
    params.replan = 6;
    params.state = Some(scorelife::engine::coords::Coords::from([
        0.0, 0.0, -0.157, 0.0,
    ]));
    let mut app = app(params);
    press(&mut app, &[Action::Step, Action::Step]);
    let text = screen(&app, 80, 24);
    let lines: Vec<&str> = text.lines().collect();
    // the chart's title whole
    assert!(
        lines[0].contains("S(l, x) · γ 0.5 · H 60 · order 6 "),
        "{}",
        lines[0]
    );
    // the cart-pole's panel beside the trajectories, with room for the pole
    let cart = lines
        .iter()
        .position(|l| l.contains("cart-pole"))
        .expect("the cart-pole");
    assert!(cart > 12, "in the lower row:\n{text}");
    assert!(lines.len() - cart >= 8, "8 rows tall:\n{text}");
    // both decisions under the minima, and the last one's plan on the status line
    let decisions = lines
        .iter()
        .filter(|l| l.contains("││") && (l.contains(" plan ") || l.contains(" rest ")))
        .count();
    assert!(decisions >= 2, "{text}");
    let status = lines[lines.len() - 2];
    assert!(
        status.contains("plan") && status.chars().count() <= 80,
        "{status}"
    );
    assert_snapshot!("exact_80x24", text);
}

#[test]
fn basin_cells_overlap_their_later_neighbours_so_no_seam_shows() {
    let dir = tempfile::tempdir().expect("temp dir");
    let path = dir.path().join("basin.svg");
    let out = crate::common::bin()
        .args([
            "--figure", "basin", "--cells", "4x3", "--steps", "20", "--order", "3",
        ])
        .args(["--theme", "default", "--export"])
        .arg(&path)
        .output()
        .expect("run");
    crate::common::assert_success(&out);
    let text = std::fs::read_to_string(&path).expect("written");
    let doc = roxmltree::Document::parse(&text).expect("svg");
    let number = |n: &roxmltree::Node, a: &str| -> i64 {
        n.attribute(a).and_then(|v| v.parse().ok()).unwrap_or(0)
    };
    // the cells: the large rectangles but the background
    let cells: Vec<[i64; 4]> = doc
        .descendants()
        .filter(|n| n.has_tag_name("rect"))
        .map(|n| {
            [
                number(&n, "x"),
                number(&n, "y"),
                number(&n, "width"),
                number(&n, "height"),
            ]
        })
        .filter(|[_, _, w, h]| *w > 60 && *h > 60 && *w < 1000)
        .collect();
    assert_eq!(cells.len(), 24, "4x3 cells in each of two maps");
    // every cell with a neighbour on its right (same bottom edge) reaches past its left edge
    let mut pairs = 0;
    for a in &cells {
        let right = cells
            .iter()
            .filter(|b| b[1] + b[3] == a[1] + a[3] && b[0] > a[0] && b[0] - a[0] < 200)
            .min_by_key(|b| b[0]);
        if let Some(b) = right {
            pairs += 1;
            assert!(
                a[0] + a[2] > b[0],
                "{a:?} ends at {}, its neighbour starts at {}",
                a[0] + a[2],
                b[0]
            );
        }
    }
    assert_eq!(
        pairs,
        2 * 3 * 3,
        "three neighbours on the right in each row"
    );
}
