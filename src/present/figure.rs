//! What is drawn, independent of the medium: the explorer (ratatui) and the SVG exporter
//! (plotters) both render these panels, so the screen and the file show the same numbers.

use crate::engine::bound::ScoreMin;
use crate::engine::coords::Coords;
use crate::engine::curve::Curve;
use crate::engine::episode::Episode;
use crate::engine::params::Params;
use crate::engine::systems::SystemId;
pub use crate::present::role::Role;
use crate::present::systems::{self, Quantity};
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
    /// Coloured cells under the series (the basin maps); `None` for plain charts.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub heatmap: Option<Heatmap>,
}

/// A figure: panels in a grid of `columns`, under one title.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Sheet {
    pub title: String,
    pub columns: usize,
    pub panels: Vec<Panel>,
}

/// A grid of values drawn as coloured cells centred on `x` × `y`, with a colour bar over
/// `range` (values outside it take the end colours).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Heatmap {
    /// Cell centres along x, increasing.
    pub x: Vec<f64>,
    /// Cell centres along y, increasing.
    pub y: Vec<f64>,
    /// One row per y, one value per x; `None` where nothing is known yet.
    pub values: Vec<Vec<Option<f64>>>,
    pub range: [f64; 2],
    /// What the colour bar measures.
    pub label: String,
    /// The cells are a board's squares (a finite system's states by row and column): drawn
    /// square, row 0 at the top as the board view has it.
    pub board: bool,
}

impl Heatmap {
    /// Where a value falls on the colour scale, 0 at `range[0]` and 1 at `range[1]`.
    pub fn position(&self, value: f64) -> f64 {
        let [lo, hi] = self.range;
        if hi > lo {
            ((value - lo) / (hi - lo)).clamp(0.0, 1.0)
        } else {
            1.0
        }
    }

    /// The edges of cell `i` of `centres`: halfway to each neighbour (a lone centre gets a
    /// unit of room).
    pub fn cell_edges(centres: &[f64], i: usize) -> [f64; 2] {
        let half = |a: usize, b: usize| (centres[b] - centres[a]) / 2.0;
        let n = centres.len();
        if n < 2 {
            return [centres[i] - 0.5, centres[i] + 0.5];
        }
        let left = if i == 0 { half(0, 1) } else { half(i - 1, i) };
        let right = if i + 1 == n {
            half(n - 2, n - 1)
        } else {
            half(i, i + 1)
        };
        [centres[i] - left, centres[i] + right]
    }

    /// The outer edges of the cells along x.
    pub fn x_edges(&self) -> [f64; 2] {
        outer_edges(&self.x)
    }

    /// The outer edges of the cells along y.
    pub fn y_edges(&self) -> [f64; 2] {
        outer_edges(&self.y)
    }
}

