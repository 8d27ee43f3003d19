//! The self-similarity view (`s`): Theorem 2 at the current step.

use super::axes::readable;
use super::palette::Palette;
use super::plot::panel_box;
use super::{num, spinner};
use crate::tui::app::App;
use crate::tui::worker::Kind as Work;
use ratatui::Frame;
use ratatui::layout::{Alignment, Constraint, Rect};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Paragraph, Wrap};

/// A one-line message in the middle of a titled box (waiting, or why nothing is drawn).
pub(super) fn message_box(
    frame: &mut Frame,
    area: Rect,
    title: Line<'static>,
    text: Vec<Line<'static>>,
    palette: &Palette,
) {
    let block = palette.block_fit(title, area);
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
/// [phi_N, phi_N + M^-N] of S(., x_0) rescaled (dots), with N, phi_N, psi_N and how much
/// the two differ.
pub(super) fn draw(app: &App, frame: &mut Frame, area: Rect, palette: &Palette) {
    let n = app.episode().steps();
    let updating = app.busy_with(Work::SelfSim);
    let mut title = vec![Span::styled(
        " Theorem 2 · self-similarity ",
        palette.highlight(),
    )];
    let shown = app.latest().selfsim.as_ref();
    if let Some(view) = shown {
        title.push(Span::styled(
            format!(
                "· N = {} · H − N = {} · order {} ",
                view.steps,
                view.horizon.saturating_sub(view.steps),
                app.params().order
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
