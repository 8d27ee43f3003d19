//! Presentation for any medium: the figure model both the terminal and SVG draw, themes,
//! how series are told apart, the SVG renderer, and how numbers are written.

mod dashes;
pub mod figure;
pub mod format;
pub mod look;
pub mod svg;
pub mod theme;
