//! A panel's legend: one item per named series (its swatch and name, the minima with
//! their values), laid out in rows above the chart.

use super::marks::{hollow_dot, line_width};
use super::style::{Style, fit, number, text_width};
use super::{Area, DrawResult};
use crate::present::figure::{Kind, Panel, Role, Series};
use crate::present::look::{Dash, Look};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// A series' legend text; the minima carry their values.
fn legend_text(series: &Series) -> String {
    match (series.kind, series.points.first()) {
        // the fit's minimum is the fit's value, not S
        (Kind::Marker, Some(p)) if series.role == Role::PolyMin => {
            format!(
                "{}: fit = {} at l = {}",
                series.name,
                number(p[1]),
                number(p[0])
            )
        }
        (Kind::Marker, Some(p)) => {
            format!(
                "{}: S = {} at l = {}",
                series.name,
                number(p[1]),
                number(p[0])
            )
        }
        // outside the window, or no finite value to draw
        (_, None) => format!("{} (not shown)", series.name),
        _ => series.name.clone(),
    }
}

/// Where a legend item goes: the series, its text and its top-left corner.
pub(super) struct LegendItem {
    index: usize,
    text: String,
    x: i32,
    pub(super) y: i32,
}

/// The legend's items: one per named series, wrapping onto new rows.
pub(super) fn legend_layout(
    style: &Style,
    panel: &Panel,
    width: i32,
    at: (i32, i32),
) -> Vec<LegendItem> {
    let size = style.font_px(13.0);
    let row = style.tx(20.0);
    let swatch = style.tx(30.0);
    let (mut x, mut y) = at;
    let mut items = Vec::new();
    for (index, series) in panel.series.iter().enumerate() {
        if series.name.is_empty() {
            continue;
        }
        let room = width - at.0 - swatch - style.tx(6.0);
        let text = fit(&legend_text(series), size, room);
        let item = swatch + style.tx(6.0) + text_width(&text, size) + style.tx(22.0);
        if x > at.0 && x + item > width {
            x = at.0;
            y += row;
        }
        items.push(LegendItem { index, text, x, y });
        x += item;
    }
    items
}

/// The legend: per item a swatch in the series' colour and dash, and its name.
pub(super) fn draw_legend(
    area: &Area,
    style: &Style,
    panel: &Panel,
    looks: &[Look],
    items: &[LegendItem],
) -> DrawResult {
    let row = style.tx(20.0);
    let swatch = style.tx(30.0);
    let text_style = style
        .font(13.0, style.fg())
        .pos(Pos::new(HPos::Left, VPos::Center));
    for item in items {
        let (series, look) = (&panel.series[item.index], looks[item.index]);
        let (x, mid) = (item.x, item.y + row / 2);
        let color = style.rgb(look.color);
        match series.kind {
            Kind::Line => {
                style.dash(look.dash);
                area.draw(&PathElement::new(
                    vec![(x, mid), (x + swatch, mid)],
                    ShapeStyle::from(color).stroke_width(line_width(series, style)),
                ))?;
                style.dash(Dash::Solid);
            }
            Kind::Scatter => {
                for dx in [0.2, 0.5, 0.8] {
                    let cx = x + (swatch as f64 * dx) as i32;
                    area.draw(&hollow_dot(style, (cx, mid), color))?;
                }
            }
            Kind::Marker => {
                let c = (x + swatch / 2, mid);
                if series.role == Role::PolyMin {
                    area.draw(&TriangleMarker::new(c, style.tx(7.0), color.filled()))?;
                } else if series.role == Role::Optimum {
                    let pen = ShapeStyle::from(color).stroke_width(style.tx(2.5) as u32);
                    area.draw(&Cross::new(c, style.tx(7.0), pen))?;
                } else {
                    area.draw(&Circle::new(c, style.tx(6.0) as u32, color.filled()))?;
                }
            }
        }
        area.draw_text(&item.text, &text_style, (x + swatch + style.tx(6.0), mid))?;
    }
    Ok(())
}
