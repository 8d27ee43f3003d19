//! Work that would take minutes or gigabytes says so before it starts, and work whose
//! memory cannot be had is refused before it starts (a failed allocation aborts the process,
//! the terminal left raw). The estimate counts the rollout steps the work will run and the
//! values it will hold. A rollout's length is measured, not assumed: a short pilot (16 nodes
//! and 16 random life values from the initial state) tells how soon rollouts are absorbed
//! (the alive and reward costs stop at termination), so a cart-pole curve at horizon 100000
//! is seen to cost the few dozen steps its rollouts really take. Rough on purpose (within a
//! factor of 3 of the time taken, docs/performance.md: `benches/estimates.sh` measures it); a
//! heavy run is only named, never refused: only memory that is not there refuses work.

use crate::analysis::FigureName;
use crate::analysis::basin;
use crate::engine::coords::Coords;
use crate::engine::life::Life;
use crate::engine::params::{ControllerKind, Params};
use crate::engine::systems::{NodeCost, SystemId};

/// Rollout steps (of the cart-pole, see `step_cost`) one thread runs per second, measured on
/// this project's 2-core machine (the cart-pole step with its trigonometry and division; a
/// curve's rollouts in lanes).
const STEPS_PER_SECOND: f64 = 25e6;
/// Bytes held per node: its value, [l, S], its coefficient, and copies on the way.
const BYTES_PER_NODE: f64 = 48.0;
/// Bytes held per random life value beyond its packed digits (the value, [l, S], the job).
const BYTES_PER_SAMPLE: f64 = 96.0;
/// What one step of the system costs against the cart-pole's: its descriptor's measured
/// step cost (the acrobot's rk4 about 20 times the cart-pole's step; the others about as
/// long or less).
fn step_cost(system: SystemId) -> f64 {
    system.descriptor().step_cost
}

/// A deterministic table's node values walk the digits as a tree (each level's walks extend
/// the level above's by one step, so a node costs about M/(M-1) steps whatever the order)
/// and then add stored terms of its state's tail (`tables.rs`): measured in CPU time on
/// CliffWalking at order 11 and 12 with horizons 200 and 1000 and on Taxi at order 9, a node
/// costs about 1.7 cart-pole steps, and a stored term about a two-hundredth of one (the
/// table's own step cost, which prices its rollouts, does not enter).
const TABLE_STEPS_PER_NODE: f64 = 1.7;
const TABLE_STEPS_PER_TERM: f64 = 0.005;

/// A `--json` document holds every node's [l, S] and its Faber–Schauder coefficient: about
/// 50 bytes a node (826 MB for CliffWalking's 16.8 million nodes at order 12), which one
/// thread encodes and writes at about this many bytes a second.
const JSON_BYTES_PER_NODE: f64 = 50.0;
const JSON_BYTES_PER_SECOND: f64 = 400e6;

/// Drawing random life values costs as much as rollouts do when they are long and the
/// rollouts short: one thread draws (and pages in, and frees) about 0.7 GB of packed digits a
/// second, measured with `--figure episodes --horizon 100000 --samples 100000`; counted as
/// this many rollout steps per byte.
const STEPS_PER_LIFE_BYTE: f64 = STEPS_PER_SECOND / 0.67e9;
/// A basin map's episodes mostly end early (the pole falls from most of the grid's cells):
/// measured on the default grid at 10 × 10 and 20 × 20 cells, and the 27 minutes at
/// 200 × 200, they take about a quarter of the longest episode's work.
const BASIN_EPISODE_SHARE: f64 = 0.25;
/// What an expansion of the certified search costs beyond its rollout steps, in cart-pole
/// steps: its prefixes held, ordered and copied, about 40 and 5 more for each number of the
/// state they carry (a distribution's 64), measured in CPU time on the cart-pole and the
/// slippery cliff at the default budget.
const SEARCH_STEPS_PER_EXPANSION: f64 = 40.0;
const SEARCH_STEPS_PER_STATE_NUMBER: f64 = 5.0;
/// From here on a basin map's episodes are measured from a few cells (below, each is taken
/// to last to its cap): the paper's controllers fail the cliff and the taxi, whose episodes
/// then all run to the cap, where the cart-pole's mostly fall early.
const PILOT_SECONDS: f64 = 10.0;
/// From here on an estimate is said aloud.
const HEAVY_SECONDS: f64 = 60.0;
const HEAVY_BYTES: f64 = 2e9;
/// The pilot: this many nodes and as many random life values, each followed this far.
const PILOT_LIVES: usize = 16;
const PILOT_STEPS: usize = 4096;

