//! The figure as SVG, drawn with plotters from the medium-independent panels of
//! [`crate::present::figure`]: the Score-life chart, the trajectory and the cart-pole, under a
//! title that names every parameter.
//!
//! plotters is built without its `ttf` feature, so no font library is needed: text goes
//! into the file as `<text>` elements (`font-family="sans-serif"`) for the viewer to set.
//! Every series is drawn in its theme role's colour (distinct hues and dashes where a
//! role repeats, [`crate::present::look`]) and named in a legend above its chart, so the
//! file can be read back series by series (tests/it/export.rs does) and printed in grey.
//!
//! This module writes the document and lays out its pages (the figure, a sheet, their
//! headers); `chart` draws a panel (with its `axes`, its `legend` and its series' `marks`)
//! and `system` a system's drawing, both on the sizes and fonts of `style`.

mod axes;
mod chart;
mod legend;
mod marks;
mod style;
mod system;

use crate::engine::curve::Curve;
use crate::engine::episode::Episode;
use crate::engine::params::{ControllerKind, Params};
use crate::present::dashes::{DashedSvg, SharedDashes};
use crate::present::figure::{self, Panel, Sheet, Window};
use crate::present::systems::{self, Drawing};
use crate::present::theme::Theme;
use chart::draw_panel;
use plotters::coord::Shift;
use plotters::prelude::*;
use style::{Style, fit, number, wrap, wrap_words};
use system::{draw_board, draw_cartpole, draw_sketch};

/// The pixel sizes `--width` and `--height` accept.
pub const SIZE_RANGE: std::ops::RangeInclusive<u32> = 100..=10_000;

type Area<'a> = DrawingArea<DashedSvg<'a>, Shift>;

/// Why no document was drawn.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum SvgError {
    /// A side outside [`SIZE_RANGE`].
    #[error(
        "figure size {width}x{height}: expected each side in {}..={}",
        SIZE_RANGE.start(),
        SIZE_RANGE.end()
    )]
    Size { width: u32, height: u32 },
    /// plotters' own failure (its backend writes into a string: in practice never).
    #[error("cannot draw the figure: {0}")]
    Draw(String),
}

/// The whole figure as an SVG document of `width` × `height` pixels.
pub fn render(
    params: &Params,
    episode: &Episode,
    curve: &Curve,
    window: Window,
    theme: &Theme,
    width: u32,
    height: u32,
) -> Result<String, SvgError> {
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
) -> Result<String, SvgError> {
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
) -> Result<String, SvgError> {
    let dashes = SharedDashes::default();
    let mut out = String::new();
    {
        let backend = DashedSvg::new(
            SVGBackend::with_string(&mut out, (width, height)),
            dashes.clone(),
        );
        let root = backend.into_drawing_area();
        let style = Style::new(theme, width, height, dashes.clone());
        draw(&root, &style).map_err(|e| SvgError::Draw(e.to_string()))?;
        root.present().map_err(|e| SvgError::Draw(e.to_string()))?;
    }
    let svg = dashes.borrow().apply(&out);
    Ok(svg)
}

fn check_size(width: u32, height: u32) -> Result<(), SvgError> {
    if !SIZE_RANGE.contains(&width) || !SIZE_RANGE.contains(&height) {
        return Err(SvgError::Size { width, height });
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
