//! A paper figure (`F`) in place of the chart.

use super::palette::{Palette, fit_line};
use super::plot::panel_box;
use super::spinner;
use crate::analysis::FigureName;
use crate::tui::app::App;
use ratatui::Frame;
use ratatui::layout::{Alignment, Constraint, Layout, Rect};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Paragraph, Wrap};

/// A paper figure (`F`) in place of the chart: its sheet's panels in a grid.
pub(super) fn draw(app: &App, frame: &mut Frame, area: Rect, palette: &Palette, name: FigureName) {
    // counted among the figures F cycles through on this system, as the status line counts
    let figures = crate::analysis::figures_on(app.params().system);
    let index = figures
        .iter()
        .position(|(_, f)| *f == name)
        .map_or(0, |i| i + 1);
    let mut title = vec![Span::styled(
        format!(" figure {} ({index}/{}) · ", name.name(), figures.len()),
        palette.highlight(),
    )];
    let whose = app.figure_params();
    let footer = Line::styled(
        format!(
            " {} · {} · F next · Esc back · e exports ",
            whose.describe(),
            whose.other_hint()
        ),
        palette.muted(),
    )
    .right_aligned();
    let Some(sheet) = app.shown_sheet() else {
        let text = match &app.latest().sheet {
            Some((built, Err(e))) if *built == name => vec![
                Line::styled(
                    format!("figure {} could not be built", name.name()),
                    palette.error(),
                ),
                Line::raw(e.to_string()),
            ],
            _ => vec![Line::styled(
                format!(
                    "{} building figure {} with {}…",
                    spinner(app),
                    name.name(),
                    whose.describe()
                ),
                palette.muted(),
            )],
        };
        let block = palette
            .block_fit(Line::from(title), area)
            .title_bottom(fit_line(
                footer.clone(),
                usize::from(area.width.saturating_sub(2)),
            ));
        let inner = block.inner(area);
        frame.render_widget(block, area);
        frame.render_widget(
            Paragraph::new(text)
                .alignment(Alignment::Center)
                .wrap(Wrap { trim: true }),
            inner.centered_vertically(Constraint::Length(3)),
        );
        return;
    };
    title.push(Span::styled(format!("{} ", sheet.title), palette.muted()));
    let block = palette
        .block_fit(Line::from(title), area)
        .title_bottom(fit_line(
            footer.clone(),
            usize::from(area.width.saturating_sub(2)),
        ));
    let inner = block.inner(area);
    frame.render_widget(block, area);
    let count = sheet.panels.len().max(1);
    let columns = sheet.columns.clamp(1, count);
    let rows = count.div_ceil(columns);
    let row_areas = inner.layout_vec(&Layout::vertical(vec![
        Constraint::Ratio(1, rows as u32);
        rows
    ]));
    for (r, row_area) in row_areas.iter().enumerate() {
        let cells = row_area.layout_vec(&Layout::horizontal(vec![
            Constraint::Ratio(
                1,
                columns as u32
            );
            columns
        ]));
        for (c, cell) in cells.iter().enumerate() {
            let Some(panel) = sheet.panels.get(r * columns + c) else {
                continue;
            };
            let title = Line::styled(format!(" {} ", panel.title), palette.highlight());
            panel_box(app, frame, *cell, panel, title, None, palette);
        }
    }
}
