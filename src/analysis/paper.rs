//! The figures of the paper: Fig. 1 (a function and its two neighbours, Theorem 1), Fig. 2
//! (the Faber–Schauder partial sums), Figs. 3 and 7 (polynomial fits), Fig. 5 (several γ),
//! Figs. 4 and 6 (both controllers' episodes).

use super::{Error, FigureName, basin, cost_label, fmt_state, node_line, panel, state_units};
use crate::engine::coords::Coords;
use crate::engine::episode::Episode;
use crate::engine::faber::Faber;
use crate::engine::params::Params;
use crate::present::figure::{
    Axis, Kind, Panel, Role, Series, Sheet, Window, padded_bounds, score_panel, trajectory_panels,
};
use crate::present::systems;

/// The state of the paper's Fig. 3.
pub const FIG3_STATE: Coords = Coords::of([-0.0039, -0.3902, 0.0058, 0.5853]);
/// The gammas of the paper's Fig. 5.
pub const FIG5_GAMMAS: [f64; 4] = [0.5, 0.6, 0.7, 0.8];
/// The state of Figs. 1, 2 and 5.
pub(super) const ORIGIN: Coords = Coords::of([0.0; 4]);

fn function_panel(params: &Params, state: &Coords, title: &str) -> Panel {
    let values = params.model().node_values(state, params.order);
    let min = Faber::global_min(&values).1;
    panel(
        format!("{title} at x = {}", fmt_state(state)),
        "S(l, x)",
        vec![
            node_line("S(l, x)", Role::Faber, &values),
            Series::new(
                "min",
                Role::ExactMin,
                Kind::Marker,
                vec![[min.l, min.value]],
            ),
        ],
    )
}

/// Fig. 1: S(., x) and, by Theorem 1, its M pieces: S(., f(x, a)) for each action a (the
/// function on [a/M, (a+1)/M], rescaled).
pub(super) fn origin(params: &Params) -> Sheet {
    let x = params.initial_state();
    let model = params.model();
    let m = params.base();
    let shorter = Params {
        horizon: params.horizon.max(2) - 1,
        ..params.clone()
    };
    let own = params.actions == params.system.default_actions();
    let neighbour_title = |a: u8| {
        let words = systems::action_title(params.system, own, a, &model.action_label(a));
        format!("f(x, {a}) ({words})")
    };
    let mut panels = vec![function_panel(params, &x, "S(l, x)")];
    panels.extend(
        (0..m).map(|a| function_panel(&shorter, &model.step(&x, a).1, &neighbour_title(a))),
    );
    let what = match m {
        2 => "S(l, x) and its two neighbours' functions (Theorem 1)".to_string(),
        _ => format!("S(l, x) and its {m} neighbours' functions (Theorem 1)"),
    };
    // Fig. 1 is at the origin; anywhere else (the explorer's state, --state) it is the
    // figure's construction at that state, and the title says which
    let heading = if x == ORIGIN {
        FigureName::Origin.heading(&what)
    } else {
        format!("Fig. 1's construction at x = {}: {what}", fmt_state(&x))
    };
    Sheet {
        title: format!(
            "{heading} · {} · γ {} · H {} · {units}",
            cost_label(params),
            params.gamma,
            params.horizon,
            units = state_units(params)
        ),
        columns: if m <= 3 { 2 } else { 3 },
        panels,
    }
}

/// Fig. 2: partial sums of the Faber–Schauder series, converging on the fractal.
pub(super) fn faber(params: &Params) -> Sheet {
    let x = params.initial_state();
    let values = params.model().node_values(&x, params.order);
    let stride = |level: u32| usize::from(params.base()).pow(params.order - level);
    let mut series: Vec<Series> = [1, 2, 4, 6]
        .into_iter()
        .filter(|&level| level < params.order)
        .map(|level| {
            let coarse: Vec<f64> = values.iter().step_by(stride(level)).copied().collect();
            node_line(&format!("order {level}"), Role::Reference, &coarse)
        })
        .collect();
    series.push(node_line(
        &format!("order {}", params.order),
        Role::Faber,
        &values,
    ));
    Sheet {
        title: format!(
            "{} · x = {} · {} · γ {} · {units}",
            FigureName::Faber
                .heading("the Faber–Schauder series' partial sums converge on S(l, x)"),
            fmt_state(&x),
            cost_label(params),
            params.gamma,
            units = state_units(params)
        ),
        columns: 1,
        panels: vec![panel(
            "partial sums of the series".into(),
            "S(l, x)",
            series,
        )],
    }
}

