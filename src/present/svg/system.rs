//! A system's drawing at the episode's state, beside the trajectory: the cart-pole to
//! scale, a classic-control sketch with equal scales, or a finite system's board.

use super::axes::{range, tick_format};
use super::style::{Style, number};
use super::{Area, DrawResult};
use crate::engine::episode::Episode;
use crate::present::look::Dash;
use crate::present::role::Role;
use crate::present::systems::{self, BoardDrawing, CartPoleDrawing, Mark, Part, Sketch};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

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
pub(super) fn draw_board(
    area: &Area,
    style: &Style,
    episode: &Episode,
    drawing: &BoardDrawing,
) -> DrawResult {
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
pub(super) fn draw_cartpole(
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
pub(super) fn draw_sketch(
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
