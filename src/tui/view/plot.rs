//! Series on axes of our own: the chart with its axes drawn at the exact cells of their
//! ticks, its legend, and a panel of the figure model in a box.

use super::axes::{AxisSpec, dyadic_ticks, integer_ticks, readable, ticks};
use super::palette::{Palette, fit_line};
use crate::present::figure::{self, Kind, Panel, Role, Series};
use crate::tui::app::{App, ChartMarker};
use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::symbols::Marker;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Axis, Chart, Dataset, GraphType, Paragraph};

/// A chart with axes of our own: ticks sit at the exact cell of their value (ratatui's
/// Chart spreads labels evenly, which misplaces them), labels never overlap.
pub(super) fn plot(
    frame: &mut Frame,
    area: Rect,
    datasets: Vec<Dataset>,
    x: &AxisSpec,
    y_axis: &AxisSpec,
    palette: &Palette,
) {
    let Some(graph) = graph_area(area, y_axis) else {
        return;
    };
    let label_width = graph.x - area.x - 1;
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
        let col = graph.x + column_of(*v, x.bounds, graph.width, 2);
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

/// Where [`plot`] puts the plot itself in `area`: right of the y axis's labels and its
/// line, above the x axis and its labels; None when there is no room for one.
pub(super) fn graph_area(area: Rect, y_axis: &AxisSpec) -> Option<Rect> {
    let label_width = y_axis
        .ticks
        .iter()
        .map(|(_, l)| l.chars().count() as u16)
        .max()
        .unwrap_or(0)
        .min(area.width / 3);
    if area.width <= label_width + 2 || area.height < 3 {
        return None;
    }
    Some(Rect::new(
        area.x + label_width + 1,
        area.y,
        area.width - label_width - 1,
        area.height - 2,
    ))
}

/// Dots across one cell with `marker`, as the chart's canvas has them.
pub(super) fn dots_per_cell(marker: Marker) -> u16 {
    match marker {
        Marker::Braille | Marker::Quadrant | Marker::Sextant | Marker::Octant => 2,
        _ => 1,
    }
}

/// The column (of `cells`) where the chart's canvas draws `v` on an axis over `bounds`
/// with `dots` dots a cell: the nearest of its dots, then that dot's cell.
pub(super) fn column_of(v: f64, [lo, hi]: [f64; 2], cells: u16, dots: u16) -> u16 {
    let last_dot = f64::from(cells) * f64::from(dots) - 1.0;
    let f = ((v - lo) / (hi - lo)).clamp(0.0, 1.0);
    ((f * last_dot).round() as u16 / dots).min(cells.saturating_sub(1))
}

/// The values [`column_of`] puts in `column`, as a range [from, to) (the ends of the axis
/// closed).
pub(super) fn column_span(column: u16, [lo, hi]: [f64; 2], cells: u16, dots: u16) -> [f64; 2] {
    let last_dot = (f64::from(cells) * f64::from(dots) - 1.0).max(1.0);
    let at = |dot: f64| lo + (hi - lo) * (dot / last_dot).clamp(0.0, 1.0);
    let first_dot = f64::from(column) * f64::from(dots);
    [at(first_dot - 0.5), at(first_dot + f64::from(dots) - 0.5)]
}

/// The chart marker the user picked (`m`), as ratatui names it.
pub(super) fn marker(app: &App) -> Marker {
    match app.marker() {
        ChartMarker::Braille => Marker::Braille,
        ChartMarker::Dot => Marker::Dot,
        ChartMarker::HalfBlock => Marker::HalfBlock,
    }
}

/// The symbol of a series in its legend and, for emphasised points, on the chart.
pub(super) fn symbol(series: &Series) -> char {
    match (series.role, series.kind) {
        (Role::ExactMin, _) => '◆',
        (Role::PolyMin, _) => '◇',
        (Role::BestSample, _) => '○',
        (Role::Optimum, _) => '★',
        (Role::ScoreMin, _) => '▲',
        (_, Kind::Scatter) => '•',
        (Role::Cursor, _) => '│',
        _ => '━',
    }
}

/// The legend as one line of coloured samples, drawn above the plot so it never covers it.
pub(super) fn legend(series: &[Series], palette: &Palette) -> Line<'static> {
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

/// Draws series on axes: each line reduced to what the area's columns can show, then plotted.
pub(super) fn plot_series(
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

/// Datasets for a panel's series (the data is owned by `points`).
pub(super) fn datasets<'a>(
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
pub(super) fn points(series: &[Series], x_bounds: [f64; 2], columns: u16) -> Vec<Vec<(f64, f64)>> {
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

/// A panel of `figure` in a bordered box: its legend, the plot, and a readout line.
pub(super) fn panel_box(
    app: &App,
    frame: &mut Frame,
    area: Rect,
    panel: &Panel,
    title: Line<'static>,
    readout: Option<Line<'static>>,
    palette: &Palette,
) {
    let block = palette.block_fit(title, area);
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
        let legend = fit_line(legend(&panel.series, palette), usize::from(inner.width));
        frame.render_widget(Paragraph::new(legend), legend_area);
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
        // four at most even in a short panel: with two, a range like 0..500 or ±2.4 got a
        // step as wide as itself and one label, "0" (the episodes figure's panels)
        ticks: ticks(y_bounds, (chart_area.height as usize / 3).clamp(4, 8)),
    };
    plot_series(frame, chart_area, &panel.series, &x, &y, app, palette);
    if let Some(readout) = readout.filter(|_| readout_rows > 0) {
        let readout = fit_line(readout, usize::from(inner.width));
        frame.render_widget(Paragraph::new(readout), readout_area);
    }
}
