//! The integration tests of `scorelife`, in one binary: the library and its dependencies
//! are linked once, not once per file. Each file here is a module named as the
//! binary it was (`tests/tui.rs` is `tui`, so `cargo test --test it tui::` runs its
//! tests); a file split by topic keeps that name as a prefix (`tui_params`, `cli_errors`:
//! `cargo test --test it tui` runs them all), and its snapshots are named after it. The
//! engine's own tests are in `engine/tests/`.
//!
//! `tests/cancel.rs` stays a binary of its own: its tests check that superseded heavy work
//! gives way (stopped part-way, on quitting too), and in this one they would share rayon's threads with
//! the tests running beside them.

mod common;

mod basin;
mod basin_shards;
mod basin_view;
mod bound;
mod circles;
mod classic;
mod cli;
mod cli_errors;
mod cli_help;
mod docs;
mod export;
mod figures;
mod finite;
mod fuzz;
mod guards;
mod input;
mod layers;
mod mouse;
mod output;
mod params_file;
mod picture;
mod rough_edges;
mod script;
mod stochastic;
mod sweep;
mod systems;
mod tui;
mod tui_figures;
mod tui_params;
mod tui_steps;
mod validation;
mod views;
