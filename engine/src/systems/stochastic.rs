//! Finite systems whose actions have several outcomes (FrozenLake, the slippery cliff): a
//! life value stays an open-loop action sequence, and S(l, x) is the expected discounted cost
//! of those fixed digits, computed exactly by carrying the distribution over states.
//!
//! d_0 = e_x; at step k, cost_k = sum_s sum_list (d_k(s) p) g and d_{k+1}(s') += d_k(s) p
//! for the entries that do not terminate (mass that terminates leaves: absorbing, cost 0);
//! states ascending, then gymnasium's list in order, accumulators from +0.0, no fused
//! multiply-add. A deterministic table (one entry a list) gives the deterministic rollout's
//! bits. [`Spread`] is that rollout as a [`System`] whose state is the distribution, so every
//! batch, tree, controller and the certified search run on it unchanged; [`Stochastic`] is
//! the [`Model`] the front ends hold, whose states stay the index `[s]` an agent observes.
//!
//! The rules as decided: docs/design.md §19.

use super::finite::{Table, index};
use crate::bound::{ScoreMin, Search};
use crate::control::{Approx, Bound, Controller, Decision, Diagnostics, Exact, Optimizer};
use crate::coords::Coords;
use crate::cost::Cost;
use crate::life::{Digits, Life, Lives};
use crate::model::{Model, Planners, Plant};
use crate::poly::FitError;
use crate::rng::Pcg64;
use crate::score::{ScoreLife, Step};
use crate::system::{Spec, System};
use serde::{Serialize, Serializer};
use std::fmt;
use std::sync::{Arc, LazyLock};
use std::time::Instant;

/// The most states a stochastic table may have (FrozenLake8x8's 64).
pub const MAX_STATES: usize = 64;

/// A distribution over a table's states: the mass at each (0 past the table's states).
#[derive(Clone, Copy, PartialEq)]
pub struct Dist(pub [f64; MAX_STATES]);

impl Dist {
    /// All mass at `s`; none at all if `s` is terminal (S is 0 there).
    pub fn point(table: &Table, s: usize) -> Self {
        let mut mass = [0.0; MAX_STATES];
        if !table.terminal[s] {
            mass[s] = 1.0;
        }
        Self(mass)
    }

    /// The total mass, summed over the states in order.
    pub fn mass(&self) -> f64 {
        self.0.iter().fold(0.0, |sum, m| sum + m)
    }

    /// The state holding the most mass (the first of equal ones), where the rollout is
    /// most likely to be.
    pub fn likeliest(&self) -> usize {
        (1..MAX_STATES).fold(0, |best, s| if self.0[s] > self.0[best] { s } else { best })
    }
}

impl fmt::Debug for Dist {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_map()
            .entries(self.0.iter().enumerate().filter(|(_, m)| **m != 0.0))
            .finish()
    }
}

impl AsRef<[f64]> for Dist {
    fn as_ref(&self) -> &[f64] {
        &self.0
    }
}

impl Serialize for Dist {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.collect_seq(self.0.iter())
    }
}

/// A finite table's rollouts on distributions: its stage "reward" is the expected reward
/// of the step (under `alive`, the expected count of steps taken, each rewarded 1), so the
/// cost `reward` on it is the expected stage cost.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Spread {
    pub table: &'static Table,
    /// Whether the cost is `alive` (g = -1 for every step taken) rather than `reward`.
    pub alive: bool,
}

impl Spread {
    /// One step of d under `action`: the next distribution and the expected reward, in the
    /// order the definition fixes.
    #[inline]
    pub fn transition(&self, d: &Dist, action: u8) -> (Dist, f64) {
        let t = self.table;
        let a = action.min(t.actions - 1);
        let mut next = [0.0; MAX_STATES];
        let mut reward = 0.0;
        for (s, &mass) in d.0[..t.states()].iter().enumerate() {
            // no mass is ever at a terminal state, and zero mass adds nothing
            if mass == 0.0 {
                continue;
            }
            for o in t.entries(s, a) {
                let weight = mass * o.p;
                reward += weight * if self.alive { 1.0 } else { o.reward };
                let to = o.next as usize;
                if !(o.terminated || t.terminal[to]) {
                    next[to] += weight;
                }
            }
        }
        (Dist(next), reward)
    }
}

