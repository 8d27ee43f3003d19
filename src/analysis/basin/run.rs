//! The episodes of a basin map: the two controllers it shows, one episode per cell and
//! controller, all of them (or the rows asked for) in one parallel pass.

use super::grid::Grid;
use crate::analysis::{Error, exact_counterpart};
use crate::engine::coords::Coords;
use crate::engine::overrides::Overrides;
use crate::engine::params::{ControllerKind, ParamError, Params, Preset};
use rayon::prelude::*;
use std::sync::atomic::{AtomicUsize, Ordering};

/// The `episodes` figure's pair, `[approx, exact]`: the approximate controller with the
/// parameters given, the exact one by that figure's rules ([`exact_counterpart`]).
pub fn controllers(params: &Params) -> [Params; 2] {
    [
        Params {
            controller: ControllerKind::Approx,
            ..params.clone()
        },
        exact_counterpart(params),
    ]
}

/// Which of the named controller's parameters the controller beside it takes as well
/// (beyond the system, its action set, the seed and the state, which it always shares).
/// The command line shares the ones given as flags; the explorer the ones that differ from
/// the named controller's preset.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Shared {
    /// The stage cost, with its weights `q` where they were given too.
    pub cost: bool,
    pub q: bool,
    pub gamma: bool,
    pub horizon: bool,
}

impl Shared {
    /// Nothing but the system: the partner at its preset exactly.
    pub const NONE: Shared = Shared {
        cost: false,
        q: false,
        gamma: false,
        horizon: false,
    };

    /// The parameters given (on the command line, or in a `--params` file under it).
    pub fn given(given: &Overrides) -> Self {
        Self {
            cost: given.cost.is_some(),
            q: given.q.is_some(),
            gamma: given.gamma.is_some(),
            horizon: given.horizon.is_some(),
        }
    }

    /// What either shares.
    pub fn or(self, other: Shared) -> Shared {
        Shared {
            cost: self.cost || other.cost,
            q: self.q || other.q,
            gamma: self.gamma || other.gamma,
            horizon: self.horizon || other.horizon,
        }
    }

    /// Those of the named controller's parameters that differ from its preset's own on
    /// its system (what someone exploring has changed).
    pub fn differing(named: &Params) -> Self {
        let preset = named.preset.params_on(named.system);
        Self {
            cost: named.cost != preset.cost,
            q: named.q != preset.q,
            gamma: named.gamma.to_bits() != preset.gamma.to_bits(),
            horizon: named.horizon != preset.horizon,
        }
    }
}

/// The two controllers a basin map shows, `[named, partner]`: the one `named.controller`
/// names (approx, exact, bound or dp) with its parameters as they are, and beside it the
/// approximate controller at approx-paper, or the exact controller at exact-paper when the
/// named one is the approximate one. The partner has the named one's system, action set
/// (the preset's order and replanning for it), seed and state, and the cost, weights, γ and
/// horizon that `shared` says. An error names the partner's parameter it cannot take.
pub fn pair(named: &Params, shared: &Shared) -> Result<[Params; 2], ParamError> {
    let (controller, preset) = match named.controller {
        ControllerKind::Approx => (ControllerKind::Exact, Preset::ExactPaper),
        ControllerKind::Exact | ControllerKind::Bound | ControllerKind::Dp => {
            (ControllerKind::Approx, Preset::ApproxPaper)
        }
    };
    let base = preset.params_on(named.system);
    let base = if base.actions == named.actions {
        base
    } else {
        base.with_actions(named.actions)
    };
    let mut partner = Params {
        controller,
        seed: named.seed,
        state: named.state,
        ..base
    };
    if shared.cost {
        partner.cost = named.cost;
    }
    if shared.q {
        partner.q = named.q;
    }
    if shared.gamma {
        partner.gamma = named.gamma;
    }
    if shared.horizon {
        partner.horizon = named.horizon;
    }
    partner.validate()?;
    Ok([named.clone(), partner])
}

