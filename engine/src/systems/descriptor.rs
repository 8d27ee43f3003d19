//! Everything the engine knows of one system beyond its dynamics, in one value: each system's
//! file defines its [`Descriptor`], and `SystemId` reads every answer from it, so nothing
//! elsewhere decides by the system's name (and no match on systems has a default arm that a
//! new system would fall into silently).

use crate::actions::{ActionRules, ActionSet};
use crate::coords::Coords;
use crate::cost::Cost;
use crate::model::Model;
use crate::system::{Range, Spec};
use crate::systems::finite::Table;
use std::sync::{Arc, LazyLock};

/// One system's facts.
pub struct Descriptor {
    /// Its id, coordinates and time step.
    pub spec: &'static Spec,
    /// What its action values may be.
    pub action_rules: ActionRules,
    /// gymnasium's own action set.
    pub default_actions: fn() -> ActionSet,
    /// Where the actions cannot be chosen (`--actions` is refused), what they are.
    pub fixed_actions: Option<&'static str>,
    /// The quadratic cost's default weights, one per coordinate (a finite system has one
    /// weight, never used, so that its parameters have a `q` like every other's).
    pub default_q: Coords,
    /// The range of each coordinate a state given by hand must keep to, where the
    /// environment bounds it (None: any finite number).
    pub state_bounds: &'static [Option<Range>],
    /// The box gymnasium's reset draws a continuous state from, one range per coordinate
    /// (empty for a finite system, whose reset is a distribution over its table).
    pub reset_box: &'static [Range],
    /// What its task counts as done (docs/design.md §13).
    pub success: Success,
    /// What one rollout step costs, in cart-pole steps (measured; estimates scale by it).
    pub step_cost: f64,
    /// What a curve's node costs (measured; estimates use it).
    pub node_cost: NodeCost,
    /// A continuous state with its default basin axes, or a finite system's table and board.
    pub layout: Layout,
    /// S(l, x) of the system with these actions and this cost.
    pub model: fn(ActionSet, Cost, f64, usize) -> Arc<dyn Model>,
}

/// The task's own rule for an episode that did what it asks.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Success {
    /// Balanced: the episode lasts to its cap (the cart-pole; gymnasium counts an episode
    /// whose last step falls as the cap's return too).
    LastsToCap,
    /// Held upright: within `angle` (rad) of upright, the angle normalised, in each of the
    /// last `states` states (false for an episode of fewer steps; the pendulum).
    HeldUpright { angle: f64, states: usize },
    /// The goal reached: the episode terminates on or before its cap (the flag, the line,
    /// the cliff's goal, the taxi's delivery).
    Terminates,
    /// The goal reached: the episode ends with reward 1 (FrozenLake's goal; its holes end
    /// it too, with 0).
    RewardOne,
}

/// How a curve's nodes are computed, for the estimates: each node's own rollout, or a
/// finite table's walk of shared digits and stored tails.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum NodeCost {
    /// A rollout per node past the shared prefixes, each step at the step cost.
    Rollout,
    /// A deterministic table's walk of the digits as a tree, its tails added from stored
    /// terms: a fixed cost a node, whatever the horizon.
    TableWalk,
    /// A rollout per node whose steps cost this many cart-pole steps each (a distribution's
    /// tail carried on the few states still rewarded).
    TailStep(f64),
}

/// What a state is: coordinates, or one index of a table on a board.
pub enum Layout {
    /// Coordinates; the default basin map varies these two over their ranges.
    Continuous { basin_axes: [BasinAxis; 2] },
    /// One index of a table, the agent on a board (the basin map is every cell).
    Board(Board),
}

/// One default axis of a basin map: a coordinate and its range.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BasinAxis {
    pub index: usize,
    pub lo: f64,
    pub hi: f64,
}

/// A finite system's table and the board its agent moves on.
pub struct Board {
    pub table: &'static LazyLock<Table>,
    pub rows: usize,
    pub cols: usize,
    /// The state with the agent at (row, col) and the rest of the given state (Taxi's
    /// passenger and destination).
    pub at_cell: fn(base: usize, row: usize, col: usize) -> usize,
    /// The agent's (row, col) in a state.
    pub cell_of: fn(state: usize) -> (usize, usize),
}