impl System for Spread {
    type State = Dist;

    fn spec(&self) -> &'static Spec {
        self.table.spec
    }

    fn state(&self, coords: &Coords) -> Dist {
        Dist::point(self.table, index(&coords.to_array(), self.table.states()))
    }

    fn actions(&self) -> u8 {
        self.table.actions
    }

    #[inline]
    fn step(&self, state: &Dist, action: u8) -> Dist {
        self.transition(state, action).0
    }

    #[inline]
    fn transition_lanes<const L: usize>(
        &self,
        states: &mut [Dist; L],
        actions: &[u8; L],
    ) -> ([f64; L], [bool; L]) {
        let mut rewards = [0.0; L];
        let mut ended = [false; L];
        for i in 0..L {
            let (next, reward) = self.transition(&states[i], actions[i]);
            states[i] = next;
            rewards[i] = reward;
            ended[i] = self.terminated(&next);
        }
        (rewards, ended)
    }

    /// All mass has left (terminated).
    #[inline]
    fn terminated(&self, state: &Dist) -> bool {
        state.0.iter().all(|&m| m == 0.0)
    }

    #[inline]
    fn reward(&self, state: &Dist, action: u8, _: &Dist) -> f64 {
        self.transition(state, action).1
    }

    fn least_reward_cost(&self) -> f64 {
        if self.alive {
            return Cost::ALIVE;
        }
        self.table
            .outcomes
            .iter()
            .fold(f64::INFINITY, |least, o| least.min(-o.reward))
    }

    fn max_episode_steps(&self) -> usize {
        self.table.max_episode_steps
    }

    fn reset(&self, seed: u64) -> Dist {
        Dist::point(self.table, self.table.reset(seed))
    }

    fn action_label(&self, action: u8) -> String {
        self.table
            .labels
            .get(usize::from(action))
            .map_or_else(|| action.to_string(), |l| (*l).to_string())
    }

    fn tail_table(&self) -> Option<&'static Table> {
        Some(self.table)
    }

    /// sum_s d(s) V(s), states ascending from +0.0.
    #[inline]
    fn weigh(&self, state: &Dist, values: &[f64]) -> f64 {
        state.0[..self.table.states()]
            .iter()
            .zip(values)
            .fold(0.0, |sum, (d, v)| sum + d * v)
    }

    /// Each step's sums run over every entry of the distribution's states.
    fn rounding_scale(&self) -> f64 {
        4.0 * self.table.widest() as f64
    }
}

/// S(l, x) of a stochastic table behind the one trait object a run dispatches through.
pub fn model(
    table: &'static LazyLock<Table>,
    cost: Cost,
    gamma: f64,
    horizon: usize,
) -> Arc<dyn Model> {
    Arc::new(Stochastic::new(table, cost, gamma, horizon))
}

/// S(l, x) of a stochastic table on the index states an agent observes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stochastic {
    /// The rollouts on distributions (their cost is `reward`: [`Spread`]'s expected one).
    pub score: ScoreLife<Spread>,
    /// The cost as the parameters name it.
    pub cost: Cost,
}

impl Stochastic {
    /// S on `table` (at most [`MAX_STATES`] states).
    pub fn new(table: &'static Table, cost: Cost, gamma: f64, horizon: usize) -> Self {
        assert!(
            table.states() <= MAX_STATES,
            "a distribution of {MAX_STATES} states at most"
        );
        let spread = Spread {
            table,
            alive: matches!(cost, Cost::Alive),
        };
        Self {
            score: ScoreLife::of(spread, Cost::Reward, gamma, horizon),
            cost,
        }
    }

    pub fn table(&self) -> &'static Table {
        self.score.system.table
    }

    fn index(&self, state: &Coords) -> usize {
        index(&state.to_array(), self.table().states())
    }

    fn dist(&self, state: &Coords) -> Dist {
        Dist::point(self.table(), self.index(state))
    }

    /// g of one entry: -r, or -1 under `alive`.
    fn entry_cost(&self, reward: f64) -> f64 {
        if self.score.system.alive {
            Cost::ALIVE
        } else {
            -reward
        }
    }
}