/// Figs. 3 and 7: the polynomial fit against the fractal.
pub(super) fn fit(name: FigureName, params: &Params, what: &str) -> Result<Sheet, Error> {
    let x = params.initial_state();
    let curve = params.curve(&x)?;
    let panel = score_panel(params, &curve, Window::default(), None, None);
    Ok(Sheet {
        title: format!(
            "{} · x = {} · {} · γ {} · H {} · {} samples · {units}",
            name.heading(&format!(
                "{what} of degree {} against the fractal S(l, x)",
                params.degree
            )),
            fmt_state(&x),
            cost_label(params),
            params.gamma,
            params.horizon,
            params.samples,
            units = state_units(params)
        ),
        columns: 1,
        panels: vec![panel],
    })
}

/// Fig. 5: the origin's function for several gammas.
pub(super) fn gammas(params: &Params) -> Sheet {
    let x = params.initial_state();
    Sheet {
        title: format!(
            "{} · x = {} · {} · H {} · {units}",
            FigureName::Gammas.heading("S(l, x) for four discount factors γ"),
            fmt_state(&x),
            cost_label(params),
            params.horizon,
            units = state_units(params)
        ),
        columns: 2,
        panels: FIG5_GAMMAS
            .iter()
            .map(|&gamma| {
                let p = Params {
                    gamma,
                    ..params.clone()
                };
                let mut panel = function_panel(&p, &x, "");
                panel.title = format!("γ = {gamma}");
                panel
            })
            .collect(),
    }
}

/// Figs. 4 and 6: both controllers from the same initial state, a column each, every
/// panel on its own step axis (the exact run may end long before the approximate one).
pub(super) fn episodes(
    params: &Params,
    steps: usize,
    progress: basin::Progress,
) -> Result<Sheet, Error> {
    let [approximate, exact] = basin::controllers(params);
    let runs = [("approximate", &approximate), ("exact", &exact)];
    let mut taken = [0; 2];
    let mut episodes: Vec<(&str, Episode)> = Vec::new();
    for (i, (name, p)) in runs.iter().enumerate() {
        let episode = p.run_episode_observed(steps, |k| {
            taken[i] = k;
            progress(taken[0] + taken[1], 2 * steps);
        })?;
        episodes.push((*name, episode));
    }
    // the rewards, then one row a trajectory quantity
    let mut rows: Vec<Vec<Panel>> = vec![Vec::new(); 1 + systems::quantities(params.system).len()];
    for (name, episode) in &episodes {
        let last = episode.steps().max(1) as f64;
        // gymnasium's reward is +1 a step, so the cumulative reward after k steps is k
        let reward: Vec<[f64; 2]> = episode
            .cumulative_rewards()
            .into_iter()
            .enumerate()
            .map(|(k, r)| [k as f64, r])
            .collect();
        rows[0].push(Panel {
            title: format!(
                "{name} controller: cumulative reward ({}) · {} steps",
                systems::reward_rule(params.system),
                episode.steps()
            ),
            x: Axis {
                label: systems::step_label(params.system),
                bounds: [0.0, last],
            },
            y: Axis {
                label: "reward".into(),
                bounds: padded_bounds(reward.iter().map(|p| p[1])),
            },
            series: vec![Series::new(
                format!("{name} ({} steps)", episode.steps()),
                Role::Faber,
                Kind::Line,
                reward,
            )],
            heatmap: None,
        });
        let panels = trajectory_panels(params.system, episode, false);
        for ((mut panel, q), row) in panels
            .into_iter()
            .zip(systems::quantities(params.system))
            .zip(&mut rows[1..])
        {
            panel.title = format!("{name} controller: {} {}", q.title, q.name);
            row.push(panel);
        }
    }
    let x0 = params.initial_state();
    let setting = |p: &Params| {
        format!(
            "{}, γ {}, H {}, order {}",
            cost_label(p),
            p.gamma,
            p.horizon,
            p.order
        )
    };
    Ok(Sheet {
        title: format!(
            "{} · x_0 = {} (seed {}) · {units} · approximate: {}, degree {} · exact: {}, replan {}",
            FigureName::Episodes.heading("both controllers from one initial state"),
            fmt_state(&x0),
            params.seed,
            setting(&approximate),
            approximate.degree,
            setting(&exact),
            exact.replan,
            units = state_units(params)
        ),
        columns: 2,
        panels: rows.into_iter().flatten().collect(),
    })
}
