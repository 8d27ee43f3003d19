//! `render(app, frame)`: a pure function of the app's state. Every chart is drawn from the
//! medium-independent panels of `present::figure`, so the screen and the SVG export agree.
//!
//! The screen, top to bottom (each box is one file of this folder):
//!
//! ```text
//! +--------------------------------------+-----------------+
//! |                                      | parameters      |
//! |  score | selfsim | sheet | basin     +-----------------+
//! |  (the app's Screen: the Score-life   | details         |
//! |   chart, Theorem 2, a figure, or the | (minima, steps) |
//! |   basin map, which also takes the    |                 |
//! |   trajectories' row)                 |                 |
//! |                                      +-----------------+
//! |                                      | cartpole        |
//! +-------------------+------------------+-----------------+
//! | trajectory (x)    | trajectory (θ)   | spectrum        |
//! | (a board system: its index | board)  |                 |
//! |                   |                  | (f, >= 100 cols)|
//! +-------------------+------------------+-----------------+
//! | status: step, reward, last decision, timings           |
//! | status: work in flight, last message     ? help  q quit|
//! +--------------------------------------------------------+
//!            help (?) drawn over the middle of it all
//! ```
//!
//! On a short terminal (80x24) the cart-pole leaves the side column for the trajectories'
//! row, right of them. A finite system's board always stands there, beside the one panel of
//! its trajectory (its state's index), except while the basin map takes that row. Below 80x24 a message replaces it all. [`areas`] places the boxes; [`render`] draws in
//! them and [`spot`] tells the mouse what is under a cell, from the same areas (and the
//! chart's and the parameters' own geometry, shared the same way), so a click hits what is
//! drawn. `names` holds the words the screen uses for the app's things, `palette` turns the
//! theme into styles, `axes` places and labels ticks, `plot` draws series on those axes.

pub mod axes;
mod basin;
mod cartpole;
mod details;
mod help;
pub mod names;
pub mod palette;
mod parameters;
mod plot;
mod score;
mod selfsim;
mod sheet;
mod spectrum;
mod status;
mod trajectory;

use super::app::{App, PARAMS, Screen};
use crate::present::format::{self, SCREEN};
use crate::present::{figure, systems};
use palette::Palette;
use ratatui::Frame;
use ratatui::layout::{Alignment, Constraint, Layout, Position, Rect};
use ratatui::text::Line;
use ratatui::widgets::{Block, Paragraph, Wrap};

/// Below this the layout cannot show its panels; a message says so instead.
pub const MIN_WIDTH: u16 = 80;
pub const MIN_HEIGHT: u16 = 24;
/// The spectrum panel (`f`) is drawn on terminals at least this wide.
pub const SPECTRUM_MIN_WIDTH: u16 = 100;

const SPINNER: [&str; 10] = ["⠋", "⠙", "⠹", "⠸", "⠼", "⠴", "⠦", "⠧", "⠇", "⠏"];

/// Where each panel goes on a terminal of a given size: the one computation behind both
/// [`render`] and the mouse's hit test ([`spot`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Areas {
    /// The chart area: the app's Screen (taller while the basin map is open).
    pub main: Rect,
    pub params: Rect,
    pub info: Rect,
    /// The system's drawing: the side column's foot, or beside the trajectory on a board
    /// system (whose trajectory is one panel, its state's index).
    pub drawing: Rect,
    /// The trajectory's panels, side by side (not drawn while the basin map takes their
    /// row).
    pub trajectory: Rect,
    /// The spectrum panel, when it is shown.
    pub spectrum: Option<Rect>,
    pub status: Rect,
}

