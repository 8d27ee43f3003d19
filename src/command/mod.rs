//! The command line and the headless modes: flags, JSON, SVG export, and the files they
//! write; the explorer's key table, which `--help` lists.
//!
//! Every refusal and failure is a typed error (`cli::CliError`, `output::OutputError`,
//! `headless::HeadlessError`, `sweep::SweepError`...) whose Display is the one line the
//! program prints before it exits with status 2.

pub mod cli;
pub mod expected;
pub mod guard;
pub mod headless;
pub mod help;
pub mod keymap;
pub mod mode;
pub mod output;
pub mod progress;
pub mod report;
pub mod sweep;

pub use cli::params_file;
