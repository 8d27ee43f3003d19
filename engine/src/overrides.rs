//! What a command line, a `--params` document or a value typed in the explorer says of the
//! parameters: one plain value, every field optional, applied to the same base by
//! [`Overrides::params`]. Its field names are `--json`'s `params` keys, so a document written
//! by `--json` reads back into the parameters that wrote it, on every system.
//!
//! Strict where it is read from a document: an unknown key, a string where a number belongs
//! and `null` anywhere but `state` (where `--json` writes it for "none given") are errors.

use crate::actions::ActionSet;
use crate::control::Optimizer;
use crate::coords::Coords;
use crate::params::{ControllerKind, CostKind, PRESET_REPLAN, ParamError, Params, Preset};
use crate::systems::SystemId;
use serde::{Deserialize, Deserializer};

/// Parameters given, each where it was given.
#[derive(Debug, Clone, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Overrides {
    #[serde(default, deserialize_with = "given")]
    pub system: Option<SystemId>,
    #[serde(default, deserialize_with = "given")]
    pub preset: Option<Preset>,
    #[serde(default, deserialize_with = "given")]
    pub actions: Option<Vec<f64>>,
    #[serde(default, deserialize_with = "given")]
    pub cost: Option<CostKind>,
    #[serde(default, deserialize_with = "given")]
    pub q: Option<Vec<f64>>,
    #[serde(default, deserialize_with = "given")]
    pub gamma: Option<f64>,
    #[serde(default, deserialize_with = "given")]
    pub horizon: Option<usize>,
    #[serde(default, deserialize_with = "given")]
    pub order: Option<u32>,
    #[serde(default, deserialize_with = "given")]
    pub degree: Option<usize>,
    #[serde(default, deserialize_with = "given")]
    pub samples: Option<usize>,
    #[serde(default, deserialize_with = "given")]
    pub controller: Option<ControllerKind>,
    #[serde(default, deserialize_with = "given")]
    pub optimizer: Option<Optimizer>,
    #[serde(default, deserialize_with = "given")]
    pub replan: Option<usize>,
    #[serde(default, deserialize_with = "given")]
    pub tolerance: Option<f64>,
    #[serde(default, deserialize_with = "given")]
    pub budget: Option<u64>,
    /// `null` is "no state given", as `--json` writes it.
    #[serde(default)]
    pub state: Option<Vec<f64>>,
    #[serde(default, deserialize_with = "given")]
    pub seed: Option<u64>,
    /// Controller steps before the output (not a parameter of S: the run's).
    #[serde(default, deserialize_with = "given")]
    pub steps: Option<usize>,
}

/// A value that is there: `null` is refused (as the value's own type refuses it).
fn given<'de, D: Deserializer<'de>, T: Deserialize<'de>>(d: D) -> Result<Option<T>, D::Error> {
    T::deserialize(d).map(Some)
}

/// By its gymnasium id.
impl<'de> Deserialize<'de> for SystemId {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let id = String::deserialize(d)?;
        SystemId::parse(&id).ok_or_else(|| {
            let ids: Vec<&str> = SystemId::ALL.iter().map(|s| s.id()).collect();
            serde::de::Error::custom(format!("expected one of {}", ids.join(", ")))
        })
    }
}

impl Overrides {
    /// Every parameter of `params` (and no steps): the overrides that give them back.
    pub fn of(params: &Params) -> Self {
        Self {
            system: Some(params.system),
            preset: Some(params.preset),
            actions: Some(params.actions.as_slice().to_vec()),
            cost: Some(params.cost),
            q: Some(params.q.to_vec()),
            gamma: Some(params.gamma),
            horizon: Some(params.horizon),
            order: Some(params.order),
            degree: Some(params.degree),
            samples: Some(params.samples),
            controller: Some(params.controller),
            optimizer: Some(params.optimizer),
            replan: Some(params.replan),
            tolerance: Some(params.tolerance),
            budget: Some(params.budget),
            state: params.state.map(|s| s.to_vec()),
            seed: Some(params.seed),
            steps: None,
        }
    }

    /// These, with `other`'s where these have none.
    pub fn or(self, other: Self) -> Self {
        Self {
            system: self.system.or(other.system),
            preset: self.preset.or(other.preset),
            actions: self.actions.or(other.actions),
            cost: self.cost.or(other.cost),
            q: self.q.or(other.q),
            gamma: self.gamma.or(other.gamma),
            horizon: self.horizon.or(other.horizon),
            order: self.order.or(other.order),
            degree: self.degree.or(other.degree),
            samples: self.samples.or(other.samples),
            controller: self.controller.or(other.controller),
            optimizer: self.optimizer.or(other.optimizer),
            replan: self.replan.or(other.replan),
            tolerance: self.tolerance.or(other.tolerance),
            budget: self.budget.or(other.budget),
            state: self.state.or(other.state),
            seed: self.seed.or(other.seed),
            steps: self.steps.or(other.steps),
        }
    }

