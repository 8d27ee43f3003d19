//! The mouse, driven through the explorer's own event loop on ratatui's TestBackend: a
//! click on the Score-life chart puts the l cursor in the column clicked (checked against
//! where the chart then draws it), the wheel zooms around the pointer, a click on a
//! parameter row selects it (also scrolled, at 80x24), and clicks anywhere else do nothing.

use crate::common::{self, buffer, small};
use crossterm::event::{
    Event, KeyCode, KeyEvent, KeyModifiers, MouseButton, MouseEvent, MouseEventKind,
};
use ratatui::Terminal;
use ratatui::backend::TestBackend;
use ratatui::buffer::Buffer;
use ratatui::style::Color;
use scorelife::engine::params::Preset;
use scorelife::tui::app::PARAMS;
use scorelife::tui::terminal::{Events, event_loop};
use scorelife::tui::{App, ExplorerError, buffer_text};
use std::collections::VecDeque;
use std::ops::RangeInclusive;
use std::time::Duration;

/// What the scripted events say when they run out (the loop returns it as its error, so
/// the same app can be driven again).
const DONE: &str = "script done";

/// Events one at a time: each is followed by a quiet poll, so the loop draws between two
/// of them as it does between a user's clicks; then [`DONE`].
struct Script(VecDeque<Option<Event>>);

impl Events for Script {
    fn next(&mut self, _: Duration) -> Result<Option<Event>, ExplorerError> {
        self.0
            .pop_front()
            .ok_or_else(|| ExplorerError::Terminal(DONE.to_string()))
    }
}

/// The explorer on small approx-paper settings, its first curve drawn.
fn app() -> App {
    common::app(small(Preset::ApproxPaper))
}

/// Drives `events` through `event_loop` on a virtual terminal of `size`, then lets the
/// work they started finish.
fn drive(app: &mut App, (width, height): (u16, u16), events: &[Event]) {
    let mut terminal = Terminal::new(TestBackend::new(width, height)).unwrap();
    let mut script = Script(
        events
            .iter()
            .flat_map(|e| [Some(e.clone()), None])
            .collect(),
    );
    let end = event_loop(&mut terminal, app, &mut script);
    assert_eq!(
        end.map_err(|e| e.to_string()),
        Err(format!("terminal: {DONE}")),
        "the loop ran to the script's end"
    );
    app.wait_idle();
}

fn mouse(kind: MouseEventKind, column: u16, row: u16) -> Event {
    Event::Mouse(MouseEvent {
        kind,
        column,
        row,
        modifiers: KeyModifiers::NONE,
    })
}

fn click(column: u16, row: u16) -> Event {
    mouse(MouseEventKind::Down(MouseButton::Left), column, row)
}

fn wheel_up(column: u16, row: u16) -> Event {
    mouse(MouseEventKind::ScrollUp, column, row)
}

fn wheel_down(column: u16, row: u16) -> Event {
    mouse(MouseEventKind::ScrollDown, column, row)
}

fn key(c: char) -> Event {
    Event::Key(KeyEvent::new(KeyCode::Char(c), KeyModifiers::NONE))
}

fn frame(app: &App, (width, height): (u16, u16)) -> Buffer {
    buffer(app, width, height)
}

fn row_text(buffer: &Buffer, y: u16) -> String {
    (0..buffer.area.width)
        .map(|x| buffer[(x, y)].symbol())
        .collect()
}

/// The chart as the screen shows it, read from the cells alone: the plot's columns
/// (over the x axis, right of its corner), the plot's rows, and the cursor's colour (that
/// of the readout's "│" under the plot).
struct Plot {
    columns: RangeInclusive<u16>,
    rows: RangeInclusive<u16>,
    cursor: Color,
}

