//! The figure as SVG, drawn with plotters from the medium-independent panels of
//! [`crate::present::figure`]: the Score-life chart, the trajectory and the cart-pole, under a
//! title that names every parameter.
//!
//! plotters is built without its `ttf` feature, so no font library is needed: text goes
//! into the file as `<text>` elements (`font-family="sans-serif"`) for the viewer to set.
//! Every series is drawn in its theme role's colour (distinct hues and dashes where a
//! role repeats, [`crate::present::look`]) and named in a legend above its chart, so the
//! file can be read back series by series (tests/it/export.rs does) and printed in grey.

use crate::engine::curve::Curve;
use crate::engine::episode::Episode;
use crate::engine::params::{ControllerKind, Params};
use crate::present::dashes::{DashedSvg, Dashes, SharedDashes};
use crate::present::figure::{self, Heatmap, Kind, Panel, Role, Series, Sheet, Window};
use crate::present::format;
use crate::present::look::{self, Dash, Look};
use crate::present::systems::{self, BoardDrawing, CartPoleDrawing, Drawing, Mark, Part, Sketch};
use crate::present::theme::{Color as ThemeColor, Theme};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// The pixel sizes `--width` and `--height` accept.
pub const SIZE_RANGE: std::ops::RangeInclusive<u32> = 100..=10_000;

type Area<'a> = DrawingArea<DashedSvg<'a>, Shift>;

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
    let score = figure::score_panel(params, curve, window, None, None);
    let trajectory = figure::trajectory_panels(params.system, episode, false);
    let drawing = systems::drawing(params.system, &episode.state);
    document(theme, width, height, |root, style| {
        draw_figure(root, style, params, episode, &score, &trajectory, &drawing)
    })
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
    document(theme, width, height, |root, style| {
        draw_sheet(root, style, sheet)
    })
}

/// An SVG document of `width` × `height` pixels drawn by `draw`, its dashes written in.
fn document(
    theme: &Theme,
    width: u32,
    height: u32,
    draw: impl FnOnce(&Area, &Style) -> DrawResult,
) -> Result<String, String> {
    let dashes = SharedDashes::default();
    let mut out = String::new();
    {
        let backend = DashedSvg::new(
            SVGBackend::with_string(&mut out, (width, height)),
            dashes.clone(),
        );
        let root = backend.into_drawing_area();
        let style = Style::new(theme, width, height, dashes.clone());
        draw(&root, &style).map_err(|e| format!("cannot draw the figure: {e}"))?;
        root.present()
            .map_err(|e| format!("cannot draw the figure: {e}"))?;
    }
    let svg = dashes.borrow().apply(&out);
    Ok(svg)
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
    let pad = style.px(22.0);
    let mut items = sheet.title.split(" · ").map(str::to_string);
    let heading = items.next().unwrap_or_default();
    let header = draw_header(root, style, &heading, &items.collect::<Vec<_>>())?;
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
    /// Text, line widths and the room they take: shrink less than the figure, and no
    /// further than 0.8 of their full size (10 px tick labels) down to a 480 × 360 figure,
    /// so small exports stay readable.
    text: f64,
    /// Where the dash of the next lines is set.
    dashes: SharedDashes,
}

impl<'t> Style<'t> {
    fn new(theme: &'t Theme, width: u32, height: u32, dashes: SharedDashes) -> Self {
        let scale = (width as f64 / 1200.0).min(height as f64 / 900.0).max(0.1);
        let text = if scale < 1.0 {
            scale.sqrt().max((2.0 * scale).min(0.8))
        } else {
            scale
        };
        Self {
            theme,
            scale,
            text,
            dashes,
        }
    }

    /// The dash of the lines drawn from now on.
    fn dash(&self, dash: Dash) {
        let pattern: Vec<f64> = dash.pattern().iter().map(|v| v * self.text).collect();
        Dashes::set(&self.dashes, &pattern);
    }

    /// The rendered size of a font of `base` pixels at full size.
    fn font_px(&self, base: f64) -> f64 {
        (base * self.text).max(4.0)
    }

