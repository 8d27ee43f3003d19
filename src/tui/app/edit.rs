//! Parameter editing: one parameter changed by one notch, checked, and what it invalidates.

use super::{App, Param};
use crate::engine::actions::ActionSet;
use crate::engine::bound::MAX_BUDGET;
use crate::engine::control::Optimizer;
use crate::engine::params::{
    ControllerKind, CostKind, MAX_HORIZON, PRESET_REPLAN, PRESETS, Params,
};
use crate::engine::poly::MAX_DEGREE;
use crate::engine::systems::SystemId;
use crate::present::systems;
use std::ops::RangeInclusive;

/// A change of one parameter and what it invalidates.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Effect {
    /// Only the controller is rebuilt (the curve does not depend on it).
    Controller,
    /// The model or the curve's settings: curve recomputed, controller rebuilt.
    Curve,
    /// A new initial state or a new preset: the episode starts again.
    Reset,
    /// The certified search's settings: the controller rebuilt, min S searched again.
    Search,
}

fn round(value: f64) -> f64 {
    (value * 1e9).round() / 1e9
}

/// `value` one notch of `by` up or down, kept in `bounds` on the side it moved to.
fn notch(value: usize, by: usize, up: bool, bounds: RangeInclusive<usize>) -> usize {
    if up {
        (value + by).min(*bounds.end())
    } else {
        value.saturating_sub(by).max(*bounds.start())
    }
}

impl App {
    /// Changes one parameter by one notch up (`dir` > 0) or down; an out-of-range value is
    /// refused with the reason.
    pub(super) fn adjust(&mut self, param: Param, dir: i64) {
        let (next, effect) = self.notched(param, dir > 0);
        if let Some(refusal) = self.refusal(param, &next) {
            self.complain(refusal);
            return;
        }
        self.take_params(param, next);
        self.follow(effect);
        self.figure_follows_params();
    }

    /// Sets `param` to the value typed, read and checked exactly as its flag is on the
    /// command line (the same parser, the same checks beside the other parameters); a
    /// refusal is said. True if taken.
    pub(super) fn type_param(&mut self, param: Param, text: &str) -> bool {
        // what stays beside the new value: all the rest, but what follows it on the
        // command line (a preset's own values; an action set's order and replanning)
        let all = crate::command::cli::PARAMS_FLAGS
            .into_iter()
            .filter(|k| *k != "steps");
        let keep: Vec<&str> = match param {
            Param::Preset => vec!["system", "actions", "state", "seed"],
            Param::Actions => all.filter(|k| !["order", "replan"].contains(k)).collect(),
            Param::Order => all.filter(|k| *k != "replan").collect(),
            _ => all.collect(),
        };
        let read = crate::command::cli::Cli::params_with(&self.params, &keep, param.name(), text);
        let mut next = match read {
            Ok(next) => next,
            Err(e) => {
                let e = e.to_string();
                // in the explorer's words: no flag syntax
                let reason = e.strip_prefix("--").unwrap_or(&e);
                self.complain(format!("{} not changed: {reason}", param.name()));
                return false;
            }
        };
        if param == Param::Order {
            // as with n and N: replan follows the order down, and back up to the one chosen
            next.replan = self.replan_choice.min(next.order as usize);
        }
        if let Some(refusal) = self.refusal(param, &next) {
            self.complain(refusal);
            return false;
        }
        self.take_params(param, next);
        self.follow(effect_of(param));
        self.figure_follows_params();
        true
    }

