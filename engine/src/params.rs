//! Every parameter of a session, the paper's presets, and their validation.

use crate::actions::ActionSet;
use crate::bound::{MAX_BUDGET, ScoreMin, Search};
use crate::control::{Controller, Optimizer};
use crate::coords::Coords;
use crate::cost::Cost;
use crate::curve::{Curve, CurveSpec};
use crate::dp::{Dp, DpController, Report};
use crate::episode::Episode;
use crate::model::Model;
use crate::poly::{FitError, MAX_DEGREE};
use crate::rng::{Stream, stream};
use crate::systems::finite::index;
use crate::systems::{Success, SystemId};
use serde::{Deserialize, Serialize};
use std::fmt;
use std::sync::Arc;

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
    /// A replan outside 1..=order (the exact controller's), or 1..=horizon (the others').
    Replan {
        replan: usize,
        order: u32,
    },
    /// A replan of the bound controller outside 1..=horizon.
    ReplanHorizon {
        replan: usize,
        horizon: usize,
    },
    /// A tolerance that is not a finite positive number.
    Tolerance(f64),
    /// A budget outside 1..=2^32.
    Budget(u64),
    /// A weight of `q` that is negative or not finite.
    Q(f64, SystemId),
    /// A coordinate of the initial state that is not finite, or outside the range the
    /// environment keeps it in.
    State(f64, SystemId),
    /// `q`, `state` or `actions` (the parameter named) given as a list the system does not
    /// allow (another number of coordinates, a value that is no number or out of range);
    /// the value is the list as given.
    List {
        parameter: &'static str,
        value: String,
        system: SystemId,
    },
    /// An action set the system does not allow (as `--actions` writes it).
    Actions(String, SystemId),
    /// A cost the system does not have (a quadratic cost on a finite system's index).
    Cost(CostKind, SystemId),
    /// The dp controller on a system without a table.
    Dp(SystemId),
    /// An initial state at the task's goal already (a finite system's goal, a car at the
    /// flag): an episode from it would take no step. The value is the state as written.
    Terminal(String, SystemId),
}

/// The numbers of a comma-separated list, if each is a finite number.
fn numbers(text: &str) -> Option<Vec<f64>> {
    text.split(',')
        .map(|part| part.trim().parse::<f64>().ok().filter(|v| v.is_finite()))
        .collect()
}

impl SystemId {
    /// `parameter` given as `text`, a list this system does not allow.
    fn list_error(self, parameter: &'static str, text: &str) -> ParamError {
        ParamError::List {
            parameter,
            value: text.into(),
            system: self,
        }
    }

    /// `--q` as typed: one finite non-negative weight per coordinate.
    pub fn parse_q(self, text: &str) -> Result<Coords, ParamError> {
        let error = || self.list_error("q", text);
        if self.is_finite() {
            return Err(error());
        }
        let q = numbers(text).ok_or_else(error)?;
        if q.len() != self.spec().dim() || q.iter().any(|w| *w < 0.0) {
            return Err(error());
        }
        Coords::new(&q).ok_or_else(error)
    }

    /// `--state` as typed: one finite number per coordinate.
    pub fn parse_state(self, text: &str) -> Result<Coords, ParamError> {
        let error = || self.list_error("state", text);
        if let Some(table) = self.table() {
            let s = text.trim().parse::<usize>().ok();
            return match s.filter(|&s| s < table.states()) {
                Some(s) => Ok(Coords::of([s as f64])),
                None => Err(error()),
            };
        }
        let x = numbers(text).ok_or_else(error)?;
        if x.len() != self.spec().dim() || self.out_of_bounds(&x).is_some() {
            return Err(error());
        }
        Coords::new(&x).ok_or_else(error)
    }

    /// `--actions` as typed: the system's action values.
    pub fn parse_actions(self, text: &str) -> Result<ActionSet, ParamError> {
        let error = || self.list_error("actions", text);
        if self.fixed_actions().is_some() {
            return Err(error());
        }
        let values: Vec<f64> = text
            .split(',')
            .map(|part| part.trim().parse::<f64>().ok())
            .collect::<Option<_>>()
            .ok_or_else(error)?;
        ActionSet::new(&values, &self.action_rules()).map_err(|_| error())
    }
}

