//! The minima and the decisions of the episode so far.

use super::num;
use super::palette::{Palette, fit_line};
use crate::engine::control::Diagnostics;
use crate::present::figure::Role;
use crate::tui::app::App;
use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::Paragraph;

/// The minima, and the decisions of the episode so far (latest first).
pub(super) fn draw(app: &App, frame: &mut Frame, area: Rect, palette: &Palette) {
    let block = palette.block(Line::styled(" minima · decisions ", palette.highlight()));
    let inner = block.inner(area);
    frame.render_widget(block, area);
    let muted = palette.muted();
    let mut lines = Vec::new();
    if let Some((curve, _)) = &app.latest().curve {
        // the smallest node (digits, then action 0 for ever), not the minimum of S
        lines.push(Line::from(vec![
            Span::styled("◆ ", palette.role(Role::ExactMin)),
            Span::styled("node   l  ", muted),
            Span::raw(num(curve.exact_min.l, 6)),
            Span::styled("  S  ", muted),
            Span::raw(num(curve.exact_min.value, 6)),
        ]));
        if let Some(optimum) = curve.optimum {
            lines.push(Line::from(vec![
                Span::styled("★ ", palette.role(Role::Optimum)),
                Span::styled("DP     V* ", muted),
                Span::raw(num(optimum.value, 6)),
                Span::styled("  node − V* ", muted),
                Span::raw(num(curve.exact_min.value - optimum.value, 4)),
            ]));
        }
        lines.push(Line::from(vec![
            Span::styled("◇ ", palette.role(Role::PolyMin)),
            Span::styled("poly   l  ", muted),
            Span::raw(num(curve.poly.min.l, 6)),
            Span::styled("  S  ", muted),
            Span::raw(num(curve.poly.min.value, 6)),
        ]));
    }
    let room = (inner.height as usize).saturating_sub(lines.len());
    let steps = app
        .episode()
        .trajectory
        .iter()
        .zip(&app.episode().decisions);
    for (t, d) in steps.rev().take(room) {
        let mut spans = vec![
            Span::styled(format!("{:>4} ", t.step), muted),
            Span::styled(app.action_name(d.action), palette.highlight()),
        ];
        match &d.diagnostics {
            Diagnostics::Approx { q } => {
                spans.push(Span::styled("  Q ", muted));
                spans.push(Span::raw(
                    q.iter().map(|v| num(*v, 5)).collect::<Vec<_>>().join("  "),
                ));
            }
            Diagnostics::Dp { value, .. } => {
                spans.push(Span::styled("  V* ", muted));
                spans.push(Span::raw(num(*value, 5)));
            }
            Diagnostics::Bound {
                min,
                planned,
                replanned,
            } => {
                spans.push(Span::styled("  S* ", muted));
                spans.push(Span::raw(num(min.value, 5)));
                spans.push(Span::styled(
                    if *replanned { " plan " } else { " rest " },
                    muted,
                ));
                spans.push(Span::raw(app.digits_text(planned)));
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
                spans.push(Span::raw(app.digits_text(planned)));
            }
        }
        lines.push(fit_line(Line::from(spans), usize::from(inner.width)));
    }
    frame.render_widget(Paragraph::new(lines), inner);
}
