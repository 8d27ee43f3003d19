//! The Faber–Schauder expansion of order n of a function known at the M^n + 1 nodes k / M^n.
//!
//! The truncated expansion is exactly the piecewise-linear interpolant of the node values,
//! written in a hierarchical hat basis: level j adds the (M - 1) M^j nodes of the grid
//! M^-(j+1) that are not on the grid M^-j, each with a hat of height 1 and half-width
//! M^-(j+1). It is evaluated level by level (at most two non-zero hats a level, O(n) per
//! point) and its global minimum sits at a node. For M = 2 these are the paper's e_ij.
//!
//! The coefficients, the O(order) evaluation and both optimizers: docs/design.md §4 and §5.

use crate::rng::{Pcg64, uniform01};
use serde::Serialize;

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Faber {
    /// M: the grid of level j is M^-(j+1) (not written: `params.actions` says it).
    #[serde(skip)]
    pub base: u8,
    /// alpha_0 = S(0).
    pub a0: f64,
    /// alpha_1 = S(1) - S(0).
    pub a1: f64,
    /// levels[j]: the (M - 1) M^j coefficients of level j, left to right; the one of the
    /// node (i M + r) / M^(j+1) (r = 1..M-1) is at i (M - 1) + r - 1.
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

/// Where l sits at one level: the parent interval i (of width M^-j), the local coordinate
/// u = M (l M^j - i) in [0, M] and the fine cell r0 = floor(u) clamped to 0..M-1. The hats
/// that can be non-zero there are those of the nodes r0 and r0 + 1 (when in 1..M-1).
#[derive(Debug, Clone, Copy)]
struct Place {
    parent: usize,
    u: f64,
    cell: usize,
}

/// Places l on every level, coarse to fine (the scale M^j kept as an exact integer).
fn places(l: f64, base: u8, order: usize) -> impl Iterator<Item = Place> {
    let m = usize::from(base);
    let mf = f64::from(base);
    let mut width = 1usize;
    (0..order).map(move |_| {
        let scaled = l * width as f64;
        let parent = (scaled.floor().max(0.0) as usize).min(width - 1);
        let u = mf * (scaled - parent as f64);
        let cell = (u.floor().max(0.0) as usize).min(m - 1);
        width *= m;
        Place { parent, u, cell }
    })
}

impl Faber {
    /// Coefficients from the node values S(k / M^order), k = 0..=M^order.
    pub fn from_nodes(base: u8, values: &[f64]) -> Self {
        let m = usize::from(base);
        let intervals = values.len().saturating_sub(1);
        let mut order = 0;
        let mut count = 1usize;
        while count < intervals {
            count *= m;
            order += 1;
        }
        assert!(
            intervals > 0 && count == intervals,
            "{} node values is not {base}^n + 1",
            values.len()
        );
        let mf = base as f64;
        let levels = (0..order)
            .map(|j| {
                // node indices: a parent interval spans `stride` nodes, a fine cell `step`
                let stride = intervals / m.pow(j as u32);
                let step = stride / m;
                (0..m.pow(j as u32))
                    .flat_map(|i| {
                        let (left, right) = (values[i * stride], values[(i + 1) * stride]);
                        (1..m).map(move |r| {
                            let between = (left * (m - r) as f64 + right * r as f64) / mf;
                            values[i * stride + r * step] - between
                        })
                    })
                    .collect()
            })
            .collect();
        Self {
            base,
            a0: values[0],
            a1: values[intervals] - values[0],
            levels,
        }
    }

    pub fn order(&self) -> usize {
        self.levels.len()
    }

    /// The hat of coefficient `index` of level j (node c, half-width h = M^-(j+1)) in the
    /// paper's form (|l - (c - h)| + |l - (c + h)| - |2l - 2c|) / 2h; for M = 2 this is
    /// e_ij(l) = 2^j (|l - i/2^j| + |l - (i+1)/2^j| - |2l - (2i+1)/2^j|).
    pub fn hat(base: u8, index: usize, j: usize, l: f64) -> f64 {
        let m = usize::from(base);
        let node = index / (m - 1) * m + index % (m - 1) + 1;
        let fine = (m as f64).powi(j as i32 + 1);
        let (left, right, twice) = (
            (node - 1) as f64 / fine,
            (node + 1) as f64 / fine,
            (2 * node) as f64 / fine,
        );
        fine / 2.0 * ((l - left).abs() + (l - right).abs() - (2.0 * l - twice).abs())
    }

    /// The hats of level j that can be non-zero at a place: (coefficient index, r).
    #[inline]
    fn near(&self, place: Place) -> impl Iterator<Item = (usize, usize)> {
        let m = usize::from(self.base);
        let base_index = place.parent * (m - 1);
        [place.cell, place.cell + 1]
            .into_iter()
            .filter(move |&r| (1..m).contains(&r))
            .map(move |r| (base_index + r - 1, r))
    }

    /// The expansion at l in [0, 1], in O(order).
    pub fn eval(&self, l: f64) -> f64 {
        let mut value = self.a0 + self.a1 * l;
        for (level, place) in self.levels.iter().zip(places(l, self.base, self.order())) {
            for (index, r) in self.near(place) {
                let tent = 1.0 - (place.u - r as f64).abs();
                value += level[index] * tent;
            }
        }
        value
    }

    /// dS/dl by the paper's rule d|al - b|/dl = a at the kink: the slope just right of l.
    pub fn derivative(&self, l: f64) -> f64 {
        let mut slope = self.a1;
        let mut rise = f64::from(self.base);
        for (level, place) in self.levels.iter().zip(places(l, self.base, self.order())) {
            for (index, r) in self.near(place) {
                slope += level[index] * if place.u < r as f64 { rise } else { -rise };
            }
            rise *= f64::from(self.base);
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
