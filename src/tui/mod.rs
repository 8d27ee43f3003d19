//! The interactive explorer: app state and update (keys in, state out), a pure view, a
//! worker thread for heavy computation (its kinds of work in `jobs`), and the terminal loop
//! around them.

pub mod app;
pub mod colors;
pub mod error;
pub mod export;
pub mod jobs;
pub mod keymap;
pub mod picture;
pub mod script;
pub mod slot;
pub mod terminal;
pub mod view;
pub mod worker;

pub use crate::command::keymap::Action;
pub use app::{App, Command, Options};
pub use error::ExplorerError;
pub use keymap::action_for;
pub use terminal::run;

use ratatui::buffer::Buffer;

/// A buffer as plain text, one line per row (snapshots, `--snapshot`).
pub fn buffer_text(buffer: &Buffer) -> String {
    let area = buffer.area;
    let mut text = String::with_capacity(usize::from(area.width + 1) * usize::from(area.height));
    for y in area.top()..area.bottom() {
        let mut skip = 0;
        for x in area.left()..area.right() {
            if skip > 0 {
                skip -= 1;
                continue;
            }
            let symbol = buffer[(x, y)].symbol();
            // a wide character covers the cells after it
            skip = unicode_width(symbol).saturating_sub(1);
            text.push_str(symbol);
        }
        let trimmed = text.trim_end_matches(' ').len();
        text.truncate(trimmed);
        text.push('\n');
    }
    text
}

fn unicode_width(symbol: &str) -> usize {
    use ratatui::text::Span;
    Span::raw(symbol).width()
}
