//! The paper's figures (and views it does not have) as medium-independent sheets of panels:
//! `--figure NAME --export FILE.svg` draws them, the explorer shows the live ones. One file
//! per idea: [`paper`] (the figures of the paper), [`selfsim`] (Theorem 2), [`spectrum`]
//! (the coefficient spectrum), [`basin`] (basins of attraction); here, what names a figure
//! and builds its sheet, and the pieces the sheets share.

pub mod basin;
pub mod bound;
pub mod dp;
pub mod feedback;
pub mod paper;
pub mod selfsim;
pub mod spectrum;

pub use paper::{FIG3_STATE, FIG5_GAMMAS};
pub use selfsim::SelfSimilarity;
pub use spectrum::Spectrum;

use crate::engine::control::Optimizer;
use crate::engine::coords::Coords;
use crate::engine::params::{ControllerKind, CostKind, Params, Preset};
use crate::engine::poly::FitError;
use crate::engine::systems::SystemId;
use crate::present::figure::{Axis, Kind, Panel, Role, Series, Sheet, padded_bounds};
use crate::present::systems::actions_label;
use serde::Serialize;

/// What can stop a figure or a basin map; each message is the one the command line and the
/// explorer show.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Error {
    /// Asked to stop between cells ([`basin::Cancel`]): the explorer drops the work quietly.
    #[error("cancelled")]
    Cancelled,
    /// A polynomial fit that cannot be made (a figure's, or the approximate controller's).
    #[error(transparent)]
    Fit(#[from] FitError),
    /// Rows of a basin map that are not ascending y indexes of its grid.
    #[error("rows: expected ascending row indexes below {cells}, not {row}")]
    Rows { row: usize, cells: usize },
    /// Theorem 2's view needs 1..horizon steps.
    #[error("--steps {steps}: expected 1..{horizon} steps (below the horizon) for Theorem 2")]
    SelfsimSteps { steps: usize, horizon: usize },
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum FigureName {
    /// Fig. 1: S(., origin) and the functions of its two neighbours.
    Origin,
    /// Fig. 2: the Faber–Schauder reconstruction of the origin's function.
    Faber,
    /// Fig. 3: a degree-5 fit against the fractal at the paper's state.
    Poly,
    /// Fig. 5: the origin's function for gamma 0.5, 0.6, 0.7, 0.8.
    Gammas,
    /// Figs. 4 and 6: reward and trajectories of both controllers from one seed.
    Episodes,
    /// Fig. 7: the quadratic approximation against the exact function.
    Quadratic,
    /// Theorem 2 live: x_N's function inside x_0's.
    Selfsim,
    /// The largest |alpha_ij| per level against gamma^j.
    Spectrum,
    /// Episode lengths over a grid of initial states, both controllers ([`basin`]).
    Basin,
    /// Score-life against dynamic programming on a finite system ([`dp`]).
    Dp,
    /// The certified minimum of S and what certainty costs ([`bound`]).
    Bound,
    /// Open loop against closed loop on a stochastic table ([`feedback`]).
    Feedback,
}

pub const FIGURES: [(&str, FigureName); 9] = [
    ("origin", FigureName::Origin),
    ("faber", FigureName::Faber),
    ("poly", FigureName::Poly),
    ("gammas", FigureName::Gammas),
    ("episodes", FigureName::Episodes),
    ("quadratic", FigureName::Quadratic),
    ("selfsim", FigureName::Selfsim),
    ("spectrum", FigureName::Spectrum),
    ("bound", FigureName::Bound),
];

/// `--figure dp`: not among [`FIGURES`], as only the finite systems have it.
pub const DP: (&str, FigureName) = ("dp", FigureName::Dp);

/// `--figure feedback`: not among [`FIGURES`], as only the stochastic tables have it.
pub const FEEDBACK: (&str, FigureName) = ("feedback", FigureName::Feedback);

/// The figures `F` cycles through on a system: [`FIGURES`], then [`DP`] on the finite
/// systems (elsewhere there is no table to solve), then [`FEEDBACK`] on the stochastic ones.
pub fn figures_on(system: SystemId) -> Vec<(&'static str, FigureName)> {
    let dp = system.is_finite().then_some(DP);
    let feedback = system
        .table()
        .is_some_and(|t| !t.deterministic)
        .then_some(FEEDBACK);
    FIGURES.into_iter().chain(dp).chain(feedback).collect()
}

/// `--figure basin`: not among [`FIGURES`] (the explorer's `F` cycle), as it needs a grid and
/// takes seconds; the explorer has its own basin view.
pub const BASIN: (&str, FigureName) = ("basin", FigureName::Basin);

/// A figure's name refused: the names there are.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("expected one of {}", .names.join(", "))]
pub struct UnknownFigure {
    pub names: Vec<&'static str>,
}

impl FigureName {
    pub fn parse(text: &str) -> Result<Self, UnknownFigure> {
        FIGURES
            .iter()
            .chain([&BASIN, &DP, &FEEDBACK])
            .find(|(n, _)| *n == text)
            .map(|(_, f)| *f)
            .ok_or_else(|| {
                let names = FIGURES
                    .iter()
                    .chain([&BASIN, &DP, &FEEDBACK])
                    .map(|(n, _)| *n)
                    .collect();
                UnknownFigure { names }
            })
    }

    pub fn name(self) -> &'static str {
        FIGURES
            .iter()
            .chain([&BASIN, &DP, &FEEDBACK])
            .find(|(_, f)| *f == self)
            .map(|(n, _)| *n)
            .unwrap_or("?")
    }

    /// The paper's parameters for this figure; command-line flags go on top.
    pub fn defaults(self) -> Params {
        let exact = Params {
            state: Some(paper::ORIGIN),
            ..Preset::ExactPaper.params()
        };
        match self {
            FigureName::Origin | FigureName::Faber | FigureName::Gammas | FigureName::Spectrum => {
                exact
            }
            FigureName::Poly => Params {
                state: Some(FIG3_STATE),
                degree: 5,
                ..exact
            },
            FigureName::Episodes | FigureName::Basin | FigureName::Dp | FigureName::Feedback => {
                Preset::ApproxPaper.params()
            }
            // the paper's exact experiment: quadratic cost, gamma 0.5, horizon 100
            FigureName::Bound => Preset::ExactPaper.params(),
            FigureName::Quadratic => Preset::ApproxPaper.params(),
            FigureName::Selfsim => Params {
                optimizer: Optimizer::Global,
                ..Preset::ExactPaper.params()
            },
        }
    }

    /// This figure for someone exploring `params` at the state `at`: their parameters
    /// wherever the figure depends on them (cost, q, γ, horizon, order, degree, samples,
    /// action set, controller, seed), at `at` for the figures of one state; the episode
    /// figures start where their episode did (the seed or the state given) and keep their
    /// own rules for the exact run ([`exact_counterpart`]). What defines a figure stays its
    /// own: `gammas`' four γ, `quadratic`'s degree 2.
    pub fn yours(self, params: &Params, at: Coords) -> Params {
        match self {
            FigureName::Episodes
            | FigureName::Selfsim
            | FigureName::Basin
            | FigureName::Feedback => params.clone(),
            FigureName::Dp | FigureName::Bound => Params {
                state: Some(at),
                ..params.clone()
            },
            FigureName::Quadratic => Params {
                degree: 2,
                state: Some(at),
                ..params.clone()
            },
            FigureName::Origin
            | FigureName::Faber
            | FigureName::Poly
            | FigureName::Gammas
            | FigureName::Spectrum => Params {
                state: Some(at),
                ..params.clone()
            },
        }
    }

    /// Where the figure comes from: the paper's number, or beyond it.
    pub fn source(self) -> &'static str {
        match self {
            FigureName::Origin => "Fig. 1",
            FigureName::Faber => "Fig. 2",
            FigureName::Poly => "Fig. 3",
            FigureName::Gammas => "Fig. 5",
            FigureName::Episodes => "Figs. 4 and 6",
            FigureName::Quadratic => "Fig. 7",
            FigureName::Selfsim
            | FigureName::Spectrum
            | FigureName::Basin
            | FigureName::Dp
            | FigureName::Bound
            | FigureName::Feedback => "beyond the paper",
        }
    }

    /// The head of a sheet's title: the name, where it comes from, what it shows (the
    /// parameters follow, each after a " · ").
    fn heading(self, what: &str) -> String {
        format!("{} ({}): {what}", self.name(), self.source())
    }

    /// `--steps` when not given: the episode figures need steps to show anything.
    pub fn default_steps(self) -> usize {
        match self {
            FigureName::Episodes | FigureName::Basin => 500,
            FigureName::Selfsim => 8,
            _ => 0,
        }
    }
}

