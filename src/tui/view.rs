//! `render(app, frame)`: a pure function of the app's state. Every chart is drawn from the
//! medium-independent panels of `figure`, so the screen and the SVG export agree.

use super::app::{App, ChartMarker, PARAMS, actions, controller_name};
use super::keymap::{KEYMAP, keys_label};
use super::worker::Kind as Work;
use crate::engine::control::Diagnostics;
use crate::engine::systems::cartpole::{MAX_EPISODE_STEPS, X_LIMIT};
use crate::present::figure::{self, Kind, Panel, Role, Series};
use crate::present::theme::{Ansi, Color as ThemeColor, Theme};
use ratatui::Frame;
use ratatui::layout::{Alignment, Constraint, Layout, Rect};
use ratatui::style::{Color, Modifier, Style};
use ratatui::symbols::Marker;
use ratatui::text::{Line, Span};
use ratatui::widgets::canvas::{Canvas, Line as CanvasLine};
use ratatui::widgets::{
    Axis, Block, BorderType, Chart, Clear, Dataset, GraphType, Paragraph, Wrap,
};

/// Below this the layout cannot show its panels; a message says so instead.
pub const MIN_WIDTH: u16 = 80;
pub const MIN_HEIGHT: u16 = 24;
/// The spectrum panel (`f`) is drawn on terminals at least this wide.
pub const SPECTRUM_MIN_WIDTH: u16 = 100;

const SPINNER: [&str; 10] = ["⠋", "⠙", "⠹", "⠸", "⠼", "⠴", "⠦", "⠧", "⠇", "⠏"];

/// The theme's colours as ratatui styles (or no colour at all under `NO_COLOR`).
pub struct Palette<'a> {
    theme: &'a Theme,
    no_color: bool,
}

pub fn color(c: ThemeColor) -> Color {
    match c {
        ThemeColor::Rgb(r, g, b) => Color::Rgb(r, g, b),
        ThemeColor::Ansi(a) => match a {
            Ansi::Black => Color::Black,
            Ansi::Red => Color::Red,
            Ansi::Green => Color::Green,
            Ansi::Yellow => Color::Yellow,
            Ansi::Blue => Color::Blue,
            Ansi::Magenta => Color::Magenta,
            Ansi::Cyan => Color::Cyan,
            Ansi::Gray => Color::Gray,
            Ansi::DarkGray => Color::DarkGray,
            Ansi::LightRed => Color::LightRed,
            Ansi::LightGreen => Color::LightGreen,
            Ansi::LightYellow => Color::LightYellow,
            Ansi::LightBlue => Color::LightBlue,
            Ansi::LightMagenta => Color::LightMagenta,
            Ansi::LightCyan => Color::LightCyan,
            Ansi::White => Color::White,
        },
    }
}

impl<'a> Palette<'a> {
    pub fn new(theme: &'a Theme, no_color: bool) -> Self {
        Self { theme, no_color }
    }

    fn fg(&self, c: ThemeColor) -> Style {
        if self.no_color {
            Style::new()
        } else {
            Style::new().fg(color(c))
        }
    }

    /// A canvas colour (Reset under NO_COLOR).
    fn paint(&self, c: ThemeColor) -> Color {
        if self.no_color {
            Color::Reset
        } else {
            color(c)
        }
    }

    fn base(&self) -> Style {
        if self.no_color {
            Style::new()
        } else {
            Style::new()
                .fg(color(self.theme.foreground))
                .bg(color(self.theme.background))
        }
    }

    fn muted(&self) -> Style {
        self.fg(self.theme.muted)
    }

    fn highlight(&self) -> Style {
        self.fg(self.theme.highlight).add_modifier(Modifier::BOLD)
    }

    fn error(&self) -> Style {
        self.fg(self.theme.error).add_modifier(Modifier::BOLD)
    }

    fn role(&self, role: Role) -> Style {
        self.fg(self.theme.role(role))
    }

