//! `--figure feedback`: open loop against closed loop on a stochastic table. Per state,
//! dynamic programming's V* (the best feedback policy), the bracket of the open-loop
//! min_l S (the best fixed action sequence, certified where the budget allows), and the mean
//! discounted cost sum_k gamma^k g_k over 100 seeds (± 2 standard errors) of pi* and of the
//! bound controller with `--replan 1` (open-loop plans acting closed-loop: a stationary
//! policy, one search per state, cached); their success rates in a panel of their own.

use super::{Error, FigureName, cost_label};
use crate::engine::control::{Controller, Decision, Diagnostics};
use crate::engine::coords::Coords;
use crate::engine::episode::Episode;
use crate::engine::params::{ControllerKind, Params};
use crate::engine::poly::FitError;
use crate::engine::systems::SystemId;
use crate::present::figure::{Axis, Kind, Panel, Role, Series, Sheet, padded_bounds};
use crate::present::systems;
use rayon::prelude::*;

/// The seeds each state's episodes run from.
pub const SEEDS: u64 = 100;

/// One controller's episodes from one state: the mean discounted cost, its standard error
/// and the share that succeeded.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Outcomes {
    pub mean: f64,
    pub standard_error: f64,
    pub success: f64,
}

/// sum_k gamma^k g_k over the steps taken, in step order.
pub fn discounted(episode: &Episode, gamma: f64) -> f64 {
    let mut discount = 1.0;
    let mut sum = 0.0;
    for step in &episode.trajectory {
        sum += discount * step.cost;
        discount *= gamma;
    }
    sum
}

/// The episodes of `params` from state `s` for seeds 0..[`SEEDS`] (each to the cap), as
/// `--state s --seed k --steps cap` runs them, under the controller `controller` makes.
pub fn outcomes(
    params: &Params,
    s: usize,
    controller: &(dyn Fn() -> Box<dyn Controller> + Sync),
) -> Result<Outcomes, Error> {
    let runs: Vec<(f64, bool)> = (0..SEEDS)
        .into_par_iter()
        .map(|seed| {
            let at = Params {
                seed,
                state: Some(Coords::of([s as f64])),
                ..params.clone()
            };
            let mut episode = at.new_episode();
            episode.run(controller().as_mut(), usize::MAX)?;
            Ok((discounted(&episode, params.gamma), episode.succeeded()))
        })
        .collect::<Result<_, Error>>()?;
    let n = runs.len() as f64;
    let mean = runs.iter().map(|r| r.0).sum::<f64>() / n;
    let variance = runs.iter().map(|r| (r.0 - mean).powi(2)).sum::<f64>() / (n - 1.0);
    Ok(Outcomes {
        mean,
        standard_error: (variance / n).sqrt(),
        success: runs.iter().filter(|r| r.1).count() as f64 / n,
    })
}

/// A stationary policy given state by state.
pub struct Policy(pub Vec<u8>);

impl Controller for Policy {
    fn decide(&mut self, state: &Coords) -> Result<Decision, FitError> {
        let s = (state[0].max(0.0) as usize).min(self.0.len().saturating_sub(1));
        Ok(Decision {
            action: self.0.get(s).copied().unwrap_or(0),
            diagnostics: Diagnostics::Approx { q: Vec::new() },
            elapsed: Default::default(),
        })
    }
}

/// The bound controller with `--replan 1` as the stationary policy it is: the first digit
/// of the search's l* at each state (the same decision `--controller bound --replan 1`
/// makes there), searched once a state.
pub fn replan_one_policy(params: &Params) -> Vec<u8> {
    let table = params.system.table().map_or(0, |t| t.states());
    let model = params.model();
    (0..table)
        .into_par_iter()
        .map(|s| {
            let x = Coords::of([s as f64]);
            if model.terminated(&x) {
                return 0;
            }
            model
                .min_score(&x, params.search())
                .digits
                .first()
                .copied()
                .unwrap_or(0)
        })
        .collect()
}

fn panel(title: String, y_label: &str, states: usize, series: Vec<Series>) -> Panel {
    let y = padded_bounds(series.iter().flat_map(|s| s.points.iter().map(|p| p[1])));
    Panel {
        title,
        x: Axis {
            label: "state s".into(),
            bounds: [0.0, (states.max(2) - 1) as f64],
        },
        y: Axis {
            label: y_label.into(),
            bounds: y,
        },
        series,
        heatmap: None,
    }
}

/// Error bars as the two ends of mean ± 2 standard errors, one series.
fn bars(o: &[(usize, Outcomes)]) -> Vec<[f64; 2]> {
    o.iter()
        .flat_map(|(s, o)| {
            let d = 2.0 * o.standard_error;
            [[*s as f64, o.mean - d], [*s as f64, o.mean + d]]
        })
        .collect()
}

/// `--figure feedback` on a system without a stochastic table: those that have one.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error(
    "--figure feedback: {system} has no stochastic table; open loop against closed loop needs \
     one of {}",
    .stochastic.join(", ")
)]
pub struct NotStochastic {
    pub system: &'static str,
    pub stochastic: Vec<&'static str>,
}

