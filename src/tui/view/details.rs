//! The minima and the decisions of the episode so far.

use super::num;
use super::palette::{Palette, fit_line};
use crate::engine::control::Diagnostics;
use crate::engine::curve::Curve;
use crate::engine::dp::Dp;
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
        lines.extend(minima(app, curve, inner, palette));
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
            Diagnostics::Bound {
                min,
                planned,
                replanned,
            } => {
                spans.push(Span::styled("  S* ", muted));
                spans.push(Span::raw(num(min.value, 5)));
                spans.push(Span::styled(if min.certified { " ✓" } else { " ?" }, muted));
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

/// The minima panel's lines: min S with its bracket (once searched), then each minimiser's
/// S (a rollout at its l) and how far above min S it is: on a finite system dynamic
/// programming's V* first, then the smallest node (digits, then action 0 for ever; its ties
/// counted), the polynomial's minimiser (the fit's own value beside it where the width
/// allows) and the best sample.
fn minima(app: &App, curve: &Curve, area: Rect, palette: &Palette) -> Vec<Line<'static>> {
    let width = usize::from(area.width);
    // a short panel (80x24) keeps room for decisions: min S on one line, no sample row
    let compact = area.height < 10;
    let muted = palette.muted();
    let search = app.search_of_curve().map(|view| &view.min);
    let row = |glyph: &str, role: Role, name: &str, value: f64| {
        fitting(width, |digits, terse| {
            let mut spans = vec![
                Span::styled(format!("{glyph} "), palette.role(role)),
                Span::styled(
                    if terse {
                        format!("{name} ")
                    } else {
                        format!("{name:<6} S ")
                    },
                    muted,
                ),
                Span::raw(short(value, digits)),
            ];
            if let Some(min) = search {
                let above = value - min.value;
                let sign = if above >= 0.0 { "+" } else { "" };
                spans.push(Span::raw(format!(" {sign}{}", short_gap(above, digits))));
            }
            spans
        })
    };
    let mut lines = Vec::new();
    match search {
        Some(min) if compact => {
            lines.push(Line::from(fitting(width, |digits, terse| {
                let mut spans = vec![
                    Span::styled("▲ ", palette.role(Role::ScoreMin)),
                    Span::styled(if terse { "min S " } else { "min S  " }, muted),
                ];
                if min.certified {
                    spans.push(Span::raw(short(min.value, digits)));
                    spans.push(Span::styled(if terse { " ✓" } else { " certified" }, muted));
                } else {
                    // the best value found and how far the bracket is from closing
                    spans.push(Span::raw(short(min.value, digits)));
                    spans.push(Span::styled(" gap ", muted));
                    spans.push(Span::raw(short(min.gap(), 2)));
                    spans.push(Span::styled(" (B)", muted));
                }
                spans
            })));
        }
        Some(min) => {
            lines.push(Line::from(vec![
                Span::styled("▲ ", palette.role(Role::ScoreMin)),
                Span::styled("min S  ", muted),
                Span::raw(num(min.value, 6)),
                Span::styled(" l* ", muted),
                Span::raw(num(min.l, 5)),
            ]));
            lines.push(Line::from(if min.certified {
                vec![Span::styled(
                    format!("  certified · {} prefixes", min.expanded),
                    muted,
                )]
            } else {
                vec![
                    Span::styled("  ∈ [", muted),
                    Span::raw(num(min.lower, 5)),
                    Span::styled(", ", muted),
                    Span::raw(num(min.upper, 5)),
                    Span::styled("] budget spent (B)", muted),
                ]
            }));
        }
        None => lines.push(Line::from(vec![
            Span::styled("▲ ", palette.role(Role::ScoreMin)),
            Span::styled(format!("min S  {} searching…", super::spinner(app)), muted),
        ])),
    }
    // the paper's claim, min S = V*, before the heuristics where the panel is short
    if let Some(optimum) = curve.optimum {
        let (name, gap) = match search {
            Some(min) => (" min−V* ", min.value - optimum.value),
            None => (" node−V* ", curve.exact_min.value - optimum.value),
        };
        lines.push(Line::from(fitting(width, |digits, terse| {
            vec![
                Span::styled("★ ", palette.role(Role::Optimum)),
                Span::styled(if terse { "DP V* " } else { "DP     V* " }, muted),
                Span::raw(short(optimum.value, digits)),
                Span::styled(name, muted),
                Span::raw(short_gap(gap, digits)),
            ]
        })));
        // a stochastic table's policy is feedback: no life value to mark, and why
        if optimum.life.is_none()
            && let Some(reason) = app.params().system.table().and_then(Dp::no_life_reason)
        {
            lines.push(Line::from(Span::styled(format!("  {reason}"), muted)));
        }
    }
    let mut node = row("◆", Role::ExactMin, "node", curve.exact_min.value);
    if curve.exact_ties > 1 {
        node.push(Span::styled(format!(" ×{}", curve.exact_ties), muted));
    }
    lines.push(Line::from(node));
    let mut poly = row("◇", Role::PolyMin, "poly", curve.poly_score);
    let fit = [
        Span::styled(" fit ", muted),
        Span::raw(num(curve.poly.min.value, 4)),
    ];
    let used: usize = poly.iter().map(Span::width).sum();
    if used + fit.iter().map(Span::width).sum::<usize>() <= width {
        poly.extend(fit);
    }
    lines.push(Line::from(poly));
    let best = curve
        .samples
        .iter()
        .map(|p| p[1])
        .filter(|v| v.is_finite())
        .fold(f64::INFINITY, f64::min);
    if best.is_finite() && !compact {
        lines.push(Line::from(row("○", Role::BestSample, "sample", best)));
    }
    lines
}

/// A number in `digits` significant digits: the screen's plain digits at the full 6, the
/// figures' shorter style (an exponent for small magnitudes) below, so a narrow panel
/// shortens a number and keeps its exponent, never cuts its tail.
fn short(value: f64, digits: usize) -> String {
    if digits >= 6 {
        num(value, digits)
    } else {
        crate::present::format::number(value, digits, crate::present::format::FIGURE)
    }
}

/// A distance between two values: 3 digits, in the screen's plain style at the full form.
fn short_gap(value: f64, digits: usize) -> String {
    if digits >= 6 {
        num(value, 3)
    } else {
        short(value, digits.min(3))
    }
}

/// The first of the line's forms that fits `width` cells (the last if none does): its full
/// words and 6 digits, then terse words, then 4, 3 and 2 digits.
fn fitting(width: usize, line: impl Fn(usize, bool) -> Vec<Span<'static>>) -> Vec<Span<'static>> {
    let mut spans = Vec::new();
    for (digits, terse) in [(6, false), (6, true), (4, true), (3, true), (2, true)] {
        spans = line(digits, terse);
        if spans.iter().map(Span::width).sum::<usize>() <= width {
            break;
        }
    }
    spans
}
