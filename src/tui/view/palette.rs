//! The theme's colours as ratatui styles.

use crate::present::figure::Role;
use crate::present::theme::{Color as ThemeColor, Theme};
use crate::tui::colors::Colors;
use ratatui::layout::Rect;
use ratatui::style::{Color, Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, BorderType};

/// The theme's colours as ratatui styles, at the terminal's colour depth (no colour at all
/// under `NO_COLOR`).
pub struct Palette<'a> {
    theme: &'a Theme,
    colors: Colors,
    pub(super) no_color: bool,
}

impl<'a> Palette<'a> {
    pub fn new(theme: &'a Theme, colors: Colors) -> Self {
        Self {
            theme,
            colors,
            no_color: colors == Colors::None,
        }
    }

    fn color(&self, c: ThemeColor) -> Color {
        self.colors.convert(c)
    }

    pub fn fg(&self, c: ThemeColor) -> Style {
        if self.no_color {
            Style::new()
        } else {
            Style::new().fg(self.color(c))
        }
    }

    /// A canvas colour (Reset under NO_COLOR).
    pub fn paint(&self, c: ThemeColor) -> Color {
        self.color(c)
    }

    pub fn base(&self) -> Style {
        if self.no_color {
            Style::new()
        } else {
            Style::new()
                .fg(self.color(self.theme.foreground))
                .bg(self.color(self.theme.background))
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
