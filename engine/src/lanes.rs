//! Rollouts side by side. One rollout is a chain of dependent libm calls and divisions; `LANES`
//! independent ones advanced together keep the CPU busy and put their arithmetic in vector
//! registers. Each lane does exactly the operations of [`ScoreLife::score`] in its order, so
//! every value is the one a lone rollout gives.

use crate::coords::MAX_DIM;
use crate::cost::Cost;
use crate::score::ScoreLife;
use crate::system::System;

/// Rollouts advanced together when they all run to the horizon.
const LANES: usize = 4;
/// Rollouts advanced together when they end at different steps (fewer: each lane's
/// bookkeeping costs more than its share of the overlap gains).
const REFILLED_LANES: usize = 2;
/// The same for a system whose rollouts seldom end before the horizon, where the
/// bookkeeping is seldom done.
const WIDE_REFILLED_LANES: usize = 4;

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

impl<S: System> ScoreLife<S> {
    /// Whether S adds nothing more to this rollout: the horizon is reached or the state is
    /// absorbing (the test at the top of `score`'s loop).
    #[inline]
    pub(crate) fn over(&self, rollout: &Rollout<S::State>) -> bool {
        rollout.k >= self.horizon || self.absorbed(&rollout.state)
    }

    /// One step of a rollout with `action` (the body of `score`'s loop).
    #[inline]
    pub(crate) fn advance(&self, rollout: &mut Rollout<S::State>, action: u8) {
        let (g, next) = self.step(&rollout.state, action);
        rollout.total += rollout.discount * g;
        rollout.discount *= self.gamma;
        rollout.state = next;
        rollout.k += 1;
    }

    /// `out[j]` = S of rollout `start(j)` carried on to the end with the digits
    /// `digit(j, k)`, for every j. The kernels take the lanes' transition and stage costs
    /// as a closure, so the cost's kind is decided once here, not at every step.
    pub(crate) fn finish(
        &self,
        out: &mut [f64],
        start: impl Fn(usize) -> Rollout<S::State>,
        digit: impl Fn(usize, usize) -> u8,
    ) {
        let system = &self.system;
        match self.cost {
            Cost::Quadratic { q } => {
                // the weights as an array cut to the state's length, which the compiler
                // knows for the system: the cost's form is chosen once, not at each step
                let w = q.to_array::<MAX_DIM>();
                self.finish_in_step(out, start, digit, |states, actions| {
                    system.step_lanes(states, actions);
                    states.map(|x| {
                        let x = x.as_ref();
                        Cost::quadratic(&w[..x.len()], x)
                    })
                })
            }
            // no state is absorbing: every rollout runs to the horizon
            Cost::Alive if !system.can_terminate() => {
                self.finish_in_step(out, start, digit, |states, actions| {
                    system.step_lanes(states, actions);
                    [Cost::ALIVE; LANES]
                })
            }
            Cost::Reward if !system.can_terminate() => {
                self.finish_in_step(out, start, digit, |states, actions| {
                    system.transition_lanes(states, actions).0.map(|r| -r)
                })
            }
            Cost::Alive | Cost::Reward => {
                let reward = matches!(self.cost, Cost::Reward);
                if system.seldom_terminates() {
                    self.finish_refilled::<WIDE_REFILLED_LANES>(out, start, digit, reward)
                } else {
                    self.finish_refilled::<REFILLED_LANES>(out, start, digit, reward)
                }
            }
        }
    }

