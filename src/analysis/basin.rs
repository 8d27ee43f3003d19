//! Basins of attraction: a grid of initial states, each cell the length of one episode from
//! it, for the approximate and the exact controller side by side. The paper claims the
//! approximate method wins "for a wide range of initial conditions"; this is the map that
//! tests it.
//!
//! A cell is exactly the episode `--state <cell> --seed S --steps K` runs (the same fresh
//! controller and random streams), so any cell can be checked on its own.
//!
//! What a basin map is, and its JSON: docs/design.md §13.

use crate::analysis::{Error, exact_counterpart};
use crate::engine::coords::Coords;
use crate::engine::params::{ControllerKind, Params};
use crate::engine::system::Coordinate;
use crate::engine::systems::{BasinAxis, SystemId};
use crate::present::figure::{Axis, Heatmap, Kind, Panel, Role, Series, Sheet};
use rayon::prelude::*;
use serde::{Serialize, Serializer};
use serde_json::{Value, json};
use std::sync::atomic::{AtomicUsize, Ordering};

/// A state coordinate a grid axis can vary: one of the system's.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Var {
    pub system: SystemId,
    /// Its index in a state.
    pub index: usize,
}

impl Var {
    /// The coordinate with this name on the system.
    pub fn parse(system: SystemId, text: &str) -> Option<Self> {
        let index = system.spec().coordinate(text)?;
        Some(Self { system, index })
    }

    /// Every coordinate of the system.
    pub fn all(system: SystemId) -> impl Iterator<Item = Var> {
        (0..system.spec().dim()).map(move |index| Var { system, index })
    }

    fn coordinate(self) -> &'static Coordinate {
        &self.system.spec().coordinates[self.index]
    }

    /// Its name on the command line and in JSON.
    pub fn name(self) -> &'static str {
        self.coordinate().name
    }

    /// Its index in a state.
    pub fn index(self) -> usize {
        self.index
    }

    /// An axis label with the unit.
    pub fn label(self) -> String {
        self.coordinate().label()
    }

    /// Whether a state given by hand may hold this value here (the environment's range).
    fn allows(self, value: f64) -> bool {
        let bounds = self
            .system
            .state_bounds()
            .get(self.index)
            .copied()
            .flatten();
        bounds.is_none_or(|range| range.contains(value))
    }
}

/// By its name.
impl Serialize for Var {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.serialize_str(self.name())
    }
}

/// The cells a grid side may have.
pub const CELLS_RANGE: std::ops::RangeInclusive<usize> = 2..=200;

/// One side of the grid: `cells` values of `var` from `lo` to `hi`, both included.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GridAxis {
    pub var: Var,
    pub lo: f64,
    pub hi: f64,
    pub cells: usize,
}

impl GridAxis {
    /// `lo + (hi - lo) * i / (n - 1)`, i = 0..n-1.
    pub fn values(&self) -> Vec<f64> {
        let n = self.cells.max(2);
        (0..n)
            .map(|i| self.lo + (self.hi - self.lo) * i as f64 / (n - 1) as f64)
            .collect()
    }

    /// What `--basin-x`/`--basin-y` accept on a system, for error messages: the ranges
    /// are those `--state` keeps the coordinates to.
    pub fn allowed(system: SystemId) -> String {
        let names: Vec<&str> = Var::all(system).map(Var::name).collect();
        let ranges: Vec<String> = Var::all(system)
            .filter_map(|v| {
                let range = system.state_bounds().get(v.index).copied().flatten()?;
                Some(format!("{} in {}", v.name(), range.text))
            })
            .collect();
        let within = if ranges.is_empty() {
            String::new()
        } else {
            format!(", within {}", ranges.join(", "))
        };
        format!(
            "VAR:LO:HI with VAR one of {} and finite numbers LO < HI{within}",
            names.join(", ")
        )
    }

    /// `VAR:LO:HI` (the cell count comes from `--cells`).
    pub fn parse_range(system: SystemId, text: &str) -> Result<(Var, f64, f64), String> {
        let allowed = || format!("expected {}", Self::allowed(system));
        let parts: Vec<&str> = text.split(':').collect();
        let [var, lo, hi] = parts[..] else {
            return Err(allowed());
        };
        let var = Var::parse(system, var.trim()).ok_or_else(allowed)?;
        let number = |t: &str| t.trim().parse::<f64>().ok().filter(|v| v.is_finite());
        match (number(lo), number(hi)) {
            // the grid's values lo + (hi - lo) i / (n - 1) must be finite too
            // every cell a state `--state` would take
            (Some(lo), Some(hi))
                if lo < hi && (hi - lo).is_finite() && [lo, hi].iter().all(|v| var.allows(*v)) =>
            {
                Ok((var, lo, hi))
            }
            _ => Err(allowed()),
        }
    }
}