impl SystemId {
    /// The first coordinate outside the range the environment keeps it in, if any.
    pub fn out_of_bounds(self, state: &[f64]) -> Option<f64> {
        state
            .iter()
            .zip(self.state_bounds())
            .find(|(v, range)| range.is_some_and(|r| !r.contains(**v)))
            .map(|(v, _)| *v)
    }
}

/// The number as a word, for what a list must hold ("four finite numbers").
fn count_word(n: usize) -> String {
    const WORDS: [&str; 5] = ["no", "one", "two", "three", "four"];
    WORDS
        .get(n)
        .map_or_else(|| n.to_string(), |w| (*w).to_string())
}

/// What `q` allows on a system: `four finite non-negative weights a,b,c,d`.
pub fn q_allowed(system: SystemId) -> String {
    if system.is_finite() {
        return format!(
            "no weights on {}: its state is one index, which a quadratic cost cannot weigh",
            system.id()
        );
    }
    let dim = system.spec().dim();
    let letters: Vec<String> = (b'a'..)
        .take(dim)
        .map(|c| char::from(c).to_string())
        .collect();
    format!(
        "{} finite non-negative weights {}",
        count_word(dim),
        letters.join(",")
    )
}

/// What `cost` allows on a system.
pub fn cost_allowed(system: SystemId) -> String {
    if system.is_finite() {
        format!(
            "reward or alive on {} (its state is one index, which a quadratic cost cannot weigh)",
            system.id()
        )
    } else {
        "quadratic, alive or reward".into()
    }
}

/// What `state` allows on a system: `four finite numbers x,xd,th,thd`.
pub fn state_allowed(system: SystemId) -> String {
    if let Some(table) = system.table() {
        return format!("one integer state index in 0..={}", table.states() - 1);
    }
    let spec = system.spec();
    let ranges: Vec<String> = spec
        .coordinates
        .iter()
        .zip(system.state_bounds())
        .filter_map(|(c, range)| range.map(|r| format!("{} in {}", c.short, r.text)))
        .collect();
    let ranges = if ranges.is_empty() {
        String::new()
    } else {
        format!(" ({})", ranges.join(", "))
    };
    format!(
        "{} finite numbers {}{ranges}",
        count_word(spec.dim()),
        spec.shorts()
    )
}

