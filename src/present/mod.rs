//! Presentation for any medium: the figure model both the terminal and SVG draw, the roles
//! that say what a series means, themes, how series are told apart, the SVG renderer, how
//! numbers are written, and how each system is shown.

mod dashes;
pub mod figure;
pub mod format;
pub mod look;
pub mod role;
pub mod svg;
pub mod systems;
pub mod theme;
