//! The coefficient spectrum panel (`f`).

use super::axes::{AxisSpec, integer_ticks, readable, ticks};
use super::palette::{Palette, fit_line};
use super::plot::plot_series;
use super::spinner;
use crate::present::figure::Role;
use crate::tui::app::App;
use ratatui::Frame;
use ratatui::layout::{Alignment, Constraint, Layout, Rect};
use ratatui::text::{Line, Span};
use ratatui::widgets::Paragraph;

/// The coefficient spectrum of the current curve: log10 of the largest |alpha_ij| per level
/// j against j, beside gamma^j scaled to level 0; the Hölder exponent and the fitted decay.
pub(super) fn draw(app: &App, frame: &mut Frame, area: Rect, palette: &Palette) {
    let (Some(spectrum), Some((_, params))) = (&app.latest().spectrum, &app.latest().curve) else {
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
    let block = palette.block_fit(Line::from(title), area);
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
    // max |alpha_j| ~ M^(-fitted j): the exponent with its sign (a growing spectrum is +)
    let fitted = format!("{:+.3}", -spectrum.fitted);
    let muted = palette.muted();
    // the long words where the whole line fits, else the short ones: never a number cut
    let line = |long: bool| -> Vec<Span<'static>> {
        let m = spectrum.base;
        let mut readout = if gamma * f64::from(m) > 1.0 {
            let name = match (long, m) {
                (false, _) => "Hölder ".to_string(),
                (true, 2) => "Hölder log₂(1/γ) ".to_string(),
                (true, _) => format!("Hölder log(1/γ)/log {m} "),
            };
            vec![
                Span::styled(name, muted),
                Span::raw(format!("{:.3}", spectrum.holder)),
            ]
        } else if m == 2 {
            vec![Span::styled("γ ≤ ½: Lipschitz", muted)]
        } else {
            vec![Span::styled(format!("γ ≤ 1/{m}: Lipschitz"), muted)]
        };
        match spectrum.unfitted() {
            None => {
                readout.push(Span::styled(
                    if long {
                        format!(" · fitted decay {m}^")
                    } else {
                        format!(" · fit {m}^")
                    },
                    muted,
                ));
                readout.push(Span::raw(fitted.clone()));
                readout.push(Span::styled("j", muted));
            }
            // nothing to fit: said, not shown as a "?" exponent
            Some(_) if spectrum.levels.iter().all(|v| *v == 0.0) => {
                readout.push(Span::styled(" · flat: no decay", muted));
            }
            Some(_) => readout.push(Span::styled(" · too few levels to fit", muted)),
        }
        readout
    };
    let long = line(true);
    let readout = if Line::from(long.clone()).width() <= usize::from(readout_area.width) {
        long
    } else {
        line(false)
    };
    let readout = fit_line(Line::from(readout), usize::from(readout_area.width));
    frame.render_widget(Paragraph::new(readout), readout_area);
}
