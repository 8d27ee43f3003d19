//! The controlled systems, each one file implementing [`crate::system::System`], and
//! [`SystemId`], the one place that maps a system chosen at run time to its code.
//!
//! Adding a system: its file here (the `System` impl, its `Spec`, its reset), a variant of
//! `SystemId` with an arm in each method below, and its drawing in the front end.

pub mod cartpole;

use crate::actions::{ActionRules, ActionSet};
use crate::coords::Coords;
use crate::cost::{Cost, PAPER_Q};
use crate::model::Model;
use crate::score::ScoreLife;
use crate::system::{Spec, System};
use cartpole::CartPole;
use serde::{Serialize, Serializer};
use std::sync::Arc;

/// A system by its gymnasium id.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum SystemId {
    #[default]
    CartPole,
}

impl SystemId {
    pub const ALL: [SystemId; 1] = [SystemId::CartPole];

    /// Its coordinates, time step and id.
    pub fn spec(self) -> &'static Spec {
        match self {
            SystemId::CartPole => &cartpole::SPEC,
        }
    }

    /// gymnasium's id (`CartPole-v1`).
    pub fn id(self) -> &'static str {
        self.spec().id
    }

    /// The system with this id, if any.
    pub fn parse(id: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|s| s.id() == id)
    }

    /// The rules of its action values.
    pub fn action_rules(self) -> ActionRules {
        match self {
            SystemId::CartPole => cartpole::FORCE_RULES,
        }
    }

    /// gymnasium's own action set.
    pub fn default_actions(self) -> ActionSet {
        match self {
            SystemId::CartPole => cartpole::GYMNASIUM_FORCES,
        }
    }

    /// The quadratic cost's default weights, one per coordinate.
    pub fn default_q(self) -> Coords {
        match self {
            SystemId::CartPole => PAPER_Q,
        }
    }

    /// S(l, x) of this system with these actions: the one dispatch of a run, after which
    /// every rollout runs the system's own monomorphised code.
    pub fn model(
        self,
        actions: ActionSet,
        cost: Cost,
        gamma: f64,
        horizon: usize,
    ) -> Arc<dyn Model> {
        match self {
            SystemId::CartPole => typed(CartPole::new(actions), cost, gamma, horizon),
        }
    }
}

fn typed<S: System>(system: S, cost: Cost, gamma: f64, horizon: usize) -> Arc<dyn Model> {
    Arc::new(ScoreLife::of(system, cost, gamma, horizon))
}

/// The id, as `--json` writes it.
impl Serialize for SystemId {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.serialize_str(self.id())
    }
}
