//! The Score-life function S(l, x) = sum_{k<H} gamma^k g(x_k, u_k), one rollout per life value,
//! and its batch evaluation over many life values on rayon.
//!
//! The definition and Theorems 1 and 2: docs/design.md §3.

use crate::cancel::Cancel;
use crate::coords::MAX_DIM;
use crate::cost::Cost;
use crate::life::{Digits, Life, Lives};
use crate::settle;
use crate::system::System;
use rayon::prelude::*;

/// Rollouts per rayon task: enough tasks for every thread to find work (a few each, so
/// uneven ones even out), few enough that scheduling costs nothing, small enough that a
/// cancelled batch stops soon.
fn task_len(count: usize) -> usize {
    count
        .div_ceil(4 * rayon::current_num_threads())
        .clamp(64, 4096)
}

/// Everything S depends on besides (l, x): the system (its actions are the digits of l),
/// the stage cost, the discount and the horizon.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ScoreLife<S: System> {
    pub system: S,
    pub cost: Cost,
    pub gamma: f64,
    pub horizon: usize,
}

/// A rollout part way: the state reached after `k` steps, the discounted cost so far and
/// the discount of step `k`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Rollout<X> {
    pub state: X,
    pub total: f64,
    pub discount: f64,
    pub k: usize,
}

impl<X> Rollout<X> {
    pub fn start(state: X) -> Self {
        Self {
            state,
            total: 0.0,
            discount: 1.0,
            k: 0,
        }
    }
}

/// What one step of a rollout did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Step<X> {
    pub state: X,
    pub action: u8,
    pub cost: f64,
    pub next: X,
}

impl<S: System> ScoreLife<S> {
    pub fn of(system: S, cost: Cost, gamma: f64, horizon: usize) -> Self {
        Self {
            system,
            cost,
            gamma,
            horizon,
        }
    }

    /// M: the number of actions, the base of the life values.
    #[inline]
    pub fn actions(&self) -> u8 {
        self.system.actions()
    }

    /// The same function with a shorter horizon (Theorem 2 lines horizons up as H - N).
    pub fn with_horizon(&self, horizon: usize) -> Self {
        Self { horizon, ..*self }
    }

    /// g(x, u) and f(x, u): one step of the system with its stage cost.
    #[inline]
    pub fn step(&self, state: &S::State, action: u8) -> (f64, S::State) {
        let next = self.system.step(state, action);
        (self.cost.stage(&self.system, state, action, &next), next)
    }

    /// Whether the rollout from `state` contributes nothing more.
    #[inline]
    pub fn absorbed(&self, state: &S::State) -> bool {
        self.cost.stops_at_termination() && self.system.terminated(state)
    }

    /// S(l, x).
    pub fn score(&self, life: &impl Digits, state: &S::State) -> f64 {
        let mut x = *state;
        let mut total = 0.0;
        let mut discount = 1.0;
        let bound = self.later_cost_bound();
        let weights = self.quadratic_weight_magnitudes();
        for k in 0..self.horizon {
            if self.absorbed(&x) {
                break;
            }
            let (g, next) = self.step(&x, life.digit(k));
            total += discount * g;
            discount *= self.gamma;
            x = next;
            if bound.is_some_and(|b| settle::settled(total, discount, b)) {
                break;
            }
            let remaining = self.horizon - k - 1;
            if let Some(w) = &weights
                && settle::settle_asked(remaining)
                && settle::settled_under(
                    &self.system,
                    &w[..x.as_ref().len()],
                    self.gamma,
                    &[x],
                    &[total],
                    discount,
                    remaining,
                )
            {
                break;
            }
        }
        total
    }

    /// |q| of a quadratic cost, where rollouts under it may stop early (gamma <= 1, so the
    /// discounts only shrink; `settle::settled_under`).
    pub(crate) fn quadratic_weight_magnitudes(&self) -> Option<[f64; MAX_DIM]> {
        match self.cost {
            Cost::Quadratic { q } if self.discounts_shrink() => {
                Some(q.to_array::<MAX_DIM>().map(f64::abs))
            }
            _ => None,
        }
    }

    /// Whether each discount is at most the one before (0 <= gamma <= 1), which every early
    /// stop of a rollout relies on.
    #[inline]
    fn discounts_shrink(&self) -> bool {
        (0.0..=1.0).contains(&self.gamma)
    }

    /// A bound on |g| of every step after a rollout's first, where the cost and the system
    /// have one and gamma <= 1 (so that the discounts only shrink).
    #[inline]
    pub(crate) fn later_cost_bound(&self) -> Option<f64> {
        if !self.discounts_shrink() {
            return None;
        }
        match self.cost {
            Cost::Alive => Some(Cost::ALIVE.abs()),
            Cost::Reward => self.system.reward_bound(),
            Cost::Quadratic { .. } => None,
        }
    }

