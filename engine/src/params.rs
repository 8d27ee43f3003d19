//! Every parameter of a session, the paper's presets, and their validation.

use crate::control::{Approx, Controller, Exact, Optimizer};
use crate::cost::{Cost, PAPER_Q};
use crate::episode::Episode;
use crate::poly::{FitError, MAX_DEGREE};
use crate::rng::{Stream, stream};
use crate::score::ScoreLife;
use crate::systems::cartpole::{CartPole, Forces, State};
use serde::{Deserialize, Serialize};
use std::fmt;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Preset {
    ApproxPaper,
    ExactPaper,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum CostKind {
    Quadratic,
    Alive,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ControllerKind {
    Approx,
    Exact,
}

pub const PRESETS: [Preset; 2] = [Preset::ApproxPaper, Preset::ExactPaper];
pub const GAMMA_RANGE: &str = "a number in (0, 1)";
pub const MAX_ORDER: u32 = 24;
/// An expansion has at most 2^24 + 1 nodes, whatever M: M^order <= 2^24.
pub const MAX_NODES_LOG2: u32 = 24;
/// The presets' expansions have at most 2^10 + 1 nodes.
pub const PRESET_NODES_LOG2: u32 = 10;
/// The presets' replanning interval, when the order allows it.
pub const PRESET_REPLAN: usize = 10;
pub const MAX_HORIZON: usize = 100_000;

/// One session's parameters; serialised by flag name into `--json`'s `params`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Params {
    pub preset: Preset,
    /// The action set: the cart forces in newtons, in digit order.
    pub actions: Forces,
    pub cost: CostKind,
    pub q: [f64; 4],
    pub gamma: f64,
    pub horizon: usize,
    pub order: u32,
    pub degree: usize,
    pub samples: usize,
    pub controller: ControllerKind,
    pub optimizer: Optimizer,
    pub replan: usize,
    /// The initial state given on the command line; it wins over `seed`.
    pub state: Option<State>,
    pub seed: u64,
}

/// A parameter outside what it allows. Each variant names the parameter (as [`Params`]
/// names its field) and carries the bad value; [`ParamError::allowed`] says what is allowed.
/// Displayed as `NAME VALUE: expected ALLOWED`; front ends phrase it their own way (the
/// command line puts its flag in front).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ParamError {
    Gamma(f64),
    /// An order outside 1..=max, the largest with actions^order <= 2^MAX_NODES_LOG2 nodes.
    Order {
        order: u32,
        max: u32,
        actions: u8,
    },
    Horizon(usize),
    Degree(usize),
    /// Samples no more than the degree.
    Samples {
        samples: usize,
        degree: usize,
    },
    /// A replan outside 1..=order.
    Replan {
        replan: usize,
        order: u32,
    },
    /// A weight of `q` that is negative or not finite.
    Q(f64),
    /// A coordinate of the initial state that is not finite.
    State(f64),
}

impl ParamError {
    /// The parameter's name (its field in [`Params`]).
    pub fn parameter(&self) -> &'static str {
        match self {
            ParamError::Gamma(_) => "gamma",
            ParamError::Order { .. } => "order",
            ParamError::Horizon(_) => "horizon",
            ParamError::Degree(_) => "degree",
            ParamError::Samples { .. } => "samples",
            ParamError::Replan { .. } => "replan",
            ParamError::Q(_) => "q",
            ParamError::State(_) => "state",
        }
    }

    /// The bad value, as written.
    pub fn value(&self) -> String {
        match self {
            ParamError::Gamma(v) | ParamError::Q(v) | ParamError::State(v) => v.to_string(),
            ParamError::Order { order, .. } => order.to_string(),
            ParamError::Horizon(v) | ParamError::Degree(v) => v.to_string(),
            ParamError::Samples { samples, .. } => samples.to_string(),
            ParamError::Replan { replan, .. } => replan.to_string(),
        }
    }

    /// What the parameter allows.
    pub fn allowed(&self) -> String {
        match self {
            ParamError::Gamma(_) => GAMMA_RANGE.into(),
            ParamError::Order {
                max, actions: 2, ..
            } => format!("an integer in 1..={max}"),
            ParamError::Order { max, actions, .. } => format!(
                "an integer in 1..={max} ({actions}^order <= 2^{MAX_NODES_LOG2} nodes for {actions} actions)"
            ),
            ParamError::Horizon(_) => format!("an integer in 1..={MAX_HORIZON}"),
            ParamError::Degree(_) => format!("an integer in 0..={MAX_DEGREE}"),
            ParamError::Samples { degree, .. } => {
                format!("more samples than the degree ({degree}), so the fit is determined")
            }
            ParamError::Replan { order, .. } => {
                format!("an integer in 1..={order} (at most the order)")
            }
            ParamError::Q(_) => "four finite non-negative weights a,b,c,d".into(),
            ParamError::State(_) => "four finite numbers x,xd,th,thd".into(),
        }
    }
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} {}: expected {}",
            self.parameter(),
            self.value(),
            self.allowed()
        )
    }
}