/// Why the figure cannot be drawn for `params`, where it cannot: it needs a stochastic table.
pub fn refusal(params: &Params) -> Option<NotStochastic> {
    let stochastic: Vec<&'static str> = SystemId::ALL
        .into_iter()
        .filter(|s| s.table().is_some_and(|t| !t.deterministic))
        .map(SystemId::id)
        .collect();
    (!stochastic.contains(&params.system.id())).then(|| NotStochastic {
        system: params.system.id(),
        stochastic,
    })
}

pub fn sheet(params: &Params) -> Result<Sheet, Error> {
    let Some(table) = params.system.table() else {
        return Ok(Sheet {
            title: FigureName::Feedback.heading("needs a finite system"),
            columns: 1,
            panels: Vec::new(),
        });
    };
    let dp = params.dp().map(|d| d.value.clone()).unwrap_or_default();
    let open: Vec<usize> = (0..table.states())
        .filter(|&s| !table.terminal[s])
        .collect();
    let model = params.model();
    let mins: Vec<_> = open
        .par_iter()
        .map(|&s| model.min_score(&Coords::of([s as f64]), params.search()))
        .collect();
    let closed = Params {
        controller: ControllerKind::Dp,
        ..params.clone()
    };
    let open_loop = Params {
        controller: ControllerKind::Bound,
        replan: 1,
        ..params.clone()
    };
    // the bound controller with replan 1 is a stationary policy: one search a state, cached
    let policy = replan_one_policy(&open_loop);
    let mut pi_star = Vec::new();
    let mut replanned = Vec::new();
    for &s in &open {
        pi_star.push((s, outcomes(&closed, s, &|| closed.controller())?));
        let cached = || -> Box<dyn Controller> { Box::new(Policy(policy.clone())) };
        replanned.push((s, outcomes(&open_loop, s, &cached)?));
    }
    let point = |s: usize, v: f64| [s as f64, v];
    let certified = mins.iter().filter(|m| m.certified).count();
    let mut costs = vec![
        Series::new(
            "V* (closed loop)",
            Role::Optimum,
            Kind::Scatter,
            open.iter().map(|&s| point(s, dp[s])).collect(),
        ),
        Series::new(
            "min S upper (open loop)",
            Role::ScoreMin,
            Kind::Scatter,
            open.iter()
                .zip(&mins)
                .map(|(&s, m)| point(s, m.upper))
                .collect(),
        ),
        Series::new(
            "min S lower",
            Role::Limit,
            Kind::Scatter,
            open.iter()
                .zip(&mins)
                .map(|(&s, m)| point(s, m.lower))
                .collect(),
        ),
        Series::new(
            format!("π*: mean over {SEEDS} seeds"),
            Role::Poly,
            Kind::Scatter,
            pi_star.iter().map(|(s, o)| point(*s, o.mean)).collect(),
        ),
        Series::new("π* ± 2 SE", Role::Poly, Kind::Scatter, bars(&pi_star)),
        Series::new(
            "bound, replan 1: mean",
            Role::ExactMin,
            Kind::Scatter,
            replanned.iter().map(|(s, o)| point(*s, o.mean)).collect(),
        ),
        Series::new(
            "bound, replan 1 ± 2 SE",
            Role::ExactMin,
            Kind::Scatter,
            bars(&replanned),
        ),
    ];
    costs.retain(|s| !s.points.is_empty());
    let rate = |o: &[(usize, Outcomes)]| o.iter().map(|(s, o)| point(*s, o.success)).collect();
    let mean_rate = |o: &[(usize, Outcomes)]| {
        o.iter().map(|(_, o)| o.success).sum::<f64>() / o.len().max(1) as f64
    };
    let success = vec![
        Series::new("π*", Role::Poly, Kind::Scatter, rate(&pi_star)),
        Series::new(
            "bound, replan 1",
            Role::ExactMin,
            Kind::Scatter,
            rate(&replanned),
        ),
    ];
    let states = table.states();
    let panels = vec![
        panel(
            format!(
                "every state: V* (feedback) ≤ min S (one fixed sequence), certified at {certified} of {}; episodes from each state",
                open.len()
            ),
            "discounted cost",
            states,
            costs,
        ),
        panel(
            format!(
                "success rate over {SEEDS} seeds ({}): π* {:.2}, bound replan 1 {:.2} on average",
                systems::presentation(params.system).success,
                mean_rate(&pi_star),
                mean_rate(&replanned)
            ),
            "success rate",
            states,
            success,
        ),
    ];
    Ok(Sheet {
        title: format!(
            "{} · {} · {} · γ {} · H {} · budget {}",
            FigureName::Feedback.heading("open loop against closed loop"),
            systems::name(params.system),
            cost_label(params),
            params.gamma,
            params.horizon,
            params.budget
        ),
        columns: 1,
        panels,
    })
}
