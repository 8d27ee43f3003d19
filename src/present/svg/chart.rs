//! A panel as a chart: its title, its legend, its axes, a heatmap's cells and colour bar,
//! and its series in their theme colours (a board's panel upside down, its cells square).

use super::axes::{Chart, Ticked, integral, range, tick_format, ticks};
use super::legend::{draw_legend, legend_layout};
use super::marks::{draw_marker, hollow_dot, layer, line_width};
use super::style::{Style, fit, text_width};
use super::{Area, DrawResult};
use crate::present::figure::{self, Heatmap, Kind, Panel};
use crate::present::look::{self, Dash};
use plotters::prelude::*;

/// A board's panel upside down (row 0 at the top, as the board is seen), with the sum
/// that turns a drawn y back into the row it labels; any other panel as it is.
fn board_up(panel: &Panel) -> (std::borrow::Cow<'_, Panel>, Option<f64>) {
    let Some(heatmap) = panel.heatmap.as_ref().filter(|h| h.board) else {
        return (std::borrow::Cow::Borrowed(panel), None);
    };
    let [lo, hi] = heatmap.y_edges();
    let turn = lo + hi;
    let mut up = panel.clone();
    if let Some(h) = up.heatmap.as_mut() {
        h.y = h.y.iter().rev().map(|y| turn - y).collect();
        h.values.reverse();
    }
    for series in &mut up.series {
        for p in &mut series.points {
            p[1] = turn - p[1];
        }
    }
    up.y.bounds = [turn - panel.y.bounds[1], turn - panel.y.bounds[0]];
    (std::borrow::Cow::Owned(up), Some(turn))
}

/// The part of `plot` whose cells are square: a board's columns × rows at the largest cell
/// the room allows (beside its axes' labels and the colour bar), at the top left.
fn square_cells<'a>(plot: &Area<'a>, heatmap: &Heatmap, labels: (i32, i32), bar: i32) -> Area<'a> {
    let (w, h) = plot.dim_in_pixel();
    let (x_label, y_label) = labels;
    let (nx, ny) = (heatmap.x.len().max(1) as i32, heatmap.y.len().max(1) as i32);
    let cell = ((w as i32 - y_label - bar) / nx)
        .min((h as i32 - x_label) / ny)
        .max(1);
    let (width, height) = (y_label + bar + cell * nx, x_label + cell * ny);
    plot.margin(0, (h as i32 - height).max(0), 0, (w as i32 - width).max(0))
}

