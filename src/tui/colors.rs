//! How many colours the terminal shows, and the theme's colours brought down to that.
//!
//! Themes are written in 24-bit colour; a terminal that does not announce it (`COLORTERM`
//! unset, `TERM=xterm-256color`, a plain `xterm`, a Linux console) would show the escape
//! codes approximated by its own rules, or not at all. So the explorer asks the environment
//! once (`NO_COLOR`, `FORCE_COLOR`, `COLORTERM`, `TERM`, as `ls`, `bat` and the
//! `supports-color` crates read them) and draws every colour at the depth the terminal has: the nearest of the 256
//! xterm colours, or of the 16 ANSI colours (xterm's values, as the SVG output uses).

use crate::present::theme::{ANSI_NAMES, Ansi, Color as ThemeColor};
use anstyle::RgbColor;
use anstyle_lossy::palette::Palette;
use ratatui::style::Color;

/// The colours a terminal can show.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub enum Colors {
    /// None at all (`NO_COLOR`, `TERM=dumb`): the terminal's own colours, styles only.
    None,
    /// The 16 ANSI colours.
    Ansi16,
    /// The xterm 256-colour palette.
    Ansi256,
    /// 24-bit colour.
    #[default]
    TrueColor,
}

impl Colors {
    /// What the environment announces about the terminal.
    pub fn detect() -> Self {
        Self::from_env(|name| std::env::var(name).ok())
    }

    /// The depth the variables announce, in the order the conventions rank them:
    /// `NO_COLOR` (not empty: none, <https://no-color.org>); `FORCE_COLOR` 0-3 (none, 16,
    /// 256, 24-bit; also `true`/`false`); `TERM=dumb` (none); `COLORTERM=truecolor|24bit` or a
    /// `TERM` ending in `direct`/`truecolor` (24-bit); a `TERM` with `256` (256); else 16.
    pub fn from_env(var: impl Fn(&str) -> Option<String>) -> Self {
        if var("NO_COLOR").is_some_and(|v| !v.is_empty()) {
            return Colors::None;
        }
        match var("FORCE_COLOR").as_deref() {
            Some("0" | "false") => return Colors::None,
            Some("1" | "true" | "") => return Colors::Ansi16,
            Some("2") => return Colors::Ansi256,
            Some("3") => return Colors::TrueColor,
            _ => {}
        }
        let term = var("TERM").unwrap_or_default();
        if term == "dumb" {
            return Colors::None;
        }
        let colorterm = var("COLORTERM").unwrap_or_default();
        if matches!(colorterm.as_str(), "truecolor" | "24bit")
            || term.ends_with("direct")
            || term.ends_with("truecolor")
        {
            Colors::TrueColor
        } else if term.contains("256") {
            Colors::Ansi256
        } else {
            Colors::Ansi16
        }
    }

    /// How the help and the status line name the depth.
    pub fn name(self) -> &'static str {
        match self {
            Colors::None => "no colour",
            Colors::Ansi16 => "16 colours",
            Colors::Ansi256 => "256 colours",
            Colors::TrueColor => "24-bit colour",
        }
    }

    /// A theme colour as this terminal can show it (`Reset`, the terminal's own, when it
    /// shows none). ANSI names stay themselves at every depth.
    pub fn convert(self, c: ThemeColor) -> Color {
        match (self, c) {
            (Colors::None, _) => Color::Reset,
            (_, ThemeColor::Ansi(ansi)) => named(ansi),
            (Colors::TrueColor, ThemeColor::Rgb(r, g, b)) => Color::Rgb(r, g, b),
            (Colors::Ansi256, ThemeColor::Rgb(r, g, b)) => {
                Color::Indexed(anstyle_lossy::rgb_to_xterm(RgbColor(r, g, b)).index())
            }
            (Colors::Ansi16, ThemeColor::Rgb(r, g, b)) => {
                let nearest = anstyle_lossy::rgb_to_ansi(RgbColor(r, g, b), XTERM);
                named(ANSI_NAMES[anstyle::Ansi256Color::from_ansi(nearest).index() as usize].1)
            }
        }
    }
}

