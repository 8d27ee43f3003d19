//! The grid of initial states a basin map covers: two coordinates of a continuous system
//! (the others the base state's), or every cell of a finite system's board.

use crate::engine::coords::Coords;
use crate::engine::params::Params;
use crate::engine::system::Coordinate;
use crate::engine::systems::{BasinAxis, SystemId};
use serde::{Serialize, Serializer};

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

    pub(super) fn coordinate(self) -> &'static Coordinate {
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
    pub fn parse_range(system: SystemId, text: &str) -> Result<(Var, f64, f64), BadRange> {
        let allowed = || BadRange {
            allowed: Self::allowed(system),
        };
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

/// An axis's range refused (`--basin-x`, `--basin-y`): what it may be.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("expected {allowed}")]
pub struct BadRange {
    pub allowed: String,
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