    fn block(&self, title: Line<'static>) -> Block<'static> {
        Block::bordered()
            .border_type(BorderType::Rounded)
            .border_style(self.muted())
            .title(title)
    }
}

/// Draws the whole screen.
pub fn render(app: &App, frame: &mut Frame) {
    let area = frame.area();
    let palette = Palette::new(app.theme(), app.options.no_color);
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
    // the cart-pole gets about the height that keeps metres square for a 1.6 m tall view
    let cart_height = ((f64::from(side_width) * 1.6 / 10.8).round() as u16 + 2).clamp(6, 14);
    let [params, info, cart] = side.layout(&Layout::vertical([
        Constraint::Length(PARAMS.len() as u16 + 2),
        Constraint::Min(4),
        Constraint::Length(cart_height),
    ]));
    // the spectrum sits under the side column, as wide as it, when there is room
    let with_spectrum = app.show_spectrum && area.width >= SPECTRUM_MIN_WIDTH;
    let spectrum_width = if with_spectrum { side_width } else { 0 };
    let [trajectories, spectrum_area] = bottom.layout(&Layout::horizontal([
        Constraint::Min(40),
        Constraint::Length(spectrum_width),
    ]));
    let [x_panel, theta_panel] = trajectories.layout(&Layout::horizontal([
        Constraint::Ratio(1, 2),
        Constraint::Ratio(1, 2),
    ]));

    if app.figure.is_some() {
        figure_view(app, frame, score, &palette);
    } else if app.selfsim_view {
        selfsim_view(app, frame, score, &palette);
    } else {
        score_chart(app, frame, score, &palette);
    }
    parameters(app, frame, params, &palette);
    details(app, frame, info, &palette);
    cartpole(app, frame, cart, &palette);
    let [x, theta] = figure::trajectory_panels(&app.episode, false);
    trajectory(app, frame, x_panel, &palette, &x);
    trajectory(app, frame, theta_panel, &palette, &theta);
    if with_spectrum {
        spectrum(app, frame, spectrum_area, &palette);
    }
    status_line(app, frame, status, &palette);
    if app.help {
        help(frame, area, &palette);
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

// ---- numbers and axes ----------------------------------------------------------------

/// A number in at most `sig` significant digits, without a trailing exponent for
/// everyday magnitudes.
pub fn num(v: f64, sig: usize) -> String {
    if !v.is_finite() {
        return v.to_string();
    }
    if v == 0.0 {
        return "0".into();
    }
    let magnitude = v.abs().log10().floor() as i32;
    if !(-4..=6).contains(&magnitude) {
        return format!("{v:.*e}", sig.saturating_sub(1));
    }
    let decimals = (sig as i32 - 1 - magnitude).max(0) as usize;
    let text = format!("{v:.decimals$}");
    if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        text
    }
}

fn nice_step(raw: f64) -> f64 {
    let exp = raw.log10().floor();
    let base = 10f64.powf(exp);
    let f = raw / base;
    let nice = if f <= 1.0 {
        1.0
    } else if f <= 2.0 {
        2.0
    } else if f <= 2.5 {
        2.5
    } else if f <= 5.0 {
        5.0
    } else {
        10.0
    };
    nice * base
}

/// Round values inside `bounds` at a nice step, at most `max_ticks` of them, labelled
/// with as many decimals as the step needs. Each is drawn at its exact position.
pub fn ticks(bounds: [f64; 2], max_ticks: usize) -> Vec<(f64, String)> {
    let [lo, hi] = bounds;
    let max_ticks = max_ticks.max(2);
    if hi <= lo || !lo.is_finite() || !hi.is_finite() {
        return vec![(lo, num(lo, 4))];
    }
    let mut step = nice_step((hi - lo) / (max_ticks - 1) as f64);
    loop {
        let first = (lo / step - 1e-9).ceil() as i64;
        let last = (hi / step + 1e-9).floor() as i64;
        if last - first < max_ticks as i64 {
            let magnitude = step.log10().floor();
            let mantissa = step / 10f64.powf(magnitude);
            let decimals = (-magnitude).max(0.0) as usize
                + usize::from((mantissa - 2.5).abs() < 1e-9 && magnitude <= 0.0);
            let decimals = decimals.min(16);
            return (first..=last)
                .map(|k| {
                    let v = k as f64 * step;
                    (v, format!("{:.decimals$}", if k == 0 { 0.0 } else { v }))
                })
                .collect();
        }
        step = nice_step(step * 1.01);
    }
}

/// Ticks at multiples of a power of two inside `bounds` (life values are dyadic: 1/4, 3/8),
/// labelled exactly.
pub fn dyadic_ticks(bounds: [f64; 2], max_ticks: usize) -> Vec<(f64, String)> {
    let [lo, hi] = bounds;
    if hi <= lo || !lo.is_finite() || !hi.is_finite() {
        return vec![(lo, num(lo, 4))];
    }
    let mut k = ((max_ticks.max(2) - 1) as f64 / (hi - lo)).log2().floor() as i32;
    loop {
        let step = (-f64::from(k)).exp2();
        let first = (lo / step - 1e-9).ceil() as i64;
        let last = (hi / step + 1e-9).floor() as i64;
        if last - first < max_ticks.max(2) as i64 {
            let decimals = k.max(0) as usize;
            return (first..=last)
                .map(|i| {
                    let v = i as f64 * step;
                    let text = format!("{v:.decimals$}");
                    // 0.50 reads better as 0.5; exact digits kept otherwise
                    let text = if text.contains('.') {
                        text.trim_end_matches('0').trim_end_matches('.').to_string()
                    } else {
                        text
                    };
                    (v, text)
                })
                .collect();
        }
        k -= 1;
    }
}

/// Bounds with room to read: a (nearly) flat range, e.g. S = 0 everywhere at a terminated
/// state, gets a unit either side instead of ticks in the tenth decimal.
fn readable(bounds: [f64; 2]) -> [f64; 2] {
    let [lo, hi] = bounds;
    let mid = (lo + hi) / 2.0;
    if hi - lo < 1e-9 * mid.abs().max(1.0) {
        [mid - 1.0, mid + 1.0]
    } else {
        bounds
    }
}

/// How a plot's axis is drawn: its bounds and its labelled ticks.
struct AxisSpec {
    bounds: [f64; 2],
    ticks: Vec<(f64, String)>,
}

/// A chart with axes of our own: ticks sit at the exact cell of their value (ratatui's
/// Chart spreads labels evenly, which misplaces them), labels never overlap.
fn plot(
    frame: &mut Frame,
    area: Rect,
    datasets: Vec<Dataset>,
    x: &AxisSpec,
    y_axis: &AxisSpec,
    palette: &Palette,
) {
    let label_width = y_axis
        .ticks
        .iter()
        .map(|(_, l)| l.chars().count() as u16)
        .max()
        .unwrap_or(0)
        .min(area.width / 3);
    if area.width <= label_width + 2 || area.height < 3 {
        return;
    }
    let graph = Rect::new(
        area.x + label_width + 1,
        area.y,
        area.width - label_width - 1,
        area.height - 2,
    );
    let chart = Chart::new(datasets)
        .style(palette.base())
        .legend_position(None)
        .x_axis(Axis::default().bounds(x.bounds))
        .y_axis(Axis::default().bounds(y_axis.bounds));
    frame.render_widget(chart, graph);

    let style = palette.muted();
    let buf = frame.buffer_mut();
    let axis_x = graph.x - 1;
    let axis_y = graph.bottom();
    for row in graph.top()..graph.bottom() {
        buf.set_string(axis_x, row, "│", style);
    }
    buf.set_string(axis_x, axis_y, "└", style);
    for col in graph.left()..graph.right() {
        buf.set_string(col, axis_y, "─", style);
    }
    // the cell of a value: the braille dot it maps to, as the chart's canvas computes it
    let cell = |v: f64, [lo, hi]: [f64; 2], cells: u16| -> u16 {
        let dots = f64::from(cells) * 2.0 - 1.0;
        let f = ((v - lo) / (hi - lo)).clamp(0.0, 1.0);
        ((f * dots).round() as u16 / 2).min(cells - 1)
    };
    for (v, label) in &y_axis.ticks {
        let row_cells = graph.height;
        let dots = f64::from(row_cells) * 4.0 - 1.0;
        let f = ((y_axis.bounds[1] - v) / (y_axis.bounds[1] - y_axis.bounds[0])).clamp(0.0, 1.0);
        let row = graph.top() + ((f * dots).round() as u16 / 4).min(row_cells - 1);
        buf.set_string(axis_x, row, "┤", style);
        let w = label.chars().count() as u16;
        let text: String = label.chars().take(label_width as usize).collect();
        buf.set_string(area.x + label_width.saturating_sub(w), row, text, style);
    }
    let label_row = axis_y + 1;
    let mut free_from = area.x;
    for (v, label) in &x.ticks {
        let col = graph.x + cell(*v, x.bounds, graph.width);
        buf.set_string(col, axis_y, "┴", style);
        let w = label.chars().count() as u16;
        let start = col
            .saturating_sub(w / 2)
            .max(area.x)
            .min(area.right().saturating_sub(w));
        if start >= free_from {
            buf.set_string(start, label_row, label, style);
            free_from = start + w + 1;
        }
    }
}

fn marker(app: &App) -> Marker {
    match app.marker {
        ChartMarker::Braille => Marker::Braille,
        ChartMarker::Dot => Marker::Dot,
        ChartMarker::HalfBlock => Marker::HalfBlock,
    }
}

/// The symbol of a series in its legend and, for emphasised points, on the chart.
fn symbol(series: &Series) -> char {
    match (series.role, series.kind) {
        (Role::ExactMin, _) => '◆',
        (Role::PolyMin, _) => '◇',
        (_, Kind::Scatter) => '•',
        (Role::Cursor, _) => '│',
        _ => '━',
    }
}

/// The legend as one line of coloured samples, drawn above the plot so it never covers it.
fn legend(series: &[Series], palette: &Palette) -> Line<'static> {
    let mut spans = Vec::new();
    for s in series.iter().filter(|s| !s.name.is_empty()) {
        if !spans.is_empty() {
            spans.push(Span::raw("  "));
        }
        spans.push(Span::styled(
            format!("{} ", symbol(s)),
            palette.role(s.role),
        ));
        spans.push(Span::styled(s.name.clone(), palette.muted()));
    }
    Line::from(spans)
}

/// Datasets for a panel's series (the data is owned by `points`).
/// Draws series on axes: each line reduced to what the area's columns can show, then plotted.
fn plot_series(
    frame: &mut Frame,
    area: Rect,
    series: &[Series],
    x: &AxisSpec,
    y: &AxisSpec,
    app: &App,
    palette: &Palette,
) {
    let data = points(series, x.bounds, area.width);
    plot(
        frame,
        area,
        datasets(series, &data, app, palette),
        x,
        y,
        palette,
    );
}

fn datasets<'a>(
    series: &'a [Series],
    points: &'a [Vec<(f64, f64)>],
    app: &App,
    palette: &Palette,
) -> Vec<Dataset<'a>> {
    series
        .iter()
        .zip(points)
        .map(|(s, data)| {
            let (graph, m) = match s.kind {
                Kind::Line => (GraphType::Line, marker(app)),
                Kind::Scatter => (GraphType::Scatter, marker(app)),
                Kind::Marker => (GraphType::Scatter, Marker::Custom(symbol(s))),
            };
            // without colour the fit is told from the expansion by its marker
            let m = if palette.no_color && s.role == Role::Poly && m == Marker::Braille {
                Marker::Dot
            } else {
                m
            };
            Dataset::default()
                .data(data)
                .graph_type(graph)
                .marker(m)
                .style(palette.role(s.role))
        })
        .collect()
}

