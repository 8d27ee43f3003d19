//! Node values on a finite system, where what follows a node's digits depends only on the
//! state they lead to and the steps left: the tail of zeros from each state is stepped once
//! and its terms d_k g(x_k, 0) kept, so a node's tail is a run of additions of stored terms
//! (the very products and sums a lone rollout makes, in its order, so every value keeps its
//! bits). At CliffWalking's order 12 that is 16.8 million nodes without a table lookup in
//! their tails.

use crate::cancel::Cancel;
use crate::coords::Coords;
use crate::finite::Table;
use crate::score::ScoreLife;
use crate::system::System;
use rayon::prelude::*;

/// A block's scratch for grouping its leaves by state: each group's first index, the
/// leaves' sums in group order, and where each came from.
type Groups = (Vec<usize>, Vec<f64>, Vec<u32>);
/// Nodes a rayon task takes: a subtree of the digits.
const BLOCK: usize = 4096;

/// A node part way through its digits: the state reached and the cost so far.
#[derive(Debug, Clone, Copy)]
struct Walk {
    state: u32,
    total: f64,
}

impl<S: System> ScoreLife<S> {
    /// S at the M^order + 1 nodes of a finite system (`order` at most the horizon): the
    /// values of [`ScoreLife::node_values`], bit for bit.
    pub(crate) fn table_node_values(
        &self,
        table: &Table,
        state: &S::State,
        order: u32,
    ) -> Vec<f64> {
        let m = usize::from(self.actions());
        let n = order as usize;
        let states = table.states();
        let typed = |s: usize| self.system.state(&Coords::of([s as f64]));
        // g(s, a), whether s absorbs, and the discount of each step, as a rollout has them
        let mut cost = vec![0.0; states * m];
        let mut absorbed = vec![false; states];
        for s in 0..states {
            absorbed[s] = self.absorbed(&typed(s));
            for a in 0..m {
                cost[s * m + a] = self.step(&typed(s), a as u8).0;
            }
        }
        let mut discounts = Vec::with_capacity(self.horizon + 1);
        let mut d = 1.0;
        for _ in 0..=self.horizon {
            discounts.push(d);
            d *= self.gamma;
        }
        // each state's tail of zeros from step n: its terms, 0 once it is absorbed
        let width = self.horizon - n;
        let mut tails = vec![0.0; states * width];
        for s in 0..states {
            let mut x = s;
            for (j, term) in tails[s * width..(s + 1) * width].iter_mut().enumerate() {
                if absorbed[x] {
                    break;
                }
                *term = discounts[n + j] * cost[x * m];
                x = table.outcome(x, 0).next as usize;
            }
        }
        let start = (state.as_ref()[0] as usize).min(states - 1);
        let walk = |w: &mut Walk, k: usize, a: usize| {
            let s = w.state as usize;
            if !absorbed[s] {
                w.total += discounts[k] * cost[s * m + a];
                w.state = table.outcome(s, a as u8).next;
            }
        };

        let count = m.pow(order);
        let mut values = vec![0.0; count + 1];
        values[count] = self.score(
            &crate::life::Life::node(m as u8, count as u64, order),
            state,
        );
        // a block is the subtree below the first `above` digits
        let depth = (0..=order).find(|&d| m.pow(d) >= BLOCK).unwrap_or(order);
        let above = (order - depth) as usize;
        let cancel = Cancel::watched();
        values[..count]
            .par_chunks_mut(m.pow(depth))
            .enumerate()
            .for_each_init(
                || (Vec::new(), Vec::new(), (Vec::new(), Vec::new(), Vec::new())),
                |(level, below, groups): &mut (Vec<Walk>, Vec<Walk>, Groups), (index, out)| {
                    if cancel.is_cancelled() {
                        return;
                    }
                    let mut root = Walk {
                        state: start as u32,
                        total: 0.0,
                    };
                    for k in 0..above {
                        walk(&mut root, k, index / m.pow((above - 1 - k) as u32) % m);
                    }
                    level.clear();
                    level.push(root);
                    for k in above..n {
                        below.clear();
                        for parent in level.iter() {
                            for a in 0..m {
                                let mut child = *parent;
                                walk(&mut child, k, a);
                                below.push(child);
                            }
                        }
                        std::mem::swap(level, below);
                    }
                    // the leaves grouped by the state their digits reach (a counting sort):
                    // a group's tails add the same terms, one term to the whole group at a
                    // time, which the CPU does in vector registers
                    let (start, sums, from) = groups;
                    start.clear();
                    start.resize(states + 1, 0);
                    for leaf in level.iter() {
                        start[leaf.state as usize + 1] += 1;
                    }
                    for s in 0..states {
                        start[s + 1] += start[s];
                    }
                    sums.resize(level.len(), 0.0);
                    from.resize(level.len(), 0);
                    let mut next = start.clone();
                    for (k, leaf) in level.iter().enumerate() {
                        let at = &mut next[leaf.state as usize];
                        sums[*at] = leaf.total;
                        from[*at] = k as u32;
                        *at += 1;
                    }
                    for s in 0..states {
                        let group = &mut sums[start[s]..start[s + 1]];
                        if group.is_empty() || absorbed[s] {
                            continue;
                        }
                        for &term in &tails[s * width..(s + 1) * width] {
                            for total in group.iter_mut() {
                                *total += term;
                            }
                        }
                    }
                    for (sum, &k) in sums.iter().zip(from.iter()) {
                        out[k as usize] = *sum;
                    }
                },
            );
        cancel.give_up_if_cancelled();
        values
    }
}