/// A chart with a title and a legend row above it, the series in their theme colours.
pub(super) fn draw_panel(area: &Area, style: &Style, panel: &Panel, wide: bool) -> DrawResult {
    let (panel, turned) = board_up(panel);
    let panel = panel.as_ref();
    let gap = style.tx(8.0);
    let title_size = if wide { 16.0 } else { 14.5 };
    let (w, h) = area.dim_in_pixel();
    let title = fit(
        &panel.title,
        style.bold_px(title_size),
        w as i32 - style.tx(20.0),
    );
    area.draw_text(
        &title,
        &style.bold(title_size, style.fg()),
        (style.tx(10.0), gap),
    )?;
    let looks = look::looks(panel, style.theme);
    let title_bottom = gap + style.tx(title_size + 10.0);
    let legend = legend_layout(style, panel, w as i32, (style.tx(12.0), title_bottom));
    let legend_bottom = legend
        .last()
        .map_or(title_bottom, |item| item.y + style.tx(20.0));

    // a small panel gives up its legend, then its x axis' name, before its plot
    let tick = 12.5;
    let min_plot = style.tx(50.0);
    let mut x_label = style.tx(46.0);
    let y_label = style.tx(if wide { 74.0 } else { 68.0 });
    let fits = |header: i32, x_label: i32| h as i32 - header - x_label >= min_plot;
    let header = if fits(legend_bottom + gap, x_label) {
        draw_legend(area, style, panel, &looks, &legend)?;
        legend_bottom + gap
    } else {
        title_bottom
    };
    let header = header.min(h as i32 / 2);
    let x_named = fits(header, x_label);
    if !x_named {
        x_label = style.tx(26.0);
    }
    let plot = area.margin(header, style.tx(6.0), 0, style.tx(18.0));
    let bar_room = |plot: &Area| style.tx(96.0).min(plot.dim_in_pixel().0 as i32 / 3);
    let plot = match &panel.heatmap {
        Some(heatmap) if heatmap.board => {
            let bar = bar_room(&plot);
            square_cells(&plot, heatmap, (x_label, y_label), bar)
        }
        _ => plot,
    };
    // a heatmap keeps a strip on the right for its colour bar
    let (plot, bar) = match &panel.heatmap {
        Some(heatmap) => {
            let (w, _) = plot.dim_in_pixel();
            let bar_width = bar_room(&plot) as u32;
            let (plot, bar) = plot.split_horizontally(w.saturating_sub(bar_width));
            (plot, Some((bar, heatmap)))
        }
        None => (plot, None),
    };
    let (plot_w, plot_h) = plot.dim_in_pixel();
    let y_named = text_width(&panel.y.label, style.font_px(14.0)) <= plot_h as i32 - x_label;
    let tick_px = style.font_px(tick);
    // as many labelled ticks as fit without crowding
    let x_ticks = ((plot_w as f64 - y_label as f64) / (tick_px * 6.0)).clamp(3.0, 11.0) as usize;
    let y_ticks = ((plot_h as f64 - x_label as f64) / (tick_px * 3.2)).clamp(3.0, 8.0) as usize;
    let (x_range, y_range) = (range(panel.x.bounds), range(panel.y.bounds));
    let x_keys = ticks(x_range.clone(), x_ticks, integral(panel, 0), &[]);
    let y_keys = ticks(
        y_range.clone(),
        y_ticks,
        integral(panel, 1),
        &figure::limit_values(&panel.series),
    );
    let mut chart = ChartBuilder::on(&plot)
        .x_label_area_size(x_label)
        .y_label_area_size(y_label)
        .build_cartesian_2d(Ticked::new(x_range, x_keys), Ticked::new(y_range, y_keys))?;
    let x_fmt = tick_format(panel.x.bounds);
    let y_plain = tick_format(panel.y.bounds);
    // a board turned upside down labels each drawn y with its row
    let y_fmt = |v: &f64| y_plain(&turned.map_or(*v, |turn| turn - v));
    let mut mesh = chart.configure_mesh();
    mesh.x_desc(if x_named { panel.x.label.as_str() } else { "" })
        .y_desc(if y_named { panel.y.label.as_str() } else { "" })
        .x_labels(x_ticks)
        .y_labels(y_ticks)
        .x_label_formatter(&x_fmt)
        .y_label_formatter(&y_fmt)
        .label_style(style.font(tick, style.ink()))
        .axis_desc_style(style.font(14.0, style.fg()))
        .axis_style(ShapeStyle::from(style.ink()).stroke_width(1))
        .bold_line_style(ShapeStyle::from(style.grid()).stroke_width(1))
        .light_line_style(TRANSPARENT)
        .set_all_tick_mark_size(style.tx(5.0));
    if bar.is_some() {
        // grid lines would cut through the cells
        mesh.disable_mesh();
    }
    mesh.draw()?;
    if let Some((bar, heatmap)) = bar {
        draw_cells(&mut chart, style, heatmap)?;
        draw_colour_bar(&bar, style, heatmap, x_label)?;
    }

    let mut order: Vec<usize> = (0..panel.series.len()).collect();
    order.sort_by_key(|&i| layer(panel.series[i].kind));
    for index in order {
        let series = &panel.series[index];
        if series.points.is_empty() {
            continue;
        }
        let look = looks[index];
        let color = style.rgb(look.color);
        let points = series.points.iter().map(|p| (p[0], p[1]));
        match series.kind {
            Kind::Line if series.points.len() == 1 => {
                // a line through one point (a trajectory at step 0): a dot
                let radius = style.tx(3.0) as u32;
                chart.draw_series(points.map(|p| Circle::new(p, radius, color.filled())))?;
            }
            Kind::Line => {
                let stroke = ShapeStyle::from(color).stroke_width(line_width(series, style));
                // no more points than the pixels can show (an order-24 curve has 16 million):
                // per pixel column its first, lowest, highest and last, as on the screen
                let columns = chart.plotting_area().dim_in_pixel().0.max(1) as usize;
                let thinned = figure::envelope(&series.points, panel.x.bounds, columns);
                style.dash(look.dash);
                chart.draw_series(LineSeries::new(
                    thinned.iter().map(|p| (p[0], p[1])),
                    stroke,
                ))?;
                style.dash(Dash::Solid);
            }
            Kind::Scatter => {
                chart.draw_series(points.map(|p| hollow_dot(style, p, color)))?;
            }
            Kind::Marker => {
                let outline = style.rgb(style.theme.background);
                for p in points {
                    draw_marker(&mut chart, style, series.role, p, color, outline)?;
                }
            }
        }
    }
    Ok(())
}

