//! `--figure dp`: Score-life against dynamic programming where the optimum is known (the
//! finite systems). Per state, V* beside the order-n node minimum and the approximate
//! controller's smallest Q; at the current state, the node minimum as the order grows, with
//! V* as the line it reaches once the order covers pi*'s path (or does not, when the node's
//! tail of action 0 costs more than pi*'s).

use super::{Error, FigureName, cost_label};
use crate::engine::control::Diagnostics;
use crate::engine::coords::Coords;
use crate::engine::params::{ControllerKind, Params};
use crate::engine::systems::finite::index;
use crate::present::figure::{Axis, Kind, Panel, Role, Series, Sheet, padded_bounds};
use crate::present::systems;

/// `--figure dp` on a system without a table: the finite systems there are.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error(
    "--figure dp: {system} has no table to solve; dynamic programming needs a finite system \
     ({finite})"
)]
pub struct NoTable {
    pub system: &'static str,
    pub finite: String,
}

/// Why a dp figure cannot be drawn: its system has no table.
pub fn refusal(params: &Params) -> Option<NoTable> {
    (!params.system.is_finite()).then(|| NoTable {
        system: params.system.id(),
        finite: crate::engine::systems::SystemId::finite_ids(),
    })
}

fn smallest(values: &[f64]) -> f64 {
    values.iter().copied().fold(f64::INFINITY, f64::min)
}

/// A panel whose y-range is the one `series[..decisive]` need (V* and the node minima, the
/// quantities the figure is about); points of the others beyond it sit on its edge, and
/// their series' names say how many.
fn panel(
    title: String,
    x_label: &str,
    [lo, hi]: [f64; 2],
    mut series: Vec<Series>,
    decisive: usize,
) -> Panel {
    let y = padded_bounds(
        series[..decisive.min(series.len())]
            .iter()
            .flat_map(|s| s.points.iter().map(|p| p[1])),
    );
    for s in series.iter_mut().skip(decisive) {
        let (below, above) = s.points.iter_mut().fold((0, 0), |(b, a), p| {
            if p[1] < y[0] {
                p[1] = y[0];
                (b + 1, a)
            } else if p[1] > y[1] {
                p[1] = y[1];
                (b, a + 1)
            } else {
                (b, a)
            }
        });
        let edges: Vec<String> = [(below, "below"), (above, "above")]
            .iter()
            .filter(|(n, _)| *n > 0)
            .map(|(n, side)| format!("{n} {side}"))
            .collect();
        if !edges.is_empty() {
            s.name = format!("{} ({}, at the edge)", s.name, edges.join(", "));
        }
    }
    Panel {
        title,
        x: Axis {
            label: x_label.into(),
            bounds: [lo, hi],
        },
        y: Axis {
            label: "cost to go".into(),
            bounds: y,
        },
        series,
        heatmap: None,
    }
}

/// The sheet (None's reason is [`refusal`]'s: a continuous system).
pub fn sheet(params: &Params) -> Result<Sheet, Error> {
    let (Some(table), Some(dp)) = (params.system.table(), params.dp()) else {
        return Ok(Sheet {
            title: refusal(params).map(|r| r.to_string()).unwrap_or_default(),
            columns: 1,
            panels: Vec::new(),
        });
    };
    let model = params.model();
    let open: Vec<usize> = (0..table.states())
        .filter(|&s| !table.terminal[s])
        .collect();
    let at = |s: usize| Coords::of([s as f64]);

    // per state: V*, the node minimum at the order, the approximate controller's min Q
    let value: Vec<[f64; 2]> = open.iter().map(|&s| [s as f64, dp.value[s]]).collect();
    let nodes: Vec<[f64; 2]> = open
        .iter()
        .map(|&s| [s as f64, smallest(&model.node_values(&at(s), params.order))])
        .collect();
    let approx = Params {
        controller: ControllerKind::Approx,
        ..params.clone()
    };
    let mut controller = approx.controller();
    let mut q_min = Vec::with_capacity(open.len());
    for &s in &open {
        if let Diagnostics::Approx { q } = controller.decide(&at(s))?.diagnostics {
            q_min.push([s as f64, smallest(&q)]);
        }
    }
    let below = nodes
        .iter()
        .zip(&value)
        .filter(|(n, v)| n[1] < v[1] - 1e-9 * v[1].abs().max(1.0))
        .count();
    let gap = nodes
        .iter()
        .zip(&value)
        .map(|(n, v)| n[1] - v[1])
        .fold(0.0f64, f64::max);
    let per_state = panel(
        format!(
            "every state: V* against the order-{} node minimum (largest gap {gap:.3}; below V*: {below})",
            params.order
        ),
        "state s",
        [0.0, (table.states() - 1) as f64],
        // states are discrete: V* as points, not a line across unrelated indices
        vec![
            Series::new(
                format!("node min, order {}", params.order),
                Role::ExactMin,
                Kind::Scatter,
                nodes,
            ),
            Series::new("V* (value iteration)", Role::Optimum, Kind::Scatter, value),
            Series::new("approx min_a Q", Role::Poly, Kind::Scatter, q_min),
        ],
        2,
    );

    // here: the node minimum against the order
    let x = params.initial_state();
    let s = index(&x.to_array(), table.states());
    // up to pi*'s path length where the nodes allow it (the order that can reach V*)
    let steps = dp.path_length(table, s);
    let top = steps
        .map_or(params.order, |k| params.order.max(k as u32))
        .clamp(2, params.max_order().max(2));
    let orders: Vec<[f64; 2]> = (1..=top)
        .map(|n| [f64::from(n), smallest(&model.node_values(&x, n))])
        .collect();
    let reached = orders
        .iter()
        .find(|p| (p[1] - dp.value[s]).abs() <= 1e-9 * dp.value[s].abs().max(1.0))
        .map_or_else(
            || format!("not reached by order {top}"),
            |p| format!("reached at order {}", p[0]),
        );
    let path = steps.map_or_else(|| "never ends".to_string(), |k| format!("{k} steps"));
    let last = f64::from(top);
    let here = panel(
        format!(
            "at s = {s}: node minimum by order, V* = {:.4} {reached} (π*'s path: {path})",
            dp.value[s]
        ),
        "order n",
        [1.0, last],
        vec![
            Series::new("node min", Role::ExactMin, Kind::Line, orders.clone()),
            Series::new("", Role::ExactMin, Kind::Scatter, orders),
            Series::new(
                "V*",
                Role::Optimum,
                Kind::Line,
                vec![[1.0, dp.value[s]], [last, dp.value[s]]],
            ),
        ],
        3,
    );
    Ok(Sheet {
        title: format!(
            "{} · {} · {} · γ {} · H {} · {} sweeps",
            FigureName::Dp.heading("Score-life against dynamic programming's optimum"),
            systems::name(params.system),
            cost_label(params),
            params.gamma,
            params.horizon,
            dp.sweeps
        ),
        columns: 1,
        panels: vec![per_state, here],
    })
}