/// The points to hand the chart: lines with far more points than the plot has dots keep
/// their envelope (figure::envelope), so a frame costs the same at any order.
fn points(series: &[Series], x_bounds: [f64; 2], columns: u16) -> Vec<Vec<(f64, f64)>> {
    let dots = usize::from(columns.max(1)) * 2;
    series
        .iter()
        .map(|s| {
            let reduced;
            let points = if s.kind == Kind::Line {
                reduced = figure::envelope(&s.points, x_bounds, dots);
                &reduced
            } else {
                &s.points
            };
            points.iter().map(|p| (p[0], p[1])).collect()
        })
        .collect()
}

// ---- panels --------------------------------------------------------------------------

fn score_chart(app: &App, frame: &mut Frame, area: Rect, palette: &Palette) {
    let (Some(curve), Some((_, params))) = (&app.display, &app.curve) else {
        let block = palette.block(Line::styled(" Score-life S(l, x) ", palette.highlight()));
        let inner = block.inner(area);
        frame.render_widget(block, area);
        frame.render_widget(
            Paragraph::new(format!("{} computing the first curve…", spinner(app)))
                .style(palette.muted())
                .alignment(Alignment::Center),
            inner.centered_vertically(Constraint::Length(1)),
        );
        return;
    };
    let fine = app.fine.as_ref().map(|f| f.display.as_slice());
    let mut panel = figure::score_panel(params, curve, app.window, fine);
    panel.y.bounds = readable(panel.y.bounds);
    let mut title = vec![Span::styled(
        format!(" Score-life {} ", panel.title.replace("  ", " ")),
        palette.highlight(),
    )];
    if app.zoom > 0 {
        title.push(Span::styled(
            format!("· zoom ×{} · level {} ", 1u64 << app.zoom, app.fine_order()),
            palette.fg(app.theme().cursor),
        ));
    }
    if app.busy_with(Work::Curve) || app.busy_with(Work::Fine) {
        title.push(Span::styled(
            format!("{} updating ", spinner(app)),
            palette.muted(),
        ));
    }
    let block = palette.block(Line::from(title));
    let inner = block.inner(area);
    frame.render_widget(block, area);
    let [legend_area, chart_area, readout_area] = inner.layout(&Layout::vertical([
        Constraint::Length(1),
        Constraint::Min(3),
        Constraint::Length(1),
    ]));

    frame.render_widget(Paragraph::new(legend(&panel.series, palette)), legend_area);

    // the cursor goes first so every curve is drawn over it
    panel
        .series
        .insert(0, figure::cursor_series(&panel, app.cursor));
    let x = AxisSpec {
        bounds: panel.x.bounds,
        ticks: dyadic_ticks(panel.x.bounds, (chart_area.width as usize / 12).clamp(2, 9)),
    };
    let y = AxisSpec {
        bounds: panel.y.bounds,
        ticks: ticks(panel.y.bounds, (chart_area.height as usize / 3).clamp(2, 8)),
    };
    plot_series(frame, chart_area, &panel.series, &x, &y, app, palette);

    // the cursor readout: l, its first digits as actions, S(l)
    let mut readout = vec![
        Span::styled("│ ", palette.role(Role::Cursor)),
        Span::styled("l ", palette.muted()),
        Span::styled(cursor_text(app), palette.fg(app.theme().cursor)),
    ];
    if let Some((value, order)) = app.cursor_value() {
        readout.push(Span::styled(
            format!("  S{}(l) ", subscript(order)),
            palette.muted(),
        ));
        readout.push(Span::raw(num(value, 6)));
    }
    readout.push(Span::styled("  actions ", palette.muted()));
    readout.push(Span::raw(format!("{}…", actions(&app.cursor_digits()))));
    frame.render_widget(Paragraph::new(Line::from(readout)), readout_area);
}

