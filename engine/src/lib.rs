//! The pure core of Score-life programming: no terminal, no files, no command line.
//!
//! Every infinite action sequence is a life value l in [0, 1] whose digits are the actions;
//! the Score-life function S(l, x) is the discounted cost of that sequence from x. Its
//! minimum is the optimal cost-to-go and the digits of its argmin are the optimal actions.
//! The decided mathematics is written down in `docs/design.md`.
//!
//! Layers, bottom up: `rng` and `life` (random streams, digit sequences), `real` (f64
//! formulas for one value or for lanes), `cancel` (stopping work part-way), `spec` and
//! `table` (what people are told of a system, a finite system's table), `system`, `finite`
//! (a table as a system) and `systems` (what is controlled), `cost`, `settle` (when a rollout may stop early) and
//! `score` (S(l, x), its rollouts side by side in `lanes`), `faber` and `poly` (its two
//! representations), `control` (the controllers), `model` (S(l, x) and the controllers of a
//! system chosen at run time, behind one trait), `optimum` (DP's optimum beside S and
//! `--controller dp`), `curve` (both representations at one state,
//! of a model), `episode` (what a controller does), `params` (a session's parameters and
//! presets: the one layer that knows them), `overrides` (parameters given, applied to a base).

pub mod actions;
pub mod bound;
pub mod cancel;
pub mod control;
pub mod coords;
pub mod cost;
pub mod curve;
pub mod dp;
pub mod episode;
pub mod faber;
pub mod finite;
mod lanes;
pub mod life;
pub mod model;
pub mod optimum;
pub mod overrides;
pub mod params;
pub mod poly;
pub mod real;
pub mod rng;
pub mod score;
mod settle;
mod spec;
pub mod system;
pub mod systems;
mod table;
mod tables;
