//! The basin map (`b`) in place of the chart and the trajectories: both controllers' maps
//! side by side, one half-block per grid cell (two cells a character, upper and lower), in
//! the theme's heat scale; cells fill in row by row as the worker finishes them.
//!
//! ```text
//! ╭ basin map · 21 × 21 · x 0, ẋ 0 ──────────────────────────────╮
//! │   approx 72/441          exact 0/441                          │
//! │ 2 ▀▀▀▀▀▀▀▀▀▀▀▀▀▀▀▀▀▀▀▀▀  ▀▀▀▀▀▀▀▀▀▀▀▀▀▀▀▀▀▀▀▀▀               │
//! │   ...  (◆: the current state's cell)                          │
//! │-2 ▀▀▀▀▀▀▀▀▀▀▀▀▀▀▀▀▀▀▀▀▀  ▀▀▀▀▀▀▀▀▀▀▀▀▀▀▀▀▀▀▀▀▀               │
//! │   -0.2             0.2  -0.2             0.2                  │
//! │ 1 ████████████ 500 steps                                      │
//! │ → θ (rad) ↑ θ̇ (rad/s) · ◆ now                                 │
//! ╰──────────────────────────────────────────── b/Esc back · e SVG╯
//! ```
//!
//! Under `NO_COLOR` a character shows the mean of its two cells as a shade (` ░▒▓█`).

use super::num;
use super::palette::Palette;
use crate::analysis::basin::Map;
use crate::tui::app::{App, BasinView};
use ratatui::Frame;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::Style;
use ratatui::text::{Line, Span};
use ratatui::widgets::Paragraph;

const SHADES: [char; 5] = [' ', '░', '▒', '▓', '█'];
/// Lines the map area leaves for the titles, the x axis and the three legend lines.
const FRAME_LINES: u16 = 5;
/// Columns between the two maps.
const GAP: u16 = 2;

