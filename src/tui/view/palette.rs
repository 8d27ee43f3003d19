//! The theme's colours as ratatui styles.

use crate::present::figure::Role;
use crate::present::theme::{Ansi, Color as ThemeColor, Theme};
use ratatui::layout::Rect;
use ratatui::style::{Color, Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, BorderType};

/// The theme's colours as ratatui styles (or no colour at all under `NO_COLOR`).
pub struct Palette<'a> {
    theme: &'a Theme,
    pub(super) no_color: bool,
}

pub fn color(c: ThemeColor) -> Color {
    match c {
        ThemeColor::Rgb(r, g, b) => Color::Rgb(r, g, b),
        ThemeColor::Ansi(a) => match a {
            Ansi::Black => Color::Black,
            Ansi::Red => Color::Red,
            Ansi::Green => Color::Green,
            Ansi::Yellow => Color::Yellow,
            Ansi::Blue => Color::Blue,
            Ansi::Magenta => Color::Magenta,
            Ansi::Cyan => Color::Cyan,
            Ansi::Gray => Color::Gray,
            Ansi::DarkGray => Color::DarkGray,
            Ansi::LightRed => Color::LightRed,
            Ansi::LightGreen => Color::LightGreen,
            Ansi::LightYellow => Color::LightYellow,
            Ansi::LightBlue => Color::LightBlue,
            Ansi::LightMagenta => Color::LightMagenta,
            Ansi::LightCyan => Color::LightCyan,
            Ansi::White => Color::White,
        },
    }
}

impl<'a> Palette<'a> {
    pub fn new(theme: &'a Theme, no_color: bool) -> Self {
        Self { theme, no_color }
    }

    pub fn fg(&self, c: ThemeColor) -> Style {
        if self.no_color {
            Style::new()
        } else {
            Style::new().fg(color(c))
        }
    }

    /// A canvas colour (Reset under NO_COLOR).
    pub fn paint(&self, c: ThemeColor) -> Color {
        if self.no_color {
            Color::Reset
        } else {
            color(c)
        }
    }

    pub fn base(&self) -> Style {
        if self.no_color {
            Style::new()
        } else {
            Style::new()
                .fg(color(self.theme.foreground))
                .bg(color(self.theme.background))
        }
    }

    pub fn muted(&self) -> Style {
        self.fg(self.theme.muted)
    }

    pub fn highlight(&self) -> Style {
        self.fg(self.theme.highlight).add_modifier(Modifier::BOLD)
    }

    pub fn error(&self) -> Style {
        self.fg(self.theme.error).add_modifier(Modifier::BOLD)
    }

    pub fn role(&self, role: Role) -> Style {
        self.fg(self.theme.role(role))
    }

    pub fn block(&self, title: Line<'static>) -> Block<'static> {
        Block::bordered()
            .border_type(BorderType::Rounded)
            .border_style(self.muted())
            .title(title)
    }

    /// A bordered box over `area`, its title cut with "…" to fit between the corners.
    pub fn block_fit(&self, title: Line<'static>, area: Rect) -> Block<'static> {
        self.block(fit_line(title, usize::from(area.width.saturating_sub(2))))
    }
}

/// The line, cut with "…" (in the style of the text it cuts) to be at most `width` cells.
pub fn fit_line(line: Line<'static>, width: usize) -> Line<'static> {
    if line.width() <= width {
        return line;
    }
    let room = width.saturating_sub(1);
    let mut used = 0;
    let mut spans: Vec<Span<'static>> = Vec::new();
    let alignment = line.alignment;
    let mut last_style = line.style;
    for span in line.spans {
        last_style = span.style;
        if used + span.width() <= room {
            used += span.width();
            spans.push(span);
            continue;
        }
        let mut text = String::new();
        for c in span.content.chars() {
            let w = Span::raw(c.to_string()).width();
            if used + w > room {
                break;
            }
            used += w;
            text.push(c);
        }
        let text = text.trim_end().to_string();
        spans.push(Span::styled(text, span.style));
        break;
    }
    if width > 0 {
        spans.push(Span::styled("…", last_style));
    }
    let mut out = Line::from(spans);
    out.alignment = alignment;
    out
}