/// A panel of `figure` in a bordered box: its legend, the plot, and a readout line.
fn panel_box(
    app: &App,
    frame: &mut Frame,
    area: Rect,
    panel: &Panel,
    title: Line<'static>,
    readout: Option<Line<'static>>,
    palette: &Palette,
) {
    let block = palette.block(title);
    let inner = block.inner(area);
    frame.render_widget(block, area);
    let legend_rows = u16::from(inner.height >= 7);
    let readout_rows = u16::from(readout.is_some() && inner.height >= 6);
    let [legend_area, chart_area, readout_area] = inner.layout(&Layout::vertical([
        Constraint::Length(legend_rows),
        Constraint::Min(3),
        Constraint::Length(readout_rows),
    ]));
    if legend_rows > 0 {
        frame.render_widget(Paragraph::new(legend(&panel.series, palette)), legend_area);
    }
    let x_bounds = if panel.x.bounds[1] > panel.x.bounds[0] {
        panel.x.bounds
    } else {
        [panel.x.bounds[0], panel.x.bounds[0] + 1.0]
    };
    let x_count = (chart_area.width as usize / 12).clamp(2, 9);
    let x = AxisSpec {
        bounds: x_bounds,
        ticks: match panel.x.label.as_str() {
            "l" => dyadic_ticks(x_bounds, x_count),
            "level j" => integer_ticks(x_bounds, x_count),
            _ => ticks(x_bounds, x_count),
        },
    };
    let y_bounds = readable(panel.y.bounds);
    let y = AxisSpec {
        bounds: y_bounds,
        ticks: ticks(y_bounds, (chart_area.height as usize / 3).clamp(2, 8)),
    };
    plot_series(frame, chart_area, &panel.series, &x, &y, app, palette);
    if let Some(readout) = readout.filter(|_| readout_rows > 0) {
        frame.render_widget(Paragraph::new(readout), readout_area);
    }
}

/// A one-line message in the middle of a titled box (waiting, or why nothing is drawn).
fn message_box(
    frame: &mut Frame,
    area: Rect,
    title: Line<'static>,
    text: Vec<Line<'static>>,
    palette: &Palette,
) {
    let block = palette.block(title);
    let inner = block.inner(area);
    frame.render_widget(block, area);
    let height = (text.len() as u16 + 2).min(inner.height);
    frame.render_widget(
        Paragraph::new(text)
            .alignment(Alignment::Center)
            .wrap(Wrap { trim: true }),
        inner
            .inner(ratatui::layout::Margin::new(2, 0))
            .centered_vertically(Constraint::Length(height)),
    );
}