/// What a run will cost.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Estimate {
    /// Rollout steps, all threads together.
    pub steps: f64,
    /// Peak bytes of the values held.
    pub bytes: f64,
}

/// How far rollouts go from a state before they are absorbed (or reach the horizon): the
/// mean over the pilot's nodes (their digits, then zeros) and its random life values.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Lengths {
    node: f64,
    sample: f64,
}

fn lengths(params: &Params, state: &Coords) -> Lengths {
    let model = params.model();
    let horizon = params.horizon;
    let cap = horizon.min(PILOT_STEPS);
    let base = params.base();
    // a rollout the pilot does not see absorbed is taken to run to the horizon
    let length = |life: &Life| {
        let n = model.rollout(life, state, cap).len();
        if n >= cap { horizon as f64 } else { n as f64 }
    };
    let last = u64::from(base).saturating_pow(params.order);
    let node = (0..PILOT_LIVES)
        .map(|i| {
            let k = (last as f64 * i as f64 / (PILOT_LIVES - 1) as f64) as u64;
            length(&Life::node(base, k.min(last), params.order))
        })
        .sum::<f64>();
    let mut rng = crate::engine::rng::numpy_pcg64(params.seed, &[0x5eed]);
    let sample = (0..PILOT_LIVES)
        .map(|_| length(&Life::random(base, cap, &mut rng)))
        .sum::<f64>();
    // in cart-pole steps, the unit STEPS_PER_SECOND counts
    let cost = step_cost(params.system);
    let node = node / PILOT_LIVES as f64;
    let node = match params.system.descriptor().node_cost {
        NodeCost::Rollout => cost * node,
        // the digits walked as a tree, then the tail's stored terms added
        NodeCost::TableWalk => {
            let digits = f64::from(params.order).min(node);
            TABLE_STEPS_PER_NODE + TABLE_STEPS_PER_TERM * (node - digits)
        }
        NodeCost::TailStep(per_step) => per_step * node,
    };
    Lengths {
        node,
        sample: cost * sample / PILOT_LIVES as f64,
    }
}

impl Estimate {
    /// No work.
    pub const NOTHING: Self = Self {
        steps: 0.0,
        bytes: 0.0,
    };

    /// One curve at the parameters' initial state.
    pub fn curve(params: &Params) -> Self {
        Self::curve_at(params, &params.initial_state())
    }

    /// One curve at `state`: S at every node and at every sample.
    pub fn curve_at(params: &Params, state: &Coords) -> Self {
        let lengths = lengths(params, state);
        let nodes = nodes(params);
        let samples = params.samples as f64;
        Self {
            steps: nodes * lengths.node
                + samples * (lengths.sample + life_bytes(params) * STEPS_PER_LIFE_BYTE),
            bytes: nodes * BYTES_PER_NODE + samples * life_bytes(params),
        }
    }