fn outer_edges(centres: &[f64]) -> [f64; 2] {
    match centres.len() {
        0 => [0.0, 1.0],
        n => [
            Heatmap::cell_edges(centres, 0)[0],
            Heatmap::cell_edges(centres, n - 1)[1],
        ],
    }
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

/// The values of the level limit lines among `series` (the cart-pole's ±2.4 m, the
/// pendulum's ±180°): the numbers a reader checks the curves against, so both media tick
/// them.
pub fn limit_values(series: &[Series]) -> Vec<f64> {
    series
        .iter()
        .filter(|s| s.role == Role::Limit)
        .filter_map(|s| match s.points.as_slice() {
            [a, b, ..] if a[1] == b[1] => Some(a[1]),
            _ => None,
        })
        .collect()
}

/// Ticks at `keys` with each of `limits` inside `[lo, hi]` added in place of the keys
/// crowding it (closer than 0.4 of the keys' step), in increasing order.
pub fn with_limits(mut keys: Vec<f64>, limits: &[f64], [lo, hi]: [f64; 2]) -> Vec<f64> {
    let step = match keys.as_slice() {
        [a, b, ..] => b - a,
        _ => hi - lo,
    };
    let inside: Vec<f64> = limits
        .iter()
        .copied()
        .filter(|v| (lo..=hi).contains(v))
        .collect();
    if !inside.is_empty() {
        keys.retain(|k| inside.iter().all(|v| (k - v).abs() > 0.4 * step));
        keys.extend(inside);
        keys.sort_by(f64::total_cmp);
        keys.dedup();
    }
    keys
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
    // a flat range at zero (a state index 0 held, S = 0 at a terminal state) gets half a
    // unit each way, not ticks in the tenth decimal
    let pad = if hi > lo {
        0.05 * (hi - lo)
    } else {
        0.5 * lo.abs().max(1.0)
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
    score_min: Option<&ScoreMin>,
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
    // the fit's own minimum, on the fit's line (the minima panel reads S there)
    let poly_min = [curve.poly.min.l, curve.poly.min.value];
    let best = curve
        .samples
        .iter()
        .copied()
        .filter(|p| p[1].is_finite())
        .min_by(|a, b| a[1].total_cmp(&b[1]));
    let marker = |name: &str, role: Role, at: Option<[f64; 2]>| {
        let points = at.into_iter().filter(|p| window.contains(p[0])).collect();
        Series::new(name, role, Kind::Marker, points)
    };
    let order = match fine {
        Some(nodes) => format!("{} nodes in window", nodes.len()),
        None => format!("order {}", params.order),
    };
    let markers: Vec<Series> = [
        // the smallest node, digits then action 0 for ever: not the minimum of S
        marker("node min", Role::ExactMin, Some(exact)),
        // drawn at the fit's own value; S there (a rollout at its l) in its name
        marker(
            &format!(
                "poly min (S there {})",
                crate::present::format::number(curve.poly_score, 4, crate::present::format::FIGURE)
            ),
            Role::PolyMin,
            Some(poly_min),
        ),
        marker("best sample", Role::BestSample, best),
    ]
    .into_iter()
    .chain(
        curve
            .optimum
            .and_then(|o| Some(marker("DP l_π*", Role::Optimum, Some([o.life?, o.score?])))),
    )
    .chain(score_min.map(|m| marker("min S", Role::ScoreMin, Some([m.l, m.value]))))
    .collect();
    // every marker inside the window is inside the y-range too (a minimum below the
    // zoomed curve's values is drawn, not lost under the frame)
    let y = padded_bounds(
        line.iter()
            .chain(&samples)
            .chain(&poly_points)
            .chain(markers.iter().flat_map(|m| &m.points))
            .map(|p| p[1]),
    );
    Panel {
        title: format!(
            "S(l, x)  ·  γ {}  ·  H {}  ·  {}{}",
            params.gamma,
            params.horizon,
            order,
            flat_note(params, &line)
        ),
        x: Axis {
            label: "l".into(),
            bounds: [window.lo, window.hi],
        },
        y: Axis {
            label: "S(l, x)".into(),
            bounds: y,
        },
        heatmap: None,
        series: [
            Series::new("samples", Role::Samples, Kind::Scatter, samples),
            Series::new("Faber–Schauder", Role::Faber, Kind::Line, line),
            Series::new(
                format!("poly deg {}", curve.poly.degree),
                Role::Poly,
                Kind::Line,
                poly_points,
            ),
        ]
        .into_iter()
        .chain(markers)
        .collect(),
    }
}

/// A note for a flat S (every node the same value), which is drawn as a bare line: on a
/// goal task it means that no life of the horizon reaches the goal.
fn flat_note(params: &Params, line: &[[f64; 2]]) -> &'static str {
    use crate::engine::systems::descriptor::Success;
    let flat = line.len() > 1 && line.iter().all(|p| p[1] == line[0][1]);
    match (flat, params.system.descriptor().success) {
        (false, _) => "",
        (true, Success::Terminates | Success::RewardOne) => "  ·  flat: no life reaches the goal",
        (true, Success::LastsToCap | Success::HeldUpright { .. }) => {
            "  ·  flat: every life costs the same"
        }
    }
}

/// A vertical cursor at l across a panel's y range (the explorer's l cursor).
pub fn cursor_series(panel: &Panel, l: f64) -> Series {
    let [lo, hi] = panel.y.bounds;
    Series::new("cursor", Role::Cursor, Kind::Line, vec![[l, lo], [l, hi]])
}

/// The trajectory as the system's panels ([`systems::quantities`], one a quantity: two
/// on a continuous system, the state's index on a finite one), each with its own y
/// scale and its termination limits; the cart-pole's are x in metres and θ in degrees (read
/// by people; the state and the mathematics keep radians). With `velocities` each panel
/// also shows the matching velocity.
pub fn trajectory_panels(system: SystemId, episode: &Episode, velocities: bool) -> Vec<Panel> {
    let states: Vec<Coords> = episode.states().copied().collect();
    let column = |i: usize, scale: f64| -> Vec<[f64; 2]> {
        states
            .iter()
            .enumerate()
            .map(|(k, s)| [k as f64, s[i] * scale])
            .collect()
    };
    let last = (states.len().saturating_sub(1)).max(1) as f64;
    let limit = |v: f64| vec![[0.0, v], [last, v]];
    let panel = |q: &Quantity| {
        let bound = q.limit * q.scale;
        // a quantity without a limit (a finite system's index) draws none
        let mut series = Vec::new();
        if !q.limit_name.is_empty() {
            series.push(Series::new(
                q.limit_name,
                Role::Limit,
                Kind::Line,
                limit(bound),
            ));
        }
        if q.limit_name.starts_with('±') {
            series.push(Series::new("", Role::Limit, Kind::Line, limit(-bound)));
        }
        // a coordinate with no velocity beside it (a finite system's index) has none
        if velocities && !q.velocity.is_empty() {
            series.push(Series::new(
                q.velocity,
                q.velocity_role,
                Kind::Line,
                column(q.index + 1, q.scale),
            ));
        }
        if circular(q) {
            // an angle on the circle: drawn in its true range, the line broken where it wraps
            for (k, piece) in wrapped(&column(q.index, 1.0), q.scale)
                .into_iter()
                .enumerate()
            {
                let name = if k == 0 { q.name } else { "" };
                series.push(Series::new(name, q.role, Kind::Line, piece));
            }
        } else {
            series.push(Series::new(
                q.name,
                q.role,
                Kind::Line,
                column(q.index, q.scale),
            ));
        }
        let y = padded_bounds(series.iter().flat_map(|s| s.points.iter().map(|p| p[1])));
        Panel {
            title: format!("{} · step {}", q.title, episode.steps()),
            x: Axis {
                label: systems::step_label(system),
                bounds: [0.0, last],
            },
            y: Axis {
                label: q.label.into(),
                bounds: y,
            },
            series,
            heatmap: None,
        }
    };
    systems::quantities(system).iter().map(panel).collect()
}

/// Whether a quantity is an angle on the circle: its limits are ±π, a half turn each way
/// (the pendulum's θ, which gymnasium leaves unwrapped; the acrobot's, which it wraps).
fn circular(q: &Quantity) -> bool {
    q.limit_name.starts_with('±') && q.limit == std::f64::consts::PI
}

/// Angles (radians) wrapped into [-π, π) and scaled, as pieces of line: a new piece where
/// consecutive angles wrap across ±π, so no line is drawn across the plot.
fn wrapped(points: &[[f64; 2]], scale: f64) -> Vec<Vec<[f64; 2]>> {
    use std::f64::consts::{PI, TAU};
    let mut pieces: Vec<Vec<[f64; 2]>> = Vec::new();
    let mut last: Option<f64> = None;
    for &[k, angle] in points {
        let turned = (angle + PI).rem_euclid(TAU) - PI;
        if last.is_none_or(|a| (turned - a).abs() > PI) {
            pieces.push(Vec::new());
        }
        last = Some(turned);
        if let Some(piece) = pieces.last_mut() {
            piece.push([k, turned * scale]);
        }
    }
    pieces
}

/// A line of many points reduced to what `buckets` columns across `bounds` can show: per
/// column its first, lowest, highest and last point, in order. The drawn picture (the
/// fractal's envelope included) is the same; its cost no longer grows with the order.
pub fn envelope(points: &[[f64; 2]], [lo, hi]: [f64; 2], buckets: usize) -> Vec<[f64; 2]> {
    if points.len() <= buckets.saturating_mul(4) || hi <= lo {
        return points.to_vec();
    }
    let column = |x: f64| (((x - lo) / (hi - lo)) * (buckets - 1) as f64).round() as i64;
    let mut out = Vec::with_capacity(buckets * 4);
    let mut i = 0;
    while i < points.len() {
        let c = column(points[i][0]);
        let (mut j, mut min, mut max) = (i, i, i);
        while j < points.len() && column(points[j][0]) == c {
            if points[j][1] < points[min][1] {
                min = j;
            }
            if points[j][1] > points[max][1] {
                max = j;
            }
            j += 1;
        }
        let mut keep = [i, min, max, j - 1];
        keep.sort_unstable();
        for (n, &k) in keep.iter().enumerate() {
            if n == 0 || k != keep[n - 1] {
                out.push(points[k]);
            }
        }
        i = j;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn angles_wrap_into_their_true_range_and_the_line_breaks_there() {
        use std::f64::consts::PI;
        let points: Vec<[f64; 2]> = [0.5, 3.0, 3.3, 6.0, 7.0]
            .iter()
            .enumerate()
            .map(|(k, &a)| [k as f64, a])
            .collect();
        let pieces = wrapped(&points, 1.0);
        assert_eq!(pieces.len(), 2, "{pieces:?}");
        assert_eq!(pieces[0].len(), 2);
        assert!((pieces[1][0][1] - (3.3 - 2.0 * PI)).abs() < 1e-12);
        assert!(pieces.iter().flatten().all(|p| (-PI..PI).contains(&p[1])));
    }
}
