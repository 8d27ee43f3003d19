//! One episode under a controller: gymnasium's rules (terminate, or truncate at the
//! system's step limit, 500 for the cart-pole).

use crate::control::{Controller, Decision};
use crate::poly::FitError;
use crate::score::ScoreLife;
use crate::system::System;
use crate::systems::cartpole::{CartPole, State};
use serde::Serialize;

/// One step taken: the state before it, the action, its stage cost, and whether it ended
/// the episode.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Transition<X = State> {
    pub step: usize,
    pub state: X,
    /// The digit: an index into the system's actions.
    pub action: u8,
    pub cost: f64,
    pub terminated: bool,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Episode<S: System = CartPole> {
    pub model: ScoreLife<S>,
    pub initial: S::State,
    pub state: S::State,
    pub trajectory: Vec<Transition<S::State>>,
    pub decisions: Vec<Decision>,
    pub terminated: bool,
}

impl<S: System> Episode<S> {
    pub fn new(model: ScoreLife<S>, initial: S::State) -> Self {
        Self {
            model,
            initial,
            state: initial,
            trajectory: Vec::new(),
            decisions: Vec::new(),
            terminated: false,
        }
    }

    pub fn steps(&self) -> usize {
        self.trajectory.len()
    }

    /// gymnasium's TimeLimit: the episode stops after the system's step limit (500 for
    /// the cart-pole) without terminating.
    pub fn truncated(&self) -> bool {
        !self.terminated && self.steps() >= self.model.system.max_episode_steps()
    }

    pub fn done(&self) -> bool {
        self.terminated || self.truncated()
    }

    /// gymnasium's reward: +1 for every step taken, the terminating one included.
    pub fn reward(&self) -> f64 {
        self.steps() as f64
    }

    /// Every state visited so far, the initial one first and the current one last.
    pub fn states(&self) -> impl Iterator<Item = &S::State> {
        self.trajectory
            .iter()
            .map(|t| &t.state)
            .chain(std::iter::once(&self.state))
    }

    /// Takes the action the controller decides; nothing once the episode is done.
    pub fn step(
        &mut self,
        controller: &mut dyn Controller<S>,
    ) -> Result<Option<&Decision>, FitError> {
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
        self.terminated = self.model.system.terminated(&next);
        self.trajectory.push(Transition {
            step: self.steps(),
            state: self.state,
            action: decision.action,
            cost,
            terminated: self.terminated,
        });
        self.decisions.push(decision);
        self.state = next;
    }

    /// Steps until done or `limit` steps have been taken in all.
    pub fn run(
        &mut self,
        controller: &mut dyn Controller<S>,
        limit: usize,
    ) -> Result<(), FitError> {
        while self.steps() < limit && self.step(controller)?.is_some() {}
        Ok(())
    }
}