    /// The names of the parameters given, as `--json` writes them.
    pub fn given(&self) -> Vec<&'static str> {
        let fields = [
            ("system", self.system.is_some()),
            ("preset", self.preset.is_some()),
            ("actions", self.actions.is_some()),
            ("cost", self.cost.is_some()),
            ("q", self.q.is_some()),
            ("gamma", self.gamma.is_some()),
            ("horizon", self.horizon.is_some()),
            ("order", self.order.is_some()),
            ("degree", self.degree.is_some()),
            ("samples", self.samples.is_some()),
            ("controller", self.controller.is_some()),
            ("optimizer", self.optimizer.is_some()),
            ("replan", self.replan.is_some()),
            ("tolerance", self.tolerance.is_some()),
            ("budget", self.budget.is_some()),
            ("state", self.state.is_some()),
            ("seed", self.seed.is_some()),
            ("steps", self.steps.is_some()),
        ];
        fields
            .into_iter()
            .filter_map(|(name, given)| given.then_some(name))
            .collect()
    }

    /// The parameters: the preset given (else `base`) on the system given, another action
    /// set bringing its own order and replanning interval, then every value given on top,
    /// validated. An unset replan follows a smaller order down (the bound controller's, the
    /// horizon).
    pub fn params(&self, base: Params) -> Result<Params, ParamError> {
        let system = self.system.unwrap_or(base.system);
        let list = |parameter: &'static str, values: &[f64]| ParamError::List {
            parameter,
            value: list_text(values),
            system,
        };
        let base = match self.preset {
            Some(preset) => preset.params(),
            None => base,
        }
        .on(system);
        let base = match &self.actions {
            Some(values) => {
                let actions = ActionSet::new(values, &system.action_rules())
                    .map_err(|_| list("actions", values))?;
                // a fixed system's own actions (as `--json` lists them) change nothing
                if actions == base.actions {
                    base
                } else {
                    base.with_actions(actions)
                }
            }
            None => base,
        };
        let coords = |parameter, values: &Vec<f64>| {
            Coords::new(values).ok_or_else(|| list(parameter, values))
        };
        let order = self.order.unwrap_or(base.order);
        let controller = self.controller.unwrap_or(base.controller);
        let horizon = self.horizon.unwrap_or(base.horizon);
        let params = Params {
            system,
            preset: base.preset,
            actions: base.actions,
            cost: self.cost.unwrap_or(base.cost),
            q: self
                .q
                .as_ref()
                .map(|q| coords("q", q))
                .transpose()?
                .unwrap_or(base.q),
            gamma: self.gamma.unwrap_or(base.gamma),
            horizon,
            order,
            degree: self.degree.unwrap_or(base.degree),
            samples: self.samples.unwrap_or(base.samples),
            controller,
            optimizer: self.optimizer.unwrap_or(base.optimizer),
            // the bound controller plans the horizon: min(10, horizon)
            replan: self
                .replan
                .unwrap_or(if controller == ControllerKind::Bound {
                    PRESET_REPLAN.min(horizon)
                } else {
                    base.replan.min(order as usize)
                }),
            tolerance: self.tolerance.unwrap_or(base.tolerance),
            budget: self.budget.unwrap_or(base.budget),
            state: self
                .state
                .as_ref()
                .map(|s| coords("state", s))
                .transpose()?
                .or(base.state),
            seed: self.seed.unwrap_or(base.seed),
        };
        params.validate()?;
        Ok(params)
    }
}

/// A list as its flag takes it: `-10,10`.
pub fn list_text(values: &[f64]) -> String {
    let parts: Vec<String> = values.iter().map(ToString::to_string).collect();
    parts.join(",")
}

impl Overrides {
    /// Only the parameters `keep` names (by their `--json` keys).
    pub fn only(self, keep: impl Fn(&str) -> bool) -> Self {
        fn kept<T>(keep: &impl Fn(&str) -> bool, name: &str, value: Option<T>) -> Option<T> {
            value.filter(|_| keep(name))
        }
        Self {
            system: kept(&keep, "system", self.system),
            preset: kept(&keep, "preset", self.preset),
            actions: kept(&keep, "actions", self.actions),
            cost: kept(&keep, "cost", self.cost),
            q: kept(&keep, "q", self.q),
            gamma: kept(&keep, "gamma", self.gamma),
            horizon: kept(&keep, "horizon", self.horizon),
            order: kept(&keep, "order", self.order),
            degree: kept(&keep, "degree", self.degree),
            samples: kept(&keep, "samples", self.samples),
            controller: kept(&keep, "controller", self.controller),
            optimizer: kept(&keep, "optimizer", self.optimizer),
            replan: kept(&keep, "replan", self.replan),
            tolerance: kept(&keep, "tolerance", self.tolerance),
            budget: kept(&keep, "budget", self.budget),
            state: kept(&keep, "state", self.state),
            seed: kept(&keep, "seed", self.seed),
            steps: kept(&keep, "steps", self.steps),
        }
    }
}
