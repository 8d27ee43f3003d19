//! The integration tests of `scorelife`, in one binary: the library and its dependencies
//! are linked once, not once per file (issue 17). Each file here is a module named as the
//! binary it was (`tests/tui.rs` is `tui`, so `cargo test --test it tui::` runs its
//! tests); the engine's own tests are in `engine/tests/`.

mod common;

mod basin;
mod basin_view;
mod cancel;
mod cli;
mod export;
mod figures;
mod fuzz;
mod guards;
mod mouse;
mod output;
mod picture;
mod script;
mod tui;
mod validation;
