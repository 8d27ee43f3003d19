//! Dynamic programming on a finite system, the optimum the Score-life claims are checked
//! against: V* by value iteration, the greedy policy pi*, and the life values of a
//! deterministic policy by the paper's §3.2 (L = A L + C, solved with nalgebra's LU).
//!
//! The rules as decided: docs/design.md §16.

use crate::cost::Cost;
use crate::finite::{Table, Tabular};
use crate::life::Life;
use nalgebra::{DMatrix, DVector};
use serde::Serialize;
use std::sync::{Arc, Mutex, PoisonError};

/// Value iteration stops after this many sweeps if it has not reached its fixed point.
pub const MAX_SWEEPS: usize = 1_000_000;

/// The optimum of a finite system under a cost and a discount.
#[derive(Debug, Clone, PartialEq)]
pub struct Dp {
    /// V*(s), the fixed point of value iteration.
    pub value: Vec<f64>,
    /// pi*(s), greedy under V* (the lowest of equal actions; 0 at a terminal state).
    pub policy: Vec<u8>,
    /// l_pi*(s): the life value whose digits are pi*'s actions from s (§3.2); None on a
    /// stochastic table, where a policy is no one action sequence.
    pub life: Option<Vec<f64>>,
    /// Sweeps until V_{k+1} = V_k to the bit.
    pub sweeps: usize,
    /// Whether the fixed point was reached within [`MAX_SWEEPS`].
    pub converged: bool,
    /// g of each table entry, and the discount: what Q is made of.
    costs: Vec<f64>,
    gamma: f64,
}

/// g of every table entry under `cost`, in the table's order (`[i]` for `outcomes[i]`): -r
/// under `reward`, -1 under `alive`, as [`Cost::stage`] gives them.
fn stage_costs(table: &'static Table, cost: Cost) -> Vec<f64> {
    let system = Tabular { table };
    let m = usize::from(table.actions);
    let mut costs = Vec::with_capacity(table.outcomes.len());
    for s in 0..table.states() {
        for a in 0..table.actions {
            let i = s * m + usize::from(a);
            for o in &table.outcomes[table.starts[i] as usize..table.starts[i + 1] as usize] {
                costs.push(match cost {
                    Cost::Reward => -o.reward,
                    Cost::Alive => Cost::ALIVE,
                    Cost::Quadratic { .. } => {
                        cost.stage(&system, &[s as f64], a, &[f64::from(o.next)])
                    }
                });
            }
        }
    }
    costs
}

/// Q(s, a) = sum over gymnasium's list of p (g + gamma V(s')), in list order from its first
/// term, each term with no fused multiply-add; the continuation is 0 where the entry enters
/// a terminal state. A deterministic table's one entry (p = 1) gives g + gamma V(f(s, a)).
#[inline]
fn q(table: &Table, g: &[f64], gamma: f64, v: &[f64], s: usize, a: u8) -> f64 {
    let i = s * usize::from(table.actions) + usize::from(a);
    let (first, last) = (table.starts[i] as usize, table.starts[i + 1] as usize);
    let term = |j: usize| {
        let o = &table.outcomes[j];
        let next = o.next as usize;
        let to_go = if table.terminal[next] {
            0.0
        } else {
            gamma * v[next]
        };
        let value = g[j] + to_go;
        o.p * value
    };
    (first + 1..last).fold(term(first), |sum, j| sum + term(j))
}

/// The action of the smallest Q (the lowest of equal ones) and Q of every action.
fn greedy(table: &Table, g: &[f64], gamma: f64, v: &[f64], s: usize) -> (u8, Vec<f64>) {
    let qs: Vec<f64> = (0..table.actions)
        .map(|a| q(table, g, gamma, v, s, a))
        .collect();
    let best = (1..qs.len()).fold(0, |best, a| if qs[a] < qs[best] { a } else { best });
    (best as u8, qs)
}

