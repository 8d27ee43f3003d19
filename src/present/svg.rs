//! The figure as SVG, drawn with plotters from the medium-independent panels of
//! [`crate::present::figure`]: the Score-life chart, the trajectory and the cart-pole, under a
//! title that names every parameter.
//!
//! plotters is built without its `ttf` feature, so no font library is needed: text goes
//! into the file as `<text>` elements (`font-family="sans-serif"`) for the viewer to set.
//! Every series is drawn in its theme role's colour and named in a legend above its chart,
//! so the file can be read back series by series (tests/export.rs does).

use crate::analysis::Sheet;
use crate::engine::curve::Curve;
use crate::engine::episode::Episode;
use crate::engine::params::{ControllerKind, Params};
use crate::engine::systems::cartpole::X_LIMIT;
use crate::present::figure::{self, Heatmap, Kind, Panel, Role, Series, Window};
use crate::present::format;
use crate::present::theme::{Color as ThemeColor, Theme};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// The pixel sizes `--width` and `--height` accept.
pub const SIZE_RANGE: std::ops::RangeInclusive<u32> = 100..=10_000;

type Area<'a> = DrawingArea<SVGBackend<'a>, Shift>;

/// The whole figure as an SVG document of `width` × `height` pixels.
pub fn render(
    params: &Params,
    episode: &Episode,
    curve: &Curve,
    window: Window,
    theme: &Theme,
    width: u32,
    height: u32,
) -> Result<String, String> {
    check_size(width, height)?;
    let score = figure::score_panel(params, curve, window, None);
    let [position, angle] = figure::trajectory_panels(episode, false);
    let drawing = figure::cartpole_drawing(&episode.state);

    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, (width, height)).into_drawing_area();
        let style = Style::new(theme, width, height);
        draw_figure(
            &root,
            &style,
            params,
            episode,
            &score,
            [&position, &angle],
            &drawing,
        )
        .map_err(|e| format!("cannot draw the figure: {e}"))?;
        root.present()
            .map_err(|e| format!("cannot draw the figure: {e}"))?;
    }
    Ok(out)
}

/// A sheet of panels (the paper's figures) as an SVG document: its title, then the panels
/// in a grid of `sheet.columns`; when they do not fill the grid, the first spans a row.
pub fn render_sheet(
    sheet: &Sheet,
    theme: &Theme,
    width: u32,
    height: u32,
) -> Result<String, String> {
    check_size(width, height)?;
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, (width, height)).into_drawing_area();
        let style = Style::new(theme, width, height);
        draw_sheet(&root, &style, sheet).map_err(|e| format!("cannot draw the figure: {e}"))?;
        root.present()
            .map_err(|e| format!("cannot draw the figure: {e}"))?;
    }
    Ok(out)
}

fn check_size(width: u32, height: u32) -> Result<(), String> {
    if !SIZE_RANGE.contains(&width) || !SIZE_RANGE.contains(&height) {
        return Err(format!(
            "figure size {width}x{height}: expected each side in {}..={}",
            SIZE_RANGE.start(),
            SIZE_RANGE.end()
        ));
    }
    Ok(())
}

fn draw_sheet(root: &Area, style: &Style, sheet: &Sheet) -> DrawResult {
    root.fill(&style.rgb(style.theme.background))?;
    let (width, _) = root.dim_in_pixel();
    let pad = style.px(22.0);
    let items: Vec<String> = sheet.title.split(" · ").map(str::to_string).collect();
    let lines = wrap(&items, 18.0 * style.text, width as i32 - 2 * pad);
    let line_height = style.tx(26.0);
    for (i, line) in lines.iter().enumerate() {
        root.draw_text(
            line,
            &style.bold(18.0, style.fg()),
            (pad, style.tx(16.0) + i as i32 * line_height),
        )?;
    }
    let header = style.tx(24.0) + lines.len() as i32 * line_height;
    let body = root.margin(header, pad / 2, pad / 2, pad / 2);
    let columns = sheet.columns.max(1);
    let count = sheet.panels.len();
    let spanning = usize::from(!count.is_multiple_of(columns) && count > 1);
    let rows = spanning + (count - spanning).div_ceil(columns);
    let row_areas = body.split_evenly((rows.max(1), 1));
    let mut panels = sheet.panels.iter();
    for (row, area) in row_areas.iter().enumerate() {
        let cells = if row < spanning { 1 } else { columns };
        for cell in area.split_evenly((1, cells)) {
            if let Some(panel) = panels.next() {
                draw_panel(&cell, style, panel, cells == 1)?;
            }
        }
    }
    Ok(())
}

