//! A parameter outside what it allows, and the texts that say what it allows.

use super::{CostKind, GAMMA_RANGE, MAX_HORIZON, MAX_NODES_LOG2};
use crate::bound::MAX_BUDGET;
use crate::poly::MAX_DEGREE;
use crate::systems::{ListError, SystemId};
use std::fmt;

/// A parameter outside what it allows. Each variant names the parameter (as [`super::Params`]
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
    /// The parameter's name (its field in [`super::Params`]).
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

impl From<ListError> for ParamError {
    fn from(error: ListError) -> Self {
        ParamError::List {
            parameter: error.parameter,
            value: error.value,
            system: error.system,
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