fn plot(buffer: &Buffer) -> Plot {
    let readout = (0..buffer.area.height)
        .find(|&y| row_text(buffer, y).starts_with("││ l "))
        .expect("the cursor's readout");
    let axis = readout - 2;
    let corner = (0..buffer.area.width)
        .find(|&x| buffer[(x, axis)].symbol() == "└")
        .expect("the x axis' corner");
    let last = (corner + 1..buffer.area.width)
        .take_while(|&x| matches!(buffer[(x, axis)].symbol(), "─" | "┴"))
        .last()
        .expect("the x axis");
    Plot {
        columns: corner + 1..=last,
        rows: 2..=axis - 1,
        cursor: buffer[(1, readout)].fg,
    }
}

/// The columns of the plot where something is drawn in the cursor's colour.
fn cursor_columns(buffer: &Buffer) -> Vec<u16> {
    let plot = plot(buffer);
    plot.columns
        .clone()
        .filter(|&x| {
            plot.rows.clone().any(|y| {
                let cell = &buffer[(x, y)];
                cell.symbol() != " " && (cell.fg == plot.cursor || cell.bg == plot.cursor)
            })
        })
        .collect()
}

/// The screen row and column where `name`'s row of the parameters panel starts.
fn param_row(buffer: &Buffer, name: &str) -> Option<(u16, u16)> {
    let text = buffer_text(buffer);
    text.lines().enumerate().find_map(|(y, line)| {
        let chars: Vec<char> = line.chars().collect();
        let at = line.find(&format!(" {name} "))?;
        let column = line[..at].chars().count() + 1;
        // the side column's box, right of the chart's
        (column > chars.len() / 2).then_some((column as u16, y as u16))
    })
}

const WIDE: (u16, u16) = (120, 40);
const SMALL: (u16, u16) = (80, 24);

#[test]
fn a_click_on_the_chart_puts_the_cursor_in_that_column() {
    let mut app = app();
    let screen = frame(&app, WIDE);
    let plot = plot(&screen);
    let row = (plot.rows.start() + plot.rows.end()) / 2;
    let start = app.lens().cursor;
    let [own] = cursor_columns(&screen)[..] else {
        panic!("one cursor column: {:?}", cursor_columns(&screen));
    };
    let target = own + 12;
    drive(&mut app, WIDE, &[click(target, row)]);
    let l = app.lens().cursor;
    assert!(l > start, "right of the cursor: {l} > {start}");
    // a short dyadic number (on the grid of the arrow keys, or half of it)
    assert_eq!((l * 128.0).fract(), 0.0, "{l}");
    assert_eq!(cursor_columns(&frame(&app, WIDE)), vec![target]);
    // the cursor's own column leaves it where it is, to the bit
    drive(&mut app, WIDE, &[click(target, row)]);
    assert_eq!(app.lens().cursor.to_bits(), l.to_bits());
    // the arrow keys go on from there on their grid
    drive(
        &mut app,
        WIDE,
        &[Event::Key(KeyEvent::from(KeyCode::Right))],
    );
    assert_eq!(app.lens().cursor, ((l * 64.0).round() + 1.0) / 64.0);
}

#[test]
fn every_column_of_the_plot_takes_the_cursor_with_every_marker() {
    // the hit test maps a column to l exactly as the chart maps l to a column: braille (two
    // dots a cell), then dot and half-block (one)
    let mut app = app();
    for marker in 0..3 {
        let screen = frame(&app, WIDE);
        let plot = plot(&screen);
        let row = *plot.rows.start() + 1;
        for column in plot.columns.clone() {
            drive(&mut app, WIDE, &[click(column, row)]);
            let l = app.lens().cursor;
            assert_eq!(
                cursor_columns(&frame(&app, WIDE)),
                vec![column],
                "marker {marker}, column {column}, l {l}"
            );
        }
        // the plot's first and last columns are the window's ends
        drive(&mut app, WIDE, &[click(*plot.columns.start(), row)]);
        assert_eq!(app.lens().cursor, 0.0);
        drive(&mut app, WIDE, &[click(*plot.columns.end(), row)]);
        assert_eq!(app.lens().cursor, 1.0);
        drive(&mut app, WIDE, &[key('m')]);
    }
}