type DrawResult = Result<(), Box<dyn std::error::Error>>;

/// Sizes (pixels) and colours, scaled with the figure.
struct Style<'t> {
    theme: &'t Theme,
    /// Lines, markers, margins: in proportion to the figure.
    scale: f64,
    /// Text and the room it takes: shrinks less than the figure, so small exports stay
    /// readable.
    text: f64,
}

impl<'t> Style<'t> {
    fn new(theme: &'t Theme, width: u32, height: u32) -> Self {
        let scale = (width as f64 / 1200.0).min(height as f64 / 900.0).max(0.1);
        let text = if scale < 1.0 { scale.sqrt() } else { scale };
        Self { theme, scale, text }
    }

    /// A length tied to text size, in pixels (never below 1).
    fn tx(&self, base: f64) -> i32 {
        (base * self.text).round().max(1.0) as i32
    }

    /// A length in pixels at this scale (never below 1).
    fn px(&self, base: f64) -> i32 {
        (base * self.scale).round().max(1.0) as i32
    }

    /// A font whose rendered size is `base` pixels at this scale (plotters' SVG backend
    /// writes `font-size` as the given size / 1.24).
    fn font(&self, base: f64, color: RGBColor) -> TextStyle<'static> {
        let size = (base * self.text).max(4.0) * 1.24;
        let mut style = TextStyle::from(("sans-serif", size).into_font());
        style.color = color.to_backend_color();
        style
    }

    fn bold(&self, base: f64, color: RGBColor) -> TextStyle<'static> {
        let size = (base * self.text).max(4.0) * 1.24;
        let mut style = TextStyle::from(("sans-serif", size, FontStyle::Bold).into_font());
        style.color = color.to_backend_color();
        style
    }

    fn rgb(&self, color: ThemeColor) -> RGBColor {
        let (r, g, b) = color.rgb();
        RGBColor(r, g, b)
    }

    fn role(&self, role: Role) -> RGBColor {
        self.rgb(self.theme.role(role))
    }

    fn fg(&self) -> RGBColor {
        self.rgb(self.theme.foreground)
    }

    fn muted(&self) -> RGBColor {
        self.rgb(self.theme.muted)
    }

    /// Grid lines: the muted colour faded most of the way into the background.
    fn grid(&self) -> RGBColor {
        let (a, b) = (self.theme.muted.rgb(), self.theme.background.rgb());
        let mix = |m: u8, g: u8| ((m as f64) * 0.22 + (g as f64) * 0.78).round() as u8;
        RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
    }
}

/// A rough width of text in pixels (sans-serif averages a little over half an em).
fn text_width(text: &str, size: f64) -> i32 {
    (text.chars().count() as f64 * size * 0.53).ceil() as i32
}

