//! `scorelife`: the Score-life engine and everything around it.
//!
//! Layers, bottom up: each uses only itself and the layers listed before it (this list is
//! the one place the order is written; `tests/it/layers.rs` reads it and checks every
//! `crate::` path in `src/` against it):
//! - [`engine`]: the pure core (the `scorelife-engine` crate: mathematics and simulation,
//!   no terminal, no files, no command line);
//! - [`present`]: what is drawn, for any medium (the figure model and its sheets, themes,
//!   SVG, number format, how each system is shown); it knows the engine's types, not the
//!   analyses that fill its panels;
//! - [`analysis`]: the paper's figures, Theorem 2, the coefficient spectrum and the basin
//!   maps, as sheets of `present`'s panels;
//! - [`command`]: the command line, the headless modes, the files they write, and the
//!   explorer's key table (`--help` lists it);
//! - [`tui`]: the interactive explorer.

pub use scorelife_engine as engine;

pub mod analysis;
pub mod command;
pub mod present;
pub mod tui;
