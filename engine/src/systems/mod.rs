//! The controlled systems, each one file implementing [`crate::system::System`] and giving
//! its [`Descriptor`], and [`SystemId`], the registry that maps a system chosen at run time
//! to its descriptor.
//!
//! Adding a system: its file here (the `System` impl, its `Spec`, its reset, its
//! `DESCRIPTOR`), its line in [`every_system!`](crate::every_system) below, and the front
//! end's presentation file of the same name (whose table follows the same list).

pub mod descriptor;
pub use crate::finite;
mod parse;
pub mod stochastic;

use crate::actions::{ActionRules, ActionSet};
use crate::coords::Coords;
use crate::cost::Cost;
use crate::model::Model;
use crate::score::ScoreLife;
use crate::system::{Range, Spec, System};
pub use descriptor::{BasinAxis, Board, Descriptor, Layout, NodeCost, Success};
pub use parse::ListError;
use serde::{Serialize, Serializer};
use std::sync::Arc;

/// The registry: one line per system, its `SystemId` variant and the module holding its
/// descriptor (here) and its presentation (in a front end). Every table of systems is made
/// from this list: `every_system!(m)` calls the macro `m` with the lines, so a front end
/// writes `every_system!(its_own_table)` and follows it, and a system missing from a table
/// cannot happen.
#[macro_export]
macro_rules! every_system {
    ($callback:ident) => {
        $callback! {
            CartPole => cartpole,
            Pendulum => pendulum,
            MountainCar => mountaincar,
            Acrobot => acrobot,
            /// A finite system (docs/design.md §14).
            CliffWalking => cliffwalking,
            /// A finite system (docs/design.md §14).
            Taxi => taxi,
            /// A stochastic finite system (docs/design.md §19).
            FrozenLake => frozenlake,
            /// A stochastic finite system (docs/design.md §19).
            FrozenLake8x8 => frozenlake8x8,
            /// A stochastic finite system (docs/design.md §19).
            CliffWalkingSlippery => cliffwalking_slippery,
        }
    };
}

/// The engine's table: each system's module, its `SystemId` variant and its descriptor.
macro_rules! registry {
    ($($(#[$doc:meta])* $variant:ident => $module:ident,)*) => {
        $(pub mod $module;)*

        /// A system by its gymnasium id.
        #[derive(Debug, Clone, Copy, PartialEq, Eq)]
        pub enum SystemId {
            $($(#[$doc])* $variant,)*
        }

        impl SystemId {
            /// Every system, in the registry's order.
            pub const ALL: [SystemId; [$(stringify!($variant)),*].len()] =
                [$(SystemId::$variant,)*];

            /// Everything the engine knows of the system.
            pub fn descriptor(self) -> &'static Descriptor {
                match self {
                    $(SystemId::$variant => &$module::DESCRIPTOR,)*
                }
            }
        }
    };
}

crate::every_system!(registry);

/// The cart-pole, the paper's system.
impl Default for SystemId {
    fn default() -> Self {
        SystemId::CartPole
    }
}

impl SystemId {
    /// Its coordinates, time step and id.
    pub fn spec(self) -> &'static Spec {
        self.descriptor().spec
    }

    /// gymnasium's id (`CartPole-v1`).
    pub fn id(self) -> &'static str {
        self.spec().id
    }

    /// The system with this id, if any.
    pub fn parse(id: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|s| s.id() == id)
    }

    /// The finite systems' ids for a message, from the registry: "CliffWalking-v1 or
    /// Taxi-v4".
    pub fn finite_ids() -> String {
        let ids: Vec<&str> = Self::ALL
            .into_iter()
            .filter(|s| s.is_finite())
            .map(SystemId::id)
            .collect();
        match ids.split_last() {
            Some((last, [])) => (*last).to_string(),
            Some((last, rest)) => format!("{} or {last}", rest.join(", ")),
            None => String::new(),
        }
    }

    /// The rules of its action values.
    pub fn action_rules(self) -> ActionRules {
        self.descriptor().action_rules
    }

    /// gymnasium's own action set.
    pub fn default_actions(self) -> ActionSet {
        (self.descriptor().default_actions)()
    }

    /// The quadratic cost's default weights, one per coordinate.
    pub fn default_q(self) -> Coords {
        self.descriptor().default_q
    }

    /// Where the actions cannot be chosen (`--actions` is refused), what they are.
    pub fn fixed_actions(self) -> Option<&'static str> {
        self.descriptor().fixed_actions
    }

    /// The range of each coordinate a state given by hand must keep to, where the
    /// environment bounds it (None: any finite number).
    pub fn state_bounds(self) -> &'static [Option<Range>] {
        self.descriptor().state_bounds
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
        (self.descriptor().model)(actions, cost, gamma, horizon)
    }

    /// A finite system's table and board (None for a continuous one).
    fn board_of(self) -> Option<&'static Board> {
        match &self.descriptor().layout {
            Layout::Board(board) => Some(board),
            Layout::Continuous { .. } => None,
        }
    }

    /// The default basin axes of a continuous system (None for a finite one).
    pub fn basin_axes(self) -> Option<[BasinAxis; 2]> {
        match self.descriptor().layout {
            Layout::Continuous { basin_axes } => Some(basin_axes),
            Layout::Board(_) => None,
        }
    }

    /// A finite system's table (None for a continuous one).
    pub fn table(self) -> Option<&'static finite::Table> {
        self.board_of().map(|b| &**b.table)
    }

    /// A finite system's board, (rows, columns): CliffWalking's grid, the taxi's 5 × 5.
    pub fn board(self) -> Option<(usize, usize)> {
        self.board_of().map(|b| (b.rows, b.cols))
    }

    /// The state with the agent at (row, col) and the rest of `base` (Taxi's passenger and
    /// destination); `base` itself on a system without a board.
    pub fn at_cell(self, base: usize, row: usize, col: usize) -> usize {
        self.board_of()
            .map_or(base, |b| (b.at_cell)(base, row, col))
    }

    /// The agent's (row, col) in a finite system's state.
    pub fn cell_of(self, state: usize) -> Option<(usize, usize)> {
        self.board_of().map(|b| (b.cell_of)(state))
    }

    /// Whether the state is one index of a table (whose actions are fixed).
    pub fn is_finite(self) -> bool {
        self.board_of().is_some()
    }

    /// Whether `state` is one the episode ends in (a finite system's goal, a fallen pole):
    /// an episode from it would take no step.
    pub fn is_terminal(self, state: &Coords) -> bool {
        let model = self.model(self.default_actions(), Cost::Alive, 0.5, 1);
        model.terminated(state)
    }
}

/// A typed system behind the one trait object a run dispatches through.
pub(crate) fn typed<S: System>(
    system: S,
    cost: Cost,
    gamma: f64,
    horizon: usize,
) -> Arc<dyn Model> {
    Arc::new(ScoreLife::of(system, cost, gamma, horizon))
}

/// The id, as `--json` writes it.
impl Serialize for SystemId {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.serialize_str(self.id())
    }
}
