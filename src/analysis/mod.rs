//! The paper's figures (and two views it does not have) as medium-independent sheets of
//! panels: `--figure NAME --export FILE.svg` draws them, the explorer shows the live ones.

pub mod basin;

use crate::engine::control::Optimizer;
use crate::engine::curve::Curve;
use crate::engine::episode::Episode;
use crate::engine::faber::Faber;
use crate::engine::life::Life;
use crate::engine::params::{ControllerKind, CostKind, Params, Preset};
use crate::engine::score::ScoreLife;
use crate::engine::systems::cartpole::State;
use crate::present::figure::{Axis, Kind, Panel, Role, Series, Window, padded_bounds, score_panel};
use serde::Serialize;

/// A figure: panels in a grid of `columns`, under one title.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Sheet {
    pub title: String,
    pub columns: usize,
    pub panels: Vec<Panel>,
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
}

pub const FIGURES: [(&str, FigureName); 8] = [
    ("origin", FigureName::Origin),
    ("faber", FigureName::Faber),
    ("poly", FigureName::Poly),
    ("gammas", FigureName::Gammas),
    ("episodes", FigureName::Episodes),
    ("quadratic", FigureName::Quadratic),
    ("selfsim", FigureName::Selfsim),
    ("spectrum", FigureName::Spectrum),
];

/// `--figure basin`: not among [`FIGURES`] (the explorer's `F` cycle), as it needs a grid and
/// takes seconds; the explorer has its own basin view.
pub const BASIN: (&str, FigureName) = ("basin", FigureName::Basin);

/// The state of the paper's Fig. 3.
pub const FIG3_STATE: State = [-0.0039, -0.3902, 0.0058, 0.5853];
/// The gammas of the paper's Fig. 5.
pub const FIG5_GAMMAS: [f64; 4] = [0.5, 0.6, 0.7, 0.8];
const ORIGIN: State = [0.0; 4];

impl FigureName {
    pub fn parse(text: &str) -> Result<Self, String> {
        FIGURES
            .iter()
            .chain([&BASIN])
            .find(|(n, _)| *n == text)
            .map(|(_, f)| *f)
            .ok_or_else(|| {
                let names: Vec<&str> = FIGURES.iter().chain([&BASIN]).map(|(n, _)| *n).collect();
                format!("expected one of {}", names.join(", "))
            })
    }