/// The exact run beside an approximate one (the `episodes` and `basin` figures): the
/// exact-paper preset for the same action set (its order and replanning interval), from the
/// same seed and state.
pub fn exact_counterpart(params: &Params) -> Params {
    Params {
        controller: ControllerKind::Exact,
        seed: params.seed,
        state: params.state,
        ..Preset::ExactPaper
            .params_on(params.system)
            .with_actions(params.actions)
    }
}

/// The sheet of a figure for these parameters (`steps` only matters for the episode views).
pub fn build(name: FigureName, params: &Params, steps: usize) -> Result<Sheet, Error> {
    build_with(name, params, steps, &|_, _| {})
}

/// [`build`], reporting (done, total) of the long figures (`episodes`: steps; `basin`, on
/// its default grid: cells) as they go.
pub fn build_with(
    name: FigureName,
    params: &Params,
    steps: usize,
    progress: basin::Progress,
) -> Result<Sheet, Error> {
    match name {
        FigureName::Origin => Ok(paper::origin(params)),
        FigureName::Faber => Ok(paper::faber(params)),
        FigureName::Poly => paper::fit(name, params, "polynomial approximation"),
        FigureName::Gammas => Ok(paper::gammas(params)),
        FigureName::Episodes => paper::episodes(params, steps, progress),
        FigureName::Quadratic => paper::fit(name, params, "quadratic approximation"),
        FigureName::Selfsim => selfsim::sheet(params, steps),
        FigureName::Spectrum => Ok(spectrum::sheet(params)),
        FigureName::Dp => dp::sheet(params),
        FigureName::Bound => bound::sheet(params),
        FigureName::Feedback => feedback::sheet(params),
        FigureName::Basin => {
            let grid = basin::Grid {
                base: basin::Grid::base_of(params),
                ..basin::Grid::of(params.system)
            };
            let controllers = basin::pair_of(params);
            Ok(
                basin::Basin::compute(&controllers, grid, steps, progress, &basin::Cancel::NEVER)?
                    .sheet(),
            )
        }
    }
}

