//! The figure's sizes, colours and fonts, scaled with its pixels, and the measure of text
//! set in them: plotters cannot measure text without a font library, so its width is
//! estimated, and text is wrapped and cut to fit by that estimate.

use crate::present::dashes::{Dashes, SharedDashes};
use crate::present::format;
use crate::present::look::Dash;
use crate::present::role::Role;
use crate::present::theme::{Color as ThemeColor, Theme};
use plotters::prelude::*;

/// Sizes (pixels) and colours, scaled with the figure.
pub(super) struct Style<'t> {
    pub(super) theme: &'t Theme,
    /// Lines, markers, margins: in proportion to the figure.
    scale: f64,
    /// Text, line widths and the room they take: shrink less than the figure, and no
    /// further than 0.8 of their full size (10 px tick labels) down to a 480 × 360 figure,
    /// so small exports stay readable.
    text: f64,
    /// Where the dash of the next lines is set.
    dashes: SharedDashes,
}

impl<'t> Style<'t> {
    pub(super) fn new(theme: &'t Theme, width: u32, height: u32, dashes: SharedDashes) -> Self {
        let scale = (width as f64 / 1200.0).min(height as f64 / 900.0).max(0.1);
        let text = if scale < 1.0 {
            scale.sqrt().max((2.0 * scale).min(0.8))
        } else {
            scale
        };
        Self {
            theme,
            scale,
            text,
            dashes,
        }
    }

    /// The dash of the lines drawn from now on.
    pub(super) fn dash(&self, dash: Dash) {
        let pattern: Vec<f64> = dash.pattern().iter().map(|v| v * self.text).collect();
        Dashes::set(&self.dashes, &pattern);
    }

    /// The rendered size of a font of `base` pixels at full size.
    pub(super) fn font_px(&self, base: f64) -> f64 {
        (base * self.text).max(4.0)
    }

    /// The rendered size of a bold font, widened to measure its text (bold runs wider).
    pub(super) fn bold_px(&self, base: f64) -> f64 {
        self.font_px(base) * 1.1
    }

    /// A length tied to text size, in pixels (never below 1).
    pub(super) fn tx(&self, base: f64) -> i32 {
        (base * self.text).round().max(1.0) as i32
    }

    /// A length in pixels at this scale (never below 1).
    pub(super) fn px(&self, base: f64) -> i32 {
        (base * self.scale).round().max(1.0) as i32
    }

    /// A font whose rendered size is `base` pixels at this scale (plotters' SVG backend
    /// writes `font-size` as the given size / 1.24).
    pub(super) fn font(&self, base: f64, color: RGBColor) -> TextStyle<'static> {
        let size = self.font_px(base) * 1.24;
        let mut style = TextStyle::from(("sans-serif", size).into_font());
        style.color = color.to_backend_color();
        style
    }

    pub(super) fn bold(&self, base: f64, color: RGBColor) -> TextStyle<'static> {
        let size = self.font_px(base) * 1.24;
        let mut style = TextStyle::from(("sans-serif", size, FontStyle::Bold).into_font());
        style.color = color.to_backend_color();
        style
    }

    pub(super) fn rgb(&self, color: ThemeColor) -> RGBColor {
        let (r, g, b) = color.rgb();
        RGBColor(r, g, b)
    }

    pub(super) fn role(&self, role: Role) -> RGBColor {
        self.rgb(self.theme.role(role))
    }

    /// Axis lines and tick labels: most of the way from the muted colour to the
    /// foreground, dark enough to read in print.
    pub(super) fn ink(&self) -> RGBColor {
        let (a, b) = (self.theme.muted.rgb(), self.theme.foreground.rgb());
        let mix = |m: u8, f: u8| ((m as f64) * 0.3 + (f as f64) * 0.7).round() as u8;
        RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
    }

    pub(super) fn fg(&self) -> RGBColor {
        self.rgb(self.theme.foreground)
    }

    /// Grid lines: the muted colour faded most of the way into the background.
    pub(super) fn grid(&self) -> RGBColor {
        let (a, b) = (self.theme.muted.rgb(), self.theme.background.rgb());
        let mix = |m: u8, g: u8| ((m as f64) * 0.22 + (g as f64) * 0.78).round() as u8;
        RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
    }
}

/// A rough width of text in pixels (sans-serif averages a little over half an em).
pub(super) fn text_width(text: &str, size: f64) -> i32 {
    (text.chars().count() as f64 * size * 0.53).ceil() as i32
}

/// The text, cut with an ellipsis to be no wider than `width` pixels.
pub(super) fn fit(text: &str, size: f64, width: i32) -> String {
    if text_width(text, size) <= width {
        return text.to_string();
    }
    let mut out: String = text
        .chars()
        .scan(String::new(), |prefix, c| {
            prefix.push(c);
            (text_width(prefix, size) + text_width("…", size) <= width).then_some(c)
        })
        .collect();
    out = out.trim_end().to_string();
    out.push('…');
    out
}

/// Words into at most `max_lines` lines no wider than `width` pixels, the last cut with
/// an ellipsis if the words do not fit.
pub(super) fn wrap_words(text: &str, size: f64, width: i32, max_lines: usize) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    for word in text.split(' ') {
        match lines.last_mut() {
            Some(line) if text_width(&format!("{line} {word}"), size) <= width => {
                line.push(' ');
                line.push_str(word);
            }
            _ => lines.push(word.to_string()),
        }
    }
    if lines.len() > max_lines.max(1) {
        let rest = lines.split_off(max_lines.max(1) - 1).join(" ");
        lines.push(rest);
    }
    if let Some(last) = lines.last_mut() {
        *last = fit(last, size, width);
    }
    lines
}

/// Items joined by " · " into lines no wider than `width` pixels (an item wider than a
/// line on its own is cut with an ellipsis).
pub(super) fn wrap(items: &[String], size: f64, width: i32) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    for item in items {
        match lines.last_mut() {
            Some(line) if text_width(&format!("{line}  ·  {item}"), size) <= width => {
                line.push_str("  ·  ");
                line.push_str(item);
            }
            _ => lines.push(fit(item, size, width)),
        }
    }
    lines
}

/// A number in at most 4 significant digits, without trailing zeros (the figures' style).
pub(super) fn number(v: f64) -> String {
    format::number(v, 4, format::FIGURE)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_short() {
        assert_eq!(number(0.5), "0.5");
        assert_eq!(number(-4.99999), "-5");
        assert_eq!(number(200.0), "200");
        assert_eq!(number(0.0123456), "0.01235");
        assert_eq!(number(f64::NAN), "–");
    }
}