impl Preset {
    pub fn name(self) -> &'static str {
        match self {
            Preset::ApproxPaper => "approx-paper",
            Preset::ExactPaper => "exact-paper",
        }
    }

    /// The paper's settings for its two experiments.
    pub fn params(self) -> Params {
        let approx = Params {
            preset: self,
            actions: Forces::GYMNASIUM,
            cost: CostKind::Alive,
            q: PAPER_Q,
            gamma: 0.8,
            horizon: 200,
            order: PRESET_NODES_LOG2,
            degree: 2,
            samples: 200,
            controller: ControllerKind::Approx,
            optimizer: Optimizer::Global,
            replan: PRESET_REPLAN,
            state: None,
            seed: 0,
        };
        match self {
            Preset::ApproxPaper => approx,
            Preset::ExactPaper => Params {
                cost: CostKind::Quadratic,
                gamma: 0.5,
                horizon: 100,
                controller: ControllerKind::Exact,
                optimizer: Optimizer::Paper,
                ..approx
            },
        }
    }
}

impl Default for Params {
    fn default() -> Self {
        Preset::ApproxPaper.params()
    }
}

/// The largest order n with M^n <= 2^log2_nodes (at least 1).
pub fn largest_order(actions: u8, log2_nodes: u32) -> u32 {
    let limit = 1u64 << log2_nodes;
    let mut order = 1;
    while u64::from(actions).pow(order + 1) <= limit {
        order += 1;
    }
    order
}

impl Params {
    /// These parameters with another action set, the order and replanning interval set as
    /// a preset would for it: the largest n with M^n <= 2^10 (10, 6, 5 for M = 2, 3, 4),
    /// replanning every min(10, n) steps.
    pub fn with_actions(&self, actions: Forces) -> Params {
        let order = largest_order(actions.len(), PRESET_NODES_LOG2);
        Params {
            actions,
            order,
            replan: PRESET_REPLAN.min(order as usize),
            ..self.clone()
        }
    }

    /// Whether a parameter its preset sets differs from the preset's. A preset sets every
    /// parameter but the action set (whose order and replanning it follows, as
    /// [`Params::with_actions`] does), the seed and the initial state: those stay when the
    /// preset changes, so they do not modify it.
    pub fn modifies_preset(&self) -> bool {
        let preset = Params {
            state: self.state,
            seed: self.seed,
            ..self.preset.params().with_actions(self.actions)
        };
        *self != preset
    }

    /// M: the number of actions.
    pub fn base(&self) -> u8 {
        self.actions.len()
    }

    /// The largest order the action set allows (M^order <= 2^24).
    pub fn max_order(&self) -> u32 {
        largest_order(self.base(), MAX_NODES_LOG2)
    }

    pub fn system(&self) -> CartPole {
        CartPole::new(self.actions)
    }

    pub fn cost_fn(&self) -> Cost {
        match self.cost {
            CostKind::Quadratic => Cost::Quadratic { q: self.q },
            CostKind::Alive => Cost::Alive,
        }
    }