/// The index of a distribution's likeliest state, as coordinates.
fn likeliest(d: &Dist) -> Coords {
    Coords::of([d.likeliest() as f64])
}

impl Plant for Stochastic {
    fn spec(&self) -> &'static Spec {
        self.table().spec
    }
    fn actions(&self) -> u8 {
        self.table().actions
    }
    fn action_label(&self, action: u8) -> String {
        self.score.system.action_label(action)
    }
    fn max_episode_steps(&self) -> usize {
        self.table().max_episode_steps
    }
    fn reset(&self, seed: u64) -> Coords {
        Coords::of([self.table().reset(seed) as f64])
    }
    fn terminated(&self, state: &Coords) -> bool {
        self.table().terminal[self.index(state)]
    }
    fn can_terminate(&self) -> bool {
        true
    }
    fn stochastic(&self) -> bool {
        true
    }
    /// The expected stage cost and the median outcome (the entry a draw of 1/2 takes: the
    /// intended move on gymnasium's slippery lists).
    fn step(&self, state: &Coords, action: u8) -> (f64, Coords) {
        let (_, reward) = self.score.system.transition(&self.dist(state), action);
        let next = self.table().sample(self.index(state), action, 0.5).next;
        (-reward, Coords::of([f64::from(next)]))
    }
    fn sample(&self, state: &Coords, action: u8, u: f64) -> crate::model::Sampled {
        let o = self.table().sample(self.index(state), action, u);
        crate::model::Sampled {
            cost: self.entry_cost(o.reward),
            reward: o.reward,
            next: Coords::of([f64::from(o.next)]),
            terminated: o.terminated || self.table().terminal[o.next as usize],
        }
    }
    fn reward(&self, state: &Coords, action: u8, next: &Coords) -> f64 {
        let list = self.table().entries(self.index(state), action);
        let to = self.index(next) as u32;
        list.iter().find(|o| o.next == to).map_or(0.0, |o| o.reward)
    }
}

impl Planners for Stochastic {
    fn bound(&self, search: Search, replan: usize) -> Box<dyn Controller> {
        Box::new(Bound::new(self.score, search, replan))
    }
    fn approx(&self, degree: usize, samples: usize, rng: Pcg64) -> Box<dyn Controller> {
        Box::new(Observed {
            model: *self,
            approx: Approx::new(self.score, degree, samples, rng),
        })
    }
    fn exact(
        &self,
        order: u32,
        replan: usize,
        optimizer: Optimizer,
        rng: Pcg64,
    ) -> Box<dyn Controller> {
        Box::new(Exact::new(self.score, order, replan, optimizer, rng))
    }
}