    /// The certified search at `state`: M steps an expansion, a rollout with zeros every
    /// 64th and the prefixes' keeping, for as many expansions as a pilot search of at most 256 needed where
    /// it certified, else the whole budget; the memory of every prefix the budget allows.
    pub fn search_at(params: &Params, state: &Coords) -> Self {
        let pilot = crate::engine::bound::Search::new(params.tolerance, params.budget.min(256));
        let model = params.model();
        let found = model.min_score(state, pilot);
        let budget = if found.certified {
            found.expanded as f64
        } else {
            params.budget as f64
        };
        let numbers = if model.stochastic() {
            crate::engine::systems::stochastic::MAX_STATES
        } else {
            params.system.spec().dim()
        };
        let per_expansion = (f64::from(params.base()) + params.horizon as f64 / 64.0)
            * step_cost(params.system)
            + SEARCH_STEPS_PER_EXPANSION
            + SEARCH_STEPS_PER_STATE_NUMBER * numbers as f64;
        let state_bytes = 8 * params.system.spec().dim();
        Self {
            steps: budget * per_expansion,
            bytes: search_bytes(params, state_bytes),
        }
    }

    /// The certified search at every state of a table the episode has not ended in, each
    /// with its own pilot: a search certifies in a hundred expansions at one state and
    /// runs its whole budget at the next (the slippery cliff's).
    fn searches_over_table(params: &Params) -> Self {
        let Some(table) = params.system.table() else {
            return Self::NOTHING;
        };
        (0..table.states())
            .filter(|&s| !table.terminal[s])
            .map(|s| Self::search_at(params, &Coords::of([s as f64])))
            .fold(Self::NOTHING, |sum, one| Self {
                steps: sum.steps + one.steps,
                bytes: sum.bytes.max(one.bytes),
            })
    }

    /// One decision of the parameters' controller at `state`.
    pub fn decision_at(params: &Params, state: &Coords) -> Self {
        let lengths = lengths(params, state);
        match params.controller {
            ControllerKind::Exact => Self {
                steps: nodes(params) * lengths.node / params.replan.max(1) as f64,
                bytes: nodes(params) * BYTES_PER_NODE,
            },
            // at most the budget's expansions of M children each, and an expanded prefix in
            // 64 rolled out with zeros, once a replan
            ControllerKind::Bound => {
                let search = Self::search_at(params, state);
                Self {
                    steps: search.steps / params.replan.max(1) as f64,
                    ..search
                }
            }
            // value iteration on a table of at most a few thousand entries
            ControllerKind::Dp => Self {
                steps: 0.0,
                bytes: 0.0,
            },
            ControllerKind::Approx => {
                let lives = f64::from(params.base()) * params.samples as f64;
                Self {
                    steps: lives * (lengths.sample + life_bytes(params) * STEPS_PER_LIFE_BYTE),
                    bytes: lives * life_bytes(params),
                }
            }
        }
    }

    /// An episode of `steps` controller steps (at most the system's time limit).
    pub fn episode(params: &Params, steps: usize) -> Self {
        if steps == 0 {
            return Self::NOTHING;
        }
        let steps = basin::episode_steps(params, steps) as f64;
        let one = Self::decision_at(params, &params.initial_state());
        Self {
            steps: one.steps * steps,
            bytes: one.bytes,
        }
    }

    /// `steps` controller steps, then the curve where they end and the certified search
    /// there (as at the start: the pilot's state).
    pub fn run(params: &Params, steps: usize) -> Self {
        Self::curve(params)
            .then(Self::episode(params, steps))
            .then(Self::search_at(params, &params.initial_state()))
    }

    /// The basin map: an episode of both controllers from each of `cells` states, each
    /// taken to last `BASIN_EPISODE_SHARE` of the cap where episodes can end early, the
    /// whole cap where they cannot (the pendulum's).
    pub fn basin(controllers: &[Params; 2], cells: usize, steps: usize) -> Self {
        let share = if controllers[0].model().can_terminate() {
            BASIN_EPISODE_SHARE
        } else {
            1.0
        };
        Self::basin_with(controllers, cells, steps, [share; 2])
    }

