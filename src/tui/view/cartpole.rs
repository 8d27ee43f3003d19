//! The system as it stands, drawn to scale on a canvas: the cart-pole, or the sketch of a
//! classic-control system (the pendulum, the mountain car, the acrobot); a finite system's
//! board as text.

use super::num;
use super::palette::Palette;
use super::plot::marker;
use crate::present::figure::Role;
use crate::present::systems::{self, BoardDrawing, CartPoleDrawing, Drawing, Mark, Part, Sketch};
use crate::tui::app::App;
use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::Modifier;
use ratatui::style::Style;
use ratatui::text::{Line, Span};
use ratatui::widgets::Paragraph;
use ratatui::widgets::canvas::{Canvas, Line as CanvasLine};

/// The system at the episode's state.
pub(super) fn draw(app: &App, frame: &mut Frame, area: Rect, palette: &Palette) {
    match systems::drawing(app.params().system, &app.episode().state) {
        Drawing::CartPole(drawing) => draw_cartpole(app, frame, area, palette, drawing),
        Drawing::Sketch(sketch) => draw_sketch(app, frame, area, palette, &sketch),
        Drawing::Board(drawing) => draw_board(app, frame, area, palette, drawing),
    }
}

/// A sketch with equal scales where the panel's shape allows (a cell is about twice as tall
/// as wide): the ranges it must show, widened along the axis with room to spare.
fn draw_sketch(app: &App, frame: &mut Frame, area: Rect, palette: &Palette, sketch: &Sketch) {
    let mut title = vec![
        Span::styled(
            format!(" {} ", systems::name(app.params().system)),
            palette.highlight(),
        ),
        Span::styled(format!("{} ", sketch.info), palette.muted()),
    ];
    if sketch.terminated {
        title.push(Span::styled("reached ", palette.error()));
    }
    let block = palette.block_fit(Line::from(title), area);
    let inner = block.inner(area);
    let ([x0, x1], [y0, y1]) = (sketch.x, sketch.y);
    let (w, h) = (x1 - x0, y1 - y0);
    // units per cell column and per cell row, the row twice the column
    let cols = f64::from(inner.width.max(1));
    let rows = f64::from(inner.height.max(1));
    let unit = (w / cols).max(h / (2.0 * rows));
    let (half_w, half_h) = (unit * cols / 2.0, unit * 2.0 * rows / 2.0);
    let (mx, my) = ((x0 + x1) / 2.0, (y0 + y1) / 2.0);
    let theme = app.theme();
    let color = move |part: Part| {
        palette.paint(match part {
            Part::Track => theme.track,
            Part::Limit => theme.limit,
            Part::Cart => theme.cart,
            Part::Pole => theme.pole,
        })
    };
    let limit = color(Part::Limit);
    let canvas = Canvas::default()
        .block(block)
        .background_color(palette.paint(theme.background))
        .marker(marker(app))
        .x_bounds([mx - half_w, mx + half_w])
        .y_bounds([my - half_h, my + half_h])
        .paint(move |ctx| {
            for stroke in &sketch.strokes {
                if stroke.thick {
                    ctx.layer();
                }
                for pair in stroke.points.windows(2) {
                    let ([ax, ay], [bx, by]) = (pair[0], pair[1]);
                    ctx.draw(&CanvasLine::new(ax, ay, bx, by, color(stroke.part)));
                }
            }
            for ([x, y], text) in &sketch.labels {
                ctx.print(*x, *y, Span::styled(text.clone(), Style::new().fg(limit)));
            }
        });
    frame.render_widget(canvas, area);
}