/// Theorem 2 live (`s`): S(., x_N) computed directly (line) and the window
/// [phi_N, phi_N + 2^-N] of S(., x_0) rescaled (dots), with N, phi_N, psi_N and how much
/// the two differ.
fn selfsim_view(app: &App, frame: &mut Frame, area: Rect, palette: &Palette) {
    let n = app.episode.steps();
    let updating = app.busy_with(Work::SelfSim);
    let mut title = vec![Span::styled(
        " Theorem 2 · self-similarity ",
        palette.highlight(),
    )];
    let shown = app.selfsim.as_ref();
    if let Some(view) = shown {
        title.push(Span::styled(
            format!(
                "· N = {} · H − N = {} · order {} ",
                view.steps,
                view.horizon.saturating_sub(view.steps),
                app.params.order
            ),
            palette.muted(),
        ));
    }
    if updating {
        title.push(Span::styled(
            format!("{} updating to N = {n} ", spinner(app)),
            palette.muted(),
        ));
    }
    let title = Line::from(title);
    let muted = palette.muted();
    let Some(view) = shown else {
        let text = vec![Line::styled(
            format!("{} computing Theorem 2 at step N = {n}…", spinner(app)),
            muted,
        )];
        message_box(frame, area, title, text, palette);
        return;
    };
    let Some(sim) = &view.result else {
        let text = if view.steps == 0 {
            vec![
                Line::styled("N = 0: no step taken yet", palette.highlight()),
                Line::raw("Theorem 2 finds S(·, x_N) inside S(·, x_0) after N ≥ 1 steps."),
                Line::styled("space steps once, r runs · s closes this view", muted),
            ]
        } else {
            vec![
                Line::styled(
                    format!("N = {} ≥ H = {}: no horizon left", view.steps, view.horizon),
                    palette.highlight(),
                ),
                Line::raw(
                    "Theorem 2 needs N below the horizon (S(·, x_N) looks H − N steps ahead).",
                ),
                Line::styled("H raises the horizon, R resets · s closes this view", muted),
            ]
        };
        message_box(frame, area, title, text, palette);
        return;
    };
    let mut panel = sim.panel();
    // the line and the dots lie on each other when Theorem 2 holds
    let scale = sim.direct.iter().map(|p| p[1].abs()).fold(1.0f64, f64::max);
    let coincide = sim.max_difference <= 1e-9 * scale;
    panel.y.bounds = readable(panel.y.bounds);
    let readout = Line::from(vec![
        Span::styled("N ", muted),
        Span::raw(sim.steps.to_string()),
        Span::styled("  φ_N ", muted),
        Span::raw(num(sim.phi, 8)),
        Span::styled("  ψ_N ", muted),
        Span::raw(num(sim.psi, 6)),
        Span::styled("  max |Δ| ", muted),
        Span::styled(
            format!("{:.1e}", sim.max_difference),
            if coincide {
                palette.fg(app.theme().exact_min)
            } else {
                palette.error()
            },
        ),
        Span::styled(
            if coincide {
                "  they coincide (to rounding)"
            } else {
                "  they differ!"
            },
            muted,
        ),
    ]);
    panel_box(app, frame, area, &panel, title, Some(readout), palette);
}

/// A paper figure (`F`) in place of the chart: its sheet's panels in a grid.
fn figure_view(app: &App, frame: &mut Frame, area: Rect, palette: &Palette) {
    let Some(name) = app.figure else {
        return;
    };
    let index = crate::analysis::FIGURES
        .iter()
        .position(|(_, f)| *f == name)
        .map_or(0, |i| i + 1);
    let mut title = vec![Span::styled(
        format!(
            " figure {} ({index}/{}) · ",
            name.name(),
            crate::analysis::FIGURES.len()
        ),
        palette.highlight(),
    )];
    let footer = Line::styled(
        " paper parameters · F next · Esc back · e exports ",
        palette.muted(),
    )
    .right_aligned();
    let Some(sheet) = app.shown_sheet() else {
        let text = match &app.sheet {
            Some((built, Err(e))) if *built == name => vec![
                Line::styled(
                    format!("figure {} could not be built", name.name()),
                    palette.error(),
                ),
                Line::raw(e.clone()),
            ],
            _ => vec![Line::styled(
                format!(
                    "{} building figure {} with the paper's parameters…",
                    spinner(app),
                    name.name()
                ),
                palette.muted(),
            )],
        };
        let block = palette.block(Line::from(title)).title_bottom(footer);
        let inner = block.inner(area);
        frame.render_widget(block, area);
        frame.render_widget(
            Paragraph::new(text)
                .alignment(Alignment::Center)
                .wrap(Wrap { trim: true }),
            inner.centered_vertically(Constraint::Length(3)),
        );
        return;
    };
    title.push(Span::styled(format!("{} ", sheet.title), palette.muted()));
    let block = palette.block(Line::from(title)).title_bottom(footer);
    let inner = block.inner(area);
    frame.render_widget(block, area);
    let count = sheet.panels.len().max(1);
    let columns = sheet.columns.clamp(1, count);
    let rows = count.div_ceil(columns);
    let row_areas = inner.layout_vec(&Layout::vertical(vec![
        Constraint::Ratio(1, rows as u32);
        rows
    ]));
    for (r, row_area) in row_areas.iter().enumerate() {
        let cells = row_area.layout_vec(&Layout::horizontal(vec![
            Constraint::Ratio(
                1,
                columns as u32
            );
            columns
        ]));
        for (c, cell) in cells.iter().enumerate() {
            let Some(panel) = sheet.panels.get(r * columns + c) else {
                continue;
            };
            let title = Line::styled(format!(" {} ", panel.title), palette.highlight());
            panel_box(app, frame, *cell, panel, title, None, palette);
        }
    }
}

/// The cursor's l with as many decimals as its grid (1/64 of the window) needs to be read.
fn cursor_text(app: &App) -> String {
    let digits = ((f64::from(app.zoom) + 6.0) * std::f64::consts::LOG10_2).ceil() as usize;
    format!("{:.*}", digits.clamp(3, 16), app.cursor)
}

