//! Score-life programming on gymnasium's cart-pole: the pure core (no terminal, no files).
//!
//! Every infinite action sequence is a life value l in [0, 1] whose digits are the actions;
//! the Score-life function S(l, x) is the discounted cost of that sequence from x. Its
//! minimum is the optimal cost-to-go and the digits of its argmin are the optimal actions.

pub mod cartpole;
pub mod control;
pub mod cost;
pub mod curve;
pub mod episode;
pub mod faber;
pub mod figure;
pub mod life;
pub mod paper;
pub mod params;
pub mod poly;
pub mod rng;
pub mod score;
pub mod system;

// The application around the core: command line, outputs.
pub mod cli;
pub mod headless;
pub mod output;
pub mod report;
pub mod svg;
pub mod theme;
pub mod tui;
