//! Presentation for any medium: the figure model both the terminal and SVG draw, themes,
//! and the SVG renderer.

pub mod figure;
pub mod svg;
pub mod theme;
