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
    /// `digit(j, k)`, for every j. The kernels take the stage cost as a closure, so its
    /// kind is decided once here, not at every step.
    pub(crate) fn finish(
        &self,
        out: &mut [f64],
        start: impl Fn(usize) -> Rollout<S::State>,
        digit: impl Fn(usize, usize) -> u8,
    ) {
        match self.cost {
            Cost::Quadratic { q } => {
                // the weights as an array cut to the state's length, which the compiler
                // knows for the system: the cost's form is chosen once, not at each step
                let w = q.to_array::<MAX_DIM>();
                self.finish_in_step(out, start, digit, |_, _, x| {
                    let x = x.as_ref();
                    Cost::quadratic(&w[..x.len()], x)
                })
            }
            Cost::Alive => self.finish_refilled(out, start, digit, |_, _, _| Cost::ALIVE),
            Cost::Reward => self.finish_refilled(out, start, digit, |x, a, next| {
                -self.system.reward(x, a, next)
            }),
        }
    }

    /// Rollouts that all run to the horizon: groups of `LANES` that have taken the same
    /// number of steps share their step counter and discount (the same product either way).
    fn finish_in_step(
        &self,
        out: &mut [f64],
        start: impl Fn(usize) -> Rollout<S::State>,
        digit: impl Fn(usize, usize) -> u8,
        stage: impl Fn(&S::State, u8, &S::State) -> f64,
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
                let before = states;
                self.system.step_lanes(&mut states, &actions);
                for i in 0..LANES {
                    totals[i] += discount * stage(&before[i], actions[i], &states[i]);
                }
                discount *= self.gamma;
            }
            out.copy_from_slice(&totals[..n]);
        }
    }

    /// Rollouts that end at different steps (absorbed): a lane whose rollout ends takes the
    /// next one, so every lane keeps working until the last rollouts.
    fn finish_refilled(
        &self,
        out: &mut [f64],
        start: impl Fn(usize) -> Rollout<S::State>,
        digit: impl Fn(usize, usize) -> u8,
        stage: impl Fn(&S::State, u8, &S::State) -> f64,
    ) {
        const IDLE: usize = usize::MAX;
        let count = out.len();
        if count == 0 {
            return;
        }
        let first = start(0);
        let mut next = 0;
        let mut job = [IDLE; REFILLED_LANES];
        let mut states = [first.state; REFILLED_LANES];
        let mut totals = [0.0; REFILLED_LANES];
        let mut discounts = [1.0; REFILLED_LANES];
        let mut ks = [0; REFILLED_LANES];
        loop {
            // an idle lane takes the next rollout that is not over already
            for i in 0..REFILLED_LANES {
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
            for i in 0..REFILLED_LANES {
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
                let before = states;
                self.system.step_lanes(&mut states, &actions);
                for i in 0..REFILLED_LANES {
                    totals[i] += discounts[i] * stage(&before[i], actions[i], &states[i]);
                    discounts[i] *= self.gamma;
                    ks[i] += 1;
                }
                let mut ended = false;
                for i in 0..REFILLED_LANES {
                    ended |= (ks[i] >= self.horizon) | self.system.terminated(&states[i]);
                }
                if ended {
                    break;
                }
            }
            for i in 0..REFILLED_LANES {
                if job[i] != IDLE && (ks[i] >= self.horizon || self.absorbed(&states[i])) {
                    out[job[i]] = totals[i];
                    job[i] = IDLE;
                }
            }
        }
    }
}