pub(super) fn draw(app: &App, frame: &mut Frame, area: Rect, palette: &Palette) {
    let footer = Line::styled(" b or Esc back · e exports ", palette.muted()).right_aligned();
    let Some(view) = &app.latest().basin else {
        let block = palette.block(Line::styled(" basin map ", palette.highlight()));
        frame.render_widget(block.title_bottom(footer), area);
        return;
    };
    let grid = &view.grid;
    let fixed: Vec<String> = crate::analysis::basin::Var::all(grid.x.var.system)
        .filter(|v| *v != grid.x.var && *v != grid.y.var)
        .map(|v| format!("{} {}", short_name(v.name()), num(grid.base[v.index()], 3)))
        .collect();
    let progress = if view.finished() {
        String::new()
    } else {
        format!(" · row {}/{}", view.rows_done(), grid.y.cells)
    };
    let title = Line::from(vec![
        Span::styled(" basin map ", palette.highlight()),
        Span::styled(
            format!(
                "{}×{}{}{progress} ",
                grid.x.cells,
                grid.y.cells,
                if fixed.is_empty() {
                    String::new()
                } else {
                    format!(" · {}", fixed.join(", "))
                }
            ),
            palette.muted(),
        ),
    ]);
    let block = palette.block_fit(title, area).title_bottom(footer);
    let inner = block.inner(area);
    frame.render_widget(block, area);
    if inner.width < 4 || inner.height < FRAME_LINES + 1 {
        return;
    }

    // the y labels: the axis ends, right-aligned in a column of their own when there is room
    let (y_lo, y_hi) = (num(grid.y.lo, 3), num(grid.y.hi, 3));
    let labels = y_lo.chars().count().max(y_hi.chars().count()) as u16 + 1;
    let (w, h) = (grid.x.cells as u16, grid.y.cells as u16);
    // columns and half-rows a cell takes: square (a half-block is about square) or, with
    // height to spare, up to twice as tall as wide
    let across = |labels: u16| inner.width.saturating_sub(labels + GAP) / (2 * w);
    let (labels, wide) = match (across(labels), across(0)) {
        (0, 0) => (0, 1),
        (0, s) => (0, s),
        (s, _) => (labels, s),
    };
    let tall = (2 * (inner.height - FRAME_LINES) / h).clamp(1, 2 * wide);
    let scale = Scale { wide, tall };
    let map_width = w * wide;
    let map_lines = (h * tall).div_ceil(2);
    let marked = grid.cell_of(&app.episode().state);
    let buffer = frame.buffer_mut();
    for (i, map) in view.maps.iter().enumerate() {
        let left = inner.x + labels + i as u16 * (map_width + GAP);
        let title = map_title(view, map);
        put(buffer, inner, left, inner.y, &title, palette.highlight());
        let cells = Rect {
            x: left,
            y: inner.y + 1,
            width: map_width,
            height: map_lines,
        };
        draw_cells(buffer, inner, cells, app, palette, view, map, scale, marked);
        // the x axis: its two ends under the map's edges
        let x_lo = num(grid.x.lo, 3);
        let x_hi = num(grid.x.hi, 3);
        let axis_y = cells.y + map_lines;
        put(buffer, inner, left, axis_y, &x_lo, palette.muted());
        let hi_at = (left + map_width).saturating_sub(x_hi.chars().count() as u16);
        put(
            buffer,
            inner,
            hi_at.max(left + x_lo.chars().count() as u16 + 1),
            axis_y,
            &x_hi,
            palette.muted(),
        );
    }
    if labels > 0 {
        let right = |text: &str| inner.x + labels - 1 - text.chars().count() as u16;
        put(
            buffer,
            inner,
            right(&y_hi),
            inner.y + 1,
            &y_hi,
            palette.muted(),
        );
        put(
            buffer,
            inner,
            right(&y_lo),
            inner.y + map_lines,
            &y_lo,
            palette.muted(),
        );
    }

    // the legend: the colour scale, then the axes and the marker
    let legend_y = inner.y + 1 + map_lines + 1;
    let legend = Rect {
        x: inner.x,
        y: legend_y,
        width: inner.width,
        height: inner.bottom().saturating_sub(legend_y),
    };
    let mut lines = vec![scale_line(app, palette, view, inner.width)];
    let range =
        |a: &crate::analysis::basin::GridAxis| format!(" {}…{}", num(a.lo, 3), num(a.hi, 3));
    let axes = vec![
        Span::styled("→ ", palette.muted()),
        Span::raw(grid.axis_names()[0].1.clone()),
        Span::styled(range(&grid.x), palette.muted()),
        Span::styled("  ↑ ", palette.muted()),
        Span::raw(grid.axis_names()[1].1.clone()),
        Span::styled(range(&grid.y), palette.muted()),
    ];
    lines.push(Line::from(axes));
    lines.push(Line::from(vec![
        Span::styled("◆ ", palette.fg(app.theme().cursor)),
        Span::raw(if marked.is_some() {
            "the current state's cell"
        } else {
            "the current state is off the map"
        }),
    ]));
    if let Some(e) = &view.error {
        lines.push(Line::styled(
            format!("could not compute: {e}"),
            palette.error(),
        ));
    }
    frame.render_widget(Paragraph::new(lines), legend);
}

/// "x_dot" as the screen writes it.
fn short_name(var: &str) -> &str {
    match var {
        "x_dot" => "ẋ",
        "theta" => "θ",
        "theta_dot" => "θ̇",
        other => other,
    }
}

fn map_title(view: &BasinView, map: &Map) -> String {
    if view.finished() {
        format!("{} {}/{}", map.name(), map.successes(), view.grid.cells())
    } else {
        format!(
            "{} {}/{} rows",
            map.name(),
            map.lengths.len(),
            view.grid.y.cells
        )
    }
}

/// Writes `text` at (x, y), clipped to `clip`.
fn put(buffer: &mut Buffer, clip: Rect, x: u16, y: u16, text: &str, style: Style) {
    if y < clip.y || y >= clip.bottom() || x >= clip.right() {
        return;
    }
    let width = usize::from(clip.right() - x);
    buffer.set_stringn(x, y, text, width, style);
}

/// The columns and half-rows of the screen one grid cell takes.
#[derive(Clone, Copy)]
struct Scale {
    wide: u16,
    tall: u16,
}

