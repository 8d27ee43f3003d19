//! Parameter editing: one parameter changed by one notch, checked, and what it invalidates.

use super::{ACTION_SETS, App, Param};
use crate::engine::control::Optimizer;
use crate::engine::params::{
    ControllerKind, CostKind, MAX_HORIZON, PRESET_REPLAN, PRESETS, Params,
};
use crate::engine::poly::MAX_DEGREE;
use crate::engine::systems::cartpole::Forces;

/// A change of one parameter and what it invalidates.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Effect {
    /// Only the controller is rebuilt (the curve does not depend on it).
    Controller,
    /// The model or the curve's settings: curve recomputed, controller rebuilt.
    Curve,
    /// A new initial state or a new preset: the episode starts again.
    Reset,
}

fn round(value: f64) -> f64 {
    (value * 1e9).round() / 1e9
}

impl App {
    /// Changes one parameter by one notch up (`dir` > 0) or down; an out-of-range value is
    /// refused with the reason.
    pub(super) fn adjust(&mut self, param: Param, dir: i64) {
        let mut next = self.params.clone();
        let up = dir > 0;
        let effect = match param {
            Param::Preset => {
                let i = PRESETS.iter().position(|p| *p == next.preset).unwrap_or(0);
                let n = PRESETS.len();
                let preset = PRESETS[if up { (i + 1) % n } else { (i + n - 1) % n }];
                // the action set, like the initial state, stays
                next = Params {
                    state: next.state,
                    seed: next.seed,
                    ..preset.params().with_actions(next.actions)
                };
                Effect::Reset
            }
            Param::Cost => {
                next.cost = match next.cost {
                    CostKind::Alive => CostKind::Quadratic,
                    CostKind::Quadratic => CostKind::Alive,
                };
                Effect::Curve
            }
            Param::Gamma => {
                next.gamma = round(next.gamma + if up { 0.05 } else { -0.05 });
                Effect::Curve
            }
            Param::Horizon => {
                next.horizon = if up {
                    (next.horizon + 10).min(MAX_HORIZON)
                } else {
                    next.horizon.saturating_sub(10).max(1)
                };
                Effect::Curve
            }
            Param::Order => {
                next.order = if up {
                    (next.order + 1).min(next.max_order())
                } else {
                    next.order.saturating_sub(1).max(1)
                };
                // replan may not exceed the order: it follows the order down, and back up as
                // far as the replan chosen
                next.replan = self.replan_choice.min(next.order as usize);
                Effect::Curve
            }
            Param::Degree => {
                next.degree = if up {
                    (next.degree + 1).min(MAX_DEGREE)
                } else {
                    next.degree.saturating_sub(1)
                };
                Effect::Curve
            }
            Param::Samples => {
                next.samples = if up {
                    next.samples + 50
                } else {
                    next.samples.saturating_sub(50).max(next.degree + 1)
                };
                Effect::Curve
            }
            Param::Controller => {
                next.controller = match next.controller {
                    ControllerKind::Approx => ControllerKind::Exact,
                    ControllerKind::Exact => ControllerKind::Approx,
                };
                Effect::Controller
            }
            Param::Optimizer => {
                next.optimizer = match next.optimizer {
                    Optimizer::Global => Optimizer::Paper,
                    Optimizer::Paper => Optimizer::Global,
                };
                Effect::Controller
            }
            Param::Replan => {
                next.replan = if up {
                    (next.replan + 1).min(next.order as usize)
                } else {
                    next.replan.saturating_sub(1).max(1)
                };
                Effect::Controller
            }
            Param::Seed => {
                next.seed = if up {
                    next.seed.wrapping_add(1)
                } else {
                    next.seed.wrapping_sub(1)
                };
                Effect::Reset
            }
            Param::Actions => {
                // a set not in the cycle (given by --actions) steps to its first or last
                let n = ACTION_SETS.len();
                let at = ACTION_SETS
                    .iter()
                    .position(|u| *u == next.actions.as_slice());
                let i = match (at, up) {
                    (Some(i), true) => (i + 1) % n,
                    (Some(i), false) => (i + n - 1) % n,
                    (None, true) => 0,
                    (None, false) => n - 1,
                };
                let forces = Forces::new(ACTION_SETS[i]).expect("the cycle's sets are valid");
                // the presets' order and replanning for M; the episode's digits were of the
                // old M, so it starts again
                next = next.with_actions(forces);
                Effect::Reset
            }
        };
        if let Err(e) = next.validate() {
            // in the explorer's words: the parameter as its row names it, not as a flag
            self.complain(format!(
                "{} not changed: {} {}: expected {}",
                param.name(),
                e.parameter(),
                e.value(),
                e.allowed()
            ));
            return;
        }
        if next == self.params {
            self.complain(format!(
                "{} stays {}: at its limit",
                param.name(),
                param.value(&self.params)
            ));
            return;
        }
        let replan_followed = param == Param::Order && next.replan != self.params.replan;
        self.params = next;
        match param {
            Param::Replan => self.replan_choice = self.params.replan,
            // a preset (and an action set, which brings the presets' order) replans every
            // min(10, order) steps
            Param::Preset | Param::Actions => self.replan_choice = PRESET_REPLAN,
            _ => {}
        }
        self.basin_follows_params();
        let mut said = format!("{} {}", param.name(), param.value(&self.params));
        if replan_followed {
            said.push_str(&format!(" · replan {}", self.params.replan));
        }
        self.say(said);
        match effect {
            Effect::Controller => self.rebuild_controller(),
            Effect::Curve => {
                // the episode goes on from where it is, under the new model
                self.episode.model = self.params.model();
                self.rebuild_controller();
                self.request_curve();
            }
            Effect::Reset => self.reset(),
        }
        self.figure_follows_params();
    }
}
