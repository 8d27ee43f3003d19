//! What is drawn, independent of the medium: the explorer (ratatui) and the SVG exporter
//! (plotters) both render these panels, so the screen and the file show the same numbers.

use crate::cartpole::{State, THETA_LIMIT, X_LIMIT};
use crate::curve::Curve;
use crate::episode::Episode;
use crate::params::Params;
use serde::Serialize;

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Kind {
    Line,
    Scatter,
    /// A few emphasised points (minima, the cursor).
    Marker,
}

/// What a series means; themes colour by role.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Role {
    Faber,
    Poly,
    Samples,
    ExactMin,
    PolyMin,
    Cursor,
    Position,
    Angle,
    Velocity,
    AngularVelocity,
    Limit,
    /// A reference curve (e.g. Theorem 2's rescaled window, a neighbour's function).
    Reference,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Series {
    pub name: String,
    pub role: Role,
    pub kind: Kind,
    pub points: Vec<[f64; 2]>,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Axis {
    pub label: String,
    pub bounds: [f64; 2],
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Panel {
    pub title: String,
    pub x: Axis,
    pub y: Axis,
    pub series: Vec<Series>,
}

impl Series {
    pub fn new(name: impl Into<String>, role: Role, kind: Kind, points: Vec<[f64; 2]>) -> Self {
        // non-finite points never reach a renderer
        let points = points
            .into_iter()
            .filter(|p| p[0].is_finite() && p[1].is_finite())
            .collect();
        Self {
            name: name.into(),
            role,
            kind,
            points,
        }
    }
}

/// Bounds that contain every value, padded by 5% (a flat range gets a unit of room).
pub fn padded_bounds(values: impl IntoIterator<Item = f64>) -> [f64; 2] {
    let (lo, hi) = values
        .into_iter()
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    if !lo.is_finite() {
        return [0.0, 1.0];
    }
    let pad = if hi > lo {
        0.05 * (hi - lo)
    } else {
        0.5 * lo.abs().max(1e-9)
    };
    [lo - pad, hi + pad]
}

/// The window of l shown: all of [0, 1], or a zoomed part of it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Window {
    pub lo: f64,
    pub hi: f64,
}

impl Default for Window {
    fn default() -> Self {
        Self { lo: 0.0, hi: 1.0 }
    }
}

impl Window {
    pub fn contains(&self, l: f64) -> bool {
        (self.lo..=self.hi).contains(&l)
    }
}

/// The Score-life chart of a curve: the expansion, the fit, the samples and both minima,
/// restricted to a window of l. `fine` are extra node values [l, S] of a finer level inside
/// the window (the zoomed view), drawn as the expansion in place of the coarse nodes.
pub fn score_panel(
    params: &Params,
    curve: &Curve,
    window: Window,
    fine: Option<&[[f64; 2]]>,
) -> Panel {
    let inside = |p: &&[f64; 2]| window.contains(p[0]);
    let line: Vec<[f64; 2]> = fine
        .unwrap_or(&curve.nodes)
        .iter()
        .filter(inside)
        .copied()
        .collect();
    let poly_points: Vec<[f64; 2]> = (0..=200)
        .map(|i| {
            let l = window.lo + (window.hi - window.lo) * i as f64 / 200.0;
            [l, curve.poly.eval(l)]
        })
        .collect();
    let samples: Vec<[f64; 2]> = curve.samples.iter().filter(inside).copied().collect();
    let exact = [curve.exact_min.l, curve.exact_min.value];
    let poly_min = [curve.poly.min.l, curve.poly.min.value];
    let y = padded_bounds(
        line.iter()
            .chain(&samples)
            .chain(&poly_points)
            .map(|p| p[1]),
    );
    let order = match fine {
        Some(nodes) => format!("{} nodes in window", nodes.len()),
        None => format!("order {}", params.order),
    };
    Panel {
        title: format!(
            "S(l, x)  ·  γ {}  ·  H {}  ·  {}",
            params.gamma, params.horizon, order
        ),
        x: Axis {
            label: "l".into(),
            bounds: [window.lo, window.hi],
        },
        y: Axis {
            label: "S(l, x)".into(),
            bounds: y,
        },
        series: vec![
            Series::new("samples", Role::Samples, Kind::Scatter, samples),
            Series::new("Faber–Schauder", Role::Faber, Kind::Line, line),
            Series::new(
                format!("poly deg {}", curve.poly.degree),
                Role::Poly,
                Kind::Line,
                poly_points,
            ),
            Series::new(
                "exact min",
                Role::ExactMin,
                Kind::Marker,
                vec![exact]
                    .into_iter()
                    .filter(|p| window.contains(p[0]))
                    .collect(),
            ),
            Series::new(
                "poly min",
                Role::PolyMin,
                Kind::Marker,
                vec![poly_min]
                    .into_iter()
                    .filter(|p| window.contains(p[0]))
                    .collect(),
            ),
        ],
    }
}

/// x and theta (and, if asked, the velocities) against the step, with the limits.
pub fn trajectory_panel(episode: &Episode, velocities: bool) -> Panel {
    let states: Vec<State> = episode.states().copied().collect();
    let column = |i: usize| -> Vec<[f64; 2]> {
        states
            .iter()
            .enumerate()
            .map(|(k, s)| [k as f64, s[i]])
            .collect()
    };
    let last = (states.len().saturating_sub(1)).max(1) as f64;
    let limit = |v: f64| vec![[0.0, v], [last, v]];
    let mut series = vec![
        Series::new("x", Role::Position, Kind::Line, column(0)),
        Series::new("θ", Role::Angle, Kind::Line, column(2)),
        Series::new("±2.4", Role::Limit, Kind::Line, limit(X_LIMIT)),
        Series::new("", Role::Limit, Kind::Line, limit(-X_LIMIT)),
        Series::new("±12°", Role::Limit, Kind::Line, limit(THETA_LIMIT)),
        Series::new("", Role::Limit, Kind::Line, limit(-THETA_LIMIT)),
    ];
    if velocities {
        series.insert(1, Series::new("ẋ", Role::Velocity, Kind::Line, column(1)));
        series.insert(
            3,
            Series::new("θ̇", Role::AngularVelocity, Kind::Line, column(3)),
        );
    }
    let y = padded_bounds(series.iter().flat_map(|s| s.points.iter().map(|p| p[1])));
    Panel {
        title: format!("trajectory · step {}", episode.steps()),
        x: Axis {
            label: "step".into(),
            bounds: [0.0, last],
        },
        y: Axis {
            label: "state".into(),
            bounds: y,
        },
        series,
    }
}