/// What `actions` allows on a system: its rules, or nothing where the actions are fixed.
pub fn actions_allowed(system: SystemId) -> String {
    match system.fixed_actions() {
        Some(fixed) => format!(
            "no action set: {}'s actions are fixed ({fixed})",
            system.id()
        ),
        None => system.action_rules().allowed(),
    }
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
            ParamError::Replan { .. } | ParamError::ReplanHorizon { .. } => "replan",
            ParamError::Tolerance(_) => "tolerance",
            ParamError::Budget(_) => "budget",
            ParamError::Q(..) => "q",
            ParamError::State(..) => "state",
            ParamError::List { parameter, .. } => parameter,
            ParamError::Actions(..) => "actions",
            ParamError::Cost(..) => "cost",
            ParamError::Dp(_) => "controller",
            ParamError::Terminal(..) => "state",
        }
    }

    /// The bad value, as written.
    pub fn value(&self) -> String {
        match self {
            ParamError::Gamma(v)
            | ParamError::Q(v, _)
            | ParamError::State(v, _)
            | ParamError::Tolerance(v) => v.to_string(),
            ParamError::Budget(v) => v.to_string(),
            ParamError::ReplanHorizon { replan, .. } => replan.to_string(),
            ParamError::List { value, .. } => value.clone(),
            ParamError::Actions(actions, _) | ParamError::Terminal(actions, _) => actions.clone(),
            ParamError::Cost(cost, _) => cost.name().into(),
            ParamError::Dp(_) => "dp".into(),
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
            ParamError::ReplanHorizon { horizon, .. } => {
                format!("an integer in 1..={horizon} (at most the horizon)")
            }
            ParamError::Tolerance(_) => "a finite number above 0".into(),
            ParamError::Budget(_) => format!("an integer in 1..={MAX_BUDGET}"),
            ParamError::Q(_, system)
            | ParamError::List {
                parameter: "q",
                system,
                ..
            } => q_allowed(*system),
            ParamError::Actions(_, system)
            | ParamError::List {
                parameter: "actions",
                system,
                ..
            } => actions_allowed(*system),
            ParamError::Cost(_, system) => cost_allowed(*system),
            ParamError::Dp(system) => format!(
                "approx, exact or bound on {} (dp needs a finite system: {})",
                system.id(),
                SystemId::finite_ids()
            ),
            ParamError::Terminal(_, system) => format!(
                "a state the episode has not ended in ({} ends in this one): {}",
                system.id(),
                state_allowed(*system)
            ),
            ParamError::State(_, system) | ParamError::List { system, .. } => {
                state_allowed(*system)
            }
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

    pub fn cost_fn(&self) -> Cost {
        match self.cost {
            CostKind::Quadratic => Cost::Quadratic { q: self.q },
            CostKind::Alive => Cost::Alive,
            CostKind::Reward => Cost::Reward,
        }
    }

    /// S(l, x) of the system with these parameters.
    pub fn model(&self) -> Arc<dyn Model> {
        self.system
            .model(self.actions, self.cost_fn(), self.gamma, self.horizon)
    }

    /// The curve of `state` under these parameters ([`Curve::compute`]).
    pub fn curve(&self, state: &Coords) -> Result<Curve, FitError> {
        let spec = CurveSpec {
            order: self.order,
            degree: self.degree,
            samples: self.samples,
            seed: self.seed,
        };
        let model = self.model();
        let mut curve = Curve::compute(model.as_ref(), spec, state)?;
        if let (Some(table), Some(dp)) = (self.system.table(), self.dp()) {
            let s = index(&state.to_array(), table.states());
            curve.optimum = Some(dp.here(table, model.as_ref(), s));
        }
        Ok(curve)
    }

    pub fn initial_state(&self) -> Coords {
        self.state.unwrap_or_else(|| self.model().reset(self.seed))
    }

    /// A fresh controller of the chosen kind, drawing from the seed's controller stream.
    pub fn controller(&self) -> Box<dyn Controller> {
        let rng = stream(self.seed, Stream::Controller);
        let model = self.model();
        match self.controller {
            ControllerKind::Approx => model.approx(self.degree, self.samples, rng),
            ControllerKind::Exact => model.exact(self.order, self.replan, self.optimizer, rng),
            ControllerKind::Bound => model.bound(self.search(), self.replan),
            ControllerKind::Dp => match self.system.table() {
                Some(table) => Box::new(DpController {
                    table,
                    dp: Dp::shared(table, self.cost_fn(), self.gamma),
                }),
                // validate refuses dp elsewhere; the exact controller stands in
                None => model.exact(self.order, self.replan, self.optimizer, rng),
            },
        }
    }

    /// Whether `other` gives the same S(l, x): the same system, action set, cost, weights,
    /// gamma and horizon (the expansion, the fit and the controller aside).
    pub fn same_function(&self, other: &Params) -> bool {
        (
            self.system,
            self.actions,
            self.cost,
            self.q,
            self.gamma,
            self.horizon,
        ) == (
            other.system,
            other.actions,
            other.cost,
            other.q,
            other.gamma,
            other.horizon,
        )
    }

    /// How the certified search runs: these parameters' tolerance and budget.
    pub fn search(&self) -> Search {
        Search::new(self.tolerance, self.budget)
    }

    /// min_l S(l, x) at `state`, certified unless the budget runs out ([`crate::bound`]).
    pub fn score_min(&self, state: &Coords) -> ScoreMin {
        self.model().min_score(state, self.search())
    }

    /// Dynamic programming's optimum on a finite system (None on a continuous one), solved
    /// once for these costs and gamma ([`Dp::shared`]).
    pub fn dp(&self) -> Option<Arc<Dp>> {
        let table = self.system.table()?;
        Some(Dp::shared(table, self.cost_fn(), self.gamma))
    }

    /// The JSON `dp` object at `state` on a finite system (None on a continuous one).
    pub fn dp_report(&self, state: &Coords) -> Option<Report> {
        let table = self.system.table()?;
        let s = index(&state.to_array(), table.states());
        Some(self.dp()?.report(table, self.model().as_ref(), s))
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
            if system.descriptor().success == Success::Terminates && system.is_terminal(&state) {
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