/// The panels' areas on a terminal of `area`; None below [`MIN_WIDTH`]x[`MIN_HEIGHT`],
/// where a message replaces them.
pub fn areas(app: &App, area: Rect) -> Option<Areas> {
    if area.width < MIN_WIDTH || area.height < MIN_HEIGHT {
        return None;
    }
    let trajectory_height = (area.height / 4).clamp(8, 14);
    let [top, bottom, status] = area.layout(&Layout::vertical([
        Constraint::Min(12),
        Constraint::Length(trajectory_height),
        Constraint::Length(2),
    ]));
    let side_width = (area.width * 3 / 10).clamp(34, 52);
    let [main, side] = top.layout(&Layout::horizontal([
        Constraint::Min(40),
        Constraint::Length(side_width),
    ]));
    // the spectrum sits under the side column, as wide as it, when there is room
    let with_spectrum = app.spectrum_shown() && area.width >= SPECTRUM_MIN_WIDTH;
    // the basin map takes the trajectories' row too (the side column the rest of it, when
    // the spectrum is not there)
    let basin_open = matches!(app.screen(), Screen::Basin { .. });
    let taller = |r: Rect| Rect {
        height: r.height + bottom.height,
        ..r
    };
    let (main, side) = match (basin_open, with_spectrum) {
        (false, _) => (main, side),
        (true, true) => (taller(main), side),
        (true, false) => (taller(main), taller(side)),
    };
    // a board (a finite system's) stands beside the trajectory's one panel, as wide as
    // the panel or as the board, while the trajectory's row is shown
    let board_width = systems::board_width(app.params().system).filter(|_| !basin_open);
    // the cart-pole gets about the height that keeps metres square for a 1.6 m tall view
    let cart_height = match board_width {
        Some(_) => 0,
        None => ((f64::from(side_width) * 1.6 / 10.8).round() as u16 + 2).clamp(6, 14),
    };
    // a short terminal (80x24) has no room for it in the side column: it joins the
    // trajectories' row, as tall as they are, and the side column keeps the parameters and
    // the minima with a few decisions
    let compact = !with_spectrum
        && !basin_open
        && board_width.is_none()
        && side.height < PARAMS.len() as u16 + 2 + 6 + cart_height;
    let (params, info, drawing, trajectory) = if compact {
        let params_height = side
            .height
            .saturating_sub(7)
            .clamp(7, PARAMS.len() as u16 + 2);
        let [params, info] = side.layout(&Layout::vertical([
            Constraint::Length(params_height.min(side.height)),
            Constraint::Min(0),
        ]));
        let [trajectory, drawing] = bottom.layout(&Layout::horizontal([
            Constraint::Min(40),
            Constraint::Length(side_width),
        ]));
        (params, info, drawing, trajectory)
    } else {
        // on a short terminal the parameters keep five rows (they scroll), the details
        // four, and the cart-pole gives way first
        let params_height = (PARAMS.len() as u16 + 2)
            .min(side.height.saturating_sub(4 + cart_height))
            .max(7)
            .min(side.height);
        let cart_height = cart_height.min(side.height.saturating_sub(params_height + 4));
        let [params, info, drawing] = side.layout(&Layout::vertical([
            Constraint::Length(params_height),
            Constraint::Min(4),
            Constraint::Length(cart_height),
        ]));
        let spectrum_width = if with_spectrum { side_width } else { 0 };
        let [trajectory, _] = bottom.layout(&Layout::horizontal([
            Constraint::Min(40),
            Constraint::Length(spectrum_width),
        ]));
        match board_width {
            Some(width) => {
                let width = (width + 4).max(trajectory.width / 2);
                let [trajectory, drawing] = trajectory.layout(&Layout::horizontal([
                    Constraint::Min(20),
                    Constraint::Length(width),
                ]));
                (params, info, drawing, trajectory)
            }
            None => (params, info, drawing, trajectory),
        }
    };
    let spectrum = bottom.layout::<2>(&Layout::horizontal([
        Constraint::Min(40),
        Constraint::Length(side_width),
    ]))[1];
    Some(Areas {
        main,
        params,
        info,
        drawing,
        trajectory,
        spectrum: with_spectrum.then_some(spectrum),
        status,
    })
}

