//! The Faber–Schauder expansion of order n of a function known at the 2^n + 1 binary nodes.
//!
//! The truncated expansion is exactly the piecewise-linear interpolant of the node values,
//! so it is evaluated level by level (one non-zero hat per level, O(n) per point) and its
//! global minimum sits at a node.

use crate::rng::{Pcg64, uniform01};
use serde::Serialize;

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Faber {
    /// alpha_0 = S(0).
    pub a0: f64,
    /// alpha_1 = S(1) - S(0).
    pub a1: f64,
    /// levels[j][i] = alpha_ij, j = 0..order-1, i = 0..2^j-1.
    pub levels: Vec<Vec<f64>>,
}

/// A minimum found on [0, 1].
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Minimum {
    pub l: f64,
    pub value: f64,
}

/// The paper's Algorithm 3 settings.
pub const PAPER_ETA: f64 = 0.001;
pub const PAPER_DELTA: f64 = 0.01;
pub const PAPER_MAX_ITERATIONS: usize = 6000;
/// The largest f64 below 1: l is kept in [0, 1).
const BELOW_ONE: f64 = 1.0 - f64::EPSILON / 2.0;

/// Which hat of level j covers l, and where l sits in it (t in [0, 1)).
#[inline]
fn hat_index(l: f64, j: usize) -> (usize, f64) {
    let scaled = l * (j as f64).exp2();
    let width = 1usize << j;
    let i = (scaled.floor().max(0.0) as usize).min(width - 1);
    (i, scaled - i as f64)
}

impl Faber {
    /// Coefficients from the node values S(k / 2^order), k = 0..=2^order.
    pub fn from_nodes(values: &[f64]) -> Self {
        let intervals = values.len().saturating_sub(1);
        assert!(
            intervals.is_power_of_two(),
            "{} node values is not 2^n + 1",
            values.len()
        );
        let order = intervals.trailing_zeros() as usize;
        let levels = (0..order)
            .map(|j| {
                let stride = intervals >> j;
                (0..1usize << j)
                    .map(|i| {
                        let (left, right) = (values[i * stride], values[(i + 1) * stride]);
                        values[i * stride + stride / 2] - (left + right) / 2.0
                    })
                    .collect()
            })
            .collect();
        Self {
            a0: values[0],
            a1: values[intervals] - values[0],
            levels,
        }
    }

    pub fn order(&self) -> usize {
        self.levels.len()
    }

    /// The hat e_ij(l) = 2^j(|l - i/2^j| + |l - (i+1)/2^j| - |2l - (2i+1)/2^j|), written out
    /// as the paper defines it.
    pub fn hat(i: usize, j: usize, l: f64) -> f64 {
        let scale = (j as f64).exp2();
        let (left, right, mid) = (
            i as f64 / scale,
            (i + 1) as f64 / scale,
            (2 * i + 1) as f64 / scale,
        );
        scale * ((l - left).abs() + (l - right).abs() - (2.0 * l - mid).abs())
    }

    /// The expansion at l in [0, 1], in O(order).
    pub fn eval(&self, l: f64) -> f64 {
        let mut value = self.a0 + self.a1 * l;
        for (j, level) in self.levels.iter().enumerate() {
            let (i, t) = hat_index(l, j);
            let tent = 1.0 - (2.0 * t - 1.0).abs();
            value += level[i] * tent;
        }
        value
    }

    /// dS/dl by the paper's rule d|al - b|/dl = a at the kink: the slope just right of l.
    pub fn derivative(&self, l: f64) -> f64 {
        let mut slope = self.a1;
        for (j, level) in self.levels.iter().enumerate() {
            let (i, t) = hat_index(l, j);
            let rise = (j as f64 + 1.0).exp2();
            slope += level[i] * if t < 0.5 { rise } else { -rise };
        }
        slope
    }

    /// The `global` optimizer: the smallest node value (ties: smallest l), exactly the
    /// minimum of the piecewise-linear expansion over [0, 1]. Returns the node index too.
    pub fn global_min(values: &[f64]) -> (usize, Minimum) {
        let intervals = (values.len() - 1) as f64;
        let (k, value) =
            values
                .iter()
                .copied()
                .enumerate()
                .fold(
                    (0, f64::INFINITY),
                    |best, (k, v)| if v < best.1 { (k, v) } else { best },
                );
        (
            k,
            Minimum {
                l: k as f64 / intervals,
                value,
            },
        )
    }

    /// The `paper` optimizer, Algorithm 3: gradient descent from a uniform random start,
    /// stopping when the squared gradient falls below delta or the gradient changes sign.
    pub fn paper_min(&self, rng: &mut Pcg64) -> Minimum {
        let mut l = uniform01(rng);
        let mut previous: Option<f64> = None;
        for _ in 0..PAPER_MAX_ITERATIONS {
            let gradient = self.derivative(l);
            if gradient * gradient < PAPER_DELTA {
                break;
            }
            l = (l - PAPER_ETA * gradient).clamp(0.0, BELOW_ONE);
            if previous.is_some_and(|p| p * gradient < 0.0) {
                break;
            }
            previous = Some(gradient);
        }
        Minimum {
            l,
            value: self.eval(l),
        }
    }
}
