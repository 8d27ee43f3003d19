//! The Score-life chart: S(l, x) of the current state, its minima, the cursor and the zoom.

use super::axes::{AxisSpec, dyadic_ticks, readable, ticks};
use super::palette::{Palette, fit_line};
use super::plot::{column_of, column_span, dots_per_cell, graph_area, legend, marker, plot_series};
use super::{num, spinner};
use crate::present::figure::{self, Panel, Role};
use crate::tui::app::{App, CURSOR_STEPS};
use crate::tui::worker::Kind as Work;
use ratatui::Frame;
use ratatui::layout::{Alignment, Constraint, Layout, Position, Rect};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Paragraph};

/// The chart as it is drawn on an area: its panel (the cursor not yet among its series),
/// its axes and the areas inside the box. Drawing and the mouse both start here.
struct Chart {
    panel: Panel,
    x: AxisSpec,
    y: AxisSpec,
    legend: Rect,
    /// The plot with its axes and their labels.
    chart: Rect,
    readout: Rect,
}

/// The chart on `area`, or None before the first curve.
fn chart(app: &App, area: Rect) -> Option<Chart> {
    let (Some(curve), Some((_, params))) = (&app.latest().display, &app.latest().curve) else {
        return None;
    };
    let fine = app.latest().fine.as_ref().map(|f| f.display.as_slice());
    let search = app.search_of_curve().map(|view| &view.min);
    let mut panel = figure::score_panel(params, curve, app.lens().window, fine, search);
    panel.y.bounds = readable(panel.y.bounds);
    let inner = Block::bordered().inner(area);
    let [legend, chart, readout] = inner.layout(&Layout::vertical([
        Constraint::Length(1),
        Constraint::Min(3),
        Constraint::Length(1),
    ]));
    let x = AxisSpec {
        bounds: panel.x.bounds,
        ticks: dyadic_ticks(panel.x.bounds, (chart.width as usize / 12).clamp(2, 9)),
    };
    let y = AxisSpec {
        bounds: panel.y.bounds,
        // up to five labels even on a short chart (80x24), where a third of its rows gave two
        ticks: ticks(panel.y.bounds, (chart.height as usize / 3).clamp(5, 8)),
    };
    Some(Chart {
        panel,
        x,
        y,
        legend,
        chart,
        readout,
    })
}

/// The l a click at `at` puts the cursor on: one the chart draws in that column of its plot
/// (the cursor itself when it is already drawn there, else the shortest number on the
/// cursor's grid that is); None outside the plot or before the first curve.
pub(super) fn l_at(app: &App, area: Rect, at: Position) -> Option<f64> {
    let Chart { x, y, chart, .. } = chart(app, area)?;
    let graph = graph_area(chart, &y)?;
    if !graph.contains(at) {
        return None;
    }
    let column = at.x - graph.x;
    let dots = dots_per_cell(marker(app));
    let cursor = app.lens().cursor;
    if column_of(cursor, x.bounds, graph.width, dots) == column {
        return Some(cursor);
    }
    // the values drawn in this column, and the shortest on the grid of the cursor's keys
    // (the window / 64, halved until one is drawn there) nearest its middle
    let [from, to] = column_span(column, x.bounds, graph.width, dots);
    let middle = (from + to) / 2.0;
    let [lo, hi] = x.bounds;
    let mut step = (hi - lo) / CURSOR_STEPS;
    for _ in 0..40 {
        let first = ((from - lo) / step).floor() as i64;
        let last = ((to - lo) / step).ceil() as i64;
        let nearest = (first..=last)
            .map(|k| lo + k as f64 * step)
            .filter(|&l| (lo..=hi).contains(&l))
            .filter(|&l| column_of(l, x.bounds, graph.width, dots) == column)
            .min_by(|a, b| (a - middle).abs().total_cmp(&(b - middle).abs()));
        if nearest.is_some() {
            return nearest;
        }
        step /= 2.0;
    }
    Some(middle)
}

pub(super) fn draw(app: &App, frame: &mut Frame, area: Rect, palette: &Palette) {
    let Some(Chart {
        mut panel,
        x,
        y,
        legend: legend_area,
        chart: chart_area,
        readout: readout_area,
    }) = chart(app, area)
    else {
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
    // "Score-life" goes where the whole title would not fit (80x24), so γ, H and the order
    // are read whole
    let what = panel.title.replace("  ", " ");
    let full = format!(" Score-life {what} ");
    let text = if full.chars().count() + 4 > usize::from(area.width) {
        format!(" {what} ")
    } else {
        full
    };
    let mut title = vec![Span::styled(text, palette.highlight())];
    if app.lens().zoom > 0 {
        title.push(Span::styled(
            format!(
                "· zoom ×{} · level {} ",
                app.magnification(),
                app.fine_order()
            ),
            palette.fg(app.theme().cursor),
        ));
    }
    if app.busy_with(Work::Curve) || app.busy_with(Work::Fine) {
        title.push(Span::styled(
            format!("{} updating ", spinner(app)),
            palette.muted(),
        ));
    }
    frame.render_widget(palette.block_fit(Line::from(title), area), area);

    // the box's inner width, as wide as the legend's row
    let fit = |line: Line<'static>| fit_line(line, usize::from(legend_area.width));
    // the markers' shorter names, so that every one of them is read on the legend's row
    let short: Vec<_> = panel
        .series
        .iter()
        .map(|s| {
            let name = match s.role {
                Role::ExactMin => "node",
                Role::BestSample => "best",
                Role::PolyMin => "poly",
                _ => s.name.as_str(),
            };
            // the legend reads names and looks, not points
            figure::Series::new(name, s.role, s.kind, Vec::new())
        })
        .collect();
    frame.render_widget(Paragraph::new(fit(legend(&short, palette))), legend_area);

    // the cursor goes first so every curve is drawn over it
    panel
        .series
        .insert(0, figure::cursor_series(&panel, app.lens().cursor));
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
    // l* outside the zoomed window: an arrow towards it, with S there
    if let Some(view) = app.search_of_curve()
        && !app.lens().window.contains(view.min.l)
    {
        let arrow = if view.min.l < app.lens().window.lo {
            "◀"
        } else {
            "▶"
        };
        readout.push(Span::styled(
            format!("  {arrow} ▲ l* "),
            palette.role(Role::ScoreMin),
        ));
        readout.push(Span::raw(format!(
            "{} S {}",
            num(view.min.l, 5),
            num(view.min.value, 5)
        )));
    }
    readout.push(Span::styled("  actions ", palette.muted()));
    readout.push(Span::raw(format!(
        "{}…",
        app.digits_text(&app.cursor_digits())
    )));
    frame.render_widget(Paragraph::new(fit(Line::from(readout))), readout_area);
}

/// The cursor's l with as many decimals as its grid (1/64 of the window, M^-zoom wide)
/// needs to be read.
pub(super) fn cursor_text(app: &App) -> String {
    let bits = f64::from(app.lens().zoom) * f64::from(app.params().base()).log2() + 6.0;
    let digits = (bits * std::f64::consts::LOG10_2).ceil() as usize;
    format!("{:.*}", digits.clamp(3, 16), app.lens().cursor)
}

pub(super) fn subscript(n: u32) -> String {
    const DIGITS: [char; 10] = ['₀', '₁', '₂', '₃', '₄', '₅', '₆', '₇', '₈', '₉'];
    n.to_string()
        .chars()
        .map(|c| DIGITS[c.to_digit(10).unwrap_or(0) as usize])
        .collect()
}
