//! The parameters panel: every parameter, the selected one highlighted.

use super::palette::Palette;
use crate::tui::app::{App, PARAMS};
use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::{Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::Paragraph;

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
    let block = palette.block(title).title_bottom(footer);
    let inner = block.inner(area);
    frame.render_widget(block, area);
    let rows: Vec<Line> = PARAMS
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let selected = i == app.selected();
            let (mark, name_style, value_style) = if selected {
                let style = palette.highlight().add_modifier(Modifier::REVERSED);
                ("▶ ", style, style)
            } else {
                ("  ", palette.muted(), Style::new())
            };
            Line::from(vec![
                Span::styled(mark, palette.highlight()),
                Span::styled(format!("{:<11}", p.name()), name_style),
                Span::styled(format!(" {} ", p.value(app.params())), value_style),
            ])
        })
        .collect();
    frame.render_widget(Paragraph::new(rows), inner);
}