/// A grid of initial states: two coordinates vary, the other two are the base state's.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Grid {
    pub x: GridAxis,
    pub y: GridAxis,
    pub base: Coords,
}

impl Default for Grid {
    /// The cart-pole's grid: θ from -0.2 to 0.2 rad against θ̇ from -2 to 2 rad/s.
    fn default() -> Self {
        Self::of(SystemId::CartPole)
    }
}

impl Grid {
    /// A system's default grid: its descriptor's two axes, 21 × 21, from the origin; a
    /// finite system's board, every cell (columns across, rows up).
    pub fn of(system: SystemId) -> Self {
        let axis = |a: BasinAxis| GridAxis {
            var: Var {
                system,
                index: a.index,
            },
            lo: a.lo,
            hi: a.hi,
            cells: 21,
        };
        match system.basin_axes() {
            Some([x, y]) => Self {
                x: axis(x),
                y: axis(y),
                base: Coords::zeros(system.spec().dim()),
            },
            // a finite system's board, every cell: columns across, rows up
            None => {
                let (rows, cols) = system.board().unwrap_or((1, 1));
                let side = |n: usize| GridAxis {
                    var: Var { system, index: 0 },
                    lo: 0.0,
                    hi: n.saturating_sub(1) as f64,
                    cells: n,
                };
                Self {
                    x: side(cols),
                    y: side(rows),
                    base: Coords::zeros(1),
                }
            }
        }
    }

    /// The base state for a session: the given `--state`, or zeros (not the seed's reset
    /// state, so a map does not move when only the seed changes).
    pub fn base_of(params: &Params) -> Coords {
        // a finite system's base is a state of the table (Taxi's passenger and destination
        // come from it): the seed-0 reset state
        let reset = || params.model().reset(0);
        match params.state {
            Some(state) => state,
            None if params.system.is_finite() => reset(),
            None => Coords::zeros(params.system.spec().dim()),
        }
    }

    /// On a finite system: the board's (rows, columns), which the grid spans cell by cell.
    fn board(&self) -> Option<(usize, usize)> {
        self.x.var.system.board()
    }

