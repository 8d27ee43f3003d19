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
//! |                   |                  | (f, >= 100 cols)|
//! +-------------------+------------------+-----------------+
//! | status: step, reward, last decision, timings           |
//! | status: work in flight, last message     ? help  q quit|
//! +--------------------------------------------------------+
//!            help (?) drawn over the middle of it all
//! ```
//!
//! Below 80x24 a message replaces it all. `palette` turns the theme into styles, `axes`
//! places and labels ticks, `plot` draws series on those axes.

pub mod axes;
mod basin;
mod cartpole;
mod details;
mod help;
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
use crate::present::figure;
use crate::present::format::{self, SCREEN};
use palette::Palette;
use ratatui::Frame;
use ratatui::layout::{Alignment, Constraint, Layout, Rect};
use ratatui::text::Line;
use ratatui::widgets::{Block, Paragraph, Wrap};

/// Below this the layout cannot show its panels; a message says so instead.
pub const MIN_WIDTH: u16 = 80;
pub const MIN_HEIGHT: u16 = 24;
/// The spectrum panel (`f`) is drawn on terminals at least this wide.
pub const SPECTRUM_MIN_WIDTH: u16 = 100;

const SPINNER: [&str; 10] = ["⠋", "⠙", "⠹", "⠸", "⠼", "⠴", "⠦", "⠧", "⠇", "⠏"];

/// Draws the whole screen.
pub fn render(app: &App, frame: &mut Frame) {
    let area = frame.area();
    let palette = Palette::new(app.theme(), app.options().colors);
    frame.render_widget(Block::new().style(palette.base()), area);
    if area.width < MIN_WIDTH || area.height < MIN_HEIGHT {
        too_small(frame, area, &palette);
        return;
    }
    let trajectory_height = (area.height / 4).clamp(8, 14);
    let [top, bottom, status] = area.layout(&Layout::vertical([
        Constraint::Min(12),
        Constraint::Length(trajectory_height),
        Constraint::Length(2),
    ]));
    let side_width = (area.width * 3 / 10).clamp(34, 52);
    let [score, side] = top.layout(&Layout::horizontal([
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
    let (score, side) = match (basin_open, with_spectrum) {
        (false, _) => (score, side),
        (true, true) => (taller(score), side),
        (true, false) => (taller(score), taller(side)),
    };
    // the cart-pole gets about the height that keeps metres square for a 1.6 m tall view
    let cart_height = ((f64::from(side_width) * 1.6 / 10.8).round() as u16 + 2).clamp(6, 14);
    // on a short terminal the parameters keep five rows (they scroll), the details four,
    // and the cart-pole gives way first
    let params_height = (PARAMS.len() as u16 + 2)
        .min(side.height.saturating_sub(4 + cart_height))
        .max(7)
        .min(side.height);
    let cart_height = cart_height.min(side.height.saturating_sub(params_height + 4));
    let [params, info, cart] = side.layout(&Layout::vertical([
        Constraint::Length(params_height),
        Constraint::Min(4),
        Constraint::Length(cart_height),
    ]));
    let spectrum_width = if with_spectrum { side_width } else { 0 };
    let [trajectories, spectrum_area] = bottom.layout(&Layout::horizontal([
        Constraint::Min(40),
        Constraint::Length(spectrum_width),
    ]));
    let [x_panel, theta_panel] = trajectories.layout(&Layout::horizontal([
        Constraint::Ratio(1, 2),
        Constraint::Ratio(1, 2),
    ]));

    match app.screen() {
        Screen::Chart => score::draw(app, frame, score, &palette),
        Screen::SelfSim => selfsim::draw(app, frame, score, &palette),
        Screen::Figure { name, .. } => sheet::draw(app, frame, score, &palette, name),
        Screen::Basin { .. } => basin::draw(app, frame, score, &palette),
    }
    parameters::draw(app, frame, params, &palette);
    details::draw(app, frame, info, &palette);
    cartpole::draw(app, frame, cart, &palette);
    if !basin_open {
        let [x, theta] = figure::trajectory_panels(app.episode(), false);
        trajectory::draw(app, frame, x_panel, &palette, &x);
        trajectory::draw(app, frame, theta_panel, &palette, &theta);
    }
    if with_spectrum {
        spectrum::draw(app, frame, spectrum_area, &palette);
    }
    status::draw(app, frame, status, &palette);
    if app.help_shown() {
        help::draw(frame, area, &palette);
    }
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
    let height = (text.len() as u16).min(area.height);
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