    pub fn model(&self) -> ScoreLife {
        ScoreLife::of(self.system(), self.cost_fn(), self.gamma, self.horizon)
    }

    pub fn initial_state(&self) -> State {
        self.state.unwrap_or_else(|| CartPole::reset(self.seed))
    }

    /// A fresh controller of the chosen kind, drawing from the seed's controller stream.
    pub fn controller(&self) -> Box<dyn Controller> {
        let rng = stream(self.seed, Stream::Controller);
        match self.controller {
            ControllerKind::Approx => Box::new(Approx {
                model: self.model(),
                degree: self.degree,
                samples: self.samples,
                rng,
            }),
            ControllerKind::Exact => Box::new(Exact::new(
                self.model(),
                self.order,
                self.replan,
                self.optimizer,
                rng,
            )),
        }
    }

    /// A new episode from the initial state.
    pub fn new_episode(&self) -> Episode {
        Episode::new(self.model(), self.initial_state())
    }

    /// An episode run for `steps` steps (fewer if it ends) under a fresh controller.
    pub fn run_episode(&self, steps: usize) -> Result<Episode, FitError> {
        self.run_episode_observed(steps, |_| {})
    }

    /// [`Self::run_episode`], calling `on_step` with the steps taken after each one (for a
    /// progress bar).
    pub fn run_episode_observed(
        &self,
        steps: usize,
        mut on_step: impl FnMut(usize),
    ) -> Result<Episode, FitError> {
        let mut episode = self.new_episode();
        let mut controller = self.controller();
        while episode.steps() < steps && episode.step(controller.as_mut())?.is_some() {
            on_step(episode.steps());
        }
        Ok(episode)
    }

    /// Every constraint on the parameters, the first violated one reported.
    pub fn validate(&self) -> Result<(), ParamError> {
        if !(self.gamma > 0.0 && self.gamma < 1.0) {
            return Err(ParamError::Gamma(self.gamma));
        }
        let max_order = self.max_order();
        if !(1..=max_order).contains(&self.order) {
            return Err(ParamError::Order {
                order: self.order,
                max: max_order,
                actions: self.base(),
            });
        }
        if !(1..=MAX_HORIZON).contains(&self.horizon) {
            return Err(ParamError::Horizon(self.horizon));
        }
        if self.degree > MAX_DEGREE {
            return Err(ParamError::Degree(self.degree));
        }
        if self.samples <= self.degree {
            return Err(ParamError::Samples {
                samples: self.samples,
                degree: self.degree,
            });
        }
        if !(1..=self.order as usize).contains(&self.replan) {
            return Err(ParamError::Replan {
                replan: self.replan,
                order: self.order,
            });
        }
        if let Some(&bad) = self.q.iter().find(|q| !(q.is_finite() && **q >= 0.0)) {
            return Err(ParamError::Q(bad));
        }
        if let Some(state) = self.state
            && let Some(&bad) = state.iter().find(|v| !v.is_finite())
        {
            return Err(ParamError::State(bad));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_preset_is_modified_by_what_it_sets_only() {
        for preset in PRESETS {
            let params = preset.params();
            assert!(!params.modifies_preset());
            // the seed, the initial state and the action set (with its order) are not a preset's
            let kept = Params {
                seed: 7,
                state: Some([0.0, 0.1, 0.0, 0.0]),
                ..params.with_actions(Forces::new(&[-10.0, 0.0, 10.0]).unwrap())
            };
            assert!(!kept.modifies_preset());
            for changed in [
                Params {
                    gamma: 0.75,
                    ..params.clone()
                },
                Params {
                    order: 9,
                    replan: 9,
                    ..params.clone()
                },
                Params {
                    q: [1.0; 4],
                    ..params.clone()
                },
                Params {
                    optimizer: match params.optimizer {
                        Optimizer::Global => Optimizer::Paper,
                        Optimizer::Paper => Optimizer::Global,
                    },
                    ..params.clone()
                },
                Params {
                    order: 5,
                    ..kept.clone()
                },
            ] {
                assert!(changed.modifies_preset(), "{changed:?}");
            }
        }
    }
}
