//! Basins of attraction: a grid of initial states, each cell the length of one episode from
//! it, for two controllers side by side (the one named, and the paper's other method at its
//! preset beside it). The paper claims the approximate method wins "for a wide range of
//! initial conditions"; this is the map that tests it.
//!
//! A cell is exactly the episode `--state <cell> --seed S --steps K` runs (the same fresh
//! controller and random streams), so any cell can be checked on its own, and a map can be
//! computed in shards of rows ([`Basin::compute_rows`]) joined afterwards ([`join`]).
//!
//! One file per part: [`grid`] (the initial states), [`run`] (the controllers and their
//! episodes), [`sheet`] (the figure), [`document`] (the JSON, shards joined). What a basin
//! map is, and its JSON: docs/design.md §13.

pub mod document;
pub mod grid;
pub mod run;
pub mod sheet;

pub use document::{DocumentError, header, join};
pub use grid::{BadRange, CELLS_RANGE, Grid, GridAxis, Var};
pub use run::{
    Basin, Cancel, Cells, Map, Progress, Run, Shared, cell, controllers, episode_steps, pair,
    pair_of, row,
};
pub use sheet::map_panel;
