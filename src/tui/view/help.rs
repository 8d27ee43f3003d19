//! The help overlay (`?`), generated from the keymap.

use super::palette::{Palette, fit_line};
use crate::command::keymap::{Binding, MOUSE, help_rows, keys_label};
use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Clear, Paragraph};

pub(super) fn draw(frame: &mut Frame, area: Rect, palette: &Palette) {
    // one column when it fits, else two; each column as wide as its own rows need; the
    // mouse's row under them all, aligned with the first column
    let rows = help_rows();
    let columns = if rows.len() as u16 + 4 <= area.height {
        1
    } else {
        2
    };
    let per_column = rows.len().div_ceil(columns);
    let chunks: Vec<&[&Binding]> = rows.chunks(per_column).collect();
    // each description's length, per column; a column is as wide as its longest key and text
    let lengths: Vec<Vec<usize>> = chunks
        .iter()
        .map(|chunk| {
            chunk
                .iter()
                .map(|b| b.description.chars().count())
                .collect()
        })
        .collect();
    let widths: Vec<(usize, usize)> = chunks
        .iter()
        .zip(&lengths)
        .map(|(chunk, texts)| {
            let keys = chunk.iter().map(|b| keys_label(b).chars().count()).max();
            (keys.unwrap_or(0), texts.iter().copied().max().unwrap_or(0))
        })
        .collect();
    // key, 2 spaces, description; 3 spaces between columns; 1 of padding each side
    let keys_total: usize =
        widths.iter().map(|(k, d)| k + 2 + d).sum::<usize>() + 3 * (columns - 1);
    let (mouse, mouse_text) = MOUSE;
    let mouse_keys = widths.first().map_or(0, |&(k, _)| k);
    let total = keys_total.max(mouse_keys + 2 + mouse_text.chars().count());
    let width = (total + 4).min(area.width as usize) as u16;
    // too narrow: the descriptions give up room where that cuts the fewest rows and end in
    // "…", so every key stays in sight
    let widths = narrowed(
        widths,
        &lengths,
        keys_total.saturating_sub(usize::from(width.saturating_sub(4))),
    );
    // a blank row above the keys when there is room
    let margin = u16::from(per_column as u16 + 4 <= area.height);
    let height = (per_column as u16 + 3 + margin).min(area.height);
    let popup = area.centered(Constraint::Length(width), Constraint::Length(height));
    frame.render_widget(Clear, popup);
    let block = palette
        .block(Line::styled(" keys ", palette.highlight()))
        .title_bottom(Line::styled(" ? or Esc closes ", palette.muted()).right_aligned())
        .style(palette.base());
    let inner = block.inner(popup).inner(ratatui::layout::Margin::new(1, 0));
    frame.render_widget(block, popup);
    let [_, inner, mouse_row] = inner.layout(&Layout::vertical([
        Constraint::Length(margin),
        Constraint::Fill(1),
        Constraint::Length(1),
    ]));
    let mouse_line = Line::from(vec![
        Span::styled(format!("{mouse:>mouse_keys$}"), palette.highlight()),
        Span::raw("  "),
        Span::raw(mouse_text),
    ]);
    frame.render_widget(
        Paragraph::new(fit_line(mouse_line, usize::from(mouse_row.width))),
        mouse_row,
    );
    let constraints: Vec<Constraint> = widths
        .iter()
        .enumerate()
        .map(|(i, (k, d))| {
            Constraint::Length((k + 2 + d + if i + 1 < columns { 3 } else { 0 }) as u16)
        })
        .collect();
    let areas = inner.layout_vec(&Layout::horizontal(constraints));
    for ((chunk, &(key_width, text_width)), column) in chunks.iter().zip(&widths).zip(areas) {
        let rows: Vec<Line> = chunk
            .iter()
            .map(|b| {
                Line::from(vec![
                    Span::styled(
                        format!("{:>key_width$}", keys_label(b)),
                        palette.highlight(),
                    ),
                    Span::raw("  "),
                    Span::raw(b.description),
                ])
            })
            .map(|line| fit_line(line, key_width + 2 + text_width))
            .collect();
        frame.render_widget(Paragraph::new(rows), column);
    }
}

/// The columns' (key, description) widths with `excess` cells taken from the descriptions,
/// a cell at a time from the column where that cuts the fewest rows not already cut.
fn narrowed(
    mut widths: Vec<(usize, usize)>,
    lengths: &[Vec<usize>],
    excess: usize,
) -> Vec<(usize, usize)> {
    for _ in 0..excess {
        let newly_cut = |(i, (_, d)): (usize, &(usize, usize))| {
            (
                lengths[i].iter().filter(|&&n| n == *d).count(),
                usize::MAX - d,
            )
        };
        let Some(i) = widths
            .iter()
            .enumerate()
            .filter(|(_, (_, d))| *d > 1)
            .min_by_key(|&(i, w)| newly_cut((i, w)))
            .map(|(i, _)| i)
        else {
            break;
        };
        widths[i].1 -= 1;
    }
    widths
}
