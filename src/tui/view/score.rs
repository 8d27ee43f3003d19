//! The Score-life chart: S(l, x) of the current state, its minima, the cursor and the zoom.

use super::axes::{AxisSpec, dyadic_ticks, readable, ticks};
use super::palette::{Palette, fit_line};
use super::plot::{legend, plot_series};
use super::{num, spinner};
use crate::present::figure::{self, Role};
use crate::tui::app::App;
use crate::tui::worker::Kind as Work;
use ratatui::Frame;
use ratatui::layout::{Alignment, Constraint, Layout, Rect};
use ratatui::text::{Line, Span};
use ratatui::widgets::Paragraph;

pub(super) fn draw(app: &App, frame: &mut Frame, area: Rect, palette: &Palette) {
    let (Some(curve), Some((_, params))) = (&app.latest().display, &app.latest().curve) else {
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
    let fine = app.latest().fine.as_ref().map(|f| f.display.as_slice());
    let mut panel = figure::score_panel(params, curve, app.lens().window, fine);
    panel.y.bounds = readable(panel.y.bounds);
    let mut title = vec![Span::styled(
        format!(" Score-life {} ", panel.title.replace("  ", " ")),
        palette.highlight(),
    )];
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
    let block = palette.block_fit(Line::from(title), area);
    let inner = block.inner(area);
    frame.render_widget(block, area);
    let [legend_area, chart_area, readout_area] = inner.layout(&Layout::vertical([
        Constraint::Length(1),
        Constraint::Min(3),
        Constraint::Length(1),
    ]));

    let fit = |line: Line<'static>| fit_line(line, usize::from(inner.width));
    frame.render_widget(
        Paragraph::new(fit(legend(&panel.series, palette))),
        legend_area,
    );

    // the cursor goes first so every curve is drawn over it
    panel
        .series
        .insert(0, figure::cursor_series(&panel, app.lens().cursor));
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
