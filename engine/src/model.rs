//! The Score-life function of a system chosen at run time.
//!
//! Front ends do not know which system runs: they hold a [`Model`] (an `Arc<dyn Model>`
//! made once per run by [`crate::params::Params::model`]) and states as [`Coords`]. Every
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

/// S(l, x) of some system, on coordinates. See [`ScoreLife`] for each operation.
pub trait Model: Debug + Send + Sync {
    fn spec(&self) -> &'static Spec;
    fn cost(&self) -> Cost;
    fn gamma(&self) -> f64;
    fn horizon(&self) -> usize;
    /// M, the number of actions.
    fn actions(&self) -> u8;
    fn action_label(&self, action: u8) -> String;
    fn max_episode_steps(&self) -> usize;
    fn reset(&self, seed: u64) -> Coords;
    fn terminated(&self, state: &Coords) -> bool;
    /// Whether any state ends an episode (the pendulum's never end before their limit).
    fn can_terminate(&self) -> bool;
    /// Whether the rollout from `state` contributes nothing more.
    fn absorbed(&self, state: &Coords) -> bool;
    /// g(x, u) and f(x, u).
    fn step(&self, state: &Coords, action: u8) -> (f64, Coords);
    /// The environment's reward for `state --action--> next`.
    fn reward(&self, state: &Coords, action: u8, next: &Coords) -> f64;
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

impl<S: System> Model for ScoreLife<S> {
    fn spec(&self) -> &'static Spec {
        self.system.spec()
    }
    fn cost(&self) -> Cost {
        self.cost
    }
    fn gamma(&self) -> f64 {
        self.gamma
    }
    fn horizon(&self) -> usize {
        self.horizon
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
    fn can_terminate(&self) -> bool {
        self.system.can_terminate()
    }
    fn terminated(&self, state: &Coords) -> bool {
        self.system.terminated(&self.system.state(state))
    }
    fn absorbed(&self, state: &Coords) -> bool {
        ScoreLife::absorbed(self, &self.system.state(state))
    }
    fn step(&self, state: &Coords, action: u8) -> (f64, Coords) {
        let (g, next) = ScoreLife::step(self, &self.system.state(state), action);
        (g, coords(&next))
    }
    fn reward(&self, state: &Coords, action: u8, next: &Coords) -> f64 {
        let s = &self.system;
        s.reward(&s.state(state), action, &s.state(next))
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
