//! `scorelife`: the Score-life engine and everything around it.
//!
//! Layers, each depending only on those above it:
//! - [`engine`]: the pure core (the `scorelife-engine` crate: mathematics and simulation,
//!   no terminal, no files, no command line);
//! - [`analysis`]: the paper's figures, Theorem 2 and the coefficient spectrum, as data;
//! - [`present`]: what is drawn, for any medium (figure model, themes, SVG, number format);
//! - [`command`]: the command line, the headless modes and the files they write;
//! - [`tui`]: the interactive explorer.

pub use scorelife_engine as engine;

pub mod analysis;
pub mod command;
pub mod present;
pub mod tui;