/// The minima, and the decisions of the episode so far (latest first).
fn details(app: &App, frame: &mut Frame, area: Rect, palette: &Palette) {
    let block = palette.block(Line::styled(" minima · decisions ", palette.highlight()));
    let inner = block.inner(area);
    frame.render_widget(block, area);
    let muted = palette.muted();
    let mut lines = Vec::new();
    if let Some((curve, _)) = &app.curve {
        lines.push(Line::from(vec![
            Span::styled("◆ ", palette.role(Role::ExactMin)),
            Span::styled("exact  l* ", muted),
            Span::raw(num(curve.exact_min.l, 6)),
            Span::styled("  J* ", muted),
            Span::raw(num(curve.exact_min.value, 6)),
        ]));
        lines.push(Line::from(vec![
            Span::styled("◇ ", palette.role(Role::PolyMin)),
            Span::styled("poly   l  ", muted),
            Span::raw(num(curve.poly.min.l, 6)),
            Span::styled("  S  ", muted),
            Span::raw(num(curve.poly.min.value, 6)),
        ]));
    }
    let room = (inner.height as usize).saturating_sub(lines.len());
    let steps = app.episode.trajectory.iter().zip(&app.episode.decisions);
    for (t, d) in steps.rev().take(room) {
        let mut spans = vec![
            Span::styled(format!("{:>4} ", t.step), muted),
            Span::styled(actions(&[d.action]), palette.highlight()),
        ];
        match &d.diagnostics {
            Diagnostics::Approx { q } => {
                spans.push(Span::styled("  Q ", muted));
                spans.push(Span::raw(
                    q.iter().map(|v| num(*v, 5)).collect::<Vec<_>>().join("  "),
                ));
            }
            Diagnostics::Exact {
                min,
                planned,
                replanned,
            } => {
                spans.push(Span::styled("  l* ", muted));
                spans.push(Span::raw(num(min.l, 5)));
                spans.push(Span::styled(
                    if *replanned { " plan " } else { " rest " },
                    muted,
                ));
                spans.push(Span::raw(actions(planned)));
            }
        }
        lines.push(Line::from(spans));
    }
    frame.render_widget(Paragraph::new(lines), inner);
}

fn subscript(n: u32) -> String {
    const DIGITS: [char; 10] = ['₀', '₁', '₂', '₃', '₄', '₅', '₆', '₇', '₈', '₉'];
    n.to_string()
        .chars()
        .map(|c| DIGITS[c.to_digit(10).unwrap_or(0) as usize])
        .collect()
}

fn parameters(app: &App, frame: &mut Frame, area: Rect, palette: &Palette) {
    let title = Line::from(vec![
        Span::styled(" parameters ", palette.highlight()),
        Span::styled("↑↓ select · +- change ", palette.muted()),
    ]);
    let footer = Line::styled(
        format!(
            " theme {} · marker {} ",
            app.theme().name,
            app.marker.name()
        ),
        palette.muted(),
    )
    .right_aligned();
    let block = palette.block(title).title_bottom(footer);
    let inner = block.inner(area);
    frame.render_widget(block, area);
    let rows: Vec<Line> = PARAMS
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let selected = i == app.selected;
            let (mark, name_style, value_style) = if selected {
                let style = palette.highlight().add_modifier(Modifier::REVERSED);
                ("▶ ", style, style)
            } else {
                ("  ", palette.muted(), Style::new())
            };
            Line::from(vec![
                Span::styled(mark, palette.highlight()),
                Span::styled(format!("{:<11}", p.name()), name_style),
                Span::styled(format!(" {} ", p.value(&app.params)), value_style),
            ])
        })
        .collect();
    frame.render_widget(Paragraph::new(rows), inner);
}

fn cartpole(app: &App, frame: &mut Frame, area: Rect, palette: &Palette) {
    let state = app.episode.state;
    let drawing = figure::cartpole_drawing(&state);
    let mut title = vec![
        Span::styled(" cart-pole ", palette.highlight()),
        Span::styled(
            format!(
                "x {} · θ {}° ",
                num(state[0], 3),
                num(state[2].to_degrees(), 3)
            ),
            palette.muted(),
        ),
    ];
    if drawing.terminated {
        title.push(Span::styled("terminated ", palette.error()));
    }
    let block = palette.block(Line::from(title));
    let inner = block.inner(area);
    let [lo, hi] = drawing.track;
    // keep metres square on screen (a cell is about twice as tall as wide) when there is room
    let span = hi - lo;
    let height = (2.0 * span * f64::from(inner.height) / f64::from(inner.width.max(1))).max(1.45);
    let theme = app.theme();
    let (track, limit, cart, pole) = (
        palette.paint(theme.track),
        palette.paint(theme.limit),
        palette.paint(theme.cart),
        palette.paint(theme.pole),
    );
    let y_lo = -0.15;
    let rows = f64::from(inner.height.max(1)) * 4.0;
    let canvas = Canvas::default()
        .block(block)
        .background_color(if palette.no_color {
            Color::Reset
        } else {
            color(theme.background)
        })
        .marker(marker(app))
        .x_bounds([lo, hi])
        .y_bounds([y_lo, y_lo + height])
        .paint(move |ctx| {
            ctx.draw(&CanvasLine::new(lo, 0.0, hi, 0.0, track));
            for x in drawing.limits {
                ctx.draw(&CanvasLine::new(x, 0.0, x, 0.6, limit));
            }
            let [cx, cy, w, h] = drawing.cart;
            // a filled cart: one line per sub-row of the canvas
            let dy = height / rows;
            let mut y = cy;
            while y <= cy + h {
                ctx.draw(&CanvasLine::new(cx, y, cx + w, y, cart));
                y += dy;
            }
            ctx.layer();
            let [[px, py], [tx, ty]] = drawing.pole;
            ctx.draw(&CanvasLine::new(px, py, tx, ty, pole));
            ctx.print(
                -X_LIMIT,
                0.75,
                Span::styled(format!("-{X_LIMIT}"), Style::new().fg(limit)),
            );
            ctx.print(
                X_LIMIT - 0.3,
                0.75,
                Span::styled(format!("{X_LIMIT}"), Style::new().fg(limit)),
            );
        });
    frame.render_widget(canvas, area);
}

