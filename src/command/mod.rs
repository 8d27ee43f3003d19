//! The command line and the headless modes: flags, JSON, SVG export, and the files they
//! write; the explorer's key table, which `--help` lists.

pub mod cli;
pub mod expected;
pub mod guard;
pub mod headless;
pub mod help;
pub mod keymap;
pub mod mode;
pub mod output;
pub mod params_file;
pub mod progress;
pub mod report;
pub mod sweep;
