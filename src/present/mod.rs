//! Presentation for any medium: the figure model both the terminal and SVG draw, themes,
//! the SVG renderer, and how numbers are written.

pub mod figure;
pub mod format;
pub mod svg;
pub mod theme;