    /// [`Self::basin`], with each controller's share of the cap its episodes last.
    fn basin_with(controllers: &[Params; 2], cells: usize, steps: usize, shares: [f64; 2]) -> Self {
        let steps = if steps == 0 { usize::MAX } else { steps };
        controllers
            .iter()
            .zip(shares)
            .map(|(p, share)| {
                let one = Self::episode(p, steps);
                Self {
                    steps: one.steps * cells as f64 * share,
                    bytes: one.bytes,
                }
            })
            .fold(Self::NOTHING, Self::then)
    }

    /// The basin map over `grid`, the episodes' real lengths measured where the work may be
    /// heavy: if every episode running to its cap would take ten seconds or more, the
    /// episodes of both controllers from a few cells (the centre and two corners, a
    /// small part of a map that large; on a board the centre and the corners that are no
    /// hole nor goal) tell how long they last. `rows` is how many of the
    /// grid's rows are computed (a shard's, or all).
    pub fn basin_measured(
        controllers: &[Params; 2],
        grid: &basin::Grid,
        rows: usize,
        steps: usize,
    ) -> Self {
        let cells = grid.x.cells * rows;
        let whole = Self::basin_with(controllers, cells, steps, [1.0; 2]);
        if whole.seconds() < PILOT_SECONDS {
            // light work, never said aloud: every episode taken to its cap, at most the truth
            return whole;
        }
        let cap = basin::episode_steps(&controllers[0], steps);
        let (w, h) = (grid.x.cells, grid.y.cells);
        let (pilots, open) = if controllers[0].system.board().is_some() {
            // a board's holes and goal end an episode at once: the pilots are the centre
            // and the corners an episode runs from, and the map costs what its open cells do
            let model = controllers[0].model();
            let runs = |&(col, row): &(usize, usize)| !model.terminated(&grid.state(col, row));
            let candidates = [
                (w / 2, h / 2),
                (0, 0),
                (w - 1, 0),
                (0, h - 1),
                (w - 1, h - 1),
            ];
            let pilots: Vec<(usize, usize)> = candidates.into_iter().filter(runs).collect();
            let open = (0..h)
                .flat_map(|row| (0..w).map(move |col| (col, row)))
                .filter(runs)
                .count();
            (pilots, open as f64 / (w * h) as f64)
        } else {
            (vec![(w / 2, h / 2), (0, 0), (w - 1, h - 1)], 1.0)
        };
        if pilots.is_empty() {
            return whole;
        }
        let shares = controllers.clone().map(|p| {
            let lasted: usize = pilots
                .iter()
                .map(|&(col, row)| {
                    basin::cell(&p, grid.state(col, row), cap).map_or(cap, |(n, _, _)| n)
                })
                .sum();
            let share = lasted as f64 / (pilots.len() * cap.max(1)) as f64;
            (share * open).max(1.0 / cap.max(1) as f64)
        });
        Self::basin_with(controllers, cells, steps, shares)
    }

