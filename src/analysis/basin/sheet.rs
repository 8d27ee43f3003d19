//! What a basin map draws: one heatmap of episode lengths per controller, side by side,
//! with gymnasium's reset box and the state being explored.

use super::grid::{Grid, Var};
use super::run::{Basin, Map, Shared, pair};
use crate::engine::coords::Coords;
use crate::engine::params::{ControllerKind, Params};
use crate::present::figure::{Axis, Heatmap, Kind, Panel, Role, Series, Sheet};

impl Basin {
    /// The figure: one heatmap per controller, side by side.
    pub fn sheet(&self) -> Sheet {
        let g = &self.grid;
        let base = g.base;
        let mut fixed: Vec<String> = Var::all(g.x.var.system)
            .filter(|v| *v != g.x.var && *v != g.y.var)
            .map(|v| format!("{} = {}", v.name(), base[v.index()]))
            .collect();
        // the parts of a finite state the board's cells do not vary (Taxi's passenger and
        // destination)
        if g.x.var.system.is_finite() {
            fixed.extend(crate::present::systems::others(
                g.x.var.system,
                base[0] as usize,
            ));
        }
        // what every cell shares, if anything
        let fixed = if fixed.is_empty() {
            String::new()
        } else {
            format!("{} · ", fixed.join(", "))
        };
        let named = &self.maps[0].params;
        let controllers: Vec<String> = self
            .maps
            .iter()
            .enumerate()
            .map(|(i, m)| settings(&m.params, (i > 0).then_some(named)))
            .collect();
        Sheet {
            title: format!(
                "{} · {} × {} cells · {}seed {} · {}",
                crate::analysis::FigureName::Basin.heading(&format!(
                    "episode length from each initial state (at most {})",
                    self.steps
                )),
                g.x.cells,
                g.y.cells,
                fixed,
                named.seed,
                controllers.join(" · "),
            ),
            columns: self.maps.len(),
            panels: self
                .maps
                .iter()
                .map(|m| map_panel(g, m, self.steps, None))
                .collect(),
        }
    }
}

/// A controller's settings in the title: `approx: γ 0.8, H 200, degree 2, 200 samples`.
/// The controller beside the `named` one reads as its preset (`exact: exact-paper`), with
/// what it shares with the named one where that is not the preset's (`exact: exact-paper,
/// γ 0.9`).
fn settings(params: &Params, named: Option<&Params>) -> String {
    let kind = params.controller;
    if let Some(named) = named
        && let Ok([_, plain]) = pair(named, &Shared::NONE)
    {
        let mut shared = Vec::new();
        if (plain.cost, plain.q) != (params.cost, params.q) {
            shared.push(format!("cost {}", super::super::cost_label(params)));
        }
        if plain.gamma.to_bits() != params.gamma.to_bits() {
            shared.push(format!("γ {}", params.gamma));
        }
        if plain.horizon != params.horizon {
            shared.push(format!("H {}", params.horizon));
        }
        let plain = Params {
            cost: params.cost,
            q: params.q,
            gamma: params.gamma,
            horizon: params.horizon,
            ..plain
        };
        if plain == *params {
            let shared: String = shared.iter().map(|s| format!(", {s}")).collect();
            return format!("{}: {}{shared}", kind.name(), params.preset.name());
        }
    }
    let own = match kind {
        ControllerKind::Approx => format!(
            "γ {}, H {}, degree {}, {} samples",
            params.gamma, params.horizon, params.degree, params.samples
        ),
        ControllerKind::Exact => format!(
            "γ {}, H {}, order {}, replan {}, optimizer {}",
            params.gamma,
            params.horizon,
            params.order,
            params.replan,
            match params.optimizer {
                crate::engine::control::Optimizer::Global => "global",
                crate::engine::control::Optimizer::Paper => "paper",
            }
        ),
        ControllerKind::Bound => format!(
            "γ {}, H {}, replan {}, budget {}",
            params.gamma, params.horizon, params.replan, params.budget
        ),
        ControllerKind::Dp => format!("γ {}", params.gamma),
    };
    format!("{}: {own}", kind.name())
}

fn controller_title(kind: ControllerKind) -> &'static str {
    match kind {
        ControllerKind::Approx => "approximate controller",
        ControllerKind::Exact => "exact controller",
        ControllerKind::Bound => "bound controller",
        ControllerKind::Dp => "dynamic programming",
    }
}