/// A finite system's board, centred, with what it shows under it.
fn draw_board(app: &App, frame: &mut Frame, area: Rect, palette: &Palette, drawing: BoardDrawing) {
    let system = app.params().system;
    // DP's optimum (`v`), solved once for the parameters (the curves asked for it first)
    let optimum = app.optimum_shown().then(|| app.params().dp()).flatten();
    let shown = optimum.as_ref().map(|dp| systems::BoardOptimum {
        value: &dp.value,
        policy: &dp.policy,
    });
    let mut title = vec![
        Span::styled(format!(" {} ", systems::name(system)), palette.highlight()),
        Span::styled(format!("s {} ", drawing.state), palette.muted()),
    ];
    if drawing.terminated {
        title.push(Span::styled("terminated ", palette.error()));
    }
    if let Some(here) = shown
        .as_ref()
        .and_then(|o| systems::optimum_here(&drawing, o))
    {
        title.push(Span::styled(
            format!("{here} "),
            palette.role(Role::Optimum),
        ));
    }
    let (rows, caption) = systems::board_with(&drawing, shown.as_ref());
    // what the board shows goes on its lower border, so the board keeps every row it can
    let block = palette
        .block_fit(Line::from(title), area)
        .title_bottom(Line::styled(format!(" {caption} "), palette.muted()).centered());
    let theme = app.theme();
    let style = |mark: Mark| match mark {
        Mark::Plain => palette.muted(),
        Mark::Wall => palette.fg(theme.track),
        Mark::Cliff => palette.error(),
        Mark::Start => palette.base(),
        Mark::Goal => palette.fg(theme.limit).add_modifier(Modifier::BOLD),
        Mark::Passenger => palette.fg(theme.pole).add_modifier(Modifier::BOLD),
        Mark::Agent => palette.fg(theme.cart).add_modifier(Modifier::BOLD),
    };
    let mut rows = rows;
    // short of room, a frame of walls above and below goes first (Taxi's +---+ lines)
    let room = usize::from(block.inner(area).height);
    let wall = |row: &[(String, Mark)]| row.iter().all(|(_, m)| *m == Mark::Wall);
    if rows.len() > room && rows.len() >= 2 && wall(&rows[0]) && wall(&rows[rows.len() - 1]) {
        rows.remove(0);
        rows.pop();
    }
    // centred in the height too: blank lines above it take half the room it leaves
    let above = room.saturating_sub(rows.len()) / 2;
    let lines: Vec<Line<'static>> = std::iter::repeat_with(Vec::new)
        .take(above)
        .chain(rows)
        .map(|row| {
            Line::from(
                row.into_iter()
                    .map(|(text, mark)| Span::styled(text, style(mark)))
                    .collect::<Vec<_>>(),
            )
        })
        .collect();
    let paragraph = Paragraph::new(lines)
        .block(block)
        .alignment(ratatui::layout::Alignment::Center);
    frame.render_widget(paragraph, area);
}

fn draw_cartpole(
    app: &App,
    frame: &mut Frame,
    area: Rect,
    palette: &Palette,
    drawing: CartPoleDrawing,
) {
    let state = app.episode().state;
    let mut title = vec![
        Span::styled(" cart-pole ", palette.highlight()),
        Span::styled(
            format!(
                "x {} · θ {}° ",
                num(state[0], 3),
                num(state[2].to_degrees(), 3)
            ),
            palette.muted(),
        ),
    ];
    if drawing.terminated {
        title.push(Span::styled("terminated ", palette.error()));
    }
    let block = palette.block_fit(Line::from(title), area);
    let inner = block.inner(area);
    let [lo, hi] = drawing.track;
    // keep metres square on screen (a cell is about twice as tall as wide) when there is room
    let span = hi - lo;
    let height = (2.0 * span * f64::from(inner.height) / f64::from(inner.width.max(1))).max(1.45);
    let theme = app.theme();
    let (track, limit, cart, pole) = (
        palette.paint(theme.track),
        palette.paint(theme.limit),
        palette.paint(theme.cart),
        palette.paint(theme.pole),
    );
    let y_lo = -0.15;
    let rows = f64::from(inner.height.max(1)) * 4.0;
    let canvas = Canvas::default()
        .block(block)
        .background_color(palette.paint(theme.background))
        .marker(marker(app))
        .x_bounds([lo, hi])
        .y_bounds([y_lo, y_lo + height])
        .paint(move |ctx| {
            ctx.draw(&CanvasLine::new(lo, 0.0, hi, 0.0, track));
            for x in drawing.limits {
                ctx.draw(&CanvasLine::new(x, 0.0, x, 0.6, limit));
            }
            let [cx, cy, w, h] = drawing.cart;
            // a filled cart: one line per sub-row of the canvas
            let dy = height / rows;
            let mut y = cy;
            while y <= cy + h {
                ctx.draw(&CanvasLine::new(cx, y, cx + w, y, cart));
                y += dy;
            }
            ctx.layer();
            let [[px, py], [tx, ty]] = drawing.pole;
            ctx.draw(&CanvasLine::new(px, py, tx, ty, pole));
            let [left, right] = drawing.limits;
            ctx.print(
                left,
                0.75,
                Span::styled(format!("{left}"), Style::new().fg(limit)),
            );
            ctx.print(
                right - 0.3,
                0.75,
                Span::styled(format!("{right}"), Style::new().fg(limit)),
            );
        });
    frame.render_widget(canvas, area);
}