/// A heatmap's cells, each filled with its value's colour (unknown cells are left empty).
/// Each cell reaches half a cell (a pixel at least) into its neighbours on the right and
/// above, which are drawn after it and cover that part: where a viewer scales the picture,
/// an antialiased edge of a cell then blends into the cell under it, not into the
/// background (no seams between cells, which the dark theme showed; a one-pixel overlap
/// still showed them below 100 %).
fn draw_cells(chart: &mut Chart, style: &Style, heatmap: &Heatmap) -> DrawResult {
    let (nx, ny) = (heatmap.x.len(), heatmap.y.len());
    if nx == 0 || ny == 0 {
        return Ok(());
    }
    let plot = chart.plotting_area();
    let (bx, by) = plot.get_base_pixel();
    let pixel = |x: f64, y: f64| {
        let (px, py) = plot.map_coordinate(&(x, y));
        (px - bx, py - by)
    };
    // the map's own extent in pixels, which no cell goes past
    let (right, top) = (
        pixel(Heatmap::cell_edges(&heatmap.x, nx - 1)[1], 0.0).0,
        pixel(0.0, Heatmap::cell_edges(&heatmap.y, ny - 1)[1]).1,
    );
    let pixels = plot.strip_coord_spec();
    for (r, row) in heatmap.values.iter().enumerate() {
        for (c, v) in row.iter().enumerate() {
            let Some(v) = *v else { continue };
            let [x0, x1] = Heatmap::cell_edges(&heatmap.x, c);
            let [y0, y1] = Heatmap::cell_edges(&heatmap.y, r);
            let (left, upper) = pixel(x0, y1);
            let (end, lower) = pixel(x1, y0);
            // half a cell over: a viewer drawing the picture at any scale down to half
            // size finds an edge pixel covered by the earlier cell whole
            let (dx, dy) = ((end - left) / 2, (lower - upper) / 2);
            let color = style.rgb(style.theme.heat(heatmap.position(v)));
            pixels.draw(&Rectangle::new(
                [
                    ((end + dx.max(1)).min(right), (upper - dy.max(1)).max(top)),
                    (left, lower),
                ],
                color.filled(),
            ))?;
        }
    }
    Ok(())
}

/// The colour scale as a vertical bar beside the map, its range ticked on the right.
fn draw_colour_bar(area: &Area, style: &Style, heatmap: &Heatmap, x_label_area: i32) -> DrawResult {
    let [lo, hi] = heatmap.range;
    let span = range([lo, hi]);
    let mut bar = ChartBuilder::on(&area.margin(0, 0, style.tx(14.0), 0))
        .x_label_area_size(x_label_area)
        .right_y_label_area_size(style.tx(60.0))
        .build_cartesian_2d(0.0..1.0, span.clone())?;
    let fmt = tick_format([span.start, span.end]);
    bar.configure_mesh()
        .disable_mesh()
        .disable_x_axis()
        .y_desc(heatmap.label.as_str())
        .y_labels(6)
        .y_label_formatter(&fmt)
        .label_style(style.font(12.5, style.ink()))
        .axis_desc_style(style.font(14.0, style.fg()))
        .axis_style(ShapeStyle::from(style.ink()).stroke_width(1))
        .set_all_tick_mark_size(style.tx(5.0))
        .draw()?;
    let steps = 64;
    let height = (span.end - span.start) / steps as f64;
    bar.draw_series((0..steps).map(|i| {
        let y0 = span.start + i as f64 * height;
        let t = (i as f64 + 0.5) / steps as f64;
        let color = style.rgb(style.theme.heat(t));
        // half a step into the next one, drawn after it (no seams, as the map's cells)
        let y1 = if i + 1 < steps {
            y0 + height * 1.5
        } else {
            y0 + height
        };
        Rectangle::new([(0.0, y0), (1.0, y1)], color.filled())
    }))?;
    Ok(())
}
