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
    /// `levels[j]`: the (M - 1) M^j coefficients of level j, left to right; the one of the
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
                let parents = m.pow(j as u32);
                let (stride, step) = (intervals / parents, intervals / parents / m);
                let mut level = Vec::with_capacity(parents * (m - 1));
                for i in 0..parents {
                    let (left, right) = (values[i * stride], values[(i + 1) * stride]);
                    for r in 1..m {
                        let between = (left * (m - r) as f64 + right * r as f64) / mf;
                        level.push(values[i * stride + r * step] - between);
                    }
                }
                level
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

    /// Visits the hats that can be non-zero at l, level by level: `visit(j, index, r, u)`
    /// for coefficient `index` of level j, the hat of the node r (1..M-1) of the parent
    /// interval i = floor(l M^j) (clamped into 0..M^j), where l sits at the local coordinate
    /// u = M (l M^j - i) in [0, M]; the hats there are those of the nodes floor(u) and
    /// floor(u) + 1 (one a level for M = 2). The scale M^j is kept as an exact integer.
    #[inline]
    fn visit_hats(&self, l: f64, mut visit: impl FnMut(usize, usize, usize, f64)) {
        let m = usize::from(self.base);
        let mf = f64::from(self.base);
        let (mut scale, mut last) = (1.0f64, 0usize);
        for j in 0..self.levels.len() {
            let scaled = l * scale;
            let parent = (scaled.floor().max(0.0) as usize).min(last);
            let u = mf * (scaled - parent as f64);
            if m == 2 {
                visit(j, parent, 1, u);
            } else {
                let cell = (u.floor().max(0.0) as usize).min(m - 1);
                let first = parent * (m - 1);
                if cell >= 1 {
                    visit(j, first + cell - 1, cell, u);
                }
                if cell + 1 < m {
                    visit(j, first + cell, cell + 1, u);
                }
            }
            scale *= mf;
            last = last * m + m - 1;
        }
    }

    /// The expansion at l in [0, 1], in O(order).
    pub fn eval(&self, l: f64) -> f64 {
        let mut value = self.a0 + self.a1 * l;
        self.visit_hats(l, |j, index, r, u| {
            let tent = 1.0 - (u - r as f64).abs();
            value += self.levels[j][index] * tent;
        });
        value
    }

    /// dS/dl by the paper's rule d|al - b|/dl = a at the kink: the slope just right of l.
    pub fn derivative(&self, l: f64) -> f64 {
        let mf = f64::from(self.base);
        let mut slope = self.a1;
        // the slope of a level-j hat is M^(j+1)
        let mut rise = mf;
        let mut level = 0;
        self.visit_hats(l, |j, index, r, u| {
            if level < j {
                rise *= mf;
                level = j;
            }
            slope += self.levels[j][index] * if u < r as f64 { rise } else { -rise };
        });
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