/// One controller's heatmap panel. `lengths` rows may be missing or short (the explorer
/// fills them in as they finish); `marker` is a state to mark (the explorer's current one).
pub fn map_panel(grid: &Grid, map: &Map, steps: usize, marker: Option<Coords>) -> Panel {
    let (xs, ys) = (grid.x.values(), grid.y.values());
    let values: Vec<Vec<Option<f64>>> = (0..ys.len())
        .map(|r| {
            (0..xs.len())
                .map(|c| {
                    map.lengths
                        .get(r)
                        .and_then(|row| row.get(c))
                        .map(|&l| l as f64)
                })
                .collect()
        })
        .collect();
    let computed = values.iter().flatten().flatten().count();
    let successes = map.successes();
    let goal = crate::present::systems::success_words(grid.x.var.system, steps);
    let title = if computed == grid.cells() {
        format!(
            "{}: {successes}/{} cells {goal} ({:.1}%)",
            controller_title(map.params.controller),
            grid.cells(),
            100.0 * successes as f64 / grid.cells() as f64
        )
    } else {
        format!(
            "{}: {computed}/{} cells done, {successes} {goal}",
            controller_title(map.params.controller),
            grid.cells()
        )
    };
    let heatmap = Heatmap {
        x: xs,
        y: ys,
        values,
        range: [1.0, steps as f64],
        label: "episode length (steps)".into(),
    };
    let [xb, yb] = [heatmap.x_edges(), heatmap.y_edges()];
    // a board has no reset box: its cells are the states
    let board = grid.x.var.system.is_finite();
    let mut series = if board {
        Vec::new()
    } else {
        reset_box(grid, xb, yb)
    };
    let at = |state: &Coords| {
        if board {
            grid.cell_of(state)
                .map(|(row, col)| [col as f64, row as f64])
        } else {
            Some([state[grid.x.var.index()], state[grid.y.var.index()]])
        }
    };
    if let Some(point) = marker.as_ref().and_then(at) {
        series.push(Series::new(
            "current state",
            Role::Cursor,
            Kind::Marker,
            vec![point],
        ));
    }
    let [(_, x_label), (_, y_label)] = grid.axis_names();
    Panel {
        title,
        x: Axis {
            label: x_label,
            bounds: xb,
        },
        y: Axis {
            label: y_label,
            bounds: yb,
        },
        series,
        heatmap: Some(heatmap),
    }
}

/// gymnasium's reset box over the map's two coordinates (the cart-pole's ±0.05, the car's
/// positions at rest, ...) as a closed line, clipped to the map; nothing where it misses
/// the map.
fn reset_box(grid: &Grid, xb: [f64; 2], yb: [f64; 2]) -> Vec<Series> {
    let reset = grid.x.var.system.descriptor().reset_box;
    let (Some(rx), Some(ry)) = (reset.get(grid.x.var.index()), reset.get(grid.y.var.index()))
    else {
        return Vec::new();
    };
    let clip = |v: f64, [lo, hi]: [f64; 2]| v.clamp(lo, hi);
    let [x0, x1] = [rx.lo, rx.hi].map(|v| clip(v, xb));
    let [y0, y1] = [ry.lo, ry.hi].map(|v| clip(v, yb));
    // a range of one value (the car's speed at rest) is a line; outside the map, nothing
    let outside = |lo: f64, hi: f64, r: &crate::engine::system::Range, [a, b]: [f64; 2]| {
        lo > hi || r.hi < a || r.lo > b || (lo == hi && r.lo != r.hi)
    };
    if outside(x0, x1, rx, xb) || outside(y0, y1, ry, yb) || (x0 == x1 && y0 == y1) {
        return Vec::new();
    }
    let name = if rx.lo == -rx.hi && rx == ry {
        format!("gymnasium's reset box (±{})", rx.hi)
    } else {
        format!(
            "gymnasium's reset box ({} {}, {} {})",
            grid.x.var.coordinate().symbol,
            rx.text,
            grid.y.var.coordinate().symbol,
            ry.text
        )
    };
    vec![Series::new(
        name,
        Role::Reference,
        Kind::Line,
        vec![[x0, y0], [x1, y0], [x1, y1], [x0, y1], [x0, y0]],
    )]
}
