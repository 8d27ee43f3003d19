//! The Score-life function of a system chosen at run time.
//!
//! Front ends do not know which system runs: they hold a [`Model`] (an `Arc<dyn Model>`
//! made once per run by [`crate::params::Params::model`]) and states as [`Coords`]. Three
//! small traits make it up: [`Model`] evaluates S, [`Plant`] is the system an episode
//! steps, [`Planners`] builds the Score-life controllers. Every
//! method is one dynamic call into the monomorphised [`ScoreLife`] of the system, whose
//! rollouts then make direct calls: batches stay as fast as the generic code is.

use crate::bound::{ScoreMin, Search};
use crate::control::{Approx, Bound, Controller, Exact, Optimizer};
use crate::coords::Coords;
use crate::cost::Cost;
use crate::life::{Digits, Life, Lives};
use crate::rng::Pcg64;
use crate::score::{ScoreLife, Step};
use crate::system::{Spec, System};
use std::fmt::Debug;
use std::sync::Arc;

/// The system as an episode drives it: its facts, its reset and one step of the
/// environment.
pub trait Plant: Debug + Send + Sync {
    fn spec(&self) -> &'static Spec;
    /// M, the number of actions.
    fn actions(&self) -> u8;
    fn action_label(&self, action: u8) -> String;
    fn max_episode_steps(&self) -> usize;
    fn reset(&self, seed: u64) -> Coords;
    fn terminated(&self, state: &Coords) -> bool;
    /// Whether any state ends an episode (the pendulum's never end before their limit).
    fn can_terminate(&self) -> bool;
    /// Whether an action's outcome is drawn (a stochastic table's), so that episodes take
    /// the environment's draws ([`Plant::sample`]).
    fn stochastic(&self) -> bool {
        false
    }
    /// g(x, u) and f(x, u) (on a stochastic table the expected g and the median outcome).
    fn step(&self, state: &Coords, action: u8) -> (f64, Coords);
    /// The outcome an episode's step takes with the environment's draw `u` in [0, 1)
    /// (unused by a deterministic system).
    fn sample(&self, state: &Coords, action: u8, u: f64) -> Sampled {
        let _ = u;
        let (cost, next) = self.step(state, action);
        Sampled {
            cost,
            reward: self.reward(state, action, &next),
            terminated: self.terminated(&next),
            next,
        }
    }
    /// The environment's reward for `state --action--> next`.
    fn reward(&self, state: &Coords, action: u8, next: &Coords) -> f64;
}

/// The Score-life controllers, built on the monomorphised function.
pub trait Planners {
    /// The bound controller on this function.
    fn bound(&self, search: Search, replan: usize) -> Box<dyn Controller>;
    /// The approximate controller on this function.
    fn approx(&self, degree: usize, samples: usize, rng: Pcg64) -> Box<dyn Controller>;
    /// The exact controller on this function.
    fn exact(
        &self,
        order: u32,
        replan: usize,
        optimizer: Optimizer,
        rng: Pcg64,
    ) -> Box<dyn Controller>;
}

/// S(l, x) of some system, on coordinates: evaluation only (see [`ScoreLife`] for each
/// operation). The system it is of comes with it as [`Plant`], the controllers built on it
/// as [`Planners`]: code that steps a system without S takes a `&dyn Plant`.
pub trait Model: Plant + Planners {
    fn cost(&self) -> Cost;
    fn gamma(&self) -> f64;
    fn horizon(&self) -> usize;
    /// Whether the rollout from `state` contributes nothing more.
    fn absorbed(&self, state: &Coords) -> bool;
    /// Where a stochastic table's agent may be under the digits of `life` from `state`: the
    /// occupancy sum_{k < H} gamma^k d_k(s) of each state (None on a deterministic system).
    fn occupancy(&self, life: &Life, state: &Coords) -> Option<Vec<f64>> {
        let _ = (life, state);
        None
    }
    /// S(l, x).
    fn score(&self, life: &dyn Digits, state: &Coords) -> f64;
    /// The first `n` steps of the rollout of l from x.
    fn rollout(&self, life: &Life, state: &Coords, n: usize) -> Vec<Step<Coords>>;
    /// S at many life values from one state.
    fn scores(&self, lives: &[Life], state: &Coords) -> Vec<f64>;
    /// S at many (life, state) pairs.
    fn scores_at(&self, jobs: &[(&Life, Coords)]) -> Vec<f64>;
    /// S at `life(0..count)` from one state, each life value made when its rollout starts.
    fn scores_with(
        &self,
        count: usize,
        state: &Coords,
        life: &(dyn Fn(usize) -> Life + Sync),
    ) -> Vec<f64>;
    /// S at every life value of a batch of random ones, from one state.
    fn sample_scores(&self, lives: &Lives, state: &Coords) -> Vec<f64>;
    /// S at the M^order + 1 nodes.
    fn node_values(&self, state: &Coords, order: u32) -> Vec<f64>;
    /// [l, S] at the nodes `first..=last` of order `order`.
    fn node_values_between(
        &self,
        state: &Coords,
        order: u32,
        first: u64,
        last: u64,
    ) -> Vec<[f64; 2]>;
    /// Theorem 2's (φ_N, ψ_N, x_N).
    fn prefix(&self, life: &Life, state: &Coords, n: usize) -> (f64, f64, Coords);
    /// The same function with another horizon.
    fn with_horizon(&self, horizon: usize) -> Arc<dyn Model>;
    /// min_l S(l, x), certified by branch and bound unless the budget runs out.
    fn min_score(&self, state: &Coords, search: Search) -> ScoreMin;
}