/// Draws the whole screen.
pub fn render(app: &App, frame: &mut Frame) {
    let area = frame.area();
    let palette = Palette::new(app.theme(), app.options().colors);
    frame.render_widget(Block::new().style(palette.base()), area);
    let Some(areas) = areas(app, area) else {
        too_small(frame, area, &palette);
        return;
    };
    match app.screen() {
        Screen::Chart => score::draw(app, frame, areas.main, &palette),
        Screen::SelfSim => selfsim::draw(app, frame, areas.main, &palette),
        Screen::Figure { name, .. } => sheet::draw(app, frame, areas.main, &palette, name),
        Screen::Basin { .. } => basin::draw(app, frame, areas.main, &palette),
    }
    parameters::draw(app, frame, areas.params, &palette);
    details::draw(app, frame, areas.info, &palette);
    cartpole::draw(app, frame, areas.drawing, &palette);
    if !matches!(app.screen(), Screen::Basin { .. }) {
        let panels = figure::trajectory_panels(app.params().system, app.episode(), false);
        let count = panels.len().max(1) as u32;
        let cells =
            areas.trajectory.layout_vec(&Layout::horizontal(vec![
                Constraint::Ratio(1, count);
                panels.len()
            ]));
        for (panel, cell) in panels.iter().zip(cells.iter()) {
            trajectory::draw(app, frame, *cell, &palette, panel);
        }
    }
    if let Some(spectrum) = areas.spectrum {
        spectrum::draw(app, frame, spectrum, &palette);
    }
    status::draw(app, frame, areas.status, &palette);
    if app.help_shown() {
        help::draw(frame, area, &palette);
    }
}

/// What the mouse points at on the screen, as drawn.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Spot {
    /// The Score-life chart's plot, in the column where the chart draws this l.
    Chart { l: f64 },
    /// A row of the parameters panel: its parameter's index in [`PARAMS`].
    Param(usize),
}

/// What is under the cell (`column`, `row`) of a terminal of `area`, with the same layout
/// as [`render`] draws: the chart's plot while the live chart is shown, or a parameter row
/// on any screen. Nothing while the help is shown over it all or the terminal is too small.
pub fn spot(app: &App, area: Rect, column: u16, row: u16) -> Option<Spot> {
    if app.help_shown() {
        return None;
    }
    let areas = areas(app, area)?;
    let at = Position::new(column, row);
    if areas.params.contains(at) {
        return parameters::row_at(app, areas.params, at).map(Spot::Param);
    }
    if app.screen() == Screen::Chart && areas.main.contains(at) {
        return score::l_at(app, areas.main, at).map(|l| Spot::Chart { l });
    }
    None
}

fn too_small(frame: &mut Frame, area: Rect, palette: &Palette) {
    let text = vec![
        Line::styled("Terminal too small", palette.error()),
        Line::raw(format!(
            "{}×{} here; scorelife-tui needs at least {MIN_WIDTH}×{MIN_HEIGHT}.",
            area.width, area.height
        )),
        Line::styled("Enlarge the window, or press q to quit.", palette.muted()),
    ];
    // the rows the lines take once wrapped, so the last ("press q") is never cut
    let width = usize::from(area.width.max(1));
    let rows: usize = text
        .iter()
        .map(|line| wrapped_rows(&line.to_string(), width))
        .sum();
    let height = (rows as u16).min(area.height);
    let [_, middle, _] = area.layout(&Layout::vertical([
        Constraint::Fill(1),
        Constraint::Length(height),
        Constraint::Fill(1),
    ]));
    frame.render_widget(
        Paragraph::new(text)
            .alignment(Alignment::Center)
            .wrap(Wrap { trim: true }),
        middle,
    );
}

/// The rows `text` takes wrapped at word boundaries to `width` cells (a longer word takes
/// rows of its own), as the too-small message's paragraph wraps it.
fn wrapped_rows(text: &str, width: usize) -> usize {
    let (mut rows, mut used) = (0, 0);
    for word in text.split_whitespace() {
        let w = word.chars().count();
        if used > 0 && used + 1 + w <= width {
            used += 1 + w;
        } else {
            // a new row (more for a word longer than one)
            rows += w.div_ceil(width).max(1);
            used = w.min(width);
        }
    }
    rows.max(1)
}

/// The spinner's frame (the first one always in deterministic mode).
fn spinner(app: &App) -> &'static str {
    if app.options().deterministic {
        SPINNER[0]
    } else {
        SPINNER[(app.ticks() % SPINNER.len() as u64) as usize]
    }
}

/// A number as the screen writes it: at most `sig` significant digits, exponents only for
/// magnitudes far from everyday ones.
pub fn num(v: f64, sig: usize) -> String {
    format::number(v, sig, SCREEN)
}
