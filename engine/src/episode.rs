//! One episode under a controller: gymnasium's rules (terminate, or truncate at the
//! system's step limit, 500 for the cart-pole).

use crate::control::{Controller, Decision};
use crate::coords::Coords;
use crate::model::Model;
use crate::poly::FitError;
use crate::systems::pendulum::angle_normalize;
use crate::systems::{Success, SystemId};
use serde::Serialize;
use std::sync::Arc;

/// One step taken: the state before it, the action, its stage cost, and whether it ended
/// the episode: terminated (the state reached is terminal) or truncated (the step limit
/// reached first, gymnasium's TimeLimit), never both.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Transition {
    pub step: usize,
    pub state: Coords,
    /// The digit: an index into the system's actions.
    pub action: u8,
    pub cost: f64,
    pub terminated: bool,
    pub truncated: bool,
}

/// An episode of whichever system the model is of.
#[derive(Debug, Clone)]
pub struct Episode {
    pub model: Arc<dyn Model>,
    pub initial: Coords,
    pub state: Coords,
    pub trajectory: Vec<Transition>,
    pub decisions: Vec<Decision>,
    pub terminated: bool,
}

impl Episode {
    /// An episode from `initial`; one from a state it would end in (a basin map's cell on
    /// the goal) has ended already, with no step.
    pub fn new(model: Arc<dyn Model>, initial: Coords) -> Self {
        let terminated = model.terminated(&initial);
        Self {
            model,
            initial,
            state: initial,
            trajectory: Vec::new(),
            decisions: Vec::new(),
            terminated,
        }
    }

    pub fn steps(&self) -> usize {
        self.trajectory.len()
    }

    /// gymnasium's TimeLimit: the episode stops after the system's step limit (500 for
    /// the cart-pole) without terminating.
    pub fn truncated(&self) -> bool {
        !self.terminated && self.steps() >= self.model.max_episode_steps()
    }

    pub fn done(&self) -> bool {
        self.terminated || self.truncated()
    }

    /// The rewards the environment gave, summed in step order (the cart-pole's: +1 for
    /// every step taken, the terminating one included).
    pub fn reward(&self) -> f64 {
        self.rewards().fold(0.0, |sum, r| sum + r)
    }

    /// The rewards summed after each step, from 0 before the first (the cumulative reward).
    pub fn cumulative_rewards(&self) -> Vec<f64> {
        std::iter::once(0.0)
            .chain(self.rewards().scan(0.0, |sum, r| {
                *sum += r;
                Some(*sum)
            }))
            .collect()
    }

    /// The reward the environment gave for each step, in step order.
    fn rewards(&self) -> impl Iterator<Item = f64> + '_ {
        let next = self.states().skip(1);
        self.trajectory
            .iter()
            .zip(next)
            .map(|(t, next)| self.model.reward(&t.state, t.action, next))
    }

    /// Whether the episode did what its task asks (its system's [`Success`] rule), its
    /// time limit the cap: the results tables count so.
    pub fn succeeded(&self) -> bool {
        self.succeeded_within(self.model.max_episode_steps())
    }

    /// Whether the episode did what its task asks with `cap` steps at most (a basin map's
    /// `--steps`): the cart-pole balanced for all `cap` steps; the pendulum within the
    /// rule's angle of upright (normalised) in each of its last states, an episode shorter
    /// than that failing; every other system at its goal (terminated, which a run capped
    /// at `cap` can only be on or before it).
    pub fn succeeded_within(&self, cap: usize) -> bool {
        let success = SystemId::parse(self.model.spec().id)
            .map_or(Success::Terminates, |s| s.descriptor().success);
        match success {
            // an episode whose last step, the cap's, ends it still reached the cap
            Success::LastsToCap => self.steps() >= cap,
            Success::HeldUpright { angle, states } => {
                let all: Vec<&Coords> = self.states().collect();
                self.steps() >= states
                    && all[all.len() - states..]
                        .iter()
                        .all(|s| angle_normalize(s[0]).abs() <= angle)
            }
            Success::Terminates => self.terminated,
        }
    }

    /// Every state visited so far, the initial one first and the current one last.
    pub fn states(&self) -> impl Iterator<Item = &Coords> {
        self.trajectory
            .iter()
            .map(|t| &t.state)
            .chain(std::iter::once(&self.state))
    }

    /// Takes the action the controller decides; nothing once the episode is done.
    pub fn step(&mut self, controller: &mut dyn Controller) -> Result<Option<&Decision>, FitError> {
        if self.done() {
            return Ok(None);
        }
        let decision = controller.decide(&self.state)?;
        self.apply(decision);
        Ok(self.decisions.last())
    }

    /// Applies a decision made elsewhere (the explorer decides off its UI thread).
    pub fn apply(&mut self, decision: Decision) {
        let (cost, next) = self.model.step(&self.state, decision.action);
        self.terminated = self.model.terminated(&next);
        let step = self.steps();
        self.trajectory.push(Transition {
            step,
            state: self.state,
            action: decision.action,
            cost,
            terminated: self.terminated,
            truncated: !self.terminated && step + 1 >= self.model.max_episode_steps(),
        });
        self.decisions.push(decision);
        self.state = next;
    }

    /// Steps until done or `limit` steps have been taken in all.
    pub fn run(&mut self, controller: &mut dyn Controller, limit: usize) -> Result<(), FitError> {
        while self.steps() < limit && self.step(controller)?.is_some() {}
        Ok(())
    }
}
