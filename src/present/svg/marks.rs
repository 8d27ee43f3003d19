//! How a series' points are marked, the same in its chart and in its legend: line widths
//! by role, the scattered points' rings, the minima's markers, and which layer each kind
//! is drawn in.

use super::DrawResult;
use super::axes::Chart;
use super::style::Style;
use crate::present::figure::{Kind, Role, Series};
use plotters::prelude::*;

pub(super) fn line_width(series: &Series, style: &Style) -> u32 {
    match series.role {
        Role::Limit => style.tx(1.5) as u32,
        Role::Poly => style.tx(2.5) as u32,
        _ => style.tx(2.0) as u32,
    }
}

/// Which series are drawn first: the scattered points under the lines they are compared
/// with, the emphasised markers on top.
pub(super) fn layer(kind: Kind) -> u8 {
    match kind {
        Kind::Scatter => 0,
        Kind::Line => 1,
        Kind::Marker => 2,
    }
}

/// A scattered point: a ring, so a line drawn over it stays visible.
pub(super) fn hollow_dot<C>(style: &Style, at: C, color: RGBColor) -> Circle<C, u32> {
    let ring = ShapeStyle::from(color).stroke_width(style.tx(1.3) as u32);
    Circle::new(at, style.tx(3.0) as u32, ring)
}

/// The minima: a disc for the exact one, a triangle for the polynomial's, each ringed by
/// the background so they stand out on the lines.
pub(super) fn draw_marker(
    chart: &mut Chart,
    style: &Style,
    role: Role,
    p: (f64, f64),
    color: RGBColor,
    outline: RGBColor,
) -> DrawResult {
    let size = style.tx(7.0);
    let ring = ShapeStyle::from(outline).stroke_width(style.tx(2.0) as u32);
    if role == Role::PolyMin {
        chart.draw_series(std::iter::once(TriangleMarker::new(p, size + 2, ring)))?;
        chart.draw_series(std::iter::once(TriangleMarker::new(
            p,
            size,
            color.filled(),
        )))?;
    } else if role == Role::Optimum {
        let pen = ShapeStyle::from(color).stroke_width(style.tx(2.5) as u32);
        chart.draw_series(std::iter::once(Cross::new(p, size + 2, ring)))?;
        chart.draw_series(std::iter::once(Cross::new(p, size + 1, pen)))?;
    } else {
        chart.draw_series(std::iter::once(Circle::new(p, size as u32, ring)))?;
        chart.draw_series(std::iter::once(Circle::new(p, size as u32, color.filled())))?;
    }
    Ok(())
}
