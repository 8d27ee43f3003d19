//! A trajectory panel: x or θ over the steps so far, with its limits.

use super::axes::{AxisSpec, readable, ticks, with_limits};
use super::palette::Palette;
use super::plot::plot_series;
use crate::present::figure::{Panel, Role};
use crate::tui::app::App;
use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};

pub(super) fn draw(app: &App, frame: &mut Frame, area: Rect, palette: &Palette, panel: &Panel) {
    let mut title = vec![Span::raw(" ")];
    for s in panel.series.iter().rev().filter(|s| !s.name.is_empty()) {
        title.push(Span::styled(format!("━ {} ", s.name), palette.role(s.role)));
    }
    // the step where it fits whole (the status line shows it too), never cut to "step…"
    let step = Span::styled(
        format!("· step {} ", app.episode().steps()),
        palette.muted(),
    );
    let room = usize::from(area.width.saturating_sub(2));
    if title.iter().map(Span::width).sum::<usize>() + step.width() <= room {
        title.push(step);
    }
    let block = palette.block_fit(Line::from(title), area);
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
    let limits = crate::present::figure::limit_values(&series);
    let y = AxisSpec {
        bounds: y_bounds,
        ticks: with_limits(
            ticks(y_bounds, (inner.height as usize / 2).clamp(2, 5)),
            &limits,
            y_bounds,
        ),
    };
    plot_series(frame, inner, &series, &x, &y, app, palette);
}