impl Model for Stochastic {
    fn cost(&self) -> Cost {
        self.cost
    }
    fn gamma(&self) -> f64 {
        self.score.gamma
    }
    fn horizon(&self) -> usize {
        self.score.horizon
    }
    fn absorbed(&self, state: &Coords) -> bool {
        self.terminated(state)
    }
    fn occupancy(&self, life: &Life, state: &Coords) -> Option<Vec<f64>> {
        let n = self.table().states();
        let mut d = self.dist(state);
        let mut occupancy = vec![0.0; n];
        let mut discount = 1.0;
        for k in 0..self.score.horizon {
            if self.score.system.terminated(&d) {
                break;
            }
            for (o, m) in occupancy.iter_mut().zip(&d.0[..n]) {
                *o += discount * m;
            }
            d = self.score.system.step(&d, life.digit(k));
            discount *= self.score.gamma;
        }
        Some(occupancy)
    }
    fn score(&self, life: &dyn Digits, state: &Coords) -> f64 {
        self.score.score(&life, &self.dist(state))
    }
    /// The distribution's rollout, each state shown as its likeliest one.
    fn rollout(&self, life: &Life, state: &Coords, n: usize) -> Vec<Step<Coords>> {
        self.score
            .rollout(life, &self.dist(state), n)
            .into_iter()
            .map(|s| Step {
                state: likeliest(&s.state),
                action: s.action,
                cost: s.cost,
                next: likeliest(&s.next),
            })
            .collect()
    }
    fn scores(&self, lives: &[Life], state: &Coords) -> Vec<f64> {
        self.score.scores(lives, &self.dist(state))
    }
    fn scores_at(&self, jobs: &[(&Life, Coords)]) -> Vec<f64> {
        let typed: Vec<(&Life, Dist)> = jobs.iter().map(|(l, x)| (*l, self.dist(x))).collect();
        self.score.scores_at(&typed)
    }
    fn scores_with(
        &self,
        count: usize,
        state: &Coords,
        life: &(dyn Fn(usize) -> Life + Sync),
    ) -> Vec<f64> {
        let x = self.dist(state);
        self.score.batch(count, |i| (life(i), x))
    }
    fn sample_scores(&self, lives: &Lives, state: &Coords) -> Vec<f64> {
        self.score
            .batch_of_lives(lives, lives.len(), &[(0, self.dist(state))])
    }
    fn node_values(&self, state: &Coords, order: u32) -> Vec<f64> {
        let x = self.dist(state);
        if self.score.system.alive || order as usize > self.score.horizon {
            return self.score.node_values(&x, order);
        }
        zero_tail_node_values(&self.score, &x, order)
    }
    fn node_values_between(
        &self,
        state: &Coords,
        order: u32,
        first: u64,
        last: u64,
    ) -> Vec<[f64; 2]> {
        self.score
            .node_values_between(&self.dist(state), order, first, last)
    }
    /// Theorem 2's x_N is a distribution here: shown as its likeliest state.
    fn prefix(&self, life: &Life, state: &Coords, n: usize) -> (f64, f64, Coords) {
        let (phi, psi, x) = self.score.prefix(life, &self.dist(state), n);
        (phi, psi, likeliest(&x))
    }
    fn with_horizon(&self, horizon: usize) -> Arc<dyn Model> {
        Arc::new(Self {
            score: self.score.with_horizon(horizon),
            cost: self.cost,
        })
    }
    fn min_score(&self, state: &Coords, search: Search) -> ScoreMin {
        self.score.min_score(&self.dist(state), search)
    }
}

/// The states whose tail of zeros can still meet a nonzero expected reward: those with an
/// entry of action 0 that rewards, and those that reach one through action 0's entries
/// that go on. Every other state's mass adds +0.0 to each later step's sum and only ever
/// moves to other such states, so a tail of zeros may drop it without changing a bit.
fn rewarding_under_zeros(table: &Table) -> Vec<bool> {
    let n = table.states();
    let mut live: Vec<bool> = (0..n)
        .map(|s| !table.terminal[s] && table.entries(s, 0).iter().any(|o| o.reward != 0.0))
        .collect();
    loop {
        let mut grew = false;
        for s in 0..n {
            if live[s] || table.terminal[s] {
                continue;
            }
            let onwards = table.entries(s, 0).iter().any(|o| {
                let to = o.next as usize;
                !(o.terminated || table.terminal[to]) && live[to]
            });
            if onwards {
                live[s] = true;
                grew = true;
            }
        }
        if !grew {
            return live;
        }
    }
}