/// A terminal colour as RGB, with xterm's values for the 16 and 256 palettes; None for
/// `Reset` (the terminal's own colour).
pub fn rgb(color: Color) -> Option<(u8, u8, u8)> {
    let index = match color {
        Color::Reset => return None,
        Color::Rgb(r, g, b) => return Some((r, g, b)),
        Color::Indexed(i) => i,
        name => ANSI_NAMES.iter().position(|(_, a, _)| named(*a) == name)? as u8,
    };
    let c = anstyle_lossy::xterm_to_rgb(anstyle::Ansi256Color(index), XTERM);
    Some((c.r(), c.g(), c.b()))
}

/// The 16 colours with the values xterm gives them (ANSI_NAMES is in the terminal's order).
const XTERM: Palette = {
    let mut raw = [RgbColor(0, 0, 0); 16];
    let mut i = 0;
    while i < 16 {
        let (r, g, b) = ANSI_NAMES[i].2;
        raw[i] = RgbColor(r, g, b);
        i += 1;
    }
    Palette(raw)
};

/// An ANSI name as ratatui's named colour.
pub fn named(a: Ansi) -> Color {
    match a {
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
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_depth_gives_its_own_kind_of_colour() {
        let blue = ThemeColor::Rgb(0x5f, 0xb3, 0xff);
        assert_eq!(
            Colors::TrueColor.convert(blue),
            Color::Rgb(0x5f, 0xb3, 0xff)
        );
        // xterm's cube: 0x5f = 95 -> 1, 0xb3 = 179 -> 3 (175), 0xff -> 5
        assert_eq!(
            Colors::Ansi256.convert(blue),
            Color::Indexed(16 + 36 + 3 * 6 + 5)
        );
        assert_eq!(Colors::Ansi16.convert(blue), Color::LightBlue);
        assert_eq!(Colors::None.convert(blue), Color::Reset);
        let dark = ThemeColor::Rgb(0x15, 0x17, 0x1c);
        assert_eq!(Colors::Ansi16.convert(dark), Color::Black);
        let ansi = ThemeColor::Ansi(Ansi::Cyan);
        assert_eq!(Colors::Ansi256.convert(ansi), Color::Cyan);
        assert_eq!(Colors::Ansi16.convert(ansi), Color::Cyan);
    }

    fn depth(vars: &[(&str, &str)]) -> Colors {
        Colors::from_env(|name| {
            vars.iter()
                .find(|(n, _)| *n == name)
                .map(|(_, v)| v.to_string())
        })
    }

    #[test]
    fn the_environment_decides_the_depth() {
        assert_eq!(depth(&[]), Colors::Ansi16);
        assert_eq!(depth(&[("TERM", "xterm")]), Colors::Ansi16);
        assert_eq!(depth(&[("TERM", "linux")]), Colors::Ansi16);
        assert_eq!(depth(&[("TERM", "xterm-256color")]), Colors::Ansi256);
        assert_eq!(depth(&[("TERM", "tmux-256color")]), Colors::Ansi256);
        let truecolor = [("TERM", "xterm-256color"), ("COLORTERM", "truecolor")];
        assert_eq!(depth(&truecolor), Colors::TrueColor);
        assert_eq!(depth(&[("COLORTERM", "24bit")]), Colors::TrueColor);
        assert_eq!(depth(&[("TERM", "xterm-direct")]), Colors::TrueColor);
        assert_eq!(depth(&[("TERM", "dumb")]), Colors::None);
        // NO_COLOR wins over everything, but only when it is not empty
        let no_color = [
            ("NO_COLOR", "1"),
            ("COLORTERM", "truecolor"),
            ("FORCE_COLOR", "3"),
        ];
        assert_eq!(depth(&no_color), Colors::None);
        let empty = [("NO_COLOR", ""), ("COLORTERM", "truecolor")];
        assert_eq!(depth(&empty), Colors::TrueColor);
        // FORCE_COLOR names a depth whatever the terminal says
        assert_eq!(
            depth(&[("FORCE_COLOR", "3"), ("TERM", "xterm")]),
            Colors::TrueColor
        );
        assert_eq!(
            depth(&[("FORCE_COLOR", "2"), ("TERM", "dumb")]),
            Colors::Ansi256
        );
        assert_eq!(
            depth(&[("FORCE_COLOR", "0"), ("COLORTERM", "truecolor")]),
            Colors::None
        );
    }

    #[test]
    fn every_ansi_value_maps_back_to_its_own_name() {
        for (name, ansi, (r, g, b)) in ANSI_NAMES {
            assert_eq!(
                Colors::Ansi16.convert(ThemeColor::Rgb(r, g, b)),
                named(ansi),
                "{name}"
            );
        }
    }
}