    /// The rendered size of a bold font, widened to measure its text (bold runs wider).
    fn bold_px(&self, base: f64) -> f64 {
        self.font_px(base) * 1.1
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
        let size = self.font_px(base) * 1.24;
        let mut style = TextStyle::from(("sans-serif", size).into_font());
        style.color = color.to_backend_color();
        style
    }

    fn bold(&self, base: f64, color: RGBColor) -> TextStyle<'static> {
        let size = self.font_px(base) * 1.24;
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

    /// Axis lines and tick labels: most of the way from the muted colour to the
    /// foreground, dark enough to read in print.
    fn ink(&self) -> RGBColor {
        let (a, b) = (self.theme.muted.rgb(), self.theme.foreground.rgb());
        let mix = |m: u8, f: u8| ((m as f64) * 0.3 + (f as f64) * 0.7).round() as u8;
        RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
    }

    fn fg(&self) -> RGBColor {
        self.rgb(self.theme.foreground)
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

/// The text, cut with an ellipsis to be no wider than `width` pixels.
fn fit(text: &str, size: f64, width: i32) -> String {
    if text_width(text, size) <= width {
        return text.to_string();
    }
    let mut out: String = text
        .chars()
        .scan(String::new(), |prefix, c| {
            prefix.push(c);
            (text_width(prefix, size) + text_width("…", size) <= width).then_some(c)
        })
        .collect();
    out = out.trim_end().to_string();
    out.push('…');
    out
}

fn draw_figure(
    root: &Area,
    style: &Style,
    params: &Params,
    episode: &Episode,
    score: &Panel,
    trajectory: &[Panel],
    drawing: &Drawing,
) -> DrawResult {
    root.fill(&style.rgb(style.theme.background))?;
    let (width, _) = root.dim_in_pixel();
    let pad = style.px(22.0);

    // title: what is shown, then every parameter
    let title = format!(
        "Score-life function S(l, x) of the {} after {} step{}",
        systems::name(params.system),
        episode.steps(),
        if episode.steps() == 1 { "" } else { "s" }
    );
    let header = draw_header(root, style, &title, &parameter_items(params))?;

    let body = root.margin(header, pad / 2, pad / 2, pad / 2);
    let (_, body_height) = body.dim_in_pixel();
    let split = (body_height as f64 * 0.57).round() as u32;
    let (top, bottom) = body.split_vertically(split);
    draw_panel(&top, style, score, true)?;

    // the trajectory's panels share two thirds of the width, the drawing the last third
    let third = (width as f64 / 3.0).round() as i32;
    let (mut rest, right) = bottom.split_horizontally((2 * third - pad / 2).max(1) as u32);
    let each = (2 * third / trajectory.len().max(1) as i32).max(1) as u32;
    for (i, panel) in trajectory.iter().enumerate() {
        if i + 1 == trajectory.len() {
            draw_panel(&rest, style, panel, false)?;
        } else {
            let (cell, next) = rest.split_horizontally(each);
            draw_panel(&cell, style, panel, false)?;
            rest = next;
        }
    }
    match drawing {
        Drawing::CartPole(cartpole) => draw_cartpole(&right, style, episode, cartpole)?,
        Drawing::Sketch(sketch) => {
            draw_sketch(&right, style, systems::name(params.system), episode, sketch)?
        }
        Drawing::Board(board) => draw_board(&right, style, episode, board)?,
    }
    Ok(())
}

/// A figure's heading in bold (at most two lines), then its parameters joined by " · "
/// in as many lines as a third of the figure holds; returns the bottom of the header.
fn draw_header(
    root: &Area,
    style: &Style,
    heading: &str,
    items: &[String],
) -> Result<i32, Box<dyn std::error::Error>> {
    let (width, height) = root.dim_in_pixel();
    let pad = style.px(22.0);
    let room = width as i32 - 2 * pad;
    let (bold, size) = (21.0, 14.5);
    let heading_lines = wrap_words(heading, style.bold_px(bold), room, 2);
    let heading_height = style.tx(bold + 7.0);
    let mut y = style.tx(14.0);
    for line in &heading_lines {
        root.draw_text(line, &style.bold(bold, style.fg()), (pad, y))?;
        y += heading_height;
    }
    y += style.tx(4.0);
    let line_height = style.tx(size + 6.0);
    let fits = ((height as i32 / 3 - y) / line_height).max(1) as usize;
    let mut lines = wrap(items, style.font_px(size), room);
    if lines.len() > fits {
        lines.truncate(fits);
        if let Some(last) = lines.last_mut() {
            *last = fit(&format!("{last} …"), style.font_px(size), room);
        }
    }
    for line in &lines {
        root.draw_text(line, &style.font(size, style.ink()), (pad, y))?;
        y += line_height;
    }
    Ok(y + style.tx(8.0))
}

/// Words into at most `max_lines` lines no wider than `width` pixels, the last cut with
/// an ellipsis if the words do not fit.
fn wrap_words(text: &str, size: f64, width: i32, max_lines: usize) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    for word in text.split(' ') {
        match lines.last_mut() {
            Some(line) if text_width(&format!("{line} {word}"), size) <= width => {
                line.push(' ');
                line.push_str(word);
            }
            _ => lines.push(word.to_string()),
        }
    }
    if lines.len() > max_lines.max(1) {
        let rest = lines.split_off(max_lines.max(1) - 1).join(" ");
        lines.push(rest);
    }
    if let Some(last) = lines.last_mut() {
        *last = fit(last, size, width);
    }
    lines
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
        ControllerKind::Dp => "controller dp (value iteration)".to_string(),
        ControllerKind::Bound => format!(
            "controller bound (tolerance {}, budget {}, replan {})",
            number(params.tolerance),
            params.budget,
            params.replan
        ),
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
    let mut items = vec![format!("preset {}", params.preset.name())];
    if let Some(actions) = systems::actions_label(params) {
        items.push(actions);
    }
    items.extend([
        cost,
        format!("γ = {}", number(params.gamma)),
        format!("horizon {}", params.horizon),
        format!("order {}", params.order),
        format!("degree {}", params.degree),
        format!("samples {}", params.samples),
        controller,
        start,
    ]);
    items
}

/// Items joined by " · " into lines no wider than `width` pixels (an item wider than a
/// line on its own is cut with an ellipsis).
fn wrap(items: &[String], size: f64, width: i32) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    for item in items {
        match lines.last_mut() {
            Some(line) if text_width(&format!("{line}  ·  {item}"), size) <= width => {
                line.push_str("  ·  ");
                line.push_str(item);
            }
            _ => lines.push(fit(item, size, width)),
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

/// Whether every value a panel draws along coordinate `i` (0 for x, 1 for y) is a whole
/// number: a state index, an order, a step. Such an axis is ticked at whole numbers only.
fn integral(panel: &Panel, i: usize) -> bool {
    let whole = |v: f64| v.fract() == 0.0;
    let cells = panel.heatmap.as_ref().map_or(&[][..], |h| match i {
        0 => &h.x[..],
        _ => &h.y[..],
    });
    let mut values = panel
        .series
        .iter()
        .flat_map(|s| s.points.iter().map(move |p| p[i]))
        .chain(cells.iter().copied())
        .peekable();
    values.peek().is_some() && values.all(whole)
}

/// An axis' ticks: plotters' own round numbers (at most `most`), whole numbers only on an
/// `integral` axis, and each of `limits` inside the range in place of the round ticks
/// crowding it.
fn ticks(range: std::ops::Range<f64>, most: usize, integral: bool, limits: &[f64]) -> Vec<f64> {
    use plotters::coord::ranged1d::Ranged;
    use plotters::coord::types::RangedCoordf64;
    let coord: RangedCoordf64 = range.clone().into();
    let whole = |keys: &Vec<f64>| keys.iter().all(|v| v.fract() == 0.0);
    // fewer ticks until plotters' round step is a whole one
    let mut keys = coord.key_points(most);
    let mut budget = most;
    while integral && !whole(&keys) && budget > 1 {
        budget -= 1;
        keys = coord.key_points(budget);
    }
    if integral {
        keys.retain(|v| v.fract() == 0.0);
    }
    figure::with_limits(keys, limits, [range.start, range.end])
}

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

fn line_width(series: &Series, style: &Style) -> u32 {
    match series.role {
        Role::Limit => style.tx(1.5) as u32,
        Role::Poly => style.tx(2.5) as u32,
        _ => style.tx(2.0) as u32,
    }
}

/// Which series are drawn first: the scattered points under the lines they are compared
/// with, the emphasised markers on top.
fn layer(kind: Kind) -> u8 {
    match kind {
        Kind::Scatter => 0,
        Kind::Line => 1,
        Kind::Marker => 2,
    }
}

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
fn draw_panel(area: &Area, style: &Style, panel: &Panel, wide: bool) -> DrawResult {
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

/// A scattered point: a ring, so a line drawn over it stays visible.
fn hollow_dot<C>(style: &Style, at: C, color: RGBColor) -> Circle<C, u32> {
    let ring = ShapeStyle::from(color).stroke_width(style.tx(1.3) as u32);
    Circle::new(at, style.tx(3.0) as u32, ring)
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

type Chart<'a, 'b> = ChartContext<'a, DashedSvg<'b>, Cartesian2d<Ticked, Ticked>>;

/// A chart coordinate: plotters' own linear map, ticked where [`ticks`] says.
struct Ticked {
    linear: plotters::coord::types::RangedCoordf64,
    keys: Vec<f64>,
}

impl Ticked {
    fn new(range: std::ops::Range<f64>, keys: Vec<f64>) -> Self {
        Self {
            linear: range.into(),
            keys,
        }
    }
}

impl plotters::coord::ranged1d::Ranged for Ticked {
    // the labels come from the panel's own formatter (tick_format)
    type FormatOption = plotters::coord::ranged1d::DefaultFormatting;
    type ValueType = f64;

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        self.linear.map(value, limit)
    }

    fn key_points<Hint: plotters::coord::ranged1d::KeyPointHint>(&self, hint: Hint) -> Vec<f64> {
        // light grid lines are not drawn: only the ticks
        if hint.weight().allow_light_points() {
            Vec::new()
        } else {
            self.keys.clone()
        }
    }

    fn range(&self) -> std::ops::Range<f64> {
        self.linear.range()
    }
}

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

/// Where a legend item goes: the series, its text and its top-left corner.
struct LegendItem {
    index: usize,
    text: String,
    x: i32,
    y: i32,
}

/// The legend's items: one per named series, wrapping onto new rows.
fn legend_layout(style: &Style, panel: &Panel, width: i32, at: (i32, i32)) -> Vec<LegendItem> {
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
fn draw_legend(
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

/// A drawing's heading, bold in its top-left corner (`style.tx(8.0)` from the top).
fn draw_heading(area: &Area, style: &Style, text: &str) -> DrawResult {
    area.draw_text(
        text,
        &style.bold(14.5, style.fg()),
        (style.tx(10.0), style.tx(8.0)),
    )?;
    Ok(())
}

/// How the episode ended, for a heading: `  (terminated)` in the system's word, `  (truncated
/// at N)`, or nothing while it runs.
fn episode_end(episode: &Episode, terminated: bool, word: &str) -> String {
    if terminated {
        format!("  ({word})")
    } else if episode.truncated() {
        format!("  (truncated at {})", episode.model.max_episode_steps())
    } else {
        String::new()
    }
}

/// A finite system's board: one square cell a character of [`systems::board`]'s text,
/// filled in its mark's colour, the character centred in it; what it shows under it.
fn draw_board(area: &Area, style: &Style, episode: &Episode, drawing: &BoardDrawing) -> DrawResult {
    let gap = style.tx(8.0);
    let status = episode_end(episode, drawing.terminated, "terminated");
    let heading = format!(
        "{} · step {} · s = {}{status}",
        systems::name(drawing.system),
        episode.steps(),
        drawing.state
    );
    draw_heading(area, style, &heading)?;
    let (rows, caption) = systems::board(drawing);
    let columns = rows
        .iter()
        .map(|row| row.iter().map(|(t, _)| t.chars().count()).sum::<usize>())
        .max()
        .unwrap_or(1)
        .max(1);
    let (w, h) = area.dim_in_pixel();
    let top = gap + style.tx(30.0);
    let room_w = (w as i32 - style.px(20.0)).max(1) as f64 / columns as f64;
    let room_h = (h as i32 - top - style.tx(40.0)).max(1) as f64 / rows.len().max(1) as f64;
    let cell = room_w.min(room_h).max(1.0);
    let left = (w as f64 - cell * columns as f64) / 2.0;
    let color = |mark: Mark| match mark {
        Mark::Plain => None,
        Mark::Wall => Some(style.rgb(style.theme.track)),
        Mark::Cliff => Some(style.rgb(style.theme.error)),
        Mark::Start => Some(style.ink()),
        Mark::Goal => Some(style.rgb(style.theme.limit)),
        Mark::Passenger => Some(style.rgb(style.theme.pole)),
        Mark::Agent => Some(style.rgb(style.theme.cart)),
    };
    let text = style
        .font(cell * 0.45, style.fg())
        .pos(Pos::new(HPos::Center, VPos::Center));
    for (r, row) in rows.iter().enumerate() {
        let mut c = 0usize;
        for (piece, mark) in row {
            for ch in piece.chars() {
                let x0 = (left + cell * c as f64) as i32;
                let y0 = (top as f64 + cell * r as f64) as i32;
                let (x1, y1) = (x0 + cell as i32, y0 + cell as i32);
                if let Some(fill) = color(*mark) {
                    area.draw(&Rectangle::new(
                        [(x0, y0), (x1, y1)],
                        fill.mix(0.35).filled(),
                    ))?;
                }
                if !ch.is_whitespace() {
                    area.draw_text(&ch.to_string(), &text, ((x0 + x1) / 2, (y0 + y1) / 2))?;
                }
                c += 1;
            }
        }
    }
    let bottom = top + (cell * rows.len() as f64) as i32 + style.tx(16.0);
    area.draw_text(
        &caption,
        &style.font(13.0, style.fg()),
        (style.tx(12.0), bottom),
    )?;
    Ok(())
}

/// The cart on its track at the current state, to scale (equal units on both axes).
fn draw_cartpole(
    area: &Area,
    style: &Style,
    episode: &Episode,
    drawing: &CartPoleDrawing,
) -> DrawResult {
    let gap = style.tx(8.0);
    draw_heading(
        area,
        style,
        &format!("cart-pole · step {}", episode.steps()),
    )?;
    let [x, _, theta, _] = episode.state.to_array();
    let status = if drawing.terminated {
        " · terminated"
    } else if episode.truncated() {
        &format!(" · truncated at {}", episode.model.max_episode_steps())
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
            "x = {} m · θ = {}°{status}",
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
    let needed_y = [-0.35, drawing.pole[0][1] + systems::POLE_LENGTH + 0.2];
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
        .label_style(style.font(12.5, style.ink()))
        .axis_desc_style(style.font(14.0, style.fg()))
        .axis_style(ShapeStyle::from(style.ink()).stroke_width(1))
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
        style.dash(Dash::Dashed);
        chart.draw_series(LineSeries::new(
            [(lx, yr[0]), (lx, yr[1])],
            ShapeStyle::from(limit).stroke_width(style.tx(1.5) as u32),
        ))?;
        style.dash(Dash::Solid);
        let label = if i == 0 {
            format!("−{}", number(-lx))
        } else {
            format!("+{}", number(lx))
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

/// A classic-control system's sketch (the pendulum, the mountain car, the acrobot) with equal
/// scales: the ranges it must show, widened along the axis the area has room in.
fn draw_sketch(
    area: &Area,
    style: &Style,
    name: &str,
    episode: &Episode,
    sketch: &Sketch,
) -> DrawResult {
    let gap = style.tx(8.0);
    draw_heading(area, style, &format!("{name} · step {}", episode.steps()))?;
    let status = episode_end(episode, sketch.terminated, "goal reached");
    let info_top = gap + style.tx(24.5);
    area.draw_text(
        &format!("{}{status}", sketch.info),
        &style
            .font(13.0, style.fg())
            .pos(Pos::new(HPos::Left, VPos::Center)),
        (style.tx(12.0), info_top + style.tx(10.0)),
    )?;
    let header = info_top + style.tx(28.0);
    let x_label = if sketch.x_label.is_some() {
        style.tx(46.0)
    } else {
        0
    };
    let (margin_top, margin_right, margin_bottom, margin_left) =
        (header, style.px(10.0), style.px(10.0), style.px(18.0));
    let (w, h) = area.dim_in_pixel();
    let plot_w = (w as i32 - margin_left - margin_right).max(1) as f64;
    let plot_h = (h as i32 - margin_top - margin_bottom - x_label).max(1) as f64;
    let ([x0, x1], [y0, y1]) = (sketch.x, sketch.y);
    let unit = ((x1 - x0) / plot_w).max((y1 - y0) / plot_h);
    let (mx, my) = ((x0 + x1) / 2.0, (y0 + y1) / 2.0);
    let xr = [mx - unit * plot_w / 2.0, mx + unit * plot_w / 2.0];
    let yr = [my - unit * plot_h / 2.0, my + unit * plot_h / 2.0];
    let mut chart =
        ChartBuilder::on(&area.margin(margin_top, margin_right, margin_bottom, margin_left))
            .x_label_area_size(x_label)
            .build_cartesian_2d(range(xr), range(yr))?;
    if let Some(label) = sketch.x_label {
        let fmt = tick_format(xr);
        chart
            .configure_mesh()
            .disable_y_axis()
            .disable_mesh()
            .x_desc(label)
            .x_labels(7)
            .x_label_formatter(&fmt)
            .label_style(style.font(12.5, style.ink()))
            .axis_desc_style(style.font(14.0, style.fg()))
            .axis_style(ShapeStyle::from(style.ink()).stroke_width(1))
            .set_all_tick_mark_size(style.tx(5.0))
            .draw()?;
    }
    let px = |m: f64| (m / unit).round().max(1.0) as u32;
    let color = |part: Part| match part {
        Part::Track => style.rgb(style.theme.track),
        Part::Limit => style.role(Role::Limit),
        Part::Cart => style.rgb(style.theme.cart),
        Part::Pole => style.rgb(style.theme.pole),
    };
    for stroke in &sketch.strokes {
        let width = if stroke.thick {
            px(0.05)
        } else {
            style.tx(2.0) as u32
        };
        if stroke.part == Part::Limit {
            style.dash(Dash::Dashed);
        }
        chart.draw_series(LineSeries::new(
            stroke.points.iter().map(|p| (p[0], p[1])),
            ShapeStyle::from(color(stroke.part)).stroke_width(width),
        ))?;
        style.dash(Dash::Solid);
    }
    for ([x, y], text) in &sketch.labels {
        chart.draw_series(std::iter::once(Text::new(
            text.clone(),
            (*x, *y),
            style
                .font(12.5, color(Part::Limit))
                .pos(Pos::new(HPos::Left, VPos::Center)),
        )))?;
    }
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
    fn whole_number_axes_tick_whole_numbers() {
        // the order axis of the dp figure from order 1 to 3, padded: no 1.5 or 2.5
        for hi in [2.0, 3.0, 3.1, 4.0, 12.0] {
            let keys = ticks(0.9..hi, 11, true, &[]);
            assert!(!keys.is_empty(), "{keys:?}");
            assert!(keys.iter().all(|k| k.fract() == 0.0), "{keys:?}");
        }
        // a continuous axis keeps plotters' round numbers
        assert!(ticks(0.0..1.0, 11, false, &[]).contains(&0.5));
    }

    #[test]
    fn limits_are_ticked_in_place_of_the_round_numbers_beside_them() {
        let keys = ticks(-2.64..2.64, 5, false, &[2.4, -2.4]);
        assert!(keys.contains(&2.4) && keys.contains(&-2.4), "{keys:?}");
        assert!(!keys.contains(&2.0) && !keys.contains(&-2.0), "{keys:?}");
        // a limit outside the range adds no tick
        assert!(!ticks(0.0..1.0, 5, false, &[3.0]).contains(&3.0));
    }

    #[test]
    fn bad_bounds_become_drawable() {
        assert_eq!(range([f64::NAN, 1.0]), 0.0..1.0);
        let r = range([2.0, 2.0]);
        assert!(r.start < 2.0 && r.end > 2.0);
    }
}