    /// The first `n` steps of the rollout of l from x (fewer if it is absorbed first).
    pub fn rollout(&self, life: &Life, state: &S::State, n: usize) -> Vec<Step<S::State>> {
        let mut x = *state;
        let mut steps = Vec::with_capacity(n);
        for k in 0..n.min(self.horizon) {
            if self.absorbed(&x) {
                break;
            }
            let action = life.digit(k);
            let (cost, next) = self.step(&x, action);
            steps.push(Step {
                state: x,
                action,
                cost,
                next,
            });
            x = next;
        }
        steps
    }

    /// S for jobs 0..count, where `job(i)` gives the i-th (life, state): in parallel, in
    /// input order, each value the one a sequential rollout gives, so the same on any
    /// number of threads.
    pub fn batch<L, F>(&self, count: usize, job: F) -> Vec<f64>
    where
        L: Digits,
        F: Fn(usize) -> (L, S::State) + Sync,
    {
        self.batch_from(count, |i| {
            let (life, state) = job(i);
            (life, Rollout::start(state))
        })
    }

    /// [`ScoreLife::batch`] of rollouts that may have taken steps already: `job(i)` gives
    /// the i-th life and its rollout so far, which goes on with the life's digits.
    fn batch_from<L: Digits>(
        &self,
        count: usize,
        job: impl Fn(usize) -> (L, Rollout<S::State>) + Sync,
    ) -> Vec<f64> {
        let cancel = Cancel::watched();
        let mut values = vec![0.0; count];
        let len = task_len(count);
        values
            .par_chunks_mut(len)
            .enumerate()
            .for_each(|(task, out)| {
                if cancel.is_cancelled() {
                    return;
                }
                let first = task * len;
                let jobs: Vec<(L, Rollout<S::State>)> =
                    (first..first + out.len()).map(&job).collect();
                self.finish(out, |j| jobs[j].1, |j, k| jobs[j].0.digit(k));
            });
        cancel.give_up_if_cancelled();
        values
    }

    /// S of `per` lives from each state: life `block · per + j` of `lives` from the state of
    /// `(block, state)`, for each of `from` in order, the values as [`ScoreLife::batch`] gives
    /// them (the same bits). Random lives share their first digits (with M = 2 and 200 lives,
    /// about three share each prefix of six), so the states after the first `depth` digits are
    /// stepped once per prefix, a tree of M^depth leaves from each state, and every life goes
    /// on from its prefix's leaf.
    pub fn batch_of_lives(
        &self,
        lives: &Lives,
        per: usize,
        from: &[(usize, S::State)],
    ) -> Vec<f64> {
        let m = usize::from(self.actions());
        // the deepest level with at least two lives a leaf on average
        let depth = (0..self.horizon.min(16))
            .take_while(|&d| m.pow(d as u32 + 1) * 2 <= per)
            .count();
        let leaves: Vec<Vec<Rollout<S::State>>> = from
            .iter()
            .map(|(_, state)| self.prefix_tree(Rollout::start(*state), depth))
            .collect();
        let leaf =
            |life: &Life<&[u64]>| (0..depth).fold(0, |p, k| p * m + usize::from(life.digit(k)));
        self.batch_from(from.len() * per, |g| {
            let (s, j) = (g / per, g % per);
            let life = lives.get(from[s].0 * per + j);
            let start = leaves[s][leaf(&life)];
            (life, start)
        })
    }

    /// The rollouts from `root` after each of the M^depth digit prefixes of length `depth`
    /// (fewer steps where one is over first), prefix p = sum of d_k M^(depth-1-k) at index p:
    /// each shared prefix stepped once, level by level (the children of p are p M + a).
    fn prefix_tree(&self, root: Rollout<S::State>, depth: usize) -> Vec<Rollout<S::State>> {
        let m = self.actions();
        let mut level = vec![root];
        for _ in 0..depth {
            let mut below = Vec::with_capacity(level.len() * usize::from(m));
            for parent in &level {
                for a in 0..m {
                    let mut child = *parent;
                    if !self.over(&child) {
                        self.advance(&mut child, a);
                    }
                    below.push(child);
                }
            }
            level = below;
        }
        level
    }

    /// S at many life values from one state.
    pub fn scores(&self, lives: &[Life], state: &S::State) -> Vec<f64> {
        self.batch(lives.len(), |i| (&lives[i], *state))
    }