// ---- pieces the sheets share ----------------------------------------------------------

/// A state as the mathematics has it (radians); [`state_units`] says so in each title.
/// A state for a title: the coordinates to four decimals, in parentheses; a finite
/// system's state (the only kind with one coordinate) is its index, a whole number.
fn fmt_state(x: &Coords) -> String {
    if let [index] = &x[..] {
        return format!("{index:.0}");
    }
    let parts: Vec<String> = x.iter().map(|v| format!("{v:.4}")).collect();
    format!("({})", parts.join(", "))
}

/// The units of a state vector, for the titles that show one:
/// `state (x m, ẋ m/s, θ rad, θ̇ rad/s)`.
fn state_units(params: &Params) -> String {
    let parts: Vec<String> = params
        .system
        .spec()
        .coordinates
        .iter()
        .map(|c| format!("{} {}", c.symbol, c.unit))
        .collect();
    format!("state ({})", parts.join(", "))
}

/// The stage cost, and the action set when it is not gymnasium's.
fn cost_label(params: &Params) -> String {
    let cost = match params.cost {
        CostKind::Quadratic => {
            let q: Vec<String> = params.q.iter().map(ToString::to_string).collect();
            format!("quadratic q=({})", q.join(","))
        }
        CostKind::Alive | CostKind::Reward => params.cost.name().into(),
    };
    match actions_label(params) {
        Some(actions) => format!("{cost} · {actions}"),
        None => cost,
    }
}

/// M^-n, the width of the life values sharing n first digits (exact for M = 2).
fn window_width(actions: u8, n: usize) -> f64 {
    if actions == 2 {
        (-(n as f64)).exp2()
    } else {
        f64::from(actions).powi(-(n as i32))
    }
}

/// The expansion of `values` (node values) as a line over [0, 1].
fn node_line(name: &str, role: Role, values: &[f64]) -> Series {
    let n = (values.len() - 1) as f64;
    Series::new(
        name,
        role,
        Kind::Line,
        values
            .iter()
            .enumerate()
            .map(|(k, &v)| [k as f64 / n, v])
            .collect(),
    )
}

fn panel(title: String, y_label: &str, series: Vec<Series>) -> Panel {
    let y = padded_bounds(series.iter().flat_map(|s| s.points.iter().map(|p| p[1])));
    Panel {
        title,
        x: Axis {
            label: "l".into(),
            bounds: [0.0, 1.0],
        },
        y: Axis {
            label: y_label.into(),
            bounds: y,
        },
        series,
        heatmap: None,
    }
}