    /// The axes' names and labels: the coordinates', or a board's `column` and `row`.
    pub fn axis_names(&self) -> [(&'static str, String); 2] {
        match self.board() {
            Some(_) => [("column", "column".into()), ("row", "row".into())],
            None => [
                (self.x.var.name(), self.x.var.label()),
                (self.y.var.name(), self.y.var.label()),
            ],
        }
    }

    pub fn cells(&self) -> usize {
        self.x.cells * self.y.cells
    }

    /// The initial state of the cell in column `col` (x value) and row `row` (y value).
    pub fn state(&self, col: usize, row: usize) -> Coords {
        if self.board().is_some() {
            let system = self.x.var.system;
            let base = self.base.first().copied().unwrap_or(0.0) as usize;
            return Coords::of([system.at_cell(base, row, col) as f64]);
        }
        self.base
            .with(self.x.var.index(), self.x.values()[col])
            .with(self.y.var.index(), self.y.values()[row])
    }

    /// Every cell's state, row by row (y outer, x inner).
    pub fn states(&self) -> Vec<Coords> {
        (0..self.y.cells)
            .flat_map(|row| (0..self.x.cells).map(move |col| self.state(col, row)))
            .collect()
    }

    /// Row and column of the cell nearest `state`, if it lies within the grid (half a cell
    /// around its outer values).
    pub fn cell_of(&self, state: &[f64]) -> Option<(usize, usize)> {
        if self.board().is_some() {
            let system = self.x.var.system;
            let s = state.first().copied().unwrap_or(0.0) as usize;
            let (row, col) = system.cell_of(s)?;
            // on Taxi, only while the passenger and destination are the map's
            return (self.state(col, row).first() == state.first()).then_some((row, col));
        }
        let nearest = |axis: &GridAxis, v: f64| {
            let step = (axis.hi - axis.lo) / (axis.cells - 1) as f64;
            let i = ((v - axis.lo) / step).round();
            (i >= 0.0 && i < axis.cells as f64).then_some(i as usize)
        };
        let col = nearest(&self.x, state[self.x.var.index()])?;
        let row = nearest(&self.y, state[self.y.var.index()])?;
        Some((row, col))
    }
}

/// The two controllers of the map, `[approx, exact]`: the approximate one with the flags
/// given, the exact one by the `episodes` figure's rules.
pub fn controllers(params: &Params) -> [Params; 2] {
    [
        Params {
            controller: ControllerKind::Approx,
            ..params.clone()
        },
        exact_counterpart(params),
    ]
}

/// The episode from `state`, `steps` steps at most (and the system's time limit): its
/// length, its return (gymnasium's rewards summed) and whether it did what the task asks
/// with `steps` the cap (the system's success rule).
pub fn cell(params: &Params, state: Coords, steps: usize) -> Result<Run, Error> {
    let params = Params {
        state: Some(state),
        ..params.clone()
    };
    let episode = params.run_episode(steps)?;
    Ok((
        episode.steps(),
        episode.reward(),
        episode.succeeded_within(steps),
    ))
}

/// One cell's episode: its length, its return, its success.
pub type Run = (usize, f64, bool);

/// One row of a controller's map: each cell's episode length, return and success.
pub type Cells = (Vec<usize>, Vec<f64>, Vec<bool>);

fn cells(runs: &[Run]) -> Cells {
    let mut row: Cells = (Vec::new(), Vec::new(), Vec::new());
    for &(length, ret, success) in runs {
        row.0.push(length);
        row.1.push(ret);
        row.2.push(success);
    }
    row
}

/// Called from any thread with (cells done, cells in all).
pub type Progress<'a> = &'a (dyn Fn(usize, usize) + Sync);

/// Asked between cells whether to stop (the computation then ends with
/// [`Error::Cancelled`]).
pub type Cancel<'a> = &'a (dyn Fn() -> bool + Sync);

/// A [`Cancel`] that never stops.
pub fn never() -> bool {
    false
}

/// Row `row` (one y value) of both controllers' maps, `[approx, exact]`, in parallel: the
/// explorer streams a map in row by row.
pub fn row(
    params: &Params,
    grid: &Grid,
    row: usize,
    steps: usize,
    cancel: Cancel,
) -> Result<[Cells; 2], Error> {
    let states: Vec<Coords> = (0..grid.x.cells).map(|c| grid.state(c, row)).collect();
    let runs = controllers(params);
    let jobs: Vec<(&Params, Coords)> = runs
        .iter()
        .flat_map(|p| states.iter().map(move |s| (p, *s)))
        .collect();
    let all = run_cells(&jobs, episode_steps(params, steps), &|_, _| {}, cancel)?;
    let (approx, exact) = all.split_at(states.len());
    Ok([cells(approx), cells(exact)])
}

/// One episode per job on rayon, results in job order.
fn run_cells(
    jobs: &[(&Params, Coords)],
    steps: usize,
    progress: Progress,
    cancel: Cancel,
) -> Result<Vec<Run>, Error> {
    let done = AtomicUsize::new(0);
    jobs.par_iter()
        .map(|(params, state)| {
            if cancel() {
                return Err(Error::Cancelled);
            }
            let run = cell(params, *state, steps)?;
            progress(done.fetch_add(1, Ordering::Relaxed) + 1, jobs.len());
            Ok(run)
        })
        .collect()
}

/// One controller's map.
#[derive(Debug, Clone, PartialEq)]
pub struct Map {
    /// The controller's parameters (its kind among them).
    pub params: Params,
    /// One row per y value, one entry per x value.
    pub lengths: Vec<Vec<usize>>,
    /// Each episode's return (its rewards summed), laid out as `lengths`.
    pub returns: Vec<Vec<f64>>,
    /// Whether each episode did what the task asks, laid out as `lengths`.
    pub success: Vec<Vec<bool>>,
}

impl Map {
    /// The maps of both controllers with no row computed yet.
    pub fn empty_pair(params: &Params) -> Vec<Map> {
        controllers(params)
            .into_iter()
            .map(|params| Map {
                params,
                lengths: Vec::new(),
                returns: Vec::new(),
                success: Vec::new(),
            })
            .collect()
    }

    /// A row more, as [`row`] gives it.
    pub fn push_row(&mut self, (lengths, returns, success): Cells) {
        self.lengths.push(lengths);
        self.returns.push(returns);
        self.success.push(success);
    }

    /// The controller's name, `approx` or `exact` (the JSON's `name`).
    pub fn name(&self) -> &'static str {
        self.params.controller.name()
    }