    /// S at many (life, state) pairs.
    pub fn scores_at(&self, jobs: &[(&Life, S::State)]) -> Vec<f64> {
        self.batch(jobs.len(), |i| (jobs[i].0, jobs[i].1))
    }

    /// S at the M^order + 1 nodes k / M^order. Node k < M^order reads the `order` digits of
    /// k, then zeros (on a finite system each state's tail is stepped once: `tables.rs`).
    /// Elsewhere the nodes form a tree whose level j holds the states after j digits,
    /// so each shared prefix is stepped once (blocks of the tree in parallel), and the tails
    /// of zeros run side by side.
    pub fn node_values(&self, state: &S::State, order: u32) -> Vec<f64> {
        match self.system.table() {
            Some(table) if order as usize <= self.horizon => {
                self.table_node_values(table, state, order)
            }
            _ => self.tree_node_values(state, order),
        }
    }

    /// [`ScoreLife::node_values`] by the tree of shared prefixes alone, on any system (a
    /// finite one's tails are then stepped node by node).
    pub fn tree_node_values(&self, state: &S::State, order: u32) -> Vec<f64> {
        let m = usize::from(self.actions());
        let count = m.pow(order);
        let mut values = vec![0.0; count + 1];
        // the node l = 1 reads the digit M - 1 forever
        values[count] = self.score(&Life::node(m as u8, count as u64, order), state);
        // a block is the subtree of a node at level order - depth
        let depth = (0..=order)
            .find(|&d| m.pow(d) >= task_len(count))
            .unwrap_or(order);
        let block = m.pow(depth);
        let above = order - depth;
        let cancel = Cancel::watched();
        values[..count]
            .par_chunks_mut(block)
            .enumerate()
            .for_each(|(index, out)| {
                if cancel.is_cancelled() {
                    return;
                }
                // the block's root: the path of the block index's digits
                let mut root = Rollout::start(*state);
                for j in (0..above).rev() {
                    if !self.over(&root) {
                        self.advance(&mut root, (index / m.pow(j) % m) as u8);
                    }
                }
                // its tree, then the tails of zeros
                let level = self.prefix_tree(root, depth as usize);
                self.finish(out, |j| level[j], |_, _| 0);
            });
        cancel.give_up_if_cancelled();
        values
    }

    /// S at the nodes k / M^order for k in `first..=last` (a zoomed window), as [l, S].
    pub fn node_values_between(
        &self,
        state: &S::State,
        order: u32,
        first: u64,
        last: u64,
    ) -> Vec<[f64; 2]> {
        let m = self.actions();
        let intervals = u64::from(m).pow(order) as f64;
        let values = self.batch((last - first) as usize + 1, |i| {
            (Life::node(m, first + i as u64, order), *state)
        });
        values
            .iter()
            .enumerate()
            .map(|(i, &v)| [(first + i as u64) as f64 / intervals, v])
            .collect()
    }

    /// Theorem 2's (φ_N, ψ_N, x_N) for the first N digits of l from x_0: the life value of
    /// those digits, their discounted cost, and the state they lead to.
    pub fn prefix(&self, life: &Life, state: &S::State, n: usize) -> (f64, f64, S::State) {
        let mut x = *state;
        let mut psi = 0.0;
        let mut discount = 1.0;
        for k in 0..n {
            if self.absorbed(&x) {
                break;
            }
            let (g, next) = self.step(&x, life.digit(k));
            psi += discount * g;
            discount *= self.gamma;
            x = next;
        }
        (life.prefix_value(n), psi, x)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cost::Cost;

    #[test]
    fn a_cancelled_batch_returns_nothing_and_an_uncancelled_one_the_same_values() {
        let model = ScoreLife::new(Cost::Alive, 0.8, 50);
        let state = [0.0, 0.0, 0.01, 0.0];
        let plain = model.node_values(&state, 8);
        let cancel = Cancel::new();
        assert_eq!(
            cancel.watch(|| model.node_values(&state, 8)),
            Some(plain.clone())
        );
        // asked to stop after a first batch: the next one gives up, nothing comes back
        let stopped = cancel.watch(|| {
            let first = model.node_values(&state, 8);
            assert_eq!(first, plain, "a batch before the cancel runs to its end");
            cancel.cancel();
            model.node_values(&state, 12)
        });
        assert_eq!(stopped, None);
        // outside a watch, or watched by a token nobody sets, nothing is polled
        assert_eq!(model.node_values(&state, 8), plain);
        assert_eq!(
            Cancel::NEVER.watch(|| model.node_values(&state, 8)),
            Some(plain)
        );
        // a real panic is still a panic
        let caught = std::panic::catch_unwind(|| Cancel::new().watch(|| panic!("boom")));
        assert!(caught.is_err());
    }
}
