//! Colour themes (`themes/*.toml`, serde). The built-in ones are compiled in; `--theme PATH`
//! loads a user file. A malformed file is an error naming the file, the line and the key.

use crate::present::figure::Role;
use serde::{Deserialize, Deserializer};
use std::path::Path;

/// A colour refused: the text given, and what a colour may be.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{0:?} is not a colour: expected #rrggbb or an ANSI name (red, light-blue, ...)")]
pub struct NotAColour(pub String);

/// A theme that cannot be loaded (`--theme NAME|PATH`).
#[derive(Debug, thiserror::Error)]
pub enum ThemeError {
    /// Neither a built-in name nor a file's path.
    #[error("--theme {name}: expected one of {} or the path of a theme file", .builtins.join(", "))]
    Unknown {
        name: String,
        builtins: Vec<&'static str>,
    },
    #[error("--theme {name}: cannot read: {error}")]
    Unreadable { name: String, error: std::io::Error },
    #[error(transparent)]
    Parse(#[from] ThemeParseError),
}

/// A theme file's text refused: toml's message placed at its line and key (a missing key
/// has no line of its own).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("theme {file}: {}{message}", self.at())]
pub struct ThemeParseError {
    pub file: String,
    /// The line and the key at fault.
    pub place: Option<(usize, String)>,
    pub message: String,
}

impl ThemeParseError {
    /// "line N: key K: ", or nothing.
    fn at(&self) -> String {
        match &self.place {
            Some((line, key)) => format!("line {line}: key {key}: "),
            None => String::new(),
        }
    }
}

/// The one line, for the callers that report errors as text.
impl From<ThemeError> for String {
    fn from(error: ThemeError) -> Self {
        error.to_string()
    }
}

/// A colour: `#rrggbb`, or one of the 16 ANSI names (for terminals without true colour).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Color {
    Rgb(u8, u8, u8),
    Ansi(Ansi),
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Ansi {
    Black,
    Red,
    Green,
    Yellow,
    Blue,
    Magenta,
    Cyan,
    Gray,
    DarkGray,
    LightRed,
    LightGreen,
    LightYellow,
    LightBlue,
    LightMagenta,
    LightCyan,
    White,
}

/// The ANSI names a theme may use, with the RGB that SVG output gives them (xterm's).
pub const ANSI_NAMES: [(&str, Ansi, (u8, u8, u8)); 16] = [
    ("black", Ansi::Black, (0, 0, 0)),
    ("red", Ansi::Red, (205, 0, 0)),
    ("green", Ansi::Green, (0, 205, 0)),
    ("yellow", Ansi::Yellow, (205, 205, 0)),
    ("blue", Ansi::Blue, (0, 0, 238)),
    ("magenta", Ansi::Magenta, (205, 0, 205)),
    ("cyan", Ansi::Cyan, (0, 205, 205)),
    ("gray", Ansi::Gray, (229, 229, 229)),
    ("dark-gray", Ansi::DarkGray, (127, 127, 127)),
    ("light-red", Ansi::LightRed, (255, 0, 0)),
    ("light-green", Ansi::LightGreen, (0, 255, 0)),
    ("light-yellow", Ansi::LightYellow, (255, 255, 0)),
    ("light-blue", Ansi::LightBlue, (92, 92, 255)),
    ("light-magenta", Ansi::LightMagenta, (255, 0, 255)),
    ("light-cyan", Ansi::LightCyan, (0, 255, 255)),
    ("white", Ansi::White, (255, 255, 255)),
];

impl Color {
    pub fn parse(text: &str) -> Result<Self, NotAColour> {
        let text = text.trim();
        if let Some(hex) = text.strip_prefix('#')
            && hex.len() == 6
            // from_str_radix takes a leading sign: "#+fffff" is no colour
            && hex.bytes().all(|b| b.is_ascii_hexdigit())
            && let Ok(value) = u32::from_str_radix(hex, 16)
        {
            return Ok(Color::Rgb(
                (value >> 16) as u8,
                (value >> 8) as u8,
                value as u8,
            ));
        }
        ANSI_NAMES
            .iter()
            .find(|(name, _, _)| *name == text)
            .map(|(_, ansi, _)| Color::Ansi(*ansi))
            .ok_or_else(|| NotAColour(text.to_string()))
    }

    /// The colour as RGB (ANSI names take xterm's values).
    pub fn rgb(self) -> (u8, u8, u8) {
        match self {
            Color::Rgb(r, g, b) => (r, g, b),
            Color::Ansi(ansi) => ANSI_NAMES
                .iter()
                .find(|(_, a, _)| *a == ansi)
                .map(|(_, _, rgb)| *rgb)
                .unwrap_or((255, 255, 255)),
        }
    }
}

impl<'de> Deserialize<'de> for Color {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let text = String::deserialize(deserializer)?;
        Color::parse(&text).map_err(serde::de::Error::custom)
    }
}

