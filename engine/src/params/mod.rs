//! Every parameter of a session and the paper's presets: the types and their validation
//! here, what a parameter may be and how a refusal reads in `error`, what the parameters
//! make (a model, a curve, a controller, an episode) in `factory`.

mod error;
mod factory;

pub use error::{ParamError, actions_allowed, cost_allowed, q_allowed, state_allowed};

use crate::actions::ActionSet;
use crate::bound::MAX_BUDGET;
use crate::control::Optimizer;
use crate::coords::Coords;
use crate::poly::MAX_DEGREE;
use crate::systems::{Success, SystemId};
use serde::{Deserialize, Serialize};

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
    /// -r, the environment's own reward negated.
    Reward,
}

impl CostKind {
    pub fn name(self) -> &'static str {
        match self {
            CostKind::Quadratic => "quadratic",
            CostKind::Alive => "alive",
            CostKind::Reward => "reward",
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ControllerKind {
    Approx,
    Exact,
    /// The certified minimum of S over the horizon (branch and bound), replanned every
    /// `replan` steps.
    Bound,
    /// pi*, dynamic programming's optimal policy (finite systems only).
    Dp,
}

impl ControllerKind {
    /// Its name on the command line and in `--json` (`approx`, `exact`, `dp`).
    pub fn name(self) -> &'static str {
        match self {
            ControllerKind::Approx => "approx",
            ControllerKind::Exact => "exact",
            ControllerKind::Bound => "bound",
            ControllerKind::Dp => "dp",
        }
    }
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

/// One session's parameters: those every system shares, and the system's own (its action
/// set, the cost weights and the initial state, of its dimension). Serialised by flag name
/// into `--json`'s `params`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Params {
    /// The system controlled; every other parameter is read against it.
    pub system: SystemId,
    pub preset: Preset,
    /// The action set: the system's action values (the cart forces in newtons), in digit
    /// order.
    pub actions: ActionSet,
    pub cost: CostKind,
    /// The quadratic cost's weights, one per coordinate of the state.
    pub q: Coords,
    pub gamma: f64,
    pub horizon: usize,
    pub order: u32,
    pub degree: usize,
    pub samples: usize,
    pub controller: ControllerKind,
    pub optimizer: Optimizer,
    pub replan: usize,
    /// The certified search's absolute tolerance on min S (finite, > 0).
    pub tolerance: f64,
    /// The most prefixes the certified search expands (1..=2^32).
    pub budget: u64,
    /// The initial state given on the command line; it wins over `seed`.
    pub state: Option<Coords>,
    pub seed: u64,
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
        let system = SystemId::CartPole;
        let approx = Params {
            system,
            preset: self,
            actions: system.default_actions(),
            cost: CostKind::Alive,
            q: system.default_q(),
            gamma: 0.8,
            horizon: 200,
            order: PRESET_NODES_LOG2,
            degree: 2,
            samples: 200,
            controller: ControllerKind::Approx,
            optimizer: Optimizer::Global,
            replan: PRESET_REPLAN,
            tolerance: crate::bound::DEFAULT_TOLERANCE,
            budget: crate::bound::DEFAULT_BUDGET,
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

impl Preset {
    /// The preset's numbers on a system: its gamma, horizon, order rule, degree, samples,
    /// controller, optimizer and replanning; the system's own action set and weights; the
    /// cost `reward` on every system but the cart-pole (where the preset's cost stays).
    pub fn params_on(self, system: SystemId) -> Params {
        self.params().on(system)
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
    pub fn with_actions(&self, actions: ActionSet) -> Params {
        let order = largest_order(actions.len(), PRESET_NODES_LOG2);
        Params {
            actions,
            order,
            replan: PRESET_REPLAN.min(order as usize),
            ..self.clone()
        }
    }

    /// These parameters on another system: its action set (with the order and replanning a
    /// preset gives it), its default weights, no initial state, and the cost `reward` where
    /// the cost was the cart-pole's `alive`. The same parameters on the same system.
    pub fn on(&self, system: SystemId) -> Params {
        if system == self.system {
            return self.clone();
        }
        let moved = Params {
            system,
            q: system.default_q(),
            state: None,
            cost: if system != SystemId::CartPole {
                CostKind::Reward
            } else if self.cost == CostKind::Reward {
                CostKind::Alive
            } else {
                self.cost
            },
            ..self.clone()
        };
        moved.with_actions(system.default_actions())
    }

    /// Whether a parameter its preset sets differs from the preset's. A preset sets every
    /// parameter but the action set (whose order and replanning it follows, as
    /// [`Params::with_actions`] does), the seed and the initial state: those stay when the
    /// preset changes, so they do not modify it.
    pub fn modifies_preset(&self) -> bool {
        let preset = Params {
            state: self.state,
            seed: self.seed,
            ..self
                .preset
                .params_on(self.system)
                .with_actions(self.actions)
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
        // the replan <= order rule is the exact controller's alone: the others plan over
        // the horizon
        if self.controller == ControllerKind::Bound {
            if !(1..=self.horizon).contains(&self.replan) {
                return Err(ParamError::ReplanHorizon {
                    replan: self.replan,
                    horizon: self.horizon,
                });
            }
        } else if !(1..=self.order as usize).contains(&self.replan) {
            return Err(ParamError::Replan {
                replan: self.replan,
                order: self.order,
            });
        }
        if !(self.tolerance.is_finite() && self.tolerance > 0.0) {
            return Err(ParamError::Tolerance(self.tolerance));
        }
        if !(1..=MAX_BUDGET).contains(&self.budget) {
            return Err(ParamError::Budget(self.budget));
        }
        let system = self.system;
        let rules = system.action_rules();
        if ActionSet::new(self.actions.as_slice(), &rules).is_err()
            || (system.fixed_actions().is_some() && self.actions != system.default_actions())
        {
            return Err(ParamError::Actions(self.actions.to_string(), system));
        }
        if self.controller == ControllerKind::Dp && !system.is_finite() {
            return Err(ParamError::Dp(system));
        }
        if system.is_finite() && self.cost == CostKind::Quadratic {
            return Err(ParamError::Cost(self.cost, system));
        }
        let dim = system.spec().dim();
        let list = |values: &[f64]| {
            let parts: Vec<String> = values.iter().map(ToString::to_string).collect();
            parts.join(",")
        };
        // a finite system's one weight weighs nothing: only its own (as `--json` writes it)
        if self.q.len() != dim || (system.is_finite() && self.q != system.default_q()) {
            return Err(ParamError::List {
                parameter: "q",
                value: list(&self.q),
                system,
            });
        }
        if let Some(&bad) = self.q.iter().find(|q| !(q.is_finite() && **q >= 0.0)) {
            return Err(ParamError::Q(bad, system));
        }
        if let Some(state) = self.state {
            if state.len() != dim {
                return Err(ParamError::List {
                    parameter: "state",
                    value: list(&state),
                    system,
                });
            }
            if let Some(&bad) = state.iter().find(|v| !v.is_finite()) {
                return Err(ParamError::State(bad, system));
            }
            if let Some(bad) = system.out_of_bounds(&state) {
                return Err(ParamError::State(bad, system));
            }
            if let Some(table) = system.table() {
                let s = state[0];
                if !(s >= 0.0 && s.fract() == 0.0 && s < table.states() as f64) {
                    return Err(ParamError::List {
                        parameter: "state",
                        value: list(&state),
                        system,
                    });
                }
            }
            // a goal reached already leaves nothing to do; a fallen pole (whose quadratic
            // cost goes on) is an episode of no step
            if matches!(
                system.descriptor().success,
                Success::Terminates | Success::RewardOne
            ) && system.is_terminal(&state)
            {
                return Err(ParamError::Terminal(list(&state), system));
            }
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
                state: Some([0.0, 0.1, 0.0, 0.0].into()),
                ..params
                    .with_actions(crate::systems::cartpole::forces(&[-10.0, 0.0, 10.0]).unwrap())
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
                    q: [1.0; 4].into(),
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
