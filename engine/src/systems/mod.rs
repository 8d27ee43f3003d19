//! The controlled systems, each one file implementing [`crate::system::System`], and
//! [`SystemId`], the one place that maps a system chosen at run time to its code.
//!
//! Adding a system: its file here (the `System` impl, its `Spec`, its reset), a variant of
//! `SystemId` with an arm in each method below, and its drawing in the front end.

pub mod acrobot;
pub mod cartpole;
pub mod cliffwalking;
pub mod finite;
pub mod mountaincar;
pub mod pendulum;
pub mod taxi;

use crate::actions::{ActionRules, ActionSet};
use crate::coords::Coords;
use crate::cost::{Cost, PAPER_Q};
use crate::model::Model;
use crate::score::ScoreLife;
use crate::system::{Range, Spec, System};
use acrobot::Acrobot;
use cartpole::CartPole;
use mountaincar::MountainCar;
use pendulum::Pendulum;
use serde::{Serialize, Serializer};
use std::sync::Arc;

/// A system by its gymnasium id.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum SystemId {
    #[default]
    CartPole,
    Pendulum,
    MountainCar,
    Acrobot,
    /// A finite system (docs/design.md §14).
    CliffWalking,
    /// A finite system (docs/design.md §14).
    Taxi,
}

impl SystemId {
    pub const ALL: [SystemId; 6] = [
        SystemId::CartPole,
        SystemId::Pendulum,
        SystemId::MountainCar,
        SystemId::Acrobot,
        SystemId::CliffWalking,
        SystemId::Taxi,
    ];

    /// Its coordinates, time step and id.
    pub fn spec(self) -> &'static Spec {
        match self {
            SystemId::CartPole => &cartpole::SPEC,
            SystemId::Pendulum => &pendulum::SPEC,
            SystemId::MountainCar => &mountaincar::SPEC,
            SystemId::Acrobot => &acrobot::SPEC,
            SystemId::CliffWalking => &cliffwalking::SPEC,
            SystemId::Taxi => &taxi::SPEC,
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
            SystemId::Pendulum => pendulum::TORQUE_RULES,
            SystemId::MountainCar => mountaincar::ACTION_RULES,
            SystemId::Acrobot => acrobot::ACTION_RULES,
            SystemId::CliffWalking | SystemId::Taxi => finite::FIXED_RULES,
        }
    }

    /// gymnasium's own action set.
    pub fn default_actions(self) -> ActionSet {
        match self {
            SystemId::CartPole => cartpole::GYMNASIUM_FORCES,
            SystemId::Pendulum => pendulum::EXTREME_TORQUES,
            SystemId::MountainCar => mountaincar::actions(),
            SystemId::Acrobot => acrobot::actions(),
            SystemId::CliffWalking => cliffwalking::TABLE.action_set(),
            SystemId::Taxi => taxi::TABLE.action_set(),
        }
    }

    /// The quadratic cost's default weights, one per coordinate.
    pub fn default_q(self) -> Coords {
        match self {
            SystemId::CartPole => PAPER_Q,
            SystemId::Pendulum | SystemId::MountainCar | SystemId::Acrobot => {
                Coords::new(&[1.0; 4][..self.spec().dim()]).unwrap_or_default()
            }
            // no quadratic cost on an index; one weight so the parameters have a q
            SystemId::CliffWalking | SystemId::Taxi => Coords::of([0.0]),
        }
    }

    /// Where the actions cannot be chosen (`--actions` is refused), what they are.
    pub fn fixed_actions(self) -> Option<&'static str> {
        match self {
            SystemId::MountainCar => Some("0 push left, 1 no push, 2 push right"),
            SystemId::Acrobot => Some("torques -1, 0, +1 N·m"),
            SystemId::CliffWalking => Some("0 up, 1 right, 2 down, 3 left"),
            SystemId::Taxi => Some("0 south, 1 north, 2 east, 3 west, 4 pickup, 5 dropoff"),
            _ => None,
        }
    }

    /// The range of each coordinate a state given by hand must keep to, where the
    /// environment bounds it (None: any finite number).
    pub fn state_bounds(self) -> &'static [Option<Range>] {
        match self {
            SystemId::Pendulum => &pendulum::BOUNDS,
            SystemId::MountainCar => &mountaincar::BOUNDS,
            SystemId::Acrobot => &acrobot::BOUNDS,
            _ => &[],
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
            SystemId::Pendulum => typed(Pendulum::new(actions), cost, gamma, horizon),
            SystemId::MountainCar => typed(MountainCar, cost, gamma, horizon),
            SystemId::Acrobot => typed(Acrobot, cost, gamma, horizon),
            SystemId::CliffWalking => typed(cliffwalking::system(), cost, gamma, horizon),
            SystemId::Taxi => typed(taxi::system(), cost, gamma, horizon),
        }
    }
}

impl SystemId {
    /// A finite system's table (None for a continuous one).
    pub fn table(self) -> Option<&'static finite::Table> {
        match self {
            SystemId::CliffWalking => Some(&cliffwalking::TABLE),
            SystemId::Taxi => Some(&taxi::TABLE),
            _ => None,
        }
    }

    /// A finite system's board, (rows, columns): CliffWalking's grid, the taxi's 5 × 5.
    pub fn board(self) -> Option<(usize, usize)> {
        match self {
            SystemId::CliffWalking => Some((cliffwalking::ROWS, cliffwalking::COLS)),
            SystemId::Taxi => Some((taxi::ROWS, taxi::COLS)),
            _ => None,
        }
    }

    /// The state with the agent at (row, col) and the rest of `base` (Taxi's passenger and
    /// destination); `base` itself on a system without a board.
    pub fn at_cell(self, base: usize, row: usize, col: usize) -> usize {
        match self {
            SystemId::CliffWalking => row * cliffwalking::COLS + col,
            SystemId::Taxi => {
                let (_, _, passenger, destination) = taxi::decode(base);
                taxi::encode(row, col, passenger, destination)
            }
            _ => base,
        }
    }

    /// The agent's (row, col) in a finite system's state.
    pub fn cell_of(self, state: usize) -> Option<(usize, usize)> {
        match self {
            SystemId::CliffWalking => {
                Some((state / cliffwalking::COLS, state % cliffwalking::COLS))
            }
            SystemId::Taxi => {
                let (row, col, _, _) = taxi::decode(state);
                Some((row, col))
            }
            _ => None,
        }
    }

    /// Whether the state is one index of a table (whose actions are fixed).
    pub fn is_finite(self) -> bool {
        self.table().is_some()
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
