//! When a rollout may stop before its horizon with the bits of the whole: the rules the
//! lone rollout of [`crate::score::ScoreLife::score`] and the lanes of `lanes` both apply, at
//! the same steps, so that every value is the one a rollout run to its horizon gives
//! (docs/design.md §3).

use crate::cost::Cost;
use crate::system::System;

/// [`settled`]'s allowance for the rounding of the products d·g and of its own.
const SETTLE_MARGIN: f64 = 1.0 + 1.0 / (1u64 << 50) as f64;

/// Whether no later term of a rollout can change its total: each is fl(d·g) with
/// d <= `discount` (the discounts only shrink) and |g| <= `bound`, so below half the spacing
/// of the doubles next to the total, and adding it rounds back to the total. Stopping there
/// gives the bits of the rollout run to its horizon. A zero or NaN total never settles.
#[inline(always)]
pub(crate) fn settled(total: f64, discount: f64, bound: f64) -> bool {
    discount * (bound * SETTLE_MARGIN) < half_spacing(total)
}

/// Half the spacing below |total| (the smaller of the two around it): a term below it rounds
/// away when added to the total. NaN for a zero or NaN total, which then never settles.
#[inline(always)]
fn half_spacing(total: f64) -> f64 {
    let t = total.abs();
    0.5 * (t - f64::from_bits(t.to_bits().wrapping_sub(1)))
}

/// Whether [`settled`] is worth asking: the discounted bound is already tiny beside the
/// total (a cheap test, so the full one runs on the last steps only).
#[inline(always)]
pub(crate) fn near_settled(total: f64, discount: f64, bound: f64) -> bool {
    discount * bound < total.abs() * (1.0 / (1u64 << 45) as f64)
}

/// The most steps before the horizon from which [`settled_under`] is asked: carried much
/// further, the bounds of a fast system grow faster than the discounts shrink (the
/// cart-pole's theta_dot^2 term takes its bound to infinity within some fifty steps; on
/// order-14 nodes at horizon 200 every test from 64 steps failed, every one from 32 held).
pub(crate) const SETTLE_REACH: usize = 32;

/// The step after `k` (of a rollout with this horizon) at which a settle test under a
/// quadratic cost is next worth making: where 32, 16, 8, ... steps remain, so that all the
/// tests together carry bounds at most 63 steps; the horizon after the last.
#[inline(always)]
pub(crate) fn settle_checkpoint(k: usize, horizon: usize) -> usize {
    let remaining = horizon - k;
    if remaining > SETTLE_REACH {
        horizon - SETTLE_REACH
    } else if remaining > 1 {
        // the largest power of two below `remaining`
        horizon - (1 << (usize::BITS - 1 - (remaining - 1).leading_zeros()))
    } else {
        horizon
    }
}

/// Whether the scalar rollout of [`ScoreLife::score`] makes the test with `remaining`
/// steps left: at the same checkpoints.
#[inline(always)]
pub(crate) fn settle_asked(remaining: usize) -> bool {
    remaining <= SETTLE_REACH && remaining.is_power_of_two()
}

/// Whether no later term of `L` rollouts under a quadratic cost with the weights'
/// magnitudes `weights` can change their totals, `remaining` steps before the horizon: the
/// system's [`System::step_bound`]s carried from each state bound each later state, so
/// each later term fl(d·g) is at most fl(d·G) with the same discount d (the same products)
/// and G the cost of the bounds; every one below half the spacing of the doubles next to
/// its total rounds back to it. A zero or NaN total, an unbounded step or a NaN bound never
/// settles. The lanes' bounds are carried side by side, so their chains overlap.
#[inline(never)]
pub(crate) fn settled_under<S: System, const L: usize>(
    system: &S,
    weights: &[f64],
    gamma: f64,
    states: &[S::State; L],
    totals: &[f64; L],
    mut discount: f64,
    remaining: usize,
) -> bool {
    let halves = totals.map(half_spacing);
    let mut bounds = *states;
    for _ in 0..remaining {
        for b in bounds.iter_mut() {
            let Some(next) = system.step_bound(b) else {
                return false;
            };
            *b = next;
        }
        let mut small = true;
        for i in 0..L {
            small &= discount * Cost::quadratic(weights, bounds[i].as_ref()) < halves[i];
        }
        if !small {
            return false;
        }
        discount *= gamma;
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The lanes and the scalar rollout test for a final total at the same steps, 32, 16, ...,
    /// 1 before the horizon, from wherever a rollout starts.
    #[test]
    fn checkpoints_are_the_halving_steps_before_the_horizon() {
        for horizon in [1, 2, 7, 32, 33, 100, 200] {
            for start in 0..horizon {
                let mut lanes = Vec::new();
                let mut k = start;
                while k < horizon {
                    k = settle_checkpoint(k, horizon);
                    if k < horizon {
                        lanes.push(horizon - k);
                    }
                }
                // `score` asks after step k with horizon - k - 1 steps left
                let scalar: Vec<usize> = (start..horizon)
                    .map(|k| horizon - k - 1)
                    .filter(|&r| settle_asked(r))
                    .collect();
                assert_eq!(lanes, scalar, "horizon {horizon}, from step {start}");
            }
        }
        assert_eq!(
            (0..100)
                .map(|k| 100 - k - 1)
                .filter(|&r| settle_asked(r))
                .collect::<Vec<_>>(),
            [32, 16, 8, 4, 2, 1]
        );
    }
}