fn trajectory(app: &App, frame: &mut Frame, area: Rect, palette: &Palette, panel: &Panel) {
    let mut title = vec![Span::raw(" ")];
    for s in panel.series.iter().rev().filter(|s| !s.name.is_empty()) {
        title.push(Span::styled(format!("━ {} ", s.name), palette.role(s.role)));
    }
    title.push(Span::styled(
        format!("· step {} ", app.episode.steps()),
        palette.muted(),
    ));
    let block = palette.block(Line::from(title));
    let inner = block.inner(area);
    frame.render_widget(block, area);
    let x_bounds = [0.0, panel.x.bounds[1].max(10.0)];
    // limit lines run across the whole x range
    let mut series = panel.series.clone();
    for s in series.iter_mut().filter(|s| s.role == Role::Limit) {
        if let Some(p) = s.points.last_mut() {
            p[0] = x_bounds[1];
        }
    }
    let x = AxisSpec {
        bounds: x_bounds,
        ticks: ticks(x_bounds, (inner.width as usize / 10).clamp(2, 11)),
    };
    let y_bounds = readable(panel.y.bounds);
    let y = AxisSpec {
        bounds: y_bounds,
        ticks: ticks(y_bounds, (inner.height as usize / 2).clamp(2, 5)),
    };
    plot_series(frame, inner, &series, &x, &y, app, palette);
}

/// Integer ticks (levels j) inside `bounds`, at a step of 1, 2, 5, 10...
fn integer_ticks(bounds: [f64; 2], max_ticks: usize) -> Vec<(f64, String)> {
    let [lo, hi] = bounds;
    let mut step = 1i64;
    let mut k = 0;
    loop {
        let first = (lo / step as f64).ceil() as i64;
        let last = (hi / step as f64).floor() as i64;
        if last - first < max_ticks.max(2) as i64 {
            return (first..=last)
                .map(|i| ((i * step) as f64, (i * step).to_string()))
                .collect();
        }
        step = [2, 5, 10][k % 3] * 10i64.pow((k / 3) as u32);
        k += 1;
    }
}

/// The coefficient spectrum of the current curve: log10 of the largest |alpha_ij| per level
/// j against j, beside gamma^j scaled to level 0; the Hölder exponent and the fitted decay.
fn spectrum(app: &App, frame: &mut Frame, area: Rect, palette: &Palette) {
    let (Some(spectrum), Some((_, params))) = (&app.spectrum, &app.curve) else {
        let block = palette.block(Line::styled(" spectrum ", palette.highlight()));
        let inner = block.inner(area);
        frame.render_widget(block, area);
        frame.render_widget(
            Paragraph::new(format!("{} waiting for the curve…", spinner(app)))
                .style(palette.muted())
                .alignment(Alignment::Center),
            inner.centered_vertically(Constraint::Length(1)),
        );
        return;
    };
    let gamma = params.gamma;
    let mut panel = spectrum.panel(gamma);
    let title = vec![
        Span::styled(" spectrum ", palette.highlight()),
        Span::styled("━ ", palette.role(Role::Faber)),
        Span::styled("log₁₀max|α_ij| ", palette.muted()),
        Span::styled("━ ", palette.role(Role::Reference)),
        Span::styled("γ^j ", palette.muted()),
    ];
    let block = palette.block(Line::from(title));
    let inner = block.inner(area);
    frame.render_widget(block, area);
    let [chart_area, readout_area] = inner.layout(&Layout::vertical([
        Constraint::Min(3),
        Constraint::Length(1),
    ]));
    panel.y.bounds = readable(panel.y.bounds);
    let x = AxisSpec {
        bounds: panel.x.bounds,
        ticks: integer_ticks(panel.x.bounds, (chart_area.width as usize / 5).clamp(2, 12)),
    };
    let y = AxisSpec {
        bounds: panel.y.bounds,
        ticks: ticks(panel.y.bounds, (chart_area.height as usize / 2).clamp(2, 5)),
    };
    plot_series(frame, chart_area, &panel.series, &x, &y, app, palette);
    // max |alpha_j| ~ 2^(-fitted j): the exponent with its sign (a growing spectrum is +)
    let fitted = if spectrum.fitted.is_finite() {
        format!("{:+.3}", -spectrum.fitted)
    } else {
        "?".into()
    };
    let muted = palette.muted();
    let long = readout_area.width >= 46;
    let mut readout = if gamma > 0.5 {
        vec![
            Span::styled(
                if long {
                    "Hölder log₂(1/γ) "
                } else {
                    "Hölder "
                },
                muted,
            ),
            Span::raw(format!("{:.3}", spectrum.holder)),
        ]
    } else {
        vec![Span::styled("γ ≤ ½: Lipschitz", muted)]
    };
    readout.push(Span::styled(
        if long {
            " · fitted decay 2^"
        } else {
            " · fit 2^"
        },
        muted,
    ));
    readout.push(Span::raw(fitted));
    readout.push(Span::styled("j", muted));
    frame.render_widget(Paragraph::new(Line::from(readout)), readout_area);
}

fn spinner(app: &App) -> &'static str {
    if app.options.deterministic {
        SPINNER[0]
    } else {
        SPINNER[(app.ticks % SPINNER.len() as u64) as usize]
    }
}

fn millis(app: &App, d: Option<std::time::Duration>) -> String {
    match d {
        _ if app.options.deterministic => "-- ms".into(),
        Some(d) => format!("{:.1} ms", d.as_secs_f64() * 1e3),
        None => "-".into(),
    }
}

