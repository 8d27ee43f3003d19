//! The parameters panel: every parameter, the selected one highlighted; on a short
//! terminal the rows scroll to keep the selected one in view (a scrollbar says where).

use super::palette::{Palette, fit_line};
use crate::tui::app::{App, PARAMS};
use ratatui::Frame;
use ratatui::layout::{Margin, Position, Rect};
use ratatui::style::{Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Paragraph, Scrollbar, ScrollbarOrientation, ScrollbarState};

pub(super) fn draw(app: &App, frame: &mut Frame, area: Rect, palette: &Palette) {
    let title = Line::from(vec![
        Span::styled(" parameters ", palette.highlight()),
        Span::styled("↑↓ select · +- change ", palette.muted()),
    ]);
    let footer = Line::styled(
        format!(
            " theme {} · marker {} ",
            app.theme().name,
            app.marker().name()
        ),
        palette.muted(),
    )
    .right_aligned();
    let width = usize::from(area.width.saturating_sub(2));
    let block = palette
        .block_fit(title, area)
        .title_bottom(fit_line(footer, width));
    frame.render_widget(block, area);
    let Rows {
        inner,
        first,
        visible,
    } = rows(app, area);
    let rows: Vec<Line> = PARAMS
        .iter()
        .enumerate()
        .skip(first)
        .take(visible)
        .map(|(i, p)| {
            let selected = i == app.selected();
            let (mark, name_style, value_style) = if selected {
                let style = palette.highlight().add_modifier(Modifier::REVERSED);
                ("▶ ", style, style)
            } else {
                ("  ", palette.muted(), Style::new())
            };
            let line = Line::from(vec![
                Span::styled(mark, palette.highlight()),
                Span::styled(format!("{:<11}", p.name()), name_style),
                Span::styled(format!(" {} ", p.value(app.params())), value_style),
            ]);
            fit_line(line, usize::from(inner.width))
        })
        .collect();
    frame.render_widget(Paragraph::new(rows), inner);
    if visible < PARAMS.len() {
        // where the rows shown are among all of them, on the right border
        let mut state = ScrollbarState::new(PARAMS.len() - visible + 1).position(first);
        frame.render_stateful_widget(
            Scrollbar::new(ScrollbarOrientation::VerticalRight)
                .begin_symbol(Some("▲"))
                .end_symbol(Some("▼"))
                .style(palette.muted()),
            area.inner(Margin {
                vertical: 1,
                horizontal: 0,
            }),
            &mut state,
        );
    }
}

/// Where the rows go in the panel's `area` and which of them are shown.
struct Rows {
    /// Inside the border.
    inner: Rect,
    /// The index of the first parameter shown, on the inner area's top row.
    first: usize,
    /// How many are shown.
    visible: usize,
}

/// The rows that fit, scrolled so the selected one is among them (drawing and the mouse
/// both ask here).
fn rows(app: &App, area: Rect) -> Rows {
    let inner = Block::bordered().inner(area);
    let visible = usize::from(inner.height).min(PARAMS.len());
    Rows {
        inner,
        first: first_row(app.selected(), visible, PARAMS.len()),
        visible,
    }
}

/// The parameter on the panel's row under `at` (none on the border or below the last).
pub(super) fn row_at(app: &App, area: Rect, at: Position) -> Option<usize> {
    let Rows {
        inner,
        first,
        visible,
    } = rows(app, area);
    if !inner.contains(at) {
        return None;
    }
    let offset = usize::from(at.y - inner.y);
    (offset < visible).then_some(first + offset)
}

/// The first row shown of `count` when `visible` fit: the selected row stays in view, with
/// a row of context beyond it where there is one.
pub fn first_row(selected: usize, visible: usize, count: usize) -> usize {
    if visible >= count || visible == 0 {
        return 0;
    }
    let context = usize::from(visible >= 3);
    let lowest = (selected + 1 + context).saturating_sub(visible);
    lowest.min(count - visible)
}