/// Every colour the explorer and the exporter use.
#[derive(Debug, Clone, PartialEq, Eq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Theme {
    pub name: String,
    pub background: Color,
    pub foreground: Color,
    /// Borders, axes, tick labels.
    pub muted: Color,
    /// The selected parameter, the focused panel.
    pub highlight: Color,
    pub error: Color,
    pub faber: Color,
    pub poly: Color,
    pub samples: Color,
    pub exact_min: Color,
    pub poly_min: Color,
    pub cursor: Color,
    pub position: Color,
    pub angle: Color,
    pub velocity: Color,
    pub angular_velocity: Color,
    pub limit: Color,
    pub reference: Color,
    pub cart: Color,
    pub pole: Color,
    pub track: Color,
    /// The colour scale of heatmaps (the basin maps), from the lowest value to the highest:
    /// two or more stops. Optional in a theme file (viridis when absent).
    #[serde(default = "viridis", deserialize_with = "scale")]
    pub heat: Vec<Color>,
}

/// Five stops of matplotlib's viridis: dark to light, readable in grey and by most colour
/// blind viewers.
pub fn viridis() -> Vec<Color> {
    [
        (0x44, 0x01, 0x54),
        (0x3b, 0x52, 0x8b),
        (0x21, 0x91, 0x8c),
        (0x5e, 0xc9, 0x62),
        (0xfd, 0xe7, 0x25),
    ]
    .map(|(r, g, b)| Color::Rgb(r, g, b))
    .to_vec()
}

fn scale<'de, D: Deserializer<'de>>(deserializer: D) -> Result<Vec<Color>, D::Error> {
    let stops = Vec::<Color>::deserialize(deserializer)?;
    if stops.len() < 2 {
        return Err(serde::de::Error::custom(
            "expected a list of two or more colours, lowest value first",
        ));
    }
    Ok(stops)
}

/// The built-in themes, in the order `t` cycles through them.
pub const BUILTIN: [(&str, &str); 3] = [
    ("default", include_str!("../../themes/default.toml")),
    ("light", include_str!("../../themes/light.toml")),
    ("ansi", include_str!("../../themes/ansi.toml")),
];

impl Theme {
    /// The colour of a figure role.
    pub fn role(&self, role: Role) -> Color {
        match role {
            Role::Faber => self.faber,
            Role::Poly => self.poly,
            Role::Samples => self.samples,
            Role::ExactMin => self.exact_min,
            Role::PolyMin => self.poly_min,
            Role::Cursor => self.cursor,
            Role::Position => self.position,
            Role::Angle => self.angle,
            Role::Velocity => self.velocity,
            Role::AngularVelocity => self.angular_velocity,
            Role::Limit => self.limit,
            Role::Reference | Role::Optimum => self.reference,
            Role::BestSample => self.samples,
            Role::ScoreMin => self.foreground,
        }
    }

    /// The heat scale at `t` in [0, 1]: interpolated between RGB stops; with ANSI names (a
    /// 16-colour terminal) the nearest stop.
    pub fn heat(&self, t: f64) -> Color {
        let stops = &self.heat;
        let t = if t.is_finite() {
            t.clamp(0.0, 1.0)
        } else {
            0.0
        };
        let Some(last) = stops.len().checked_sub(1) else {
            return self.foreground;
        };
        let at = t * last as f64;
        if stops.iter().any(|c| matches!(c, Color::Ansi(_))) {
            return stops[(at.round() as usize).min(last)];
        }
        let i = (at.floor() as usize).min(last.saturating_sub(1));
        let w = at - i as f64;
        let (a, b) = (stops[i].rgb(), stops[(i + 1).min(last)].rgb());
        let mix = |x: u8, y: u8| (x as f64 * (1.0 - w) + y as f64 * w).round() as u8;
        Color::Rgb(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
    }

    /// A built-in theme by name.
    pub fn builtin(name: &str) -> Option<Self> {
        let (_, text) = BUILTIN.iter().find(|(n, _)| *n == name)?;
        Self::parse(name, text).ok()
    }

    /// A built-in name, or else a path to a theme file.
    pub fn load(name_or_path: &str) -> Result<Self, ThemeError> {
        if let Some(theme) = Self::builtin(name_or_path) {
            return Ok(theme);
        }
        let name = || name_or_path.to_string();
        let path = Path::new(name_or_path);
        if !path.exists() {
            return Err(ThemeError::Unknown {
                name: name(),
                builtins: BUILTIN.iter().map(|(n, _)| *n).collect(),
            });
        }
        let text = std::fs::read_to_string(path).map_err(|error| ThemeError::Unreadable {
            name: name(),
            error,
        })?;
        Self::parse(name_or_path, &text).map_err(ThemeError::Parse)
    }

    /// Parses theme text; errors name the file, the line and the key.
    pub fn parse(file: &str, text: &str) -> Result<Self, ThemeParseError> {
        toml::from_str(text).map_err(|e: toml::de::Error| {
            let message = e.message().to_string();
            let place = match e.span() {
                // a missing key has no line of its own: the span is the whole table
                Some(span) if message.starts_with("missing field") && span.start == 0 => None,
                Some(span) => {
                    let line = text[..span.start.min(text.len())].matches('\n').count() + 1;
                    let source = text.lines().nth(line - 1).unwrap_or_default();
                    let key = source.split('=').next().unwrap_or_default().trim();
                    Some((line, key.to_string()))
                }
                None => None,
            };
            ThemeParseError {
                file: file.to_string(),
                place,
                message,
            }
        })
    }
}
