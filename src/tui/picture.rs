//! A picture of the explorer: the cells of a rendered screen as an SVG, each character at
//! its cell (so the grid holds whatever monospace font the viewer has), runs of one
//! background as one rectangle, runs of one style as one text element. The README's picture
//! is made this way from a key script, so it shows the screen the code draws today.

use super::colors;
use crate::present::theme::Theme;
use ratatui::buffer::Buffer;
use ratatui::style::{Color, Modifier};
use std::fmt::Write;

/// A cell's size in pixels, and the font size that fills it.
const CELL_W: f64 = 9.0;
const CELL_H: f64 = 18.0;
const FONT: f64 = 15.0;

/// One cell as the picture paints it.
#[derive(Clone, Copy, PartialEq, Eq)]
struct Look {
    fg: (u8, u8, u8),
    bg: (u8, u8, u8),
    bold: bool,
}

/// The screen as an SVG document; the terminal's own colours (`Reset`) are the theme's
/// foreground and background.
pub fn svg(buffer: &Buffer, theme: &Theme) -> String {
    let area = buffer.area;
    let (width, height) = (
        f64::from(area.width) * CELL_W,
        f64::from(area.height) * CELL_H,
    );
    let mut out = String::new();
    let _ = writeln!(
        out,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" viewBox="0 0 {width} {height}" font-family="DejaVu Sans Mono, Menlo, Consolas, monospace" font-size="{FONT}" xml:space="preserve">"#
    );
    let (fg, bg) = (theme.foreground.rgb(), theme.background.rgb());
    let _ = writeln!(
        out,
        r#"<rect width="100%" height="100%" fill="{}"/>"#,
        hex(bg)
    );
    for y in area.top()..area.bottom() {
        let looks: Vec<(Look, &str)> = (area.left()..area.right())
            .map(|x| {
                let cell = &buffer[(x, y)];
                let mut look = Look {
                    fg: rgb(cell.fg, fg),
                    bg: rgb(cell.bg, bg),
                    bold: cell.modifier.contains(Modifier::BOLD),
                };
                if cell.modifier.contains(Modifier::REVERSED) {
                    std::mem::swap(&mut look.fg, &mut look.bg);
                }
                (look, cell.symbol())
            })
            .collect();
        let top = f64::from(y - area.top()) * CELL_H;
        for (start, len, look) in runs(&looks, |a, b| a.bg == b.bg) {
            if look.bg != bg {
                let _ = writeln!(
                    out,
                    r#"<rect x="{}" y="{top}" width="{}" height="{CELL_H}" fill="{}"/>"#,
                    start as f64 * CELL_W,
                    len as f64 * CELL_W,
                    hex(look.bg)
                );
            }
        }
        let baseline = top + CELL_H * 0.75;
        for (start, len, look) in runs(&looks, |a, b| a.fg == b.fg && a.bold == b.bold) {
            let cells = &looks[start..start + len];
            // trailing blanks draw nothing
            let len = len
                - cells
                    .iter()
                    .rev()
                    .take_while(|(_, s)| s.trim().is_empty())
                    .count();
            if len == 0 {
                continue;
            }
            let cells = &cells[..len];
            let weight = if look.bold {
                r#" font-weight="bold""#
            } else {
                ""
            };
            // one element per word of ASCII, every character at its cell (x per character;
            // no textLength, which resvg applies to each character an x list starts anew,
            // stretching it over the run's width; librsvg 2.54 honours neither and lays
            // the word out in the font's own advance, a monospace font's 0.6 em: 9 px); no
            // spaces in any element (a browser collapses them, xml:space or not); every other
            // character (box drawing, braille, symbols) an element of its own, held to its
            // cell, so no viewer and no fallback font of other widths can run a line past
            // its panel
            let _ = writeln!(out, r#"<g fill="{}"{weight}>"#, hex(look.fg));
            // braille (the charts) as its dots, one path for the run: no viewer needs a
            // font with braille patterns, and the dots sit where the terminal puts them
            let mut dots = String::new();
            for (from, to) in words(cells) {
                let word = &cells[from..to];
                if let [(_, symbol)] = word
                    && let Some(pattern) = braille(symbol)
                {
                    braille_dots(&mut dots, (start + from) as f64 * CELL_W, top, pattern);
                } else if word.iter().all(|(_, s)| s.is_ascii()) {
                    let _ = writeln!(
                        out,
                        r#"<text x="{}" y="{baseline}">{}</text>"#,
                        xs_of(start + from, word.len()),
                        text_of(word)
                    );
                } else {
                    let _ = writeln!(
                        out,
                        r#"<text x="{}" y="{baseline}" textLength="{CELL_W}" lengthAdjust="spacingAndGlyphs">{}</text>"#,
                        (start + from) as f64 * CELL_W,
                        text_of(word)
                    );
                }
            }
            if !dots.is_empty() {
                let _ = writeln!(out, r#"<path d="{dots}"/>"#);
            }
            out.push_str("</g>\n");
        }
    }
    out.push_str("</svg>\n");
    out
}

/// The dots of a braille pattern character (U+2801 to U+28FF) as its 8-bit pattern.
fn braille(symbol: &str) -> Option<u8> {
    let mut chars = symbol.chars();
    let c = chars.next()?;
    let code = u32::from(c).checked_sub(0x2800)?;
    (chars.next().is_none() && (1..=0xFF).contains(&code)).then_some(code as u8)
}

/// A braille cell's dots as small squares appended to a path: two columns of four, bit k
/// of the pattern for Unicode's dot k + 1 (dots 1 to 3 and 7 down the left column, 4 to 6
/// and 8 down the right).
fn braille_dots(path: &mut String, x: f64, y: f64, pattern: u8) {
    const PLACES: [(u8, u8); 8] = [
        (0, 0),
        (0, 1),
        (0, 2),
        (1, 0),
        (1, 1),
        (1, 2),
        (0, 3),
        (1, 3),
    ];
    let side = 2.0;
    for (bit, (column, row)) in PLACES.iter().enumerate() {
        if pattern & (1 << bit) != 0 {
            let cx = x + CELL_W * (0.25 + 0.5 * f64::from(*column));
            let cy = y + CELL_H * (0.125 + 0.25 * f64::from(*row));
            let _ = write!(
                path,
                "M{} {}h{side}v{side}h-{side}z",
                cx - side / 2.0,
                cy - side / 2.0
            );
        }
    }
}

/// The words of a run of cells, as (from, to) ranges: maximal stretches of printable ASCII,
/// and every other character alone; blanks separate them and belong to none.
fn words(cells: &[(Look, &str)]) -> Vec<(usize, usize)> {
    let mut out: Vec<(usize, usize)> = Vec::new();
    for (i, (_, symbol)) in cells.iter().enumerate() {
        if symbol.trim().is_empty() {
            continue;
        }
        match out.last_mut() {
            Some((_, to)) if *to == i && symbol.is_ascii() && cells[i - 1].1.is_ascii() => {
                *to = i + 1;
            }
            _ => out.push((i, i + 1)),
        }
    }
    out
}

/// The x of each of `len` cells from `start`, as an SVG list.
fn xs_of(start: usize, len: usize) -> String {
    (start..start + len)
        .map(|i| (i as f64 * CELL_W).to_string())
        .collect::<Vec<_>>()
        .join(" ")
}

/// The cells' characters, escaped (an empty symbol, a wide character's second cell, as a
/// space).
fn text_of(cells: &[(Look, &str)]) -> String {
    let mut text = String::new();
    for (_, symbol) in cells {
        escape_into(&mut text, if symbol.is_empty() { " " } else { symbol });
    }
    text
}

/// Maximal runs of neighbouring cells that `same` groups: (start, length, look).
fn runs(looks: &[(Look, &str)], same: impl Fn(&Look, &Look) -> bool) -> Vec<(usize, usize, Look)> {
    let mut out: Vec<(usize, usize, Look)> = Vec::new();
    for (i, (look, _)) in looks.iter().enumerate() {
        match out.last_mut() {
            Some((_, len, last)) if same(last, look) => *len += 1,
            _ => out.push((i, 1, *look)),
        }
    }
    out
}

fn escape_into(out: &mut String, text: &str) {
    for c in text.chars() {
        match c {
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '&' => out.push_str("&amp;"),
            c => out.push(c),
        }
    }
}

fn hex((r, g, b): (u8, u8, u8)) -> String {
    format!("#{r:02x}{g:02x}{b:02x}")
}

/// A cell's colour as RGB (xterm's values), `Reset` the given default.
fn rgb(color: Color, default: (u8, u8, u8)) -> (u8, u8, u8) {
    colors::rgb(color).unwrap_or(default)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_256_palette_is_xterms() {
        assert_eq!(rgb(Color::Indexed(16), (1, 1, 1)), (0, 0, 0));
        assert_eq!(rgb(Color::Indexed(75), (1, 1, 1)), (95, 175, 255));
        assert_eq!(rgb(Color::Indexed(231), (1, 1, 1)), (255, 255, 255));
        assert_eq!(rgb(Color::Indexed(232), (1, 1, 1)), (8, 8, 8));
        assert_eq!(rgb(Color::Indexed(255), (1, 1, 1)), (238, 238, 238));
        assert_eq!(rgb(Color::Indexed(9), (1, 1, 1)), (255, 0, 0));
        assert_eq!(rgb(Color::Reset, (1, 2, 3)), (1, 2, 3));
    }

    #[test]
    fn braille_is_drawn_as_its_dots() {
        assert_eq!(braille("⠁"), Some(1));
        assert_eq!(braille("⣿"), Some(0xFF));
        // the blank pattern, other characters and longer symbols are text
        assert_eq!(braille("\u{2800}"), None);
        assert_eq!(braille("a"), None);
        assert_eq!(braille("⠁⠁"), None);
        let mut path = String::new();
        // dot 1 (top left) and dot 8 (bottom right)
        braille_dots(&mut path, 0.0, 0.0, 0b1000_0001);
        assert_eq!(path, "M1.25 1.25h2v2h-2zM5.75 14.75h2v2h-2z");
    }

    #[test]
    fn cells_become_rectangles_and_placed_text() {
        use ratatui::layout::Rect;
        use ratatui::style::Style;
        let theme = Theme::builtin("default").unwrap();
        let mut buffer = Buffer::empty(Rect::new(0, 0, 6, 2));
        buffer.set_string(0, 0, "a<b", Style::new().fg(Color::Rgb(1, 2, 3)));
        let reversed = Style::new()
            .fg(Color::Rgb(9, 9, 9))
            .bg(Color::Rgb(7, 7, 7))
            .add_modifier(Modifier::REVERSED | Modifier::BOLD);
        buffer.set_string(2, 1, "xy", reversed);
        let svg = svg(&buffer, &theme);
        assert!(svg.contains(r#"width="54" height="36""#), "{svg}");
        // three characters, each at its cell, escaped, in their colour
        assert!(
            svg.contains(
                r##"<g fill="#010203">
<text x="0 9 18" y="13.5">a&lt;b</text>
</g>"##
            ),
            "{svg}"
        );
        // reversed: the foreground is the cell's background, the rectangle its foreground
        assert!(
            svg.contains(r##"<rect x="18" y="18" width="18" height="18" fill="#090909"/>"##),
            "{svg}"
        );
        assert!(
            svg.contains(
                r##"<g fill="#070707" font-weight="bold">
<text x="18 27" y="31.5">xy</text>"##
            ),
            "{svg}"
        );
        // blank cells draw nothing: one background, one rectangle, two words of text
        assert_eq!(svg.matches("<rect").count(), 2);
        assert_eq!(svg.matches("<text").count(), 2);
    }
}