    /// Rollouts that all run to the horizon: groups of `LANES` that have taken the same
    /// number of steps share their step counter and discount (the same product either way).
    /// `transition` steps the lanes and gives each one's stage cost.
    fn finish_in_step(
        &self,
        out: &mut [f64],
        start: impl Fn(usize) -> Rollout<S::State>,
        digit: impl Fn(usize, usize) -> u8,
        transition: impl Fn(&mut [S::State; LANES], &[u8; LANES]) -> [f64; LANES],
    ) {
        for (group, out) in out.chunks_mut(LANES).enumerate() {
            let first = group * LANES;
            let n = out.len();
            // a short last group repeats its last rollout in the spare lanes
            let rollouts: [Rollout<S::State>; LANES] =
                std::array::from_fn(|i| start(first + i.min(n - 1)));
            let lead = rollouts[0];
            let together = rollouts
                .iter()
                .all(|r| r.k == lead.k && r.discount.to_bits() == lead.discount.to_bits());
            if !together {
                for (i, value) in out.iter_mut().enumerate() {
                    let mut r = rollouts[i];
                    while !self.over(&r) {
                        let action = digit(first + i, r.k);
                        self.advance(&mut r, action);
                    }
                    *value = r.total;
                }
                continue;
            }
            let mut states = rollouts.map(|r| r.state);
            let mut totals = rollouts.map(|r| r.total);
            let mut discount = lead.discount;
            for k in lead.k..self.horizon {
                let actions: [u8; LANES] = std::array::from_fn(|i| digit(first + i.min(n - 1), k));
                let costs = transition(&mut states, &actions);
                for i in 0..LANES {
                    totals[i] += discount * costs[i];
                }
                discount *= self.gamma;
            }
            out.copy_from_slice(&totals[..n]);
        }
    }

    /// Rollouts that end at different steps (absorbed), `L` at a time: a lane whose rollout
    /// ends takes the next one, so every lane keeps working until the last rollouts. The
    /// stage cost is the reward's (`reward`) or the alive cost's.
    fn finish_refilled<const L: usize>(
        &self,
        out: &mut [f64],
        start: impl Fn(usize) -> Rollout<S::State>,
        digit: impl Fn(usize, usize) -> u8,
        reward: bool,
    ) {
        const IDLE: usize = usize::MAX;
        let count = out.len();
        if count == 0 {
            return;
        }
        let first = start(0);
        let mut next = 0;
        let mut job = [IDLE; L];
        let mut states = [first.state; L];
        let mut totals = [0.0; L];
        let mut discounts = [1.0; L];
        let mut ks = [0; L];
        let mut ended: [bool; L];
        loop {
            // an idle lane takes the next rollout that is not over already
            for i in 0..L {
                while job[i] == IDLE && next < count {
                    let r = start(next);
                    if self.over(&r) {
                        out[next] = r.total;
                    } else {
                        job[i] = next;
                        (states[i], totals[i], discounts[i], ks[i]) =
                            (r.state, r.total, r.discount, r.k);
                    }
                    next += 1;
                }
            }
            let Some(busy) = job.iter().position(|&j| j != IDLE) else {
                return;
            };
            // idle lanes step a copy of a busy one (dropped after)
            for i in 0..L {
                if job[i] == IDLE {
                    (job[i], states[i], ks[i]) = (IDLE, states[busy], ks[busy]);
                }
            }
            // every lane steps until a rollout ends
            loop {
                let actions = std::array::from_fn(|i| {
                    if job[i] == IDLE {
                        0
                    } else {
                        digit(job[i], ks[i])
                    }
                });
                let costs = if reward {
                    let rewards;
                    (rewards, ended) = self.system.transition_lanes(&mut states, &actions);
                    rewards.map(|r| -r)
                } else {
                    self.system.step_lanes(&mut states, &actions);
                    ended = states.map(|x| self.system.terminated(&x));
                    [Cost::ALIVE; L]
                };
                for i in 0..L {
                    totals[i] += discounts[i] * costs[i];
                    discounts[i] *= self.gamma;
                    ks[i] += 1;
                }
                let mut any = false;
                for i in 0..L {
                    any |= (ks[i] >= self.horizon) | ended[i];
                }
                if any {
                    break;
                }
            }
            // both costs stop at termination, so a terminated state is absorbing
            for i in 0..L {
                if job[i] != IDLE && (ks[i] >= self.horizon || ended[i]) {
                    out[job[i]] = totals[i];
                    job[i] = IDLE;
                }
            }
        }
    }
}