    /// The parameters with `param` one notch up or down, and what the change invalidates.
    fn notched(&self, param: Param, up: bool) -> (Params, Effect) {
        let mut next = self.params.clone();
        let effect = match param {
            Param::Preset => {
                next = next_preset(&next, up);
                Effect::Reset
            }
            Param::Cost => {
                // the cart-pole's own cost is alive, every other system's reward
                next.cost = match next.cost {
                    CostKind::Alive | CostKind::Reward => CostKind::Quadratic,
                    CostKind::Quadratic if next.system == SystemId::CartPole => CostKind::Alive,
                    CostKind::Quadratic => CostKind::Reward,
                };
                Effect::Curve
            }
            Param::Gamma => {
                next.gamma = round(next.gamma + if up { 0.05 } else { -0.05 });
                Effect::Curve
            }
            Param::Horizon => {
                next.horizon = notch(next.horizon, 10, up, 1..=MAX_HORIZON);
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
                next.degree = notch(next.degree, 1, up, 0..=MAX_DEGREE);
                Effect::Curve
            }
            Param::Samples => {
                next.samples = notch(next.samples, 50, up, next.degree + 1..=usize::MAX);
                Effect::Curve
            }
            Param::Controller => {
                // dp where there is a table to solve: approx, exact, bound, dp
                let finite = next.system.is_finite();
                next.controller = match next.controller {
                    ControllerKind::Approx => ControllerKind::Exact,
                    ControllerKind::Exact => ControllerKind::Bound,
                    ControllerKind::Bound if finite => ControllerKind::Dp,
                    ControllerKind::Bound | ControllerKind::Dp => ControllerKind::Approx,
                };
                // the bound controller's replan may run to the horizon, the exact one's
                // to the order
                if next.controller != ControllerKind::Bound {
                    next.replan = next.replan.min(next.order as usize);
                }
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
                // the bound controller plans the horizon, the exact one the order
                let most = if next.controller == ControllerKind::Bound {
                    next.horizon
                } else {
                    next.order as usize
                };
                next.replan = notch(next.replan, 1, up, 1..=most);
                Effect::Controller
            }
            Param::Tolerance => {
                let tolerance = if up {
                    next.tolerance * 10.0
                } else {
                    next.tolerance / 10.0
                };
                // a decade a notch, kept to a short number (1e-9, not 1.0000000000000001e-9)
                next.tolerance = format!("{tolerance:.0e}").parse().unwrap_or(next.tolerance);
                Effect::Search
            }
            Param::Budget => {
                next.budget = if up {
                    next.budget.saturating_mul(2).min(MAX_BUDGET)
                } else {
                    (next.budget / 2).max(1)
                };
                Effect::Search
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
                // the presets' order and replanning for M; the episode's digits were of the
                // old M, so it starts again
                next = next.with_actions(next_actions(&next, up));
                Effect::Reset
            }
        };
        (next, effect)
    }

    /// Why `next` cannot be taken, if it cannot: a value out of range, or no change at all.
    fn refusal(&self, param: Param, next: &Params) -> Option<String> {
        if let Err(e) = next.validate() {
            // in the explorer's words: the parameter as its row names it, not as a flag
            return Some(format!(
                "{} not changed: {} {}: expected {}",
                param.name(),
                e.parameter(),
                e.value(),
                e.allowed()
            ));
        }
        if *next == self.params {
            return Some(format!(
                "{} stays {}: at its limit",
                param.name(),
                param.value(&self.params)
            ));
        }
        None
    }

    /// `next` becomes the parameters (the replan chosen and the basin map following them),
    /// and the status line says the new value.
    fn take_params(&mut self, param: Param, next: Params) {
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
    }

    /// What a change invalidates, built or computed again.
    fn follow(&mut self, effect: Effect) {
        match effect {
            Effect::Controller => self.rebuild_controller(),
            Effect::Curve => {
                // the episode goes on from where it is, under the new model
                self.episode.model = self.params.model();
                self.rebuild_controller();
                self.request_curve();
            }
            Effect::Reset => self.reset(),
            Effect::Search => {
                self.rebuild_controller();
                self.request_search(self.params.clone(), self.episode.state);
            }
        }
    }
}

/// What a change of `param` invalidates, whatever its new value.
fn effect_of(param: Param) -> Effect {
    match param {
        Param::Preset | Param::Seed | Param::Actions => Effect::Reset,
        Param::Controller | Param::Optimizer | Param::Replan => Effect::Controller,
        Param::Tolerance | Param::Budget => Effect::Search,
        Param::Cost
        | Param::Gamma
        | Param::Horizon
        | Param::Order
        | Param::Degree
        | Param::Samples => Effect::Curve,
    }
}

/// The next preset in the cycle (or the one before), with the parameters' action set,
/// initial state and seed.
fn next_preset(params: &Params, up: bool) -> Params {
    let i = PRESETS
        .iter()
        .position(|p| *p == params.preset)
        .unwrap_or(0);
    let n = PRESETS.len();
    let preset = PRESETS[if up { (i + 1) % n } else { (i + n - 1) % n }];
    // the action set, like the initial state, stays
    Params {
        state: params.state,
        seed: params.seed,
        ..preset.params_on(params.system).with_actions(params.actions)
    }
}

/// The next action set of the cycle (or the one before).
fn next_actions(params: &Params, up: bool) -> ActionSet {
    // a set not in the cycle (given by --actions) steps to its first or last
    let sets = systems::action_sets(params.system);
    let n = sets.len();
    let at = sets.iter().position(|u| *u == params.actions.as_slice());
    let i = match (at, up) {
        (Some(i), true) => (i + 1) % n,
        (Some(i), false) => (i + n - 1) % n,
        (None, true) => 0,
        (None, false) => n - 1,
    };
    let system = params.system;
    ActionSet::new(sets[i], &system.action_rules()).expect("the cycle's sets are valid")
}