fn status_line(app: &App, frame: &mut Frame, area: Rect, palette: &Palette) {
    let [first, second] = area.layout(&Layout::vertical([
        Constraint::Length(1),
        Constraint::Length(1),
    ]));
    let episode = &app.episode;
    let sep = || Span::styled(" · ", palette.muted());
    let (state, state_style) = if episode.terminated {
        ("terminated", palette.error())
    } else if episode.truncated() {
        ("truncated", palette.highlight())
    } else if app.running {
        ("running", palette.fg(app.theme().exact_min))
    } else {
        ("paused", palette.muted())
    };
    let mut spans = vec![
        Span::styled("step ", palette.muted()),
        Span::raw(format!("{}/{MAX_EPISODE_STEPS}", episode.steps())),
        sep(),
        Span::styled("reward ", palette.muted()),
        Span::raw(num(episode.reward(), 6)),
        sep(),
        Span::styled(state, state_style),
        sep(),
        Span::styled(controller_name(app.params.controller), palette.muted()),
    ];
    if let Some(decision) = app.last_decision() {
        spans.push(sep());
        spans.push(Span::styled("last ", palette.muted()));
        spans.push(Span::styled(
            actions(&[decision.action]),
            palette.highlight(),
        ));
        match &decision.diagnostics {
            Diagnostics::Approx { q } => {
                for (a, v) in q.iter().enumerate() {
                    spans.push(Span::styled(
                        format!("  Q({}) ", actions(&[a as u8])),
                        palette.muted(),
                    ));
                    spans.push(Span::raw(num(*v, 5)));
                }
            }
            Diagnostics::Exact {
                min,
                planned,
                replanned,
            } => {
                spans.push(Span::styled("  l* ", palette.muted()));
                spans.push(Span::raw(num(min.l, 5)));
                spans.push(Span::styled(" J* ", palette.muted()));
                spans.push(Span::raw(num(min.value, 5)));
                spans.push(Span::styled(" plan ", palette.muted()));
                spans.push(Span::raw(actions(planned)));
                if *replanned {
                    spans.push(Span::styled(" (new)", palette.muted()));
                }
            }
        }
        spans.push(sep());
        spans.push(Span::styled("decision ", palette.muted()));
        spans.push(Span::raw(millis(app, Some(decision.elapsed))));
    }
    spans.push(sep());
    spans.push(Span::styled("curve ", palette.muted()));
    spans.push(Span::raw(millis(app, app.curve_time)));
    // on a narrow terminal the timings go whole rather than as a cut-off word; the
    // decision itself is kept (and cut at the edge if it must be)
    let width = |spans: &[Span]| spans.iter().map(Span::width).sum::<usize>();
    let keep = spans
        .iter()
        .position(|s| s.content == "last ")
        .unwrap_or(spans.len());
    while width(&spans) > first.width as usize {
        match spans.iter().rposition(|s| s.content == " · ") {
            Some(i) if i > keep => spans.truncate(i),
            _ => break,
        }
    }
    frame.render_widget(Paragraph::new(Line::from(spans)), first);

    let mut work = Vec::new();
    if app.busy_with(Work::Decide) {
        work.push("decision");
    }
    if app.busy_with(Work::Curve) {
        work.push("curve");
    }
    if app.busy_with(Work::Fine) {
        work.push("zoom nodes");
    }
    if app.busy_with(Work::SelfSim) {
        work.push("self-similarity");
    }
    if app.busy_with(Work::Figure) {
        work.push("figure");
    }
    let mut message = Vec::new();
    if !work.is_empty() {
        message.push(Span::styled(
            format!("{} computing {} ", spinner(app), work.join(", ")),
            palette.highlight(),
        ));
    }
    message.push(Span::styled(
        app.status.clone(),
        if app.status_is_error {
            palette.error()
        } else {
            Style::new()
        },
    ));
    let hint = Line::from(vec![
        Span::styled("?", palette.highlight()),
        Span::styled(" help  ", palette.muted()),
        Span::styled("q", palette.highlight()),
        Span::styled(" quit ", palette.muted()),
    ]);
    let [left, right] = second.layout(&Layout::horizontal([
        Constraint::Min(1),
        Constraint::Length(hint.width() as u16),
    ]));
    frame.render_widget(Paragraph::new(Line::from(message)), left);
    frame.render_widget(Paragraph::new(hint), right);
}

fn help(frame: &mut Frame, area: Rect, palette: &Palette) {
    // one column when it fits, else two; each column as wide as its own rows need
    let columns = if KEYMAP.len() as u16 + 4 <= area.height {
        1
    } else {
        2
    };
    let per_column = KEYMAP.len().div_ceil(columns);
    let chunks: Vec<&[super::keymap::Binding]> = KEYMAP.chunks(per_column).collect();
    let widths: Vec<(usize, usize)> = chunks
        .iter()
        .map(|chunk| {
            let keys = chunk.iter().map(|b| keys_label(b).chars().count()).max();
            let text = chunk.iter().map(|b| b.description.chars().count()).max();
            (keys.unwrap_or(0), text.unwrap_or(0))
        })
        .collect();
    // key, 2 spaces, description; 3 spaces between columns; 1 of padding each side
    let total: usize = widths.iter().map(|(k, d)| k + 2 + d).sum::<usize>() + 3 * (columns - 1);
    let width = (total + 4).min(area.width as usize) as u16;
    let margin = u16::from(per_column as u16 + 4 <= area.height);
    let height = (per_column as u16 + 2 + 2 * margin).min(area.height);
    let popup = area.centered(Constraint::Length(width), Constraint::Length(height));
    frame.render_widget(Clear, popup);
    let block = palette
        .block(Line::styled(" keys ", palette.highlight()))
        .title_bottom(Line::styled(" ? or Esc closes ", palette.muted()).right_aligned())
        .style(palette.base());
    let inner = block
        .inner(popup)
        .inner(ratatui::layout::Margin::new(1, margin));
    frame.render_widget(block, popup);
    let constraints: Vec<Constraint> = widths
        .iter()
        .enumerate()
        .map(|(i, (k, d))| {
            Constraint::Length((k + 2 + d + if i + 1 < columns { 3 } else { 0 }) as u16)
        })
        .collect();
    let areas = inner.layout_vec(&Layout::horizontal(constraints));
    for ((chunk, &(key_width, _)), column) in chunks.iter().zip(&widths).zip(areas) {
        let rows: Vec<Line> = chunk
            .iter()
            .map(|b| {
                Line::from(vec![
                    Span::styled(
                        format!("{:>key_width$}", keys_label(b)),
                        palette.highlight(),
                    ),
                    Span::raw("  "),
                    Span::raw(b.description),
                ])
            })
            .collect();
        frame.render_widget(Paragraph::new(rows), column);
    }
}
