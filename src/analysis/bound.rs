//! `--figure bound`: the certified minimum of S, and what certainty costs. On a finite
//! system, per state, dynamic programming's V* and the horizon's optimum V_H beside the
//! certified min S and the node minimum (the paper's claim min S = V* checked state by
//! state); on any system, at the current state, the prefixes the search expanded to certify
//! as gamma grows, beside S's Hölder exponent log(1/γ)/log M, the roughness that makes
//! certainty dear.

use super::{Error, FigureName, cost_label, fmt_state, state_units};
use crate::engine::coords::Coords;
use crate::engine::dp;
use crate::engine::params::Params;
use crate::present::figure::{Axis, Kind, Panel, Role, Series, Sheet, padded_bounds};
use crate::present::format::{FIGURE, number};
use crate::present::systems;

/// The discounts the cost of certainty is measured at.
pub const GAMMAS: [f64; 13] = [
    0.3, 0.35, 0.4, 0.45, 0.5, 0.55, 0.6, 0.65, 0.7, 0.75, 0.8, 0.85, 0.9,
];

fn panel(title: String, x_label: &str, y_label: &str, x: [f64; 2], series: Vec<Series>) -> Panel {
    let y = padded_bounds(series.iter().flat_map(|s| s.points.iter().map(|p| p[1])));
    Panel {
        title,
        x: Axis {
            label: x_label.into(),
            bounds: x,
        },
        y: Axis {
            label: y_label.into(),
            bounds: y,
        },
        series,
        heatmap: None,
    }
}

/// The per-state panel of a finite system: V*, V_H, the certified min S (its lower and
/// upper ends where they differ) and the order-n node minimum, state by state.
fn every_state(params: &Params) -> Option<Panel> {
    let table = params.system.table()?;
    let optimum = params.dp()?;
    let model = params.model();
    let sweeps = dp::sweeps(table, params.cost_fn(), params.gamma, params.horizon);
    let horizon_optimum = &sweeps[params.horizon];
    let open: Vec<usize> = (0..table.states())
        .filter(|&s| !table.terminal[s])
        .collect();
    let at = |s: usize| Coords::of([s as f64]);
    let point = |s: usize, v: f64| [s as f64, v];
    let mut mins = Vec::new();
    let mut lowers = Vec::new();
    let mut nodes = Vec::new();
    let (mut certified, mut gap) = (0, 0.0f64);
    for &s in &open {
        let found = model.min_score(&at(s), params.search());
        certified += usize::from(found.certified);
        gap = gap.max((found.value - horizon_optimum[s]).abs());
        if found.lower < found.upper {
            lowers.push(point(s, found.lower));
        }
        mins.push(point(s, found.value));
        let node = model
            .node_values(&at(s), params.order)
            .into_iter()
            .fold(f64::INFINITY, f64::min);
        nodes.push(point(s, node));
    }
    let value: Vec<[f64; 2]> = open.iter().map(|&s| point(s, optimum.value[s])).collect();
    let horizon: Vec<[f64; 2]> = open.iter().map(|&s| point(s, horizon_optimum[s])).collect();
    let mut series = vec![
        Series::new(
            format!("node min, order {}", params.order),
            Role::ExactMin,
            Kind::Scatter,
            nodes,
        ),
        Series::new("V*", Role::Optimum, Kind::Scatter, value),
        Series::new(
            format!("V_H (H = {})", params.horizon),
            Role::Reference,
            Kind::Scatter,
            horizon,
        ),
        Series::new("certified min S", Role::ScoreMin, Kind::Scatter, mins),
    ];
    if !lowers.is_empty() {
        series.push(Series::new(
            "lower bound (not certified)",
            Role::Limit,
            Kind::Scatter,
            lowers,
        ));
    }
    Some(panel(
        format!(
            "every state: min S certified at {certified} of {} states; largest |min S − V_H| {}",
            open.len(),
            number(gap, 3, FIGURE)
        ),
        "state s",
        "cost to go",
        [0.0, (table.states() - 1) as f64],
        series,
    ))
}

/// The prefixes expanded to certify min S at `state` for each of [`GAMMAS`] (a search that
/// spends its budget drawn apart), and S's Hölder exponent at each.
fn cost_of_certainty(params: &Params, state: &Coords) -> [Panel; 2] {
    let m = f64::from(params.base());
    let mut certified = Vec::new();
    let mut spent = Vec::new();
    for gamma in GAMMAS {
        let at = Params {
            gamma,
            ..params.clone()
        };
        let found = at.model().min_score(state, at.search());
        let point = [gamma, (found.expanded.max(1) as f64).log10()];
        if found.certified {
            certified.push(point);
        } else {
            spent.push(point);
        }
    }
    let mut series = vec![Series::new(
        "certified",
        Role::ScoreMin,
        Kind::Line,
        certified.clone(),
    )];
    series.push(Series::new("", Role::ScoreMin, Kind::Scatter, certified));
    if !spent.is_empty() {
        series.push(Series::new(
            format!("budget {} spent", params.budget),
            Role::Limit,
            Kind::Scatter,
            spent,
        ));
    }
    let [lo, hi] = [GAMMAS[0], GAMMAS[GAMMAS.len() - 1]];
    let expansions = panel(
        format!(
            "at {}: prefixes expanded to certify",
            state_text(params, state)
        ),
        "γ",
        "log₁₀ prefixes expanded",
        [lo, hi],
        series,
    );
    let holder: Vec<[f64; 2]> = (0..=60)
        .map(|i| {
            let gamma = lo + (hi - lo) * f64::from(i) / 60.0;
            [gamma, (1.0 / gamma).ln() / m.ln()]
        })
        .collect();
    let exponent = panel(
        format!(
            "S's Hölder exponent log(1/γ)/log M, M = {}: the rougher S, the dearer certainty",
            params.base()
        ),
        "γ",
        "log(1/γ) / log M",
        [lo, hi],
        vec![Series::new(
            "log(1/γ)/log M",
            Role::Reference,
            Kind::Line,
            holder,
        )],
    );
    [expansions, exponent]
}

/// A state for a title: a finite system's index, or the coordinates.
fn state_text(params: &Params, state: &Coords) -> String {
    if params.system.is_finite() {
        format!("s = {}", state[0])
    } else {
        format!("x = {} ({})", fmt_state(state), state_units(params))
    }
}

pub fn sheet(params: &Params) -> Result<Sheet, Error> {
    let state = params.initial_state();
    let mut panels: Vec<Panel> = every_state(params).into_iter().collect();
    panels.extend(cost_of_certainty(params, &state));
    Ok(Sheet {
        title: format!(
            "{} · {} · {} · γ {} · H {} · tolerance {} · budget {}",
            FigureName::Bound.heading("the certified minimum of S and what certainty costs"),
            systems::name(params.system),
            cost_label(params),
            params.gamma,
            params.horizon,
            number(params.tolerance, 3, FIGURE),
            params.budget
        ),
        columns: 1,
        panels,
    })
}