/// V* by synchronous value iteration from V_0 = 0: every V_{k+1}(s) = min_a Q(s, a) from
/// V_k (0 at a terminal state), until V_{k+1} = V_k bit for bit. Returns V, the sweeps
/// made and whether the fixed point was reached.
fn value_iteration(table: &Table, g: &[f64], gamma: f64) -> (Vec<f64>, usize, bool) {
    let n = table.states();
    let mut v = vec![0.0; n];
    let mut next = vec![0.0; n];
    for sweep in 1..=MAX_SWEEPS {
        for (s, out) in next.iter_mut().enumerate() {
            *out = if table.terminal[s] {
                0.0
            } else {
                (0..table.actions)
                    .map(|a| q(table, g, gamma, &v, s, a))
                    .fold(f64::INFINITY, f64::min)
            };
        }
        let same = next.iter().zip(&v).all(|(a, b)| a.to_bits() == b.to_bits());
        std::mem::swap(&mut v, &mut next);
        if same {
            return (v, sweep, true);
        }
    }
    (v, MAX_SWEEPS, false)
}

/// V_0, ..., V_n: the first n sweeps of value iteration from V_0 = 0 (as
/// `value_iteration` makes them), V_k(s) being the best k-step cost from s of any
/// feedback policy. The certified search bounds its tails with them.
pub fn sweeps(table: &'static Table, cost: Cost, gamma: f64, n: usize) -> Vec<Vec<f64>> {
    let g = stage_costs(table, cost);
    let mut values = Vec::with_capacity(n + 1);
    values.push(vec![0.0; table.states()]);
    for k in 0..n {
        let v = &values[k];
        let next = (0..table.states())
            .map(|s| {
                if table.terminal[s] {
                    0.0
                } else {
                    (0..table.actions)
                        .map(|a| q(table, &g, gamma, v, s, a))
                        .fold(f64::INFINITY, f64::min)
                }
            })
            .collect();
        values.push(next);
    }
    values
}

/// The largest |g(s, a)| of the table under `cost`.
pub fn largest_cost(table: &'static Table, cost: Cost) -> f64 {
    stage_costs(table, cost)
        .iter()
        .fold(0.0, |largest, g| largest.max(g.abs()))
}

/// pi*(s) = argmin_a Q(s, a) under `v` (ties: the lowest action), 0 at a terminal state.
fn policy(table: &Table, g: &[f64], gamma: f64, v: &[f64]) -> Vec<u8> {
    (0..table.states())
        .map(|s| {
            if table.terminal[s] {
                0
            } else {
                greedy(table, g, gamma, v, s).0
            }
        })
        .collect()
}

/// The §3.2 system of a deterministic policy: A_ij = 1/M where j = f(i, pi(i)) and i is not
/// terminal (one entry a row), C_i = pi(i)/M.
pub fn life_system(table: &Table, policy: &[u8]) -> (DMatrix<f64>, DVector<f64>) {
    let n = table.states();
    let m = f64::from(table.actions);
    let mut a = DMatrix::zeros(n, n);
    let mut c = DVector::zeros(n);
    for i in 0..n {
        if !table.terminal[i] {
            let j = table.outcome(i, policy[i]).next as usize;
            a[(i, j)] += 1.0 / m;
        }
        c[i] = f64::from(policy[i]) / m;
    }
    (a, c)
}

/// The life values of a deterministic policy: L = A L + C solved as (I - A) L = C by LU
/// (None if I - A is singular, which it never is: A's rows sum to 1/M at most).
pub fn policy_life(table: &Table, policy: &[u8]) -> Option<Vec<f64>> {
    let (a, c) = life_system(table, policy);
    let n = table.states();
    let system = DMatrix::identity(n, n) - a;
    system.lu().solve(&c).map(|l| l.iter().copied().collect())
}

