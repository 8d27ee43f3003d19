//! How the series of a panel are told apart: each gets a colour and a dash pattern, so
//! they stay distinct where colours are hard to tell (greyscale print, colour blindness)
//! and where several series share one role (a sheet's partial sums).

use crate::present::figure::{Kind, Panel, Role};
use crate::present::theme::{Color, Theme};

/// A line's dash pattern.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dash {
    Solid,
    Dashed,
    LongDash,
    DashDot,
    Dotted,
}

impl Dash {
    /// Alternating on and off lengths in pixels at a 1200 × 900 figure (empty: solid).
    pub fn pattern(self) -> &'static [f64] {
        match self {
            Dash::Solid => &[],
            Dash::Dashed => &[7.0, 4.0],
            Dash::LongDash => &[16.0, 5.0],
            Dash::DashDot => &[10.0, 4.0, 2.5, 4.0],
            Dash::Dotted => &[2.5, 3.5],
        }
    }
}

/// A series' colour and dash.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Look {
    pub color: Color,
    pub dash: Dash,
}

/// A role's own dash: the data solid, fits and references dashed, limits short-dashed.
fn role_dash(role: Role) -> Dash {
    match role {
        Role::Poly => Dash::LongDash,
        Role::Reference => Dash::Dashed,
        Role::Velocity | Role::AngularVelocity => Dash::DashDot,
        Role::Limit => Dash::Dashed,
        _ => Dash::Solid,
    }
}

/// Where a role repeats in a panel, its occurrences after the first take the colours of
/// these roles (the first not yet used in the panel), so the hues stay the theme's own.
const SPARE_HUES: [Role; 9] = [
    Role::Velocity,
    Role::AngularVelocity,
    Role::ExactMin,
    Role::Poly,
    Role::PolyMin,
    Role::Cursor,
    Role::Reference,
    Role::Faber,
    Role::Angle,
];

/// The dashes of a repeated role's occurrences, in order.
const REPEAT_DASHES: [Dash; 4] = [Dash::Dotted, Dash::DashDot, Dash::Dashed, Dash::LongDash];

/// The look of every series of a panel, in order. A series without a name continues the
/// one before it of its role (the lower limit line, a window's second edge) and looks
/// the same; named series of one role that repeats get distinct hues and dashes.
pub fn looks(panel: &Panel, theme: &Theme) -> Vec<Look> {
    let named = |role: Role| {
        panel
            .series
            .iter()
            .filter(|s| s.role == role && !s.name.is_empty())
            .count()
    };
    let mut used: Vec<Color> = panel.series.iter().map(|s| theme.role(s.role)).collect();
    let mut spare = SPARE_HUES
        .iter()
        .map(|&r| theme.role(r))
        .collect::<Vec<_>>()
        .into_iter();
    let mut out: Vec<Look> = Vec::with_capacity(panel.series.len());
    for (i, series) in panel.series.iter().enumerate() {
        let own = Look {
            color: theme.role(series.role),
            dash: role_dash(series.role),
        };
        let earlier = (0..i).rev().find(|&j| panel.series[j].role == series.role);
        let look = match earlier {
            Some(j) if series.name.is_empty() => out[j],
            _ if series.role == Role::Limit || named(series.role) < 2 => own,
            _ => {
                let rank = panel.series[..i]
                    .iter()
                    .filter(|s| s.role == series.role && !s.name.is_empty())
                    .count();
                let color = if rank == 0 {
                    own.color
                } else {
                    let next = spare.by_ref().find(|c| !used.contains(c));
                    next.unwrap_or(own.color)
                };
                used.push(color);
                let dash = match series.kind {
                    Kind::Line => REPEAT_DASHES[rank % REPEAT_DASHES.len()],
                    _ => Dash::Solid,
                };
                Look { color, dash }
            }
        };
        out.push(look);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::present::figure::{Axis, Series};

    fn panel(series: &[(&str, Role)]) -> Panel {
        let axis = || Axis {
            label: "l".into(),
            bounds: [0.0, 1.0],
        };
        Panel {
            title: String::new(),
            x: axis(),
            y: axis(),
            series: series
                .iter()
                .map(|(n, r)| Series::new(*n, *r, Kind::Line, vec![[0.0, 0.0], [1.0, 1.0]]))
                .collect(),
            heatmap: None,
        }
    }

    #[test]
    fn repeated_roles_get_distinct_hues_and_dashes() {
        let theme = Theme::builtin("light").expect("light");
        let p = panel(&[
            ("order 1", Role::Reference),
            ("order 2", Role::Reference),
            ("order 4", Role::Reference),
            ("order 6", Role::Reference),
            ("order 10", Role::Faber),
        ]);
        let looks = looks(&p, &theme);
        for (i, a) in looks.iter().enumerate() {
            for b in &looks[i + 1..] {
                assert_ne!(a.color, b.color, "{looks:?}");
                assert_ne!(a.dash, b.dash, "{looks:?}");
            }
        }
        assert_eq!(looks[4].dash, Dash::Solid, "the series itself stays solid");
    }

    #[test]
    fn an_unnamed_series_continues_its_role() {
        let theme = Theme::builtin("default").expect("default");
        let p = panel(&[
            ("±2.4", Role::Limit),
            ("", Role::Limit),
            ("x", Role::Position),
        ]);
        let looks = looks(&p, &theme);
        assert_eq!(looks[0], looks[1]);
        assert_eq!(looks[0].dash, Dash::Dashed);
        assert_eq!(looks[2].color, theme.position);
        assert_eq!(looks[2].dash, Dash::Solid);
    }
}
