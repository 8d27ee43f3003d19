//! Theorem 2 (self-similarity): after N steps, S(., x_N) is the window [φ_N, φ_N + M^-N]
//! of S(., x_0) (M actions), shifted by ψ_N and scaled by γ^N.
//!
//! The theorem as stated for this program: docs/design.md §3.

use super::{
    Error, FigureName, cost_label, fmt_state, node_line, panel, state_units, window_width,
};
use crate::engine::episode::Episode;
use crate::engine::life::Life;
use crate::engine::model::Model;
use crate::engine::params::Params;
use crate::present::figure::{Kind, Panel, Role, Series, Sheet};
use serde::Serialize;

/// Theorem 2 at step N of an episode: the window [φ_N, φ_N + M^-N] of S_H(., x_0), rescaled,
/// and S_{H-N}(., x_N) computed directly; they coincide up to rounding.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SelfSimilarity {
    pub steps: usize,
    pub phi: f64,
    pub psi: f64,
    /// [l, (S_H(φ_N + l M^-N, x_0) - ψ_N) / γ^N] at the nodes of the window.
    pub rescaled: Vec<[f64; 2]>,
    /// [l, S_{H-N}(l, x_N)] at the same nodes.
    pub direct: Vec<[f64; 2]>,
    /// The largest |rescaled - direct|.
    pub max_difference: f64,
}

impl SelfSimilarity {
    /// At the state the episode's actions reached. None when N = 0 or N >= H.
    pub fn compute(model: &dyn Model, episode: &Episode, order: u32) -> Option<Self> {
        let n = episode.steps();
        if n == 0 || n >= model.horizon() {
            return None;
        }
        let actions: Vec<u8> = episode.trajectory.iter().map(|t| t.action).collect();
        let m = model.actions();
        let (phi, psi, x_n) = model.prefix(&Life::new(m, &actions, 0), &episode.initial, n);
        let count = u64::from(m).pow(order) as usize + 1;
        let within = |k: usize| {
            Life::new(
                m,
                &[
                    actions.clone(),
                    Life::node(m, k as u64, order).prefix(order as usize),
                ]
                .concat(),
                if k == count - 1 { m - 1 } else { 0 },
            )
        };
        let scale = model.gamma().powi(n as i32);
        let from_x0 = model.scores_with(count, &episode.initial, &within);
        let shorter = model.with_horizon(model.horizon() - n);
        let direct = shorter.node_values(&x_n, order);
        let l = |k: usize| k as f64 / (count - 1) as f64;
        let rescaled: Vec<[f64; 2]> = from_x0
            .iter()
            .enumerate()
            .map(|(k, s)| [l(k), (s - psi) / scale])
            .collect();
        let direct: Vec<[f64; 2]> = direct.iter().enumerate().map(|(k, &s)| [l(k), s]).collect();
        let max_difference = rescaled
            .iter()
            .zip(&direct)
            .map(|(a, b)| (a[1] - b[1]).abs())
            .fold(0.0, f64::max);
        Some(Self {
            steps: n,
            phi,
            psi,
            rescaled,
            direct,
            max_difference,
        })
    }

    pub fn panel(&self) -> Panel {
        panel(
            format!(
                "S(·, x_N) and x_0's window rescaled: max |Δ| = {:.1e}",
                self.max_difference
            ),
            "S(l, x_N)",
            vec![
                Series::new(
                    "S(l, x_N) directly",
                    Role::Faber,
                    Kind::Line,
                    self.direct.clone(),
                ),
                Series::new(
                    "window of S(·, x_0), rescaled",
                    Role::Reference,
                    Kind::Scatter,
                    self.rescaled.clone(),
                ),
            ],
        )
    }
}

/// The `selfsim` figure: S(., x_0) with the window marked, beside the two series.
pub(super) fn sheet(params: &Params, steps: usize) -> Result<Sheet, Error> {
    let episode = run(params, steps)?;
    let model = params.model();
    let sim = SelfSimilarity::compute(model.as_ref(), &episode, params.order).ok_or(
        Error::SelfsimSteps {
            steps,
            horizon: params.horizon,
        },
    )?;
    let values = model.node_values(&episode.initial, params.order);
    let m = params.base();
    let width = window_width(m, sim.steps);
    let mut whole = panel(
        format!("S(·, x_0) and the window [φ_N, φ_N + {m}^-N]"),
        "S(l, x_0)",
        vec![node_line("S(l, x_0)", Role::Faber, &values)],
    );
    let [lo, hi] = whole.y.bounds;
    for (name, edge) in [("window", sim.phi), ("", sim.phi + width)] {
        whole.series.push(Series::new(
            name,
            Role::Cursor,
            Kind::Line,
            vec![[edge, lo], [edge, hi]],
        ));
    }
    Ok(Sheet {
        title: format!(
            "{} · N = {} steps, φ_N = {:.6}, ψ_N = {:.4} · x_0 = {} · {} · γ {} · H {} · {units}",
            FigureName::Selfsim.heading("Theorem 2, x_N's function inside x_0's"),
            sim.steps,
            sim.phi,
            sim.psi,
            fmt_state(&episode.initial),
            cost_label(params),
            params.gamma,
            params.horizon,
            units = state_units(params)
        ),
        columns: 2,
        panels: vec![whole, sim.panel()],
    })
}

fn run(params: &Params, steps: usize) -> Result<Episode, Error> {
    Ok(params.run_episode(steps)?)
}