impl Dp {
    /// V*, pi* and l_pi* of `table` under `cost` and `gamma`.
    pub fn solve(table: &'static Table, cost: Cost, gamma: f64) -> Self {
        let costs = stage_costs(table, cost);
        let (value, sweeps, converged) = value_iteration(table, &costs, gamma);
        let policy = policy(table, &costs, gamma, &value);
        let life = table
            .deterministic
            .then(|| policy_life(table, &policy).unwrap_or_else(|| vec![f64::NAN; table.states()]));
        Self {
            value,
            policy,
            life,
            sweeps,
            converged,
            costs,
            gamma,
        }
    }

    /// [`Dp::solve`] once a process for each (table, cost, gamma): the curves of every
    /// state, the JSON, the board and the dp controller all ask for the same optimum, and on
    /// Taxi the §3.2 solve takes longer than a curve. The last few are kept.
    pub fn shared(table: &'static Table, cost: Cost, gamma: f64) -> Arc<Self> {
        type Solved = Vec<((usize, Cost, u64), Arc<Dp>)>;
        static SOLVED: Mutex<Solved> = Mutex::new(Vec::new());
        let key = (std::ptr::from_ref(table) as usize, cost, gamma.to_bits());
        let mut solved = SOLVED.lock().unwrap_or_else(PoisonError::into_inner);
        if let Some((_, dp)) = solved.iter().find(|(k, _)| *k == key) {
            return Arc::clone(dp);
        }
        let dp = Arc::new(Self::solve(table, cost, gamma));
        if solved.len() == 8 {
            solved.remove(0);
        }
        solved.push((key, Arc::clone(&dp)));
        dp
    }

    /// Q(s, a) of every action under V*.
    pub fn q_values(&self, table: &Table, s: usize) -> Vec<f64> {
        greedy(table, &self.costs, self.gamma, &self.value, s).1
    }

    /// Why a policy has no life value on this table, where it has none: the reason the
    /// screen gives for a null `dp.life`.
    pub fn no_life_reason(table: &Table) -> Option<&'static str> {
        (!table.deterministic).then_some(
            "no l_π*: on a stochastic table a policy is feedback, not one action sequence",
        )
    }

    /// The steps pi* takes from `s` to a terminal state (None if it never gets there).
    pub fn path_length(&self, table: &Table, s: usize) -> Option<usize> {
        let mut x = s;
        for k in 0..=table.states() {
            if table.terminal[x] {
                return Some(k);
            }
            x = table.outcome(x, self.policy[x]).next as usize;
        }
        None
    }

    /// pi*'s first `n` actions from `s` (0 once a terminal state is reached): the first
    /// `n` digits of l_pi*(s).
    pub fn path(&self, table: &Table, s: usize, n: usize) -> Vec<u8> {
        let mut x = s;
        (0..n)
            .map(|_| {
                let a = self.policy[x];
                if !table.terminal[x] {
                    x = table.outcome(x, a).next as usize;
                }
                a
            })
            .collect()
    }

    /// l_pi*(s) as digits: its first `n` (those a horizon-`n` rollout reads), then 0 for
    /// ever. Exact where the f64 `life[s]` is rounded.
    pub fn life_digits(&self, table: &Table, s: usize, n: usize) -> Life {
        Life::new(table.actions, &self.path(table, s, n), 0)
    }
}

/// The optimum at one state, beside what Score-life finds there.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Here {
    /// l_pi*(x), from the §3.2 solve (None on a stochastic table).
    pub life: Option<f64>,
    /// S(l_pi*(x), x) over the horizon, read from pi*'s own digits (exact where `life` is
    /// rounded to an f64, whose digits can slip past the 53rd bit); None where `life` is.
    pub score: Option<f64>,
    /// V*(x).
    pub value: f64,
}

/// The JSON `dp` object: the optimum at every state and at the current one.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Report {
    pub here: Here,
    pub life: Option<Vec<f64>>,
    pub policy: Vec<u8>,
    pub value: Vec<f64>,
}