    /// How many cells' episodes did what the task asks.
    pub fn successes(&self) -> usize {
        self.success.iter().flatten().filter(|&&s| s).count()
    }

    pub fn fraction(&self) -> f64 {
        let cells = self.lengths.iter().map(Vec::len).sum::<usize>();
        self.successes() as f64 / cells.max(1) as f64
    }
}

/// Both controllers' maps over one grid.
#[derive(Debug, Clone, PartialEq)]
pub struct Basin {
    pub grid: Grid,
    /// The longest episode (`--steps`, at most gymnasium's 500).
    pub steps: usize,
    pub maps: Vec<Map>,
}

impl Basin {
    /// Both maps; `steps` of 0 means gymnasium's 500. All cells of both controllers share one
    /// parallel pass, so the two cores stay busy to the end.
    pub fn compute(
        params: &Params,
        grid: Grid,
        steps: usize,
        progress: Progress,
        cancel: Cancel,
    ) -> Result<Self, Error> {
        let steps = episode_steps(params, steps);
        let states = grid.states();
        let runs = controllers(params);
        let jobs: Vec<(&Params, Coords)> = runs
            .iter()
            .flat_map(|p| states.iter().map(move |s| (p, *s)))
            .collect();
        let all = run_cells(&jobs, steps, progress, cancel)?;
        let maps = runs
            .into_iter()
            .zip(all.chunks(states.len()))
            .map(|(params, runs)| {
                let mut map = Map {
                    params,
                    lengths: Vec::new(),
                    returns: Vec::new(),
                    success: Vec::new(),
                };
                for row in runs.chunks(grid.x.cells) {
                    map.push_row(cells(row));
                }
                map
            })
            .collect();
        Ok(Self { grid, steps, maps })
    }

    /// The `--json` document (its schema is in the README).
    pub fn json(&self) -> Value {
        let [x, y] = self.grid.axis_names();
        let axis = |a: &GridAxis, name: &str| json!({"var": name, "lo": a.lo, "hi": a.hi, "values": a.values()});
        let controllers: Vec<Value> = self
            .maps
            .iter()
            .map(|m| {
                let mut params = json!(m.params);
                params["steps"] = json!(self.steps);
                json!({"name": m.name(), "params": params, "lengths": m.lengths, "returns": m.returns, "success": m.success})
            })
            .collect();
        json!({
            "figure": "basin",
            "axes": [axis(&self.grid.x, x.0), axis(&self.grid.y, y.0)],
            "base_state": self.grid.base,
            "controllers": controllers,
        })
    }

    /// The figure: one heatmap per controller, side by side.
    pub fn sheet(&self) -> Sheet {
        let g = &self.grid;
        let base = g.base;
        let mut fixed: Vec<String> = Var::all(g.x.var.system)
            .filter(|v| *v != g.x.var && *v != g.y.var)
            .map(|v| format!("{} = {}", v.name(), base[v.index()]))
            .collect();
        // the parts of a finite state the board's cells do not vary (Taxi's passenger and
        // destination)
        if g.x.var.system.is_finite() {
            fixed.extend(crate::present::systems::others(
                g.x.var.system,
                base[0] as usize,
            ));
        }
        // what every cell shares, if anything
        let fixed = if fixed.is_empty() {
            String::new()
        } else {
            format!("{} · ", fixed.join(", "))
        };
        let approx = &self.maps[0].params;
        Sheet {
            title: format!(
                "{} · {} × {} cells · {}seed {} · approx: γ {}, H {}, degree {}, {} samples · exact: exact-paper",
                super::FigureName::Basin.heading(&format!(
                    "episode length from each initial state (at most {})",
                    self.steps
                )),
                g.x.cells,
                g.y.cells,
                fixed,
                approx.seed,
                approx.gamma,
                approx.horizon,
                approx.degree,
                approx.samples,
            ),
            columns: self.maps.len(),
            panels: self
                .maps
                .iter()
                .map(|m| map_panel(g, m, self.steps, None))
                .collect(),
        }
    }
}

/// `--steps` 0 (not given) is the system's time limit (gymnasium's 500 for the
/// cart-pole); more is capped at that limit.
pub fn episode_steps(params: &Params, steps: usize) -> usize {
    let limit = params.model().max_episode_steps();
    if steps == 0 { limit } else { steps.min(limit) }
}

