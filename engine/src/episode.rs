//! One episode under a controller: gymnasium's rules (terminate, or truncate at the
//! system's step limit, 500 for the cart-pole).

use crate::control::{Controller, Decision};
use crate::coords::Coords;
use crate::model::Model;
use crate::poly::FitError;
use crate::rng::{Pcg64, numpy_pcg64, uniform01};
use crate::systems::pendulum::angle_normalize;
use crate::systems::{Success, SystemId};
use serde::Serialize;
use std::sync::Arc;

/// One step taken: the state before it, the action, its stage cost, and whether it ended
/// the episode: terminated (the state reached is terminal) or truncated (the step limit
/// reached first, gymnasium's TimeLimit); never both, but on a stochastic table, whose
/// TimeLimit marks the cap's step truncated even when it terminates too.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Transition {
    pub step: usize,
    pub state: Coords,
    /// The digit: an index into the system's actions.
    pub action: u8,
    pub cost: f64,
    pub terminated: bool,
    pub truncated: bool,
    /// The environment's reward for the step (its outcome's, where outcomes are drawn).
    #[serde(skip)]
    pub reward: f64,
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
    /// The environment's stream after its reset, on a stochastic table (each step draws
    /// one number from it to pick the outcome, as gymnasium's `categorical_sample` does).
    pub env: Option<Pcg64>,
}

impl Episode {
    /// An episode from `initial`; one from a state it would end in (a basin map's cell on
    /// the goal) has ended already, with no step.
    pub fn new(model: Arc<dyn Model>, initial: Coords) -> Self {
        Self::seeded(model, initial, 0)
    }

    /// An episode from `initial` whose environment was reset with `seed`: on a stochastic
    /// table its steps take gymnasium's draws, the stream PCG64(SeedSequence(seed)) after
    /// the one number the reset drew (also when the state was then set by hand).
    pub fn seeded(model: Arc<dyn Model>, initial: Coords, seed: u64) -> Self {
        let terminated = model.terminated(&initial);
        let env = model.stochastic().then(|| {
            let mut rng = numpy_pcg64(seed, &[]);
            uniform01(&mut rng);
            rng
        });
        Self {
            model,
            initial,
            state: initial,
            trajectory: Vec::new(),
            decisions: Vec::new(),
            terminated,
            env,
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
        self.trajectory.iter().map(|t| t.reward)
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
            Success::RewardOne => {
                self.terminated && self.trajectory.last().is_some_and(|t| t.reward == 1.0)
            }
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
        let u = self.env.as_mut().map_or(0.0, uniform01);
        let sampled = self.model.sample(&self.state, decision.action, u);
        let next = sampled.next;
        self.terminated = sampled.terminated;
        let step = self.steps();
        self.trajectory.push(Transition {
            step,
            state: self.state,
            action: decision.action,
            cost: sampled.cost,
            terminated: self.terminated,
            truncated: (!self.terminated || self.env.is_some())
                && step + 1 >= self.model.max_episode_steps(),
            reward: sampled.reward,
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