#[test]
fn the_wheel_zooms_around_the_pointer() {
    for (sets, base) in [(0, 2u64), (2, 4)] {
        let mut app = app();
        for _ in 0..sets {
            drive(&mut app, WIDE, &[key('a')]);
        }
        assert_eq!(u64::from(app.params().base()), base);
        let screen = frame(&app, WIDE);
        let plot = plot(&screen);
        let row = *plot.rows.start() + 2;
        let column = plot.columns.start() + (plot.columns.end() - plot.columns.start()) * 4 / 5;
        // the l under the pointer: the one a click there gives
        drive(&mut app, WIDE, &[click(column, row)]);
        let pointer = app.lens().cursor;
        drive(&mut app, WIDE, &[click(*plot.columns.start(), row)]);
        assert_eq!(app.lens().cursor, 0.0);

        drive(&mut app, WIDE, &[wheel_up(column, row)]);
        let lens = *app.lens();
        assert_eq!(lens.cursor, pointer, "the pointer's l is the cursor");
        assert_eq!((lens.zoom, app.magnification()), (1, base));
        assert!(
            lens.window.contains(pointer),
            "{:?} holds {pointer}",
            lens.window
        );
        let width = lens.window.hi - lens.window.lo;
        assert!((width - 1.0 / base as f64).abs() < 1e-15, "{width}");
        assert!(app.latest().fine.is_some(), "the finer nodes came");
        assert_eq!(cursor_columns(&frame(&app, WIDE)).len(), 1);

        // again, at another column of the zoomed chart: around the l drawn there
        let screen = frame(&app, WIDE);
        let plot = self::plot(&screen);
        let column = plot.columns.start() + 5;
        drive(&mut app, WIDE, &[click(column, row)]);
        let pointer = app.lens().cursor;
        drive(&mut app, WIDE, &[wheel_up(column, row)]);
        assert_eq!(app.lens().zoom, 2);
        assert_eq!(app.lens().cursor, pointer);
        assert!(app.lens().window.contains(pointer));

        // down twice: all of [0, 1] again, the cursor where the pointer was
        drive(&mut app, WIDE, &[wheel_down(column, row)]);
        assert_eq!(app.lens().zoom, 1);
        drive(&mut app, WIDE, &[wheel_down(column, row)]);
        assert_eq!(app.lens().zoom, 0);
        assert_eq!((app.lens().window.lo, app.lens().window.hi), (0.0, 1.0));
        assert!(app.latest().fine.is_none());
    }
}

#[test]
fn a_click_on_a_parameter_row_selects_it() {
    let mut app = app();
    let screen = frame(&app, WIDE);
    for name in ["horizon", "seed", "preset", "controller"] {
        let (column, row) = param_row(&screen, name).expect(name);
        drive(&mut app, WIDE, &[click(column + 3, row)]);
        assert_eq!(app.selected_param().name(), name);
    }
    // every row, by index
    for (index, param) in PARAMS.iter().enumerate() {
        let name = param.name();
        let (column, row) = param_row(&screen, name).expect(name);
        drive(&mut app, WIDE, &[click(column, row)]);
        assert_eq!(app.selected(), index);
    }
}