fn controller_title(kind: ControllerKind) -> &'static str {
    match kind {
        ControllerKind::Approx => "approximate controller",
        ControllerKind::Exact => "exact controller",
        ControllerKind::Bound => "bound controller",
        ControllerKind::Dp => "dynamic programming",
    }
}

/// One controller's heatmap panel. `lengths` rows may be missing or short (the explorer
/// fills them in as they finish); `marker` is a state to mark (the explorer's current one).
pub fn map_panel(grid: &Grid, map: &Map, steps: usize, marker: Option<Coords>) -> Panel {
    let (xs, ys) = (grid.x.values(), grid.y.values());
    let values: Vec<Vec<Option<f64>>> = (0..ys.len())
        .map(|r| {
            (0..xs.len())
                .map(|c| {
                    map.lengths
                        .get(r)
                        .and_then(|row| row.get(c))
                        .map(|&l| l as f64)
                })
                .collect()
        })
        .collect();
    let computed = values.iter().flatten().flatten().count();
    let successes = map.successes();
    let goal = crate::present::systems::success_words(grid.x.var.system, steps);
    let title = if computed == grid.cells() {
        format!(
            "{}: {successes}/{} cells {goal} ({:.1}%)",
            controller_title(map.params.controller),
            grid.cells(),
            100.0 * successes as f64 / grid.cells() as f64
        )
    } else {
        format!(
            "{}: {computed}/{} cells done, {successes} {goal}",
            controller_title(map.params.controller),
            grid.cells()
        )
    };
    let heatmap = Heatmap {
        x: xs,
        y: ys,
        values,
        range: [1.0, steps as f64],
        label: "episode length (steps)".into(),
    };
    let [xb, yb] = [heatmap.x_edges(), heatmap.y_edges()];
    // a board has no reset box: its cells are the states
    let board = grid.x.var.system.is_finite();
    let mut series = if board {
        Vec::new()
    } else {
        reset_box(grid, xb, yb)
    };
    let at = |state: &Coords| {
        if board {
            grid.cell_of(state)
                .map(|(row, col)| [col as f64, row as f64])
        } else {
            Some([state[grid.x.var.index()], state[grid.y.var.index()]])
        }
    };
    if let Some(point) = marker.as_ref().and_then(at) {
        series.push(Series::new(
            "current state",
            Role::Cursor,
            Kind::Marker,
            vec![point],
        ));
    }
    let [(_, x_label), (_, y_label)] = grid.axis_names();
    Panel {
        title,
        x: Axis {
            label: x_label,
            bounds: xb,
        },
        y: Axis {
            label: y_label,
            bounds: yb,
        },
        series,
        heatmap: Some(heatmap),
    }
}

/// gymnasium's reset box over the map's two coordinates (the cart-pole's ±0.05, the car's
/// positions at rest, ...) as a closed line, clipped to the map; nothing where it misses
/// the map.
fn reset_box(grid: &Grid, xb: [f64; 2], yb: [f64; 2]) -> Vec<Series> {
    let reset = grid.x.var.system.descriptor().reset_box;
    let (Some(rx), Some(ry)) = (reset.get(grid.x.var.index()), reset.get(grid.y.var.index()))
    else {
        return Vec::new();
    };
    let clip = |v: f64, [lo, hi]: [f64; 2]| v.clamp(lo, hi);
    let [x0, x1] = [rx.lo, rx.hi].map(|v| clip(v, xb));
    let [y0, y1] = [ry.lo, ry.hi].map(|v| clip(v, yb));
    // a range of one value (the car's speed at rest) is a line; outside the map, nothing
    let outside = |lo: f64, hi: f64, r: &crate::engine::system::Range, [a, b]: [f64; 2]| {
        lo > hi || r.hi < a || r.lo > b || (lo == hi && r.lo != r.hi)
    };
    if outside(x0, x1, rx, xb) || outside(y0, y1, ry, yb) || (x0 == x1 && y0 == y1) {
        return Vec::new();
    }
    let name = if rx.lo == -rx.hi && rx == ry {
        format!("gymnasium's reset box (±{})", rx.hi)
    } else {
        format!(
            "gymnasium's reset box ({} {}, {} {})",
            grid.x.var.coordinate().symbol,
            rx.text,
            grid.y.var.coordinate().symbol,
            ry.text
        )
    };
    vec![Series::new(
        name,
        Role::Reference,
        Kind::Line,
        vec![[x0, y0], [x1, y0], [x1, y1], [x0, y1], [x0, y0]],
    )]
}
