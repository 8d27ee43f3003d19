//! The two status lines: the episode and the last decision, then work in flight and the last message.

use super::names::controller_name;
use super::palette::{Palette, fit_line};
use super::{num, spinner};
use crate::engine::control::Diagnostics;
use crate::tui::app::{App, Prompt, PromptFor};
use crate::tui::worker::Kind as Work;
use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::{Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::Paragraph;

pub(super) fn millis(app: &App, d: Option<std::time::Duration>) -> String {
    match d {
        _ if app.options().deterministic => "-- ms".into(),
        Some(d) => format!("{:.1} ms", d.as_secs_f64() * 1e3),
        None => "-".into(),
    }
}

pub(super) fn draw(app: &App, frame: &mut Frame, area: Rect, palette: &Palette) {
    let [first, second] = area.layout(&Layout::vertical([
        Constraint::Length(1),
        Constraint::Length(1),
    ]));
    let episode = app.episode();
    let sep = || Span::styled(" · ", palette.muted());
    let (state, state_style) = if episode.terminated {
        ("terminated", palette.error())
    } else if episode.truncated() {
        ("truncated", palette.highlight())
    } else if app.is_running() {
        ("running", palette.fg(app.theme().exact_min))
    } else {
        ("paused", palette.muted())
    };
    let mut spans = vec![
        Span::styled("step ", palette.muted()),
        Span::raw(format!(
            "{}/{}",
            episode.steps(),
            episode.model.max_episode_steps()
        )),
        sep(),
        Span::styled("reward ", palette.muted()),
        Span::raw(num(episode.reward(), 6)),
        sep(),
        Span::styled(state, state_style),
        sep(),
        Span::styled(controller_name(app.params().controller), palette.muted()),
    ];
    if let Some(decision) = app.last_decision() {
        spans.push(sep());
        spans.push(Span::styled("last ", palette.muted()));
        spans.push(Span::styled(
            app.action_name(decision.action),
            palette.highlight(),
        ));
        match &decision.diagnostics {
            Diagnostics::Dp { value, .. } => {
                spans.push(Span::styled("  V* ", palette.muted()));
                spans.push(Span::raw(num(*value, 5)));
            }
            Diagnostics::Approx { q } => {
                for (a, v) in q.iter().enumerate() {
                    spans.push(Span::styled(
                        format!("  Q({}) ", app.action_name(a as u8)),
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
                spans.push(Span::raw(app.digits_text(planned)));
                if *replanned {
                    spans.push(Span::styled(" (new)", palette.muted()));
                }
            }
            Diagnostics::Bound {
                min,
                planned,
                replanned,
            } => {
                spans.push(Span::styled("  min S ", palette.muted()));
                spans.push(Span::raw(num(min.value, 5)));
                spans.push(Span::styled(
                    if min.certified {
                        " certified".to_string()
                    } else {
                        format!(" ∈ [{}, …] budget spent", num(min.lower, 5))
                    },
                    palette.muted(),
                ));
                spans.push(Span::styled(" plan ", palette.muted()));
                spans.push(Span::raw(app.digits_text(planned)));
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
    spans.push(Span::raw(millis(app, app.latest().curve_time)));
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
    // still too wide (80 columns, the exact controller's plan): the controller's name goes
    // (the parameters panel shows it), then the line ends in an ellipsis
    if width(&spans) > first.width as usize {
        let name = controller_name(app.params().controller);
        if let Some(i) = spans.iter().position(|s| s.content == name) {
            spans.drain(i - 1..=i);
        }
    }
    let line = fit_line(Line::from(spans), usize::from(first.width));
    frame.render_widget(Paragraph::new(line), first);

    if let Some(prompt) = app.prompt() {
        draw_prompt(app, frame, second, palette, prompt);
        return;
    }
    let mut work: Vec<String> = Vec::new();
    if app.busy_with(Work::Decide) {
        work.push(match app.queued_steps() {
            0 => "decision".into(),
            1 => "decision, 1 more step queued".into(),
            n => format!("decision, {n} more steps queued"),
        });
    }
    if app.busy_with(Work::Curve) {
        work.push("curve".into());
    }
    if app.busy_with(Work::Fine) {
        work.push("zoom nodes".into());
    }
    if app.busy_with(Work::SelfSim) {
        work.push("self-similarity".into());
    }
    if app.busy_with(Work::Figure) {
        work.push("figure".into());
    }
    if app.busy_with(Work::Basin) {
        work.push("basin map".into());
    }
    if app.busy_with(Work::Search) {
        work.push("min S".into());
    }
    let mut message = Vec::new();
    if !work.is_empty() {
        // the work in flight and the last message are two sentences: a separator between
        // them, so "computing figure" never reads on into "figure episodes"
        let sep = if app.status().text.is_empty() {
            ""
        } else {
            " · "
        };
        message.push(Span::styled(
            format!("{} computing {}", spinner(app), work.join(", ")),
            palette.highlight(),
        ));
        message.push(Span::styled(sep, palette.muted()));
    }
    message.push(Span::styled(
        app.status().text.clone(),
        if app.status().is_error {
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
    let message = fit_line(Line::from(message), usize::from(left.width));
    frame.render_widget(Paragraph::new(message), left);
    frame.render_widget(Paragraph::new(hint), right);
}

/// The prompt line of `e` in place of the message line: the path being edited (scrolled to
/// keep the cursor in view, the terminal's cursor on it), then the last message (how to
/// answer, or why the last path was refused).
fn draw_prompt(app: &App, frame: &mut Frame, area: Rect, palette: &Palette, prompt: &Prompt) {
    let label = match prompt.purpose {
        PromptFor::Export => Span::styled("export to ", palette.highlight()),
        PromptFor::Param(param) => Span::styled(format!("{} ", param.name()), palette.highlight()),
    };
    let status = app.status();
    let message = Span::styled(
        format!(" {}", status.text),
        if status.is_error {
            palette.error()
        } else {
            palette.muted()
        },
    );
    // the path as wide as it is (at least 12 cells), the message the rest: a refusal is
    // read whole beside a path of usual length
    let room = area.width.saturating_sub(label.width() as u16);
    let path = (prompt.input.value().chars().count() as u16 + 1).clamp(12, room.max(12));
    let [left, field, right] = area.layout(&Layout::horizontal([
        Constraint::Length(label.width() as u16),
        Constraint::Length(path.min(room.saturating_sub(24).max(12))),
        Constraint::Min(0),
    ]));
    let width = usize::from(field.width.saturating_sub(1));
    let scroll = prompt.input.visual_scroll(width);
    frame.render_widget(Paragraph::new(Line::from(label)), left);
    frame.render_widget(
        Paragraph::new(prompt.input.value())
            .style(palette.highlight().add_modifier(Modifier::UNDERLINED))
            .scroll((0, scroll as u16)),
        field,
    );
    let message = fit_line(Line::from(message), usize::from(right.width));
    frame.render_widget(Paragraph::new(message), right);
    let cursor = prompt.input.visual_cursor().saturating_sub(scroll) as u16;
    frame.set_cursor_position((field.x + cursor.min(field.width.saturating_sub(1)), field.y));
}