#[test]
fn a_click_on_a_scrolled_parameter_row_at_80x24() {
    let mut app = app();
    // the last parameter: the panel scrolls to the bottom of the list
    drive(&mut app, SMALL, &[Event::Key(KeyEvent::from(KeyCode::Up))]);
    assert_eq!(app.selected(), PARAMS.len() - 1);
    let screen = frame(&app, SMALL);
    let shown: Vec<&str> = PARAMS
        .iter()
        .map(|p| p.name())
        .filter(|name| param_row(&screen, name).is_some())
        .collect();
    assert!(shown.len() < PARAMS.len(), "80x24 shows a part: {shown:?}");
    assert!(!shown.contains(&"preset"), "scrolled: {shown:?}");
    // the top row shown, then the next one, wherever the panel scrolled to
    for name in [shown[0], shown[1]] {
        let screen = frame(&app, SMALL);
        let (column, row) = param_row(&screen, name).expect(name);
        drive(&mut app, SMALL, &[click(column, row)]);
        assert_eq!(app.selected_param().name(), name);
        let text = buffer_text(&frame(&app, SMALL));
        assert!(
            text.lines().any(|l| l.contains('▶') && l.contains(name)),
            "{name} is shown selected:\n{text}"
        );
    }
    // clicking the top row shown scrolls up a row at a time (the row above comes into
    // view), up to horizon; then + changes the parameter clicked
    for _ in 0..PARAMS.len() {
        let screen = frame(&app, SMALL);
        if param_row(&screen, "horizon").is_some() {
            break;
        }
        let top = PARAMS
            .iter()
            .find_map(|p| param_row(&screen, p.name()))
            .expect("a row shown");
        drive(&mut app, SMALL, &[click(top.0, top.1)]);
    }
    let screen = frame(&app, SMALL);
    let (column, row) = param_row(&screen, "horizon").expect("horizon in view");
    drive(&mut app, SMALL, &[click(column, row), key('+')]);
    assert_eq!(app.selected_param().name(), "horizon");
    assert_eq!(app.params().horizon, 70);
}

#[test]
fn clicks_elsewhere_do_nothing() {
    let mut app = app();
    let screen = frame(&app, WIDE);
    let plot = plot(&screen);
    let row = *plot.rows.start() + 1;
    let inside = plot.columns.start() + 20;
    let before = |app: &App| (*app.lens(), app.selected(), app.screen(), app.help_shown());
    let start = before(&app);
    let (_, seed_row) = param_row(&screen, "seed").unwrap();
    let outside = [
        click(0, 0),                         // the chart's corner
        click(inside, 0),                    // its title
        click(inside, *plot.rows.end() + 1), // its x axis
        click(plot.columns.start() - 2, row),
        click(inside, WIDE.1 - 1), // the status line
        click(WIDE.0 - 5, WIDE.1 - 14),
        click(WIDE.0 - 1, seed_row), // the panel's border
        mouse(MouseEventKind::Down(MouseButton::Right), inside, row),
        mouse(MouseEventKind::Moved, inside, row),
        mouse(MouseEventKind::Drag(MouseButton::Left), inside, row),
        mouse(MouseEventKind::Up(MouseButton::Left), inside, row),
        wheel_up(WIDE.0 - 10, seed_row), // the wheel over the parameters
        wheel_down(inside, WIDE.1 - 1),
    ];
    for event in &outside {
        drive(&mut app, WIDE, std::slice::from_ref(event));
        assert_eq!(before(&app), start, "{event:?}");
    }
    // too small a terminal: nothing is where the mouse points
    drive(
        &mut app,
        (60, 20),
        &[click(inside.min(50), row), wheel_up(10, 10)],
    );
    assert_eq!(before(&app), start);

    // over the help: nothing, neither the chart nor a parameter
    drive(&mut app, WIDE, &[key('?')]);
    let (column, seed) = param_row(&screen, "seed").unwrap();
    drive(
        &mut app,
        WIDE,
        &[
            click(inside, row),
            wheel_up(inside, row),
            click(column, seed),
        ],
    );
    assert!(app.help_shown());
    assert_eq!((*app.lens(), app.selected()), (start.0, start.1));
    drive(&mut app, WIDE, &[key('?')]);

    // the self-similarity view in the chart's place: its area does nothing, the
    // parameters still select (as ↑ ↓ do there)
    drive(&mut app, WIDE, &[key('s')]);
    assert!(app.screen().selfsim_open());
    drive(&mut app, WIDE, &[click(inside, row), wheel_up(inside, row)]);
    assert_eq!(*app.lens(), start.0);
    drive(&mut app, WIDE, &[click(column, seed)]);
    assert_eq!(app.selected_param().name(), "seed");
}