/// [`pair`] for the explorer, and wherever no flags were given: sharing what differs from
/// the named controller's preset. Its parameters were validated, and so is the partner of
/// valid parameters; should it not be, the named one's own pair ([`Shared::NONE`]).
pub fn pair_of(named: &Params) -> [Params; 2] {
    pair(named, &Shared::differing(named))
        .or_else(|_| pair(named, &Shared::NONE))
        .unwrap_or_else(|_| controllers(named))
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

/// Polled between cells: once it is set the computation ends with [`Error::Cancelled`]
/// ([`Cancel::NEVER`] runs it to its end).
pub use crate::engine::cancel::Cancel;

/// Row `row` (one y value) of both controllers' maps, `[named, partner]` as [`pair`]
/// gives them, in parallel: the explorer streams a map in row by row.
pub fn row(
    controllers: &[Params; 2],
    grid: &Grid,
    row: usize,
    steps: usize,
    cancel: &Cancel,
) -> Result<[Cells; 2], Error> {
    let states: Vec<Coords> = (0..grid.x.cells).map(|c| grid.state(c, row)).collect();
    let jobs: Vec<(&Params, Coords)> = controllers
        .iter()
        .flat_map(|p| states.iter().map(move |s| (p, *s)))
        .collect();
    let all = run_cells(
        &jobs,
        episode_steps(&controllers[0], steps),
        &|_, _| {},
        cancel,
    )?;
    let (first, second) = all.split_at(states.len());
    Ok([cells(first), cells(second)])
}

/// One episode per job on rayon, results in job order.
fn run_cells(
    jobs: &[(&Params, Coords)],
    steps: usize,
    progress: Progress,
    cancel: &Cancel,
) -> Result<Vec<Run>, Error> {
    let done = AtomicUsize::new(0);
    jobs.par_iter()
        .map(|(params, state)| {
            if cancel.is_cancelled() {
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
    /// One row per y value computed (all of them, or a shard's, in the order of
    /// [`Basin::rows`]), one entry per x value.
    pub lengths: Vec<Vec<usize>>,
    /// Each episode's return (its rewards summed), laid out as `lengths`.
    pub returns: Vec<Vec<f64>>,
    /// Whether each episode did what the task asks, laid out as `lengths`.
    pub success: Vec<Vec<bool>>,
}

impl Map {
    /// A controller's map with no row computed yet.
    pub fn empty(params: Params) -> Self {
        Map {
            params,
            lengths: Vec::new(),
            returns: Vec::new(),
            success: Vec::new(),
        }
    }

    /// The maps of both controllers of [`pair_of`] with no row computed yet.
    pub fn empty_pair(params: &Params) -> Vec<Map> {
        pair_of(params).into_iter().map(Map::empty).collect()
    }

    /// A row more, as [`row`] gives it.
    pub fn push_row(&mut self, (lengths, returns, success): Cells) {
        self.lengths.push(lengths);
        self.returns.push(returns);
        self.success.push(success);
    }

    /// The controller's name, `approx`, `exact`, `bound` or `dp` (the JSON's `name`).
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

/// Both controllers' maps over one grid (or over some of its rows).
#[derive(Debug, Clone, PartialEq)]
pub struct Basin {
    pub grid: Grid,
    /// The longest episode (`--steps`, at most the system's time limit).
    pub steps: usize,
    /// `[named, partner]` ([`pair`]).
    pub maps: Vec<Map>,
    /// The rows (y indexes) computed, ascending, where only some were (a shard); None for
    /// every row.
    pub rows: Option<Vec<usize>>,
}

impl Basin {
    /// Both maps of `controllers` (as [`pair`] gives them); `steps` of 0 means the
    /// system's time limit. All cells of both controllers share one parallel pass, so the
    /// cores stay busy to the end.
    pub fn compute(
        controllers: &[Params; 2],
        grid: Grid,
        steps: usize,
        progress: Progress,
        cancel: &Cancel,
    ) -> Result<Self, Error> {
        let rows: Vec<usize> = (0..grid.y.cells).collect();
        let mut basin = Self::compute_rows(controllers, grid, steps, &rows, progress, cancel)?;
        basin.rows = None;
        Ok(basin)
    }

    /// [`Self::compute`] for the rows `rows` alone (y indexes, ascending, each below the
    /// grid's y cells): a shard of the map, which [`super::join`] joins with the others.
    /// Each cell's numbers are those of the whole map's.
    pub fn compute_rows(
        controllers: &[Params; 2],
        grid: Grid,
        steps: usize,
        rows: &[usize],
        progress: Progress,
        cancel: &Cancel,
    ) -> Result<Self, Error> {
        if let Some(bad) = rows
            .iter()
            .enumerate()
            .find(|&(i, &r)| r >= grid.y.cells || (i > 0 && rows[i - 1] >= r))
        {
            return Err(Error::Rows {
                row: *bad.1,
                cells: grid.y.cells,
            });
        }
        let steps = episode_steps(&controllers[0], steps);
        let states: Vec<Coords> = rows
            .iter()
            .flat_map(|&row| (0..grid.x.cells).map(move |col| grid.state(col, row)))
            .collect();
        let jobs: Vec<(&Params, Coords)> = controllers
            .iter()
            .flat_map(|p| states.iter().map(move |s| (p, *s)))
            .collect();
        let all = run_cells(&jobs, steps, progress, cancel)?;
        let n = states.len();
        let maps = controllers
            .iter()
            .enumerate()
            .map(|(i, params)| {
                let mut map = Map::empty(params.clone());
                for row in all[i * n..(i + 1) * n].chunks(grid.x.cells) {
                    map.push_row(cells(row));
                }
                map
            })
            .collect();
        Ok(Self {
            grid,
            steps,
            maps,
            rows: Some(rows.to_vec()),
        })
    }
}

/// `--steps` 0 (not given) is the system's time limit (gymnasium's 500 for the
/// cart-pole); more is capped at that limit.
pub fn episode_steps(params: &Params, steps: usize) -> usize {
    let limit = params.model().max_episode_steps();
    if steps == 0 { limit } else { steps.min(limit) }
}
