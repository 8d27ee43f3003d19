//! One cart-pole episode under a controller: gymnasium's rules (terminate, truncate at 500).

use crate::control::{Controller, Decision};
use crate::poly::FitError;
use crate::score::ScoreLife;
use crate::system::System;
use crate::systems::cartpole::{MAX_EPISODE_STEPS, State};
use serde::Serialize;

/// One step taken: the state before it, the action, its stage cost, and whether it ended
/// the episode.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Transition {
    pub step: usize,
    pub state: State,
    pub action: u8,
    pub cost: f64,
    pub terminated: bool,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Episode {
    pub model: ScoreLife,
    pub initial: State,
    pub state: State,
    pub trajectory: Vec<Transition>,
    pub decisions: Vec<Decision>,
    pub terminated: bool,
}

impl Episode {
    pub fn new(model: ScoreLife, initial: State) -> Self {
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

    /// gymnasium's TimeLimit: the episode stops after 500 steps without terminating.
    pub fn truncated(&self) -> bool {
        !self.terminated && self.steps() >= MAX_EPISODE_STEPS
    }

    pub fn done(&self) -> bool {
        self.terminated || self.truncated()
    }

    /// gymnasium's reward: +1 for every step taken, the terminating one included.
    pub fn reward(&self) -> f64 {
        self.steps() as f64
    }

    /// Every state visited so far, the initial one first and the current one last.
    pub fn states(&self) -> impl Iterator<Item = &State> {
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
    pub fn run(&mut self, controller: &mut dyn Controller, limit: usize) -> Result<(), FitError> {
        while self.steps() < limit && self.step(controller)?.is_some() {}
        Ok(())
    }
}
