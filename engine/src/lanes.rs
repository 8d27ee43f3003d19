//! Rollouts side by side. One rollout is a chain of dependent libm calls and divisions; `LANES`
//! independent ones advanced together keep the CPU busy and put their arithmetic in vector
//! registers. Each lane does exactly the operations of [`ScoreLife::score`] in its order, so
//! every value is the one a lone rollout gives. A rollout whose later terms can no longer change
//! its total stops there (`settle`; docs/design.md §3), with the same bits.

use crate::coords::MAX_DIM;
use crate::cost::Cost;
use crate::score::{Rollout, ScoreLife};
use crate::settle::{near_settled, settle_checkpoint, settled, settled_under};
use crate::system::System;

/// Rollouts advanced together when they all run to the horizon.
const LANES: usize = 4;
/// Rollouts advanced together when they end at different steps (fewer: each lane's
/// bookkeeping costs more than its share of the overlap gains).
const REFILLED_LANES: usize = 2;
/// The same for a system whose rollouts seldom end before the horizon, where the
/// bookkeeping is seldom done.
const WIDE_REFILLED_LANES: usize = 4;

/// The test [`ScoreLife::finish_in_step`] makes at its checkpoints: whether the lanes'
/// states, totals and next discount, this many steps before the horizon, are final.
type SettledAt<X> = fn(&[X; LANES], &[f64; LANES], f64, usize) -> bool;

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
                let transition = |states: &mut [S::State; LANES], actions: &[u8; LANES]| {
                    system.step_lanes(states, actions);
                    states.map(|x| {
                        let x = x.as_ref();
                        Cost::quadratic(&w[..x.len()], x)
                    })
                };
                // asked at the checkpoints only (`settle_checkpoint`), where gamma <= 1
                let settled_at = self.quadratic_weight_magnitudes().map(|m| {
                    move |states: &[S::State; LANES], totals: &[f64; LANES], discount, remaining| {
                        let m = &m[..states[0].as_ref().len()];
                        settled_under(system, m, self.gamma, states, totals, discount, remaining)
                    }
                });
                self.finish_in_step(out, start, digit, transition, |_, _| false, settled_at)
            }
            // no state is absorbing: every rollout runs to the horizon
            Cost::Alive if !system.can_terminate() => self.finish_in_step(
                out,
                start,
                digit,
                |states, actions| {
                    system.step_lanes(states, actions);
                    [Cost::ALIVE; LANES]
                },
                |totals, discount| self.settled_lanes(totals, discount),
                None::<SettledAt<S::State>>,
            ),
            Cost::Reward if !system.can_terminate() => self.finish_in_step(
                out,
                start,
                digit,
                |states, actions| system.transition_lanes(states, actions).0.map(|r| -r),
                |totals, discount| self.settled_lanes(totals, discount),
                None::<SettledAt<S::State>>,
            ),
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

    /// Whether every lane's total is final under a bounded stage cost ([`settled`]), the
    /// cheap test on one lane first.
    #[inline(always)]
    fn settled_lanes(&self, totals: &[f64; LANES], discount: f64) -> bool {
        self.later_cost_bound().is_some_and(|b| {
            near_settled(totals[0], discount, b) && totals.iter().all(|&t| settled(t, discount, b))
        })
    }

    /// Rollouts that all run to the horizon: groups of `LANES` that have taken the same
    /// number of steps share their step counter and discount (the same product either way).
    /// `transition` steps the lanes and gives each one's stage cost. Whether no later term
    /// can change any lane's total is asked of `settled` after every step (a cheap test of
    /// the totals), and of `settled_at` at the [`settle_checkpoint`]s only: an opaque call
    /// inside the step loop would slow every step.
    fn finish_in_step<T>(
        &self,
        out: &mut [f64],
        start: impl Fn(usize) -> Rollout<S::State>,
        digit: impl Fn(usize, usize) -> u8,
        transition: impl Fn(&mut [S::State; LANES], &[u8; LANES]) -> [f64; LANES],
        settled: impl Fn(&[f64; LANES], f64) -> bool,
        settled_at: Option<T>,
    ) where
        T: Fn(&[S::State; LANES], &[f64; LANES], f64, usize) -> bool,
    {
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
            let mut k = lead.k;
            'rollout: while k < self.horizon {
                let pause = match &settled_at {
                    Some(_) => settle_checkpoint(k, self.horizon),
                    None => self.horizon,
                };
                while k < pause {
                    let mut actions = [0u8; LANES];
                    for (i, action) in actions.iter_mut().enumerate() {
                        *action = digit(first + i.min(n - 1), k);
                    }
                    let costs = transition(&mut states, &actions);
                    for i in 0..LANES {
                        totals[i] += discount * costs[i];
                    }
                    discount *= self.gamma;
                    k += 1;
                    if settled(&totals, discount) {
                        break 'rollout;
                    }
                }
                if let Some(settled_at) = &settled_at
                    && k < self.horizon
                    && settled_at(&states, &totals, discount, self.horizon - k)
                {
                    break;
                }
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
        let mut done = [false; L];
        let bound = self.later_cost_bound().unwrap_or(f64::INFINITY);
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
            // idle lanes step a copy of a busy one (dropped after; its total too, so that
            // a settled old total does not end every step)
            for i in 0..L {
                if job[i] == IDLE {
                    (states[i], ks[i]) = (states[busy], ks[busy]);
                    (totals[i], discounts[i]) = (totals[busy], discounts[busy]);
                }
            }
            // every lane steps until a rollout ends
            let mut steps = 0u32;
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
                // settling is asked every 8 steps (a later stop gives the same bits); an
                // infinite bound never settles
                steps += 1;
                let ask = steps.is_multiple_of(8);
                let mut any = false;
                for i in 0..L {
                    let settled = ask && settled(totals[i], discounts[i], bound);
                    done[i] = (ks[i] >= self.horizon) | ended[i] | settled;
                    any |= done[i];
                }
                if any {
                    break;
                }
            }
            // both costs stop at termination, so a terminated state is absorbing
            for i in 0..L {
                if job[i] != IDLE && done[i] {
                    out[job[i]] = totals[i];
                    job[i] = IDLE;
                }
            }
        }
    }
}