fn draw_figure(
    root: &Area,
    style: &Style,
    params: &Params,
    episode: &Episode,
    score: &Panel,
    trajectory: [&Panel; 2],
    drawing: &figure::CartPoleDrawing,
) -> DrawResult {
    root.fill(&style.rgb(style.theme.background))?;
    let (width, height) = root.dim_in_pixel();
    let pad = style.px(22.0);

    // title: what is shown, then every parameter
    let title = format!(
        "Score-life function S(l, x) of the cart-pole after {} step{}",
        episode.steps(),
        if episode.steps() == 1 { "" } else { "s" }
    );
    root.draw_text(&title, &style.bold(22.0, style.fg()), (pad, style.tx(18.0)))?;
    let size = 14.5;
    let lines = wrap(
        &parameter_items(params),
        size * style.text,
        width as i32 - 2 * pad,
    );
    let line_height = style.tx(size + 6.0);
    for (i, line) in lines.iter().enumerate() {
        root.draw_text(
            line,
            &style.font(size, style.muted()),
            (pad, style.tx(50.0) + i as i32 * line_height),
        )?;
    }
    let header = (style.tx(60.0) + lines.len() as i32 * line_height).min(height as i32 / 3);

    let body = root.margin(header, pad / 2, pad / 2, pad / 2);
    let (_, body_height) = body.dim_in_pixel();
    let split = (body_height as f64 * 0.57).round() as u32;
    let (top, bottom) = body.split_vertically(split);
    draw_panel(&top, style, score, true)?;

    let third = width as f64 / 3.0;
    let columns = bottom.split_horizontally(third.round() as u32);
    let (left, rest) = columns;
    let (middle, right) = rest.split_horizontally((third.round() as i32 - pad / 2).max(1) as u32);
    draw_panel(&left, style, trajectory[0], false)?;
    draw_panel(&middle, style, trajectory[1], false)?;
    draw_cartpole(&right, style, episode, drawing)?;
    Ok(())
}

/// Every parameter of the figure, by flag name.
fn parameter_items(params: &Params) -> Vec<String> {
    let cost = match params.cost_fn() {
        crate::engine::cost::Cost::Quadratic { q } => format!(
            "cost quadratic, q = ({})",
            q.iter().map(|v| number(*v)).collect::<Vec<_>>().join(", ")
        ),
        other => format!("cost {}", other.name()),
    };
    let controller = match params.controller {
        ControllerKind::Approx => "controller approx".to_string(),
        ControllerKind::Exact => format!(
            "controller exact ({} optimizer, replan {})",
            match params.optimizer {
                crate::engine::control::Optimizer::Global => "global",
                crate::engine::control::Optimizer::Paper => "paper",
            },
            params.replan
        ),
    };
    let start = match params.state {
        Some(s) => format!(
            "state ({})",
            s.iter().map(|v| number(*v)).collect::<Vec<_>>().join(", ")
        ),
        None => format!("seed {}", params.seed),
    };
    vec![
        format!("preset {}", params.preset.name()),
        cost,
        format!("γ = {}", number(params.gamma)),
        format!("horizon {}", params.horizon),
        format!("order {}", params.order),
        format!("degree {}", params.degree),
        format!("samples {}", params.samples),
        controller,
        start,
    ]
}

/// Items joined by " · " into lines no wider than `width` pixels.
fn wrap(items: &[String], size: f64, width: i32) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    for item in items {
        match lines.last_mut() {
            Some(line) if text_width(&format!("{line}  ·  {item}"), size) <= width => {
                line.push_str("  ·  ");
                line.push_str(item);
            }
            _ => lines.push(item.clone()),
        }
    }
    lines
}

/// A number in at most 4 significant digits, without trailing zeros (the figures' style).
fn number(v: f64) -> String {
    format::number(v, 4, format::FIGURE)
}

/// Tick labels: short numbers, and a zero that rounding left as 1e-17 shown as 0.
fn tick_format(bounds: [f64; 2]) -> impl Fn(&f64) -> String {
    let span = (bounds[1] - bounds[0]).abs();
    move |v: &f64| {
        if v.abs() <= span * 1e-9 {
            "0".into()
        } else {
            number(*v)
        }
    }
}