    /// `--figure NAME` with `steps` episode steps (the figure's own default when 0).
    pub fn figure(name: FigureName, params: &Params, steps: usize) -> Self {
        let steps = if steps == 0 {
            name.default_steps()
        } else {
            steps
        };
        let curves = |n: f64| {
            let one = Self::curve(params);
            Self {
                steps: one.steps * n,
                ..one
            }
        };
        match name {
            // the origin and its two neighbours; four values of gamma
            FigureName::Origin => curves(3.0),
            FigureName::Gammas => curves(4.0),
            FigureName::Faber | FigureName::Poly | FigureName::Quadratic | FigureName::Spectrum => {
                curves(1.0)
            }
            FigureName::Episodes => basin::controllers(params)
                .iter()
                .map(|p| Self::episode(p, steps))
                .fold(Self::NOTHING, Self::then),
            FigureName::Selfsim => Self::run(params, steps).then(Self::curve(params)),
            FigureName::Basin => {
                let grid = basin::Grid::of(params.system);
                Self::basin_measured(&basin::pair_of(params), &grid, grid.y.cells, steps)
            }
            // every state's nodes and approximate decision (about a curve each)
            FigureName::Dp => curves(params.system.table().map_or(1, |t| t.states()) as f64),
            // a search per state, then 100 episodes per state for each of two controllers
            FigureName::Feedback => {
                let states = params.system.table().map_or(1, |t| t.states());
                // the episodes follow pi* or the searches' cached first digits: table lookups
                let closed = Params {
                    controller: ControllerKind::Dp,
                    ..params.clone()
                };
                let episodes = Self::episode(&closed, params.model().max_episode_steps());
                let episodes = Self {
                    steps: episodes.steps * (2 * states) as f64 * 100.0,
                    ..episodes
                };
                Self::searches_over_table(params).then(episodes)
            }
            // a search per state of a table, then one per gamma of the sweep
            FigureName::Bound => {
                let gammas = crate::analysis::bound::GAMMAS.len();
                let one = Self::search_at(params, &params.initial_state());
                Self::searches_over_table(params).then(Self {
                    steps: one.steps * gammas as f64,
                    ..one
                })
            }
        }
    }

    /// Writing the `--json` document of a curve: its nodes, encoded on one thread (counted
    /// in the steps the other threads could have run meanwhile).
    pub fn json_document(params: &Params) -> Self {
        let seconds = nodes(params) * JSON_BYTES_PER_NODE / JSON_BYTES_PER_SECOND;
        Self {
            steps: seconds * STEPS_PER_SECOND * rayon::current_num_threads() as f64,
            bytes: 0.0,
        }
    }

    /// This work, then `next`: the steps add up, the memory is the larger of the two.
    pub fn then(self, next: Self) -> Self {
        Self {
            steps: self.steps + next.steps,
            bytes: self.bytes.max(next.bytes),
        }
    }

    pub fn seconds(&self) -> f64 {
        self.steps / (STEPS_PER_SECOND * rayon::current_num_threads() as f64)
    }

    /// Whether it takes a minute or more, or gigabytes.
    pub fn is_heavy(&self) -> bool {
        self.seconds() >= HEAVY_SECONDS || self.bytes >= HEAVY_BYTES
    }

    /// "about 34 s on 2 threads (1.7e9 rollout steps, 0.8 GB of memory)": the time first, so
    /// a line cut short still says it.
    pub fn describe(&self) -> String {
        format!(
            "about {} on {} threads ({:.1e} rollout steps, {:.1} GB of memory)",
            duration(self.seconds()),
            rayon::current_num_threads(),
            self.steps,
            self.bytes / 1e9
        )
    }

    /// Refuses work whose memory is not there (more than the memory available now, or the
    /// process's address-space limit): `what` names the flags at fault ("--samples
    /// 10000000"). A failed allocation would abort the process instead, half-way.
    pub fn check_memory(&self, what: &str) -> Result<(), MemoryError> {
        match available_memory() {
            Some(available) if self.bytes > available => Err(MemoryError {
                flags: what.to_string(),
                needed: self.bytes,
                available,
            }),
            _ => Ok(()),
        }
    }
}

/// Work refused before it starts: it needs more memory than there is.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error(
    "{flags}: the work needs about {:.1} GB of memory and {:.1} GB are available; expected {}",
    .needed / 1e9,
    .available / 1e9,
    self.advice()
)]
pub struct MemoryError {
    /// The flags at fault, as the user wrote them ("--samples 10000000").
    pub flags: String,
    /// Bytes.
    pub needed: f64,
    pub available: f64,
}

impl MemoryError {
    fn advice(&self) -> &'static str {
        if self.flags.starts_with("--budget") {
            "a smaller budget"
        } else {
            "fewer samples, a lower order or a shorter horizon"
        }
    }
}