/// What one step of an episode did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sampled {
    /// g.
    pub cost: f64,
    /// The environment's reward.
    pub reward: f64,
    pub next: Coords,
    /// Whether the step terminated the episode.
    pub terminated: bool,
}

/// The coordinates of a typed state. A system's state has at most `MAX_DIM` coordinates
/// (the registry's test holds every system to it): more is a bug in that system's file,
/// never an empty state passed on.
fn coords<X: AsRef<[f64]>>(state: &X) -> Coords {
    let values = state.as_ref();
    Coords::new(values).unwrap_or_else(|| {
        panic!(
            "a state of {} coordinates: at most {} fit a Coords",
            values.len(),
            crate::coords::MAX_DIM
        )
    })
}

impl<S: System> Plant for ScoreLife<S> {
    fn spec(&self) -> &'static Spec {
        self.system.spec()
    }
    fn actions(&self) -> u8 {
        self.system.actions()
    }
    fn action_label(&self, action: u8) -> String {
        self.system.action_label(action)
    }
    fn max_episode_steps(&self) -> usize {
        self.system.max_episode_steps()
    }
    fn reset(&self, seed: u64) -> Coords {
        coords(&self.system.reset(seed))
    }
    fn terminated(&self, state: &Coords) -> bool {
        self.system.terminated(&self.system.state(state))
    }
    fn can_terminate(&self) -> bool {
        self.system.can_terminate()
    }
    fn step(&self, state: &Coords, action: u8) -> (f64, Coords) {
        let (g, next) = ScoreLife::step(self, &self.system.state(state), action);
        (g, coords(&next))
    }
    fn reward(&self, state: &Coords, action: u8, next: &Coords) -> f64 {
        let s = &self.system;
        s.reward(&s.state(state), action, &s.state(next))
    }
}

impl<S: System> Planners for ScoreLife<S> {
    fn bound(&self, search: Search, replan: usize) -> Box<dyn Controller> {
        Box::new(Bound::new(*self, search, replan))
    }
    fn approx(&self, degree: usize, samples: usize, rng: Pcg64) -> Box<dyn Controller> {
        Box::new(Approx::new(*self, degree, samples, rng))
    }
    fn exact(
        &self,
        order: u32,
        replan: usize,
        optimizer: Optimizer,
        rng: Pcg64,
    ) -> Box<dyn Controller> {
        Box::new(Exact::new(*self, order, replan, optimizer, rng))
    }
}

impl<S: System> Model for ScoreLife<S> {
    fn cost(&self) -> Cost {
        self.cost
    }
    fn gamma(&self) -> f64 {
        self.gamma
    }
    fn horizon(&self) -> usize {
        self.horizon
    }
    fn absorbed(&self, state: &Coords) -> bool {
        ScoreLife::absorbed(self, &self.system.state(state))
    }
    fn score(&self, life: &dyn Digits, state: &Coords) -> f64 {
        ScoreLife::score(self, &life, &self.system.state(state))
    }
    fn rollout(&self, life: &Life, state: &Coords, n: usize) -> Vec<Step<Coords>> {
        ScoreLife::rollout(self, life, &self.system.state(state), n)
            .into_iter()
            .map(|s| Step {
                state: coords(&s.state),
                action: s.action,
                cost: s.cost,
                next: coords(&s.next),
            })
            .collect()
    }
    fn scores(&self, lives: &[Life], state: &Coords) -> Vec<f64> {
        ScoreLife::scores(self, lives, &self.system.state(state))
    }
    fn scores_at(&self, jobs: &[(&Life, Coords)]) -> Vec<f64> {
        let typed: Vec<(&Life, S::State)> = jobs
            .iter()
            .map(|(life, x)| (*life, self.system.state(x)))
            .collect();
        ScoreLife::scores_at(self, &typed)
    }
    fn scores_with(
        &self,
        count: usize,
        state: &Coords,
        life: &(dyn Fn(usize) -> Life + Sync),
    ) -> Vec<f64> {
        let x = self.system.state(state);
        self.batch(count, |i| (life(i), x))
    }
    fn sample_scores(&self, lives: &Lives, state: &Coords) -> Vec<f64> {
        self.batch_of_lives(lives, lives.len(), &[(0, self.system.state(state))])
    }
    fn node_values(&self, state: &Coords, order: u32) -> Vec<f64> {
        ScoreLife::node_values(self, &self.system.state(state), order)
    }
    fn node_values_between(
        &self,
        state: &Coords,
        order: u32,
        first: u64,
        last: u64,
    ) -> Vec<[f64; 2]> {
        ScoreLife::node_values_between(self, &self.system.state(state), order, first, last)
    }
    fn prefix(&self, life: &Life, state: &Coords, n: usize) -> (f64, f64, Coords) {
        let (phi, psi, x) = ScoreLife::prefix(self, life, &self.system.state(state), n);
        (phi, psi, coords(&x))
    }
    fn with_horizon(&self, horizon: usize) -> Arc<dyn Model> {
        Arc::new(ScoreLife::with_horizon(self, horizon))
    }
    fn min_score(&self, state: &Coords, search: Search) -> ScoreMin {
        ScoreLife::min_score(self, &self.system.state(state), search)
    }
}