/// Axis bounds safe to draw: finite and of positive width.
fn range(bounds: [f64; 2]) -> std::ops::Range<f64> {
    let [lo, hi] = bounds;
    if !lo.is_finite() || !hi.is_finite() {
        return 0.0..1.0;
    }
    if hi > lo {
        lo..hi
    } else {
        let room = 0.5 * lo.abs().max(1e-9);
        (lo - room)..(hi + room)
    }
}

/// A series' legend text; the minima carry their values.
fn legend_text(series: &Series) -> String {
    match (series.kind, series.points.first()) {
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

fn line_width(series: &Series, style: &Style) -> u32 {
    match series.role {
        Role::Limit => style.tx(1.5) as u32,
        Role::Poly => style.tx(2.5) as u32,
        _ => style.tx(2.0) as u32,
    }
}

/// A chart with a title and a legend row above it, the series in their theme colours.
fn draw_panel(area: &Area, style: &Style, panel: &Panel, wide: bool) -> DrawResult {
    let gap = style.tx(8.0);
    let title_size = if wide { 16.0 } else { 14.5 };
    area.draw_text(
        &panel.title,
        &style.bold(title_size, style.fg()),
        (style.tx(10.0), gap),
    )?;
    let legend_top = gap + style.tx(title_size + 10.0);
    let legend_bottom = draw_legend(area, style, panel, (style.tx(12.0), legend_top))?;
    let (_, h) = area.dim_in_pixel();
    let header = (legend_bottom + gap).min(h as i32 / 2);

    let tick = 12.5;
    let x_label_area = style.tx(46.0);
    let plot = area.margin(header, style.tx(6.0), 0, style.tx(18.0));
    // a heatmap keeps a strip on the right for its colour bar
    let (plot, bar) = match &panel.heatmap {
        Some(heatmap) => {
            let (w, _) = plot.dim_in_pixel();
            let bar_width = style.tx(96.0).min(w as i32 / 3) as u32;
            let (plot, bar) = plot.split_horizontally(w.saturating_sub(bar_width));
            (plot, Some((bar, heatmap)))
        }
        None => (plot, None),
    };
    let mut chart = ChartBuilder::on(&plot)
        .x_label_area_size(x_label_area)
        .y_label_area_size(style.tx(if wide { 74.0 } else { 68.0 }))
        .build_cartesian_2d(range(panel.x.bounds), range(panel.y.bounds))?;
    let x_fmt = tick_format(panel.x.bounds);
    let y_fmt = tick_format(panel.y.bounds);
    let mut mesh = chart.configure_mesh();
    mesh.x_desc(panel.x.label.as_str())
        .y_desc(panel.y.label.as_str())
        .x_labels(if wide { 11 } else { 6 })
        .y_labels(if wide { 8 } else { 6 })
        .x_label_formatter(&x_fmt)
        .y_label_formatter(&y_fmt)
        .label_style(style.font(tick, style.muted()))
        .axis_desc_style(style.font(14.0, style.fg()))
        .axis_style(ShapeStyle::from(style.muted()).stroke_width(1))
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
        draw_colour_bar(&bar, style, heatmap, x_label_area)?;
    }

    for (index, series) in panel.series.iter().enumerate() {
        if series.points.is_empty() {
            continue;
        }
        let color = shade(style, panel, index);
        let points = series.points.iter().map(|p| (p[0], p[1]));
        match series.kind {
            Kind::Line if series.role == Role::Limit => {
                let stroke = ShapeStyle::from(color).stroke_width(line_width(series, style));
                chart.draw_series(DashedLineSeries::new(
                    points,
                    style.tx(7.0),
                    style.tx(5.0),
                    stroke,
                ))?;
            }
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
                chart.draw_series(LineSeries::new(
                    thinned.iter().map(|p| (p[0], p[1])),
                    stroke,
                ))?;
            }
            Kind::Scatter => {
                let radius = style.tx(2.6) as u32;
                chart.draw_series(
                    points.map(|p| Circle::new(p, radius, color.mix(0.75).filled())),
                )?;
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

/// A series' colour; when several series of a panel share a role (a sheet's partial sums,
/// say), the earlier ones fade towards the background so each stays distinguishable.
fn shade(style: &Style, panel: &Panel, index: usize) -> RGBColor {
    let role = panel.series[index].role;
    let color = style.role(role);
    let same: Vec<usize> = (0..panel.series.len())
        .filter(|&i| panel.series[i].role == role)
        .collect();
    if role == Role::Limit || same.len() < 2 {
        return color;
    }
    let rank = same.iter().position(|&i| i == index).unwrap_or(0) as f64;
    let weight = 0.3 + 0.7 * (rank + 1.0) / same.len() as f64;
    let background = style.rgb(style.theme.background);
    let mix = |c: u8, b: u8| (c as f64 * weight + b as f64 * (1.0 - weight)).round() as u8;
    RGBColor(
        mix(color.0, background.0),
        mix(color.1, background.1),
        mix(color.2, background.2),
    )
}

/// A heatmap's cells, each filled with its value's colour (unknown cells are left empty).
fn draw_cells(chart: &mut Chart, style: &Style, heatmap: &Heatmap) -> DrawResult {
    let cells = heatmap.values.iter().enumerate().flat_map(|(r, row)| {
        row.iter().enumerate().filter_map(move |(c, v)| {
            let v = (*v)?;
            let [x0, x1] = Heatmap::cell_edges(&heatmap.x, c);
            let [y0, y1] = Heatmap::cell_edges(&heatmap.y, r);
            let color = style.rgb(style.theme.heat(heatmap.position(v)));
            Some(Rectangle::new([(x0, y0), (x1, y1)], color.filled()))
        })
    });
    chart.draw_series(cells)?;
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
        .label_style(style.font(12.5, style.muted()))
        .axis_desc_style(style.font(14.0, style.fg()))
        .axis_style(ShapeStyle::from(style.muted()).stroke_width(1))
        .set_all_tick_mark_size(style.tx(5.0))
        .draw()?;
    let steps = 64;
    let height = (span.end - span.start) / steps as f64;
    bar.draw_series((0..steps).map(|i| {
        let y0 = span.start + i as f64 * height;
        let t = (i as f64 + 0.5) / steps as f64;
        let color = style.rgb(style.theme.heat(t));
        Rectangle::new([(0.0, y0), (1.0, y0 + height)], color.filled())
    }))?;
    Ok(())
}

type Chart<'a, 'b> = ChartContext<
    'a,
    SVGBackend<'b>,
    Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
>;

/// The minima: a disc for the exact one, a triangle for the polynomial's, each ringed by
/// the background so they stand out on the lines.
fn draw_marker(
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
    } else {
        chart.draw_series(std::iter::once(Circle::new(p, size as u32, ring)))?;
        chart.draw_series(std::iter::once(Circle::new(p, size as u32, color.filled())))?;
    }
    Ok(())
}

/// The legend: one swatch and name per named series, wrapping onto new rows; returns the
/// bottom of the last row.
fn draw_legend(
    area: &Area,
    style: &Style,
    panel: &Panel,
    at: (i32, i32),
) -> Result<i32, Box<dyn std::error::Error>> {
    let size = 13.0 * style.text;
    let row = style.tx(20.0);
    let swatch = style.tx(24.0);
    let (width, _) = area.dim_in_pixel();
    let (mut x, mut y) = at;
    let text_style = style
        .font(13.0, style.fg())
        .pos(Pos::new(HPos::Left, VPos::Center));
    for series in panel.series.iter().filter(|s| !s.name.is_empty()) {
        let text = legend_text(series);
        let item = swatch + style.tx(6.0) + text_width(&text, size) + style.tx(22.0);
        if x > at.0 && x + item > width as i32 {
            x = at.0;
            y += row;
        }
        let mid = y + row / 2;
        let color = style.role(series.role);
        match series.kind {
            Kind::Line if series.role == Role::Limit => {
                let dash = style.tx(7.0);
                let mut x0 = x;
                while x0 < x + swatch {
                    let x1 = (x0 + dash).min(x + swatch);
                    area.draw(&PathElement::new(
                        vec![(x0, mid), (x1, mid)],
                        ShapeStyle::from(color).stroke_width(line_width(series, style)),
                    ))?;
                    x0 += dash + style.tx(5.0);
                }
            }
            Kind::Line => {
                area.draw(&PathElement::new(
                    vec![(x, mid), (x + swatch, mid)],
                    ShapeStyle::from(color).stroke_width(line_width(series, style)),
                ))?;
            }
            Kind::Scatter => {
                let r = style.tx(2.6);
                for dx in [0.2, 0.5, 0.8] {
                    let cx = x + (swatch as f64 * dx) as i32;
                    area.draw(&Circle::new((cx, mid), r as u32, color.mix(0.75).filled()))?;
                }
            }
            Kind::Marker => {
                let c = (x + swatch / 2, mid);
                if series.role == Role::PolyMin {
                    area.draw(&TriangleMarker::new(c, style.tx(7.0), color.filled()))?;
                } else {
                    area.draw(&Circle::new(c, style.tx(6.0) as u32, color.filled()))?;
                }
            }
        }
        area.draw_text(&text, &text_style, (x + swatch + style.tx(6.0), mid))?;
        x += item;
    }
    Ok(y + row)
}

/// The cart on its track at the current state, to scale (equal units on both axes).
fn draw_cartpole(
    area: &Area,
    style: &Style,
    episode: &Episode,
    drawing: &figure::CartPoleDrawing,
) -> DrawResult {
    let gap = style.tx(8.0);
    area.draw_text(
        &format!("cart-pole · step {}", episode.steps()),
        &style.bold(14.5, style.fg()),
        (style.tx(10.0), gap),
    )?;
    let [x, _, theta, _] = episode.state;
    let status = if drawing.terminated {
        "  (terminated)"
    } else if episode.truncated() {
        "  (truncated at 500)"
    } else {
        ""
    };
    let info_color = if drawing.terminated {
        style.rgb(style.theme.error)
    } else {
        style.fg()
    };
    let info_style = style
        .font(13.0, info_color)
        .pos(Pos::new(HPos::Left, VPos::Center));
    let info_top = gap + style.tx(24.5);
    area.draw_text(
        &format!(
            "x = {} m   θ = {}°{status}",
            number(x),
            number(theta.to_degrees())
        ),
        &info_style,
        (style.tx(12.0), info_top + style.tx(10.0)),
    )?;
    let header = info_top + style.tx(28.0);

    // equal scales: the x range is the track; the y range follows the plotting area's shape
    let (margin_top, margin_right, margin_bottom, margin_left) =
        (header, style.px(10.0), 0, style.px(18.0));
    let x_label = style.tx(46.0);
    let (w, h) = area.dim_in_pixel();
    let plot_w = (w as i32 - margin_left - margin_right).max(1) as f64;
    let plot_h = (h as i32 - margin_top - margin_bottom - x_label).max(1) as f64;
    let [track_lo, track_hi] = drawing.track;
    let lo = track_lo.min(x - 0.3).min(drawing.pole[1][0] - 0.1);
    let hi = track_hi.max(x + 0.3).max(drawing.pole[1][0] + 0.1);
    let mut xr = [lo, hi];
    let needed_y = [-0.35, drawing.pole[0][1] + figure::POLE_LENGTH + 0.2];
    let mut yr = [needed_y[0], needed_y[0] + (xr[1] - xr[0]) * plot_h / plot_w];
    if yr[1] < needed_y[1] {
        // too flat a box: widen x instead of squashing the pole
        yr = needed_y;
        let span = (yr[1] - yr[0]) * plot_w / plot_h;
        let mid = (xr[0] + xr[1]) / 2.0;
        xr = [mid - span / 2.0, mid + span / 2.0];
    } else {
        // spare height: a little below the track, the rest above the pole
        let slack = yr[1] - needed_y[1];
        yr = [yr[0] - slack * 0.2, yr[1] - slack * 0.2];
    }
    let mut chart =
        ChartBuilder::on(&area.margin(margin_top, margin_right, margin_bottom, margin_left))
            .x_label_area_size(x_label)
            .build_cartesian_2d(range(xr), range(yr))?;
    let fmt = tick_format(xr);
    chart
        .configure_mesh()
        .disable_y_axis()
        .disable_mesh()
        .x_desc("x (m)")
        .x_labels(7)
        .x_label_formatter(&fmt)
        .label_style(style.font(12.5, style.muted()))
        .axis_desc_style(style.font(14.0, style.fg()))
        .axis_style(ShapeStyle::from(style.muted()).stroke_width(1))
        .set_all_tick_mark_size(style.tx(5.0))
        .draw()?;

    let scale = plot_w / (xr[1] - xr[0]); // pixels per metre
    let px = |m: f64| (m * scale).round().max(1.0) as u32;
    let track = style.rgb(style.theme.track);
    chart.draw_series(LineSeries::new(
        [(track_lo, 0.0), (track_hi, 0.0)],
        ShapeStyle::from(track).stroke_width(style.tx(2.0) as u32),
    ))?;
    // the termination limits
    let limit = style.role(Role::Limit);
    for (i, lx) in drawing.limits.into_iter().enumerate() {
        chart.draw_series(DashedLineSeries::new(
            [(lx, yr[0]), (lx, yr[1])],
            style.tx(7.0),
            style.tx(5.0),
            ShapeStyle::from(limit).stroke_width(style.tx(1.5) as u32),
        ))?;
        let label = if i == 0 {
            format!("−{}", number(X_LIMIT))
        } else {
            format!("+{}", number(X_LIMIT))
        };
        let anchor = if i == 0 { HPos::Left } else { HPos::Right };
        let dx = if i == 0 { 0.08 } else { -0.08 };
        chart.draw_series(std::iter::once(Text::new(
            label,
            (lx + dx, yr[1]),
            style.font(12.5, limit).pos(Pos::new(anchor, VPos::Top)),
        )))?;
    }
    // the cart, its wheels, the pole and its pivot
    let [cx, cy, cw, ch] = drawing.cart;
    let cart = style.rgb(style.theme.cart);
    chart.draw_series(std::iter::once(Rectangle::new(
        [(cx, cy + 0.03), (cx + cw, cy + ch)],
        cart.filled(),
    )))?;
    for wx in [cx + cw * 0.22, cx + cw * 0.78] {
        chart.draw_series(std::iter::once(Circle::new(
            (wx, cy + 0.035),
            px(0.035),
            track.filled(),
        )))?;
    }
    let pole = style.rgb(style.theme.pole);
    chart.draw_series(LineSeries::new(
        drawing.pole.map(|p| (p[0], p[1])),
        ShapeStyle::from(pole).stroke_width(px(0.08)),
    ))?;
    let pivot = drawing.pole[0];
    chart.draw_series(std::iter::once(Circle::new(
        (pivot[0], pivot[1]),
        px(0.03),
        style.rgb(style.theme.background).filled(),
    )))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_short() {
        assert_eq!(number(0.5), "0.5");
        assert_eq!(number(-4.99999), "-5");
        assert_eq!(number(200.0), "200");
        assert_eq!(number(0.0123456), "0.01235");
        assert_eq!(number(f64::NAN), "–");
    }

    #[test]
    fn bad_bounds_become_drawable() {
        assert_eq!(range([f64::NAN, 1.0]), 0.0..1.0);
        let r = range([2.0, 2.0]);
        assert!(r.start < 2.0 && r.end > 2.0);
    }
}