/// The cells of one map: each character holds two of them, the upper in the foreground of
/// `▀` and the lower in its background; a cell not computed yet is left empty.
#[allow(clippy::too_many_arguments)]
fn draw_cells(
    buffer: &mut Buffer,
    clip: Rect,
    area: Rect,
    app: &App,
    palette: &Palette,
    view: &BasinView,
    map: &Map,
    scale: Scale,
    marked: Option<(usize, usize)>,
) {
    let theme = app.theme();
    let rows = view.grid.y.cells;
    let position = |length: usize| {
        let [lo, hi] = [1.0, view.steps as f64];
        ((length as f64 - lo) / (hi - lo).max(1.0)).clamp(0.0, 1.0)
    };
    // (row, column) of the grid under a half-row counted from the top, and a column
    let cell = |half: u16, x: u16| -> Option<(usize, usize)> {
        let from_top = usize::from(half / scale.tall);
        (from_top < rows).then(|| (rows - 1 - from_top, usize::from(x / scale.wide)))
    };
    let value = |at: Option<(usize, usize)>| {
        at.and_then(|(r, c)| map.lengths.get(r).and_then(|row| row.get(c)))
            .map(|&l| position(l))
    };
    // the marker goes on one character: the one at the middle of the marked cell
    let centre = marked.map(|(r, c)| {
        let from_top = (rows - 1 - r) as u16;
        let half = from_top * scale.tall + scale.tall / 2;
        (c as u16 * scale.wide + scale.wide / 2, half / 2)
    });
    for line in 0..area.height {
        for x in 0..area.width {
            let (cx, cy) = (area.x + x, area.y + line);
            if cx >= clip.right() || cy >= clip.bottom() {
                continue;
            }
            let (upper, lower) = (cell(2 * line, x), cell(2 * line + 1, x));
            let (top, bottom) = (value(upper), value(lower));
            let target = &mut buffer[(cx, cy)];
            let here = centre == Some((x, line));
            if palette.no_color {
                let symbol = match (top, bottom) {
                    (None, None) => '·',
                    (t, b) => {
                        let known: Vec<f64> = [t, b].into_iter().flatten().collect();
                        let mean = known.iter().sum::<f64>() / known.len() as f64;
                        SHADES[(mean * 4.0).round() as usize]
                    }
                };
                target.set_char(if here { '◆' } else { symbol });
                continue;
            }
            let paint = |t: Option<f64>| t.map(|t| palette.paint(theme.heat(t)));
            let background = palette.paint(theme.background);
            let (symbol, fg, bg) = match (paint(top), paint(bottom)) {
                (Some(t), Some(b)) => ('▀', t, b),
                (Some(t), None) => ('▀', t, background),
                (None, Some(b)) => ('▄', b, background),
                (None, None) => ('·', palette.paint(theme.muted), background),
            };
            if here {
                // the marked cell's colour stays behind the marker
                let behind = if upper == marked { fg } else { bg };
                let behind = if symbol == '·' { background } else { behind };
                target
                    .set_char('◆')
                    .set_fg(palette.paint(theme.cursor))
                    .set_bg(behind);
            } else {
                target.set_char(symbol).set_fg(fg).set_bg(bg);
            }
        }
    }
}

/// The colour scale from 1 to the longest episode, as wide as there is room for.
fn scale_line(app: &App, palette: &Palette, view: &BasinView, width: u16) -> Line<'static> {
    let theme = app.theme();
    let steps = view.steps.to_string();
    let room = usize::from(width).saturating_sub(2 * steps.len() + 32);
    let bar = room.clamp(4, 24);
    let mut spans = vec![Span::styled("1 ", palette.muted())];
    for i in 0..bar {
        let t = (i as f64 + 0.5) / bar as f64;
        if palette.no_color {
            spans.push(Span::raw(SHADES[(t * 4.0).round() as usize].to_string()));
        } else {
            spans.push(Span::styled("█", palette.fg(theme.heat(t))));
        }
    }
    spans.push(Span::styled(
        format!(
            " {steps} steps · n/N cells {}",
            crate::present::systems::success_words(view.grid.x.var.system, view.steps)
        ),
        palette.muted(),
    ));
    Line::from(spans)
}