    pub fn name(self) -> &'static str {
        FIGURES
            .iter()
            .chain([&BASIN])
            .find(|(_, f)| *f == self)
            .map(|(n, _)| *n)
            .unwrap_or("?")
    }

    /// The paper's parameters for this figure; command-line flags go on top.
    pub fn defaults(self) -> Params {
        let exact = Params {
            state: Some(ORIGIN),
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
            FigureName::Episodes | FigureName::Basin => Preset::ApproxPaper.params(),
            FigureName::Quadratic => Preset::ApproxPaper.params(),
            FigureName::Selfsim => Params {
                optimizer: Optimizer::Global,
                ..Preset::ExactPaper.params()
            },
        }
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

fn fmt_state(x: &State) -> String {
    format!("[{:.4}, {:.4}, {:.4}, {:.4}]", x[0], x[1], x[2], x[3])
}

fn cost_label(params: &Params) -> String {
    match params.cost {
        CostKind::Quadratic => {
            let q = params.q;
            format!("quadratic q=({},{},{},{})", q[0], q[1], q[2], q[3])
        }
        CostKind::Alive => "alive".into(),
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

fn function_panel(params: &Params, state: &State, title: &str) -> Panel {
    let values = params.model().node_values(state, params.order);
    let min = Faber::global_min(&values).1;
    panel(
        format!("{title}  x = {}", fmt_state(state)),
        "S(l, x)",
        vec![
            node_line("S(l, x)", Role::Faber, &values),
            Series::new(
                "min",
                Role::ExactMin,
                Kind::Marker,
                vec![[min.l, min.value]],
            ),
        ],
    )
}

/// Fig. 1: S(., x) and, by Theorem 1, its two halves: S(., f(x, 0)) and S(., f(x, 1)).
fn origin(params: &Params) -> Sheet {
    let x = params.initial_state();
    let model = params.model();
    let neighbours = [0u8, 1].map(|a| model.step(&x, a).1);
    Sheet {
        title: format!(
            "Score-life function and its neighbours · {} · γ {} · H {}",
            cost_label(params),
            params.gamma,
            params.horizon
        ),
        columns: 2,
        panels: vec![
            function_panel(params, &x, "S(l, x)"),
            function_panel(
                &Params {
                    horizon: params.horizon.max(2) - 1,
                    ..params.clone()
                },
                &neighbours[0],
                "f(x, 0) (push left)",
            ),
            function_panel(
                &Params {
                    horizon: params.horizon.max(2) - 1,
                    ..params.clone()
                },
                &neighbours[1],
                "f(x, 1) (push right)",
            ),
        ],
    }
}

/// Fig. 2: partial sums of the Faber–Schauder series, converging on the fractal.
fn faber(params: &Params) -> Sheet {
    let x = params.initial_state();
    let values = params.model().node_values(&x, params.order);
    let stride = |level: u32| 1usize << (params.order - level);
    let mut series: Vec<Series> = [1, 2, 4, 6]
        .into_iter()
        .filter(|&level| level < params.order)
        .map(|level| {
            let coarse: Vec<f64> = values.iter().step_by(stride(level)).copied().collect();
            node_line(&format!("order {level}"), Role::Reference, &coarse)
        })
        .collect();
    series.push(node_line(
        &format!("order {}", params.order),
        Role::Faber,
        &values,
    ));
    Sheet {
        title: format!(
            "Faber–Schauder reconstruction · x = {} · {} · γ {}",
            fmt_state(&x),
            cost_label(params),
            params.gamma
        ),
        columns: 1,
        panels: vec![panel(
            "partial sums of the series".into(),
            "S(l, x)",
            series,
        )],
    }
}

/// Figs. 3 and 7: the polynomial fit against the fractal.
fn fit(params: &Params, what: &str) -> Result<Sheet, String> {
    let x = params.initial_state();
    let curve = Curve::compute(params, &x).map_err(|e| e.to_string())?;
    let mut panel = score_panel(params, &curve, Window::default(), None);
    panel.title = format!("{what} of degree {} against the fractal", params.degree);
    Ok(Sheet {
        title: format!(
            "x = {} · {} · γ {} · H {} · {} samples",
            fmt_state(&x),
            cost_label(params),
            params.gamma,
            params.horizon,
            params.samples
        ),
        columns: 1,
        panels: vec![panel],
    })
}

/// Fig. 5: the origin's function for several gammas.
fn gammas(params: &Params) -> Sheet {
    let x = params.initial_state();
    Sheet {
        title: format!(
            "Score-life function for several γ · x = {} · {} · H {}",
            fmt_state(&x),
            cost_label(params),
            params.horizon
        ),
        columns: 2,
        panels: FIG5_GAMMAS
            .iter()
            .map(|&gamma| {
                let p = Params {
                    gamma,
                    ..params.clone()
                };
                let mut panel = function_panel(&p, &x, "");
                panel.title = format!("γ = {gamma}");
                panel
            })
            .collect(),
    }
}

fn run(params: &Params, steps: usize) -> Result<Episode, String> {
    params.run_episode(steps).map_err(|e| e.to_string())
}

/// The exact run beside an approximate one (the `episodes` and `basin` figures): the
/// exact-paper preset from the same seed and state.
pub fn exact_counterpart(params: &Params) -> Params {
    Params {
        controller: ControllerKind::Exact,
        seed: params.seed,
        state: params.state,
        ..Preset::ExactPaper.params()
    }
}

fn step_panel(title: String, y_label: &str, series: Vec<Series>, steps: usize) -> Panel {
    let y = padded_bounds(series.iter().flat_map(|s| s.points.iter().map(|p| p[1])));
    Panel {
        title,
        x: Axis {
            label: "step".into(),
            bounds: [0.0, steps.max(1) as f64],
        },
        y: Axis {
            label: y_label.into(),
            bounds: y,
        },
        series,
        heatmap: None,
    }
}

/// Figs. 4 and 6: both controllers from the same initial state.
fn episodes(params: &Params, steps: usize, progress: basin::Progress) -> Result<Sheet, String> {
    let [approx, exact] = basin::controllers(params);
    let runs = [("approximate", approx.1), ("exact", exact.1)];
    let mut taken = [0; 2];
    let mut episodes: Vec<(&str, Episode)> = Vec::new();
    for (i, (name, p)) in runs.iter().enumerate() {
        let episode = p
            .run_episode_observed(steps, |k| {
                taken[i] = k;
                progress(taken[0] + taken[1], 2 * steps);
            })
            .map_err(|e| e.to_string())?;
        episodes.push((*name, episode));
    }
    let longest = episodes.iter().map(|(_, e)| e.steps()).max().unwrap_or(1);
    // gymnasium's reward is +1 a step, so the cumulative reward after k steps is k
    let reward = episodes
        .iter()
        .zip([Role::Poly, Role::Faber])
        .map(|((name, e), role)| {
            let points = (0..=e.steps()).map(|k| [k as f64, k as f64]).collect();
            Series::new(
                format!("{name} ({} steps)", e.steps()),
                role,
                Kind::Line,
                points,
            )
        })
        .collect();
    let mut sheet_panels = vec![step_panel(
        "cumulative reward".into(),
        "reward",
        reward,
        longest,
    )];
    for (name, episode) in &episodes {
        let states: Vec<State> = episode.states().copied().collect();
        let col = |i: usize| {
            states
                .iter()
                .enumerate()
                .map(|(k, s)| [k as f64, s[i]])
                .collect::<Vec<_>>()
        };
        sheet_panels.push(step_panel(
            format!("{name} controller: x and θ"),
            "state",
            vec![
                Series::new("x", Role::Position, Kind::Line, col(0)),
                Series::new("θ", Role::Angle, Kind::Line, col(2)),
            ],
            episode.steps(),
        ));
    }
    let x0 = params.initial_state();
    Ok(Sheet {
        title: format!(
            "Both controllers from x0 = {} (seed {})",
            fmt_state(&x0),
            params.seed
        ),
        columns: 3,
        panels: sheet_panels,
    })
}

/// Theorem 2 at step N of an episode: the window [φ_N, φ_N + 2^-N] of S_H(., x_0), rescaled,
/// and S_{H-N}(., x_N) computed directly; they coincide up to rounding.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SelfSimilarity {
    pub steps: usize,
    pub phi: f64,
    pub psi: f64,
    /// [l, (S_H(φ_N + l 2^-N, x_0) - ψ_N) / γ^N] at the nodes of the window.
    pub rescaled: Vec<[f64; 2]>,
    /// [l, S_{H-N}(l, x_N)] at the same nodes.
    pub direct: Vec<[f64; 2]>,
    /// The largest |rescaled - direct|.
    pub max_difference: f64,
}

impl SelfSimilarity {
    /// At the state the episode's actions reached. None when N = 0 or N >= H.
    pub fn compute(model: &ScoreLife, episode: &Episode, order: u32) -> Option<Self> {
        let n = episode.steps();
        if n == 0 || n >= model.horizon {
            return None;
        }
        let actions: Vec<u8> = episode.trajectory.iter().map(|t| t.action).collect();
        let m = model.actions();
        let (phi, psi, x_n) = model.prefix(&Life::new(m, &actions, 0), &episode.initial, n);
        let count = u64::from(m).pow(order) as usize + 1;
        let within = |k: usize| {
            Life::new(
                m,
                &[
                    actions.clone(),
                    Life::node(m, k as u64, order).prefix(order as usize),
                ]
                .concat(),
                if k == count - 1 { m - 1 } else { 0 },
            )
        };
        let scale = model.gamma.powi(n as i32);
        let from_x0 = model.batch(count, |k| (within(k), episode.initial));
        let shorter = model.with_horizon(model.horizon - n);
        let direct = shorter.node_values(&x_n, order);
        let l = |k: usize| k as f64 / (count - 1) as f64;
        let rescaled: Vec<[f64; 2]> = from_x0
            .iter()
            .enumerate()
            .map(|(k, s)| [l(k), (s - psi) / scale])
            .collect();
        let direct: Vec<[f64; 2]> = direct.iter().enumerate().map(|(k, &s)| [l(k), s]).collect();
        let max_difference = rescaled
            .iter()
            .zip(&direct)
            .map(|(a, b)| (a[1] - b[1]).abs())
            .fold(0.0, f64::max);
        Some(Self {
            steps: n,
            phi,
            psi,
            rescaled,
            direct,
            max_difference,
        })
    }

    pub fn panel(&self) -> Panel {
        panel(
            format!(
                "S(·, x_N) and x_0's window rescaled: max |Δ| = {:.1e}",
                self.max_difference
            ),
            "S(l, x_N)",
            vec![
                Series::new(
                    "S(l, x_N) directly",
                    Role::Faber,
                    Kind::Line,
                    self.direct.clone(),
                ),
                Series::new(
                    "window of S(·, x_0), rescaled",
                    Role::Reference,
                    Kind::Scatter,
                    self.rescaled.clone(),
                ),
            ],
        )
    }
}

fn selfsim(params: &Params, steps: usize) -> Result<Sheet, String> {
    let episode = run(params, steps)?;
    let model = params.model();
    let sim = SelfSimilarity::compute(&model, &episode, params.order).ok_or_else(|| {
        format!(
            "--steps {steps}: expected 1..{} steps (below the horizon) for Theorem 2",
            params.horizon
        )
    })?;
    let values = model.node_values(&episode.initial, params.order);
    let width = (-(sim.steps as f64)).exp2();
    let mut whole = panel(
        "S(·, x_0) and the window [φ_N, φ_N + 2^-N]".to_string(),
        "S(l, x_0)",
        vec![node_line("S(l, x_0)", Role::Faber, &values)],
    );
    let [lo, hi] = whole.y.bounds;
    for (name, edge) in [("window", sim.phi), ("", sim.phi + width)] {
        whole.series.push(Series::new(
            name,
            Role::Cursor,
            Kind::Line,
            vec![[edge, lo], [edge, hi]],
        ));
    }
    Ok(Sheet {
        title: format!(
            "Theorem 2 after N = {} steps: φ_N = {:.6}, ψ_N = {:.4} · x_0 = {} · {} · γ {} · H {}",
            sim.steps,
            sim.phi,
            sim.psi,
            fmt_state(&episode.initial),
            cost_label(params),
            params.gamma,
            params.horizon
        ),
        columns: 2,
        panels: vec![whole, sim.panel()],
    })
}

/// The coefficient spectrum of one expansion: per level j, max_i |alpha_ij|.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Spectrum {
    pub levels: Vec<f64>,
    /// gamma^j, scaled to meet the measured spectrum at level 0.
    pub predicted: Vec<f64>,
    /// log2(1/gamma): the Hölder exponent a gamma^j decay implies (meaningful for gamma > 1/2).
    pub holder: f64,
    /// The decay exponent fitted to the measured levels: max|alpha_j| ~ 2^(-fitted j).
    pub fitted: f64,
}

impl Spectrum {
    pub fn of(faber: &Faber, gamma: f64) -> Self {
        let levels: Vec<f64> = faber
            .levels
            .iter()
            .map(|l| l.iter().fold(0.0f64, |m, a| m.max(a.abs())))
            .collect();
        let first = levels.first().copied().unwrap_or(1.0);
        let predicted = (0..levels.len())
            .map(|j| first * gamma.powi(j as i32))
            .collect();
        let points: Vec<(f64, f64)> = levels
            .iter()
            .enumerate()
            .filter(|(_, v)| **v > 0.0)
            .map(|(j, v)| (j as f64, v.log2()))
            .collect();
        let n = points.len() as f64;
        let (mx, my) = points
            .iter()
            .fold((0.0, 0.0), |(a, b), (x, y)| (a + x / n, b + y / n));
        let (sxy, sxx) = points.iter().fold((0.0, 0.0), |(a, b), (x, y)| {
            (a + (x - mx) * (y - my), b + (x - mx) * (x - mx))
        });
        let fitted = if sxx > 0.0 { -sxy / sxx } else { f64::NAN };
        Self {
            levels,
            predicted,
            holder: (1.0 / gamma).log2(),
            fitted,
        }
    }

    pub fn panel(&self, gamma: f64) -> Panel {
        let log = |v: &[f64]| -> Vec<[f64; 2]> {
            v.iter()
                .enumerate()
                .filter(|(_, y)| **y > 0.0)
                .map(|(j, y)| [j as f64, y.log10()])
                .collect()
        };
        let series = vec![
            Series::new(
                "max |α_ij| at level j",
                Role::Faber,
                Kind::Line,
                log(&self.levels),
            ),
            Series::new(
                format!("γ^j (γ = {gamma})"),
                Role::Reference,
                Kind::Line,
                log(&self.predicted),
            ),
        ];
        let y = padded_bounds(series.iter().flat_map(|s| s.points.iter().map(|p| p[1])));
        let holder = if gamma > 0.5 {
            format!("Hölder exponent log2(1/γ) = {:.3}", self.holder)
        } else {
            "γ ≤ 1/2: Lipschitz-like decay".into()
        };
        Panel {
            title: format!(
                "coefficient spectrum · {holder} · fitted decay 2^(-{:.3} j)",
                self.fitted
            ),
            x: Axis {
                label: "level j".into(),
                bounds: [0.0, self.levels.len().saturating_sub(1).max(1) as f64],
            },
            y: Axis {
                label: "log10 max |α_ij|".into(),
                bounds: y,
            },
            series,
            heatmap: None,
        }
    }
}

fn spectrum(params: &Params) -> Sheet {
    let x = params.initial_state();
    let faber = Faber::from_nodes(params.base(), &params.model().node_values(&x, params.order));
    Sheet {
        title: format!(
            "Faber–Schauder coefficient spectrum · x = {} · {} · γ {}",
            fmt_state(&x),
            cost_label(params),
            params.gamma
        ),
        columns: 1,
        panels: vec![Spectrum::of(&faber, params.gamma).panel(params.gamma)],
    }
}

/// The sheet of a figure for these parameters (`steps` only matters for the episode views).
pub fn build(name: FigureName, params: &Params, steps: usize) -> Result<Sheet, String> {
    build_with(name, params, steps, &|_, _| {})
}

/// [`build`], reporting (done, total) of the long figures (`episodes`: steps; `basin`, on
/// its default grid: cells) as they go.
pub fn build_with(
    name: FigureName,
    params: &Params,
    steps: usize,
    progress: basin::Progress,
) -> Result<Sheet, String> {
    match name {
        FigureName::Origin => Ok(origin(params)),
        FigureName::Faber => Ok(faber(params)),
        FigureName::Poly => fit(params, "polynomial approximation"),
        FigureName::Gammas => Ok(gammas(params)),
        FigureName::Episodes => episodes(params, steps, progress),
        FigureName::Quadratic => fit(params, "quadratic approximation"),
        FigureName::Selfsim => selfsim(params, steps),
        FigureName::Spectrum => Ok(spectrum(params)),
        FigureName::Basin => {
            let grid = basin::Grid {
                base: basin::Grid::base_of(params),
                ..basin::Grid::default()
            };
            let never = std::sync::atomic::AtomicBool::new(false);
            Ok(basin::Basin::compute(params, grid, steps, progress, &never)?.sheet())
        }
    }
}