/// [`ScoreLife::node_values`] under the cost `reward`, bit for bit, with each node's tail of
/// zeros carried only on the states that can still be rewarded ([`rewarding_under_zeros`]):
/// on FrozenLake almost no mass stays there, so a tail costs a few states' lists a step
/// instead of the whole table's. The prefixes walk the tree of shared digits as the
/// generic path does; the tail sums each step over the kept states ascending, as the
/// definition orders them (the dropped ones would add +0.0).
fn zero_tail_node_values(score: &ScoreLife<Spread>, state: &Dist, order: u32) -> Vec<f64> {
    use crate::score::Rollout;
    use rayon::prelude::*;
    let table = score.system.table;
    let live = rewarding_under_zeros(table);
    let kept: Vec<usize> = (0..table.states()).filter(|&s| live[s]).collect();
    let tail = |mut r: Rollout<Dist>| {
        if score.over(&r) {
            return r.total;
        }
        let mut d = [0.0; MAX_STATES];
        for &s in &kept {
            d[s] = r.state.0[s];
        }
        while r.k < score.horizon && kept.iter().any(|&s| d[s] != 0.0) {
            let mut next = [0.0; MAX_STATES];
            let mut reward = 0.0;
            for &s in &kept {
                let mass = d[s];
                if mass == 0.0 {
                    continue;
                }
                for o in table.entries(s, 0) {
                    let weight = mass * o.p;
                    reward += weight * o.reward;
                    let to = o.next as usize;
                    if !(o.terminated || table.terminal[to]) && live[to] {
                        next[to] += weight;
                    }
                }
            }
            r.total += r.discount * -reward;
            r.discount *= score.gamma;
            r.k += 1;
            d = next;
        }
        r.total
    };
    let m = usize::from(score.actions());
    let count = m.pow(order);
    let mut values = vec![0.0; count + 1];
    // the node l = 1 reads the digit M - 1 forever
    values[count] = score.score(&Life::node(m as u8, count as u64, order), state);
    // a block is the subtree of a node at level order - depth
    let depth = (0..=order)
        .find(|&d| m.pow(d) >= count.clamp(1, 4096))
        .unwrap_or(order);
    let above = order - depth;
    let cancel = crate::cancel::Cancel::watched();
    values[..count]
        .par_chunks_mut(m.pow(depth))
        .enumerate()
        .for_each(|(index, out)| {
            if cancel.is_cancelled() {
                return;
            }
            let mut level = vec![Rollout::start(*state)];
            for j in (0..above).rev() {
                if !score.over(&level[0]) {
                    score.advance(&mut level[0], (index / m.pow(j) % m) as u8);
                }
            }
            for _ in 0..depth {
                level = level
                    .iter()
                    .flat_map(|parent| {
                        (0..m as u8).map(move |a| {
                            let mut child = *parent;
                            if !score.over(&child) {
                                score.advance(&mut child, a);
                            }
                            child
                        })
                    })
                    .collect();
            }
            for (value, leaf) in out.iter_mut().zip(level) {
                *value = tail(leaf);
            }
        });
    cancel.give_up_if_cancelled();
    values
}

/// The approximate controller on a stochastic table (paper eq. 30 acting after observing
/// x'): Q(a) = sum_list p (g + gamma [0 if terminated else min_l S_poly(l, s')]), in list
/// order from its first term, one fit per distinct s' (in the order the actions' lists
/// name them), the fits' lives drawn in that order.
pub struct Observed {
    pub model: Stochastic,
    pub approx: Approx<Spread>,
}

impl Observed {
    /// The decision at state `s`.
    pub fn decide_at(&mut self, s: usize) -> Result<Decision, FitError> {
        let start = Instant::now();
        let table = self.model.table();
        let m = table.actions;
        // the distinct next states of entries that go on, in list order
        let mut distinct: Vec<u32> = Vec::new();
        for a in 0..m {
            for o in table.entries(s, a) {
                if !(o.terminated || table.terminal[o.next as usize] || distinct.contains(&o.next))
                {
                    distinct.push(o.next);
                }
            }
        }
        let states: Vec<Dist> = distinct
            .iter()
            .map(|&n| Dist::point(table, n as usize))
            .collect();
        let to_go = self.approx.cost_to_go(&states)?;
        let gamma = self.model.score.gamma;
        let q: Vec<f64> = (0..m)
            .map(|a| {
                let term = |o: &super::finite::Outcome| {
                    let j = if o.terminated || table.terminal[o.next as usize] {
                        0.0
                    } else {
                        let at = distinct.iter().position(|&n| n == o.next).unwrap_or(0);
                        to_go[at]
                    };
                    o.p * (self.model.entry_cost(o.reward) + gamma * j)
                };
                let list = table.entries(s, a);
                list[1..]
                    .iter()
                    .fold(term(&list[0]), |sum, o| sum + term(o))
            })
            .collect();
        let action = (1..q.len()).fold(0, |best, a| if q[a] < q[best] { a } else { best }) as u8;
        Ok(Decision {
            action,
            diagnostics: Diagnostics::Approx { q },
            elapsed: start.elapsed(),
        })
    }
}

impl Controller for Observed {
    fn decide(&mut self, state: &Coords) -> Result<Decision, FitError> {
        let s = self.model.index(state);
        self.decide_at(s)
    }
}