/// The flags that set the memory a run of `params` needs, as the user would name them.
pub fn memory_flags(params: &Params) -> String {
    let samples = params.samples as f64 * life_bytes(params);
    let search = search_bytes(params, 8 * params.system.spec().dim());
    if search >= samples.max(nodes(params) * BYTES_PER_NODE) {
        format!("--budget {}", params.budget)
    } else if samples >= nodes(params) * BYTES_PER_NODE {
        format!("--samples {} --horizon {}", params.samples, params.horizon)
    } else {
        format!("--order {}", params.order)
    }
}

/// The memory this process can still have: the kernel's MemAvailable, and no more than
/// its address-space limit (`ulimit -v`). None if neither can be read.
pub fn available_memory() -> Option<f64> {
    let meminfo = std::fs::read_to_string("/proc/meminfo")
        .ok()
        .and_then(|text| {
            text.lines().find_map(|line| {
                let rest = line.strip_prefix("MemAvailable:")?;
                let kb: f64 = rest.trim().trim_end_matches("kB").trim().parse().ok()?;
                Some(kb * 1024.0)
            })
        });
    // SAFETY: getrlimit only writes the struct given.
    let limit = unsafe {
        let mut limit: libc::rlimit = std::mem::zeroed();
        (libc::getrlimit(libc::RLIMIT_AS, &mut limit) == 0 && limit.rlim_cur != libc::RLIM_INFINITY)
            .then_some(limit.rlim_cur as f64)
    };
    match (meminfo, limit) {
        (Some(a), Some(b)) => Some(a.min(b)),
        (a, b) => a.or(b),
    }
}

/// The most bytes the certified search may hold.
fn search_bytes(params: &Params, state_bytes: usize) -> f64 {
    crate::engine::bound::bytes_needed(params.budget, params.base(), state_bytes) as f64
}

fn nodes(params: &Params) -> f64 {
    f64::from(params.base()).powi(params.order as i32) + 1.0
}

/// Bytes of one random life value of `horizon` digits: its digits packed (1, 2, 4 or 8 bits
/// each, as the base needs) and what is held beside it.
fn life_bytes(params: &Params) -> f64 {
    let bits = match params.base() {
        0..=2 => 1.0,
        3..=4 => 2.0,
        5..=16 => 4.0,
        _ => 8.0,
    };
    BYTES_PER_SAMPLE + params.horizon as f64 * bits / 8.0
}

/// Seconds as a person says them: 34 s, 12 min, 9.3 h, 2.1 days.
fn duration(seconds: f64) -> String {
    match seconds {
        s if s < 90.0 => format!("{s:.0} s"),
        s if s < 5400.0 => format!("{:.0} min", s / 60.0),
        s if s < 172_800.0 => format!("{:.1} h", s / 3600.0),
        s => format!("{:.1} days", s / 86_400.0),
    }
}

/// The stderr line a headless run prints before heavy work; None for light work.
pub fn note(estimate: &Estimate) -> Option<String> {
    estimate
        .is_heavy()
        .then(|| format!("note: this run needs {}", estimate.describe()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::params::{CostKind, Preset};

    #[test]
    fn heavy_work_is_named_and_light_work_is_not() {
        let light = Preset::ApproxPaper.params();
        assert!(note(&Estimate::run(&light, 0)).is_none());
        // order 24 at horizon 100000 under the quadratic cost: no rollout is absorbed
        let mut huge = Preset::ApproxPaper.params();
        huge.cost = CostKind::Quadratic;
        huge.order = 24;
        huge.horizon = 100_000;
        let estimate = Estimate::curve(&huge);
        assert!(estimate.steps > 1.6e12, "{estimate:?}");
        assert!(estimate.seconds() > 3600.0);
        assert!(note(&estimate).unwrap().contains("(1.7e12 rollout steps"));
        // ten million samples: gigabytes
        let mut many = Preset::ApproxPaper.params();
        many.samples = 10_000_000;
        assert!(Estimate::run(&many, 5).bytes > 2e9);
        assert!(note(&Estimate::run(&many, 5)).is_some());
    }

    #[test]
    fn rollouts_absorbed_early_are_counted_as_they_run() {
        // the alive cost stops at termination: the cart-pole falls within dozens of steps,
        // whatever the horizon (the 35 minutes announced for half a second)
        let mut alive = Preset::ApproxPaper.params();
        alive.cost = CostKind::Alive;
        alive.gamma = 0.999;
        alive.horizon = 100_000;
        alive.order = 20;
        let estimate = Estimate::curve(&alive);
        let nodes = 2f64.powi(20);
        assert!(estimate.steps < nodes * 1000.0, "{estimate:?}");
        assert!(estimate.steps > nodes, "{estimate:?}");
        assert!(!estimate.is_heavy());
    }

    #[test]
    fn the_memory_of_many_long_lives_is_their_packed_digits() {
        // the abort: 125,040,000,000 bytes asked for at once
        let mut params = Preset::ApproxPaper.params();
        params.samples = 10_000_000;
        params.horizon = 100_000;
        let bytes = Estimate::figure(FigureName::Quadratic, &params, 0).bytes;
        assert!((1.2e11..1.4e11).contains(&bytes), "{bytes}");
        assert_eq!(memory_flags(&params), "--samples 10000000 --horizon 100000");
        let small = Estimate::curve(&Preset::ApproxPaper.params());
        assert!(small.check_memory("--samples 10").is_ok());
        let impossible = Estimate {
            steps: 0.0,
            bytes: 1e18,
        };
        let refused = impossible
            .check_memory("--samples 10000000")
            .unwrap_err()
            .to_string();
        assert!(
            refused.starts_with("--samples 10000000: the work needs about 1000000000.0 GB"),
            "{refused}"
        );
    }

    #[test]
    fn an_acrobot_step_is_counted_as_eight_cart_pole_steps() {
        let on = |system| {
            let mut params = Preset::ApproxPaper.params_on(system);
            params.cost = CostKind::Quadratic;
            params.order = 8;
            params.horizon = 1000;
            params.samples = 0;
            params.state = Some(Coords::new(&[0.0; 4]).unwrap());
            Estimate::curve(&params).steps
        };
        // no rollout is absorbed under the quadratic cost: nodes × horizon × the step's cost
        let nodes = 3f64.powi(8) + 1.0;
        assert_eq!(on(SystemId::Acrobot), nodes * 1000.0 * 8.0);
    }

    #[test]
    fn a_finite_systems_digits_are_walked_as_a_tree() {
        let per_node = |order| {
            let mut params = Preset::ApproxPaper.params_on(SystemId::CliffWalking);
            params.order = order;
            params.samples = 0;
            Estimate::curve(&params).steps / nodes(&params)
        };
        // a node costs about the same whatever the order: its digits share their walks
        let (short, long) = (per_node(6), per_node(12));
        assert!((long / short - 1.0).abs() < 0.05, "{short} {long}");
        assert!(long < 5.0, "{long}");
    }

    #[test]
    fn a_json_document_counts_its_nodes_writing() {
        let mut params = Preset::ApproxPaper.params_on(SystemId::CliffWalking);
        params.order = 12;
        // 16.8 million nodes of 50 bytes, encoded by one thread
        let seconds = Estimate::json_document(&params).seconds();
        let expected = (4f64.powi(12) + 1.0) * JSON_BYTES_PER_NODE / JSON_BYTES_PER_SECOND;
        assert!((seconds - expected).abs() < 1e-9 * expected, "{seconds}");
    }

    #[test]
    fn durations_read_naturally() {
        assert_eq!(duration(34.2), "34 s");
        assert_eq!(duration(720.0), "12 min");
        assert_eq!(duration(33_480.0), "9.3 h");
        assert_eq!(duration(3.0 * 86_400.0), "3.0 days");
    }
}
