//! min_l S(l, x) itself, certified: branch and bound on the digit prefixes of life values.
//!
//! A prefix p of k digits covers the life values [0.p, 0.p + M^-k], and on every one of them
//! S(p·t, x) = C(p) + gamma^k S_{H-k}(t, x_k(p)) (Theorem 2), C(p) being the rollout's first
//! k terms. A proven lower bound on every (H-k)-step tail from x_k(p) then bounds the whole
//! interval from below, and every complete digit sequence evaluated bounds the minimum from
//! above. The search expands the prefix of the smallest lower bound first and stops once
//! the best value found is within the tolerance of the smallest bound left (certified), or
//! when its budget of expanded prefixes is spent (a bracket, not certified).
//!
//! Every value is computed with the operations of a lone rollout in its order, and every
//! lower bound continues a prefix's running sum the same way: rounding is monotone, so a
//! lower bound is below every rollout value under its prefix bit for bit. The rules as
//! decided: docs/design.md §10.

use crate::cancel::Cancel;
use crate::cost::Cost;
use crate::dp;
use crate::life::Life;
use crate::score::ScoreLife;
use crate::system::System;
use rustc_hash::FxHashMap;
use serde::Serialize;
use std::cmp::Ordering;
use std::collections::hash_map::Entry as Slot;

/// The default absolute gap between the bracket's ends at which a minimum is certified.
pub const DEFAULT_TOLERANCE: f64 = 1e-9;
/// The default number of prefixes a search may expand.
pub const DEFAULT_BUDGET: u64 = 1 << 16;
/// The largest budget a search may be given.
pub const MAX_BUDGET: u64 = 1 << 32;
/// Expanded prefixes between two rollouts of an expanded prefix followed by zeros.
const ZEROS_EVERY: u64 = 64;
/// Expanded prefixes between two looks at the cancellation flag.
const STOP_EVERY: u64 = 1024;

/// How a search is run: its tolerance, its budget and whether prefixes that reach the
/// same state at the same depth dominate each other (always, but for tests that compare).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Search {
    /// The absolute gap upper - lower at which the minimum counts as certified (> 0).
    pub tolerance: f64,
    /// The most prefixes expanded (1..=2^32).
    pub budget: u64,
    /// Theorem-2 dominance: of two prefixes that reach bit-identical states at the same
    /// depth, the one with the larger cost so far is dropped.
    pub dominance: bool,
}

impl Default for Search {
    fn default() -> Self {
        Self {
            tolerance: DEFAULT_TOLERANCE,
            budget: DEFAULT_BUDGET,
            dominance: true,
        }
    }
}

impl Search {
    pub fn new(tolerance: f64, budget: u64) -> Self {
        Self {
            tolerance,
            budget,
            dominance: true,
        }
    }
}

/// What a search found: min S lies in [lower, upper]; `upper` is S at `digits` (a rollout's
/// bits), the best life value among those evaluated.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ScoreMin {
    /// Whether upper - lower <= the tolerance.
    pub certified: bool,
    /// l*'s digits up to the horizon or to the step that terminates its rollout (then
    /// zeros for ever, which S no longer reads).
    pub digits: Vec<u8>,
    /// Prefixes expanded.
    pub expanded: u64,
    /// The f64 nearest l*.
    pub l: f64,
    pub lower: f64,
    pub upper: f64,
    /// S at l*: the same as `upper`.
    pub value: f64,
}

impl ScoreMin {
    /// upper - lower, the width of the bracket.
    pub fn gap(&self) -> f64 {
        self.upper - self.lower
    }
}

/// The bytes a search with this budget may hold at most, for a system whose state takes
/// `state_bytes` (each expansion adds at most M prefixes, each in the arena, the open set
/// and the dominance table), so that a search too large for memory is refused before it
/// starts.
pub fn bytes_needed(budget: u64, actions: u8, state_bytes: usize) -> u64 {
    let node = (state_bytes + 4 * 8 + 2 * 8) as u64;
    let open = 8;
    let table = (state_bytes + 8 + 8 + 8 + 16) as u64;
    let prefixes = budget.saturating_mul(u64::from(actions)).saturating_add(1);
    prefixes.saturating_mul(node + open + table)
}

/// A prefix: the state it reaches, its rollout so far, and where its digits come from.
#[derive(Debug, Clone, Copy)]
struct Prefix<X> {
    state: X,
    /// C(p), the rollout's running sum after `depth` steps.
    total: f64,
    /// gamma^depth as the rollout multiplies it.
    discount: f64,
    /// The sum of the magnitudes of C(p)'s terms (the rounding margin of a table's tails).
    magnitude: f64,
    lower: f64,
    parent: usize,
    depth: usize,
    digit: u8,
}

impl<X: Copy> Prefix<X> {
    /// The empty prefix at `state`.
    fn root(state: X) -> Self {
        Self {
            state,
            total: 0.0,
            discount: 1.0,
            magnitude: 0.0,
            lower: f64::NEG_INFINITY,
            parent: ROOT,
            depth: 0,
            digit: 0,
        }
    }

    /// The prefix one digit longer (its bound not yet set), as a rollout takes the step:
    /// total += d·g, then d *= gamma.
    fn child<S: System<State = X>>(&self, model: &ScoreLife<S>, parent: usize, digit: u8) -> Self {
        let (g, state) = model.step(&self.state, digit);
        let term = self.discount * g;
        Self {
            state,
            total: self.total + term,
            discount: self.discount * model.gamma,
            magnitude: self.magnitude + term.abs(),
            lower: f64::NEG_INFINITY,
            parent,
            depth: self.depth + 1,
            digit,
        }
    }
}

/// A proven lower bound on every n-step tail of S from a state.
enum Tails {
    /// Each step taken costs at least this much (the cost's and system's floor).
    Floor(f64),
    /// A finite system: V_n, the n-th sweep of value iteration from V_0 = 0, for n = 0..=H
    /// (no open-loop sequence beats the best n-step feedback policy), less a rounding
    /// margin; `largest` bounds |g| of every step.
    Sweeps { values: Vec<Vec<f64>>, largest: f64 },
}

impl Tails {
    /// LB(p) = C(p) + gamma^k T_{H-k}(x_k(p)), continued in the rollout's own order.
    fn lower_bound<S: System>(&self, model: &ScoreLife<S>, p: &Prefix<S::State>) -> f64 {
        let remaining = model.horizon - p.depth;
        match self {
            Tails::Floor(b) if *b < 0.0 => {
                // every remaining step taken, each at the floor
                let (mut total, mut discount) = (p.total, p.discount);
                for _ in 0..remaining {
                    total += discount * b;
                    discount *= model.gamma;
                }
                total
            }
            // the next step is sure to be taken (the prefix is open), the later ones not
            Tails::Floor(b) if *b > 0.0 => p.total + p.discount * b,
            Tails::Floor(_) => p.total,
            Tails::Sweeps { values, largest } => {
                let tail = model.system.weigh(&p.state, &values[remaining]);
                let value = p.total + p.discount * tail;
                // the rounding of this sum, of V_n's and of every rollout under p, each at
                // most about 2(H+1) units in the last place of the magnitudes summed
                let steps = (remaining as f64).min(1.0 / (1.0 - model.gamma));
                let magnitudes = p.magnitude + p.discount * largest * steps + value.abs();
                let units = 8.0 * (model.horizon as f64 + 2.0) * f64::EPSILON / 2.0
                    * model.system.rounding_scale();
                value - units * magnitudes * 1.01
            }
        }
    }
}

/// The least cost of a step taken under `cost` on `system`: what a tail's steps add at least.
fn floor<S: System>(system: &S, cost: Cost) -> f64 {
    match cost {
        Cost::Quadratic { q } if q.iter().all(|w| *w >= 0.0) => 0.0,
        Cost::Quadratic { .. } => f64::NEG_INFINITY,
        Cost::Alive => Cost::ALIVE,
        Cost::Reward => system.least_reward_cost(),
    }
}

/// Where l*'s digits come from: a prefix, maybe one digit more (a leaf), then zeros.
#[derive(Debug, Clone, Copy)]
struct Best {
    value: f64,
    prefix: usize,
    last: Option<u8>,
    zeros: usize,
}

/// An open prefix in the heap: its sort keys beside its index, so that ordering reads the
/// arena only to break a tie between prefixes of one bound and one depth.
#[derive(Debug, Clone, Copy)]
struct Entry {
    lower: f64,
    depth: usize,
    index: usize,
}

/// The open prefixes in search order: the smallest lower bound first, then the deepest,
/// then the smallest digits (a binary heap).
struct Open {
    heap: Vec<Entry>,
}

impl Open {
    /// Whether entry `a` comes before entry `b`.
    fn before<X>(arena: &[Prefix<X>], a: &Entry, b: &Entry) -> bool {
        match a.lower.total_cmp(&b.lower) {
            Ordering::Less => true,
            Ordering::Greater => false,
            Ordering::Equal => match a.depth.cmp(&b.depth) {
                Ordering::Greater => true,
                Ordering::Less => false,
                Ordering::Equal => Self::digits_before(arena, a.index, b.index),
            },
        }
    }

    /// Of two prefixes of the same depth, whether `a`'s digits come first: decided at the
    /// first digit where they differ, just below their common ancestor.
    fn digits_before<X>(arena: &[Prefix<X>], mut a: usize, mut b: usize) -> bool {
        if a == b {
            return false;
        }
        while arena[a].parent != arena[b].parent {
            a = arena[a].parent;
            b = arena[b].parent;
        }
        arena[a].digit < arena[b].digit
    }

    fn push<X>(&mut self, arena: &[Prefix<X>], index: usize) {
        let p = &arena[index];
        self.heap.push(Entry {
            lower: p.lower,
            depth: p.depth,
            index,
        });
        let mut i = self.heap.len() - 1;
        while i > 0 {
            let up = (i - 1) / 2;
            if !Self::before(arena, &self.heap[i], &self.heap[up]) {
                break;
            }
            self.heap.swap(i, up);
            i = up;
        }
    }

    fn peek(&self) -> Option<usize> {
        self.heap.first().map(|e| e.index)
    }

    fn pop<X>(&mut self, arena: &[Prefix<X>]) -> Option<usize> {
        let last = self.heap.pop()?;
        if self.heap.is_empty() {
            return Some(last.index);
        }
        let top = std::mem::replace(&mut self.heap[0], last);
        let n = self.heap.len();
        let mut i = 0;
        loop {
            let (l, r) = (2 * i + 1, 2 * i + 2);
            let mut first = i;
            if l < n && Self::before(arena, &self.heap[l], &self.heap[first]) {
                first = l;
            }
            if r < n && Self::before(arena, &self.heap[r], &self.heap[first]) {
                first = r;
            }
            if first == i {
                break;
            }
            self.heap.swap(i, first);
            i = first;
        }
        Some(top.index)
    }
}

/// The bits of a state: a few coordinates in place, a distribution's many boxed.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
enum Bits {
    Short([u64; crate::coords::MAX_DIM]),
    Long(Box<[u64]>),
}

/// The dominance table's key: a depth and the bits of a state.
type Key = (usize, Bits);

fn key<X: AsRef<[f64]>>(depth: usize, state: &X) -> Key {
    let state = state.as_ref();
    if state.len() > crate::coords::MAX_DIM {
        return (
            depth,
            Bits::Long(state.iter().map(|x| x.to_bits()).collect()),
        );
    }
    let mut bits = [0; crate::coords::MAX_DIM];
    for (b, x) in bits.iter_mut().zip(state) {
        *b = x.to_bits();
    }
    (depth, Bits::Short(bits))
}

/// One search in progress.
struct Bnb<'a, S: System> {
    model: &'a ScoreLife<S>,
    search: Search,
    tails: Tails,
    arena: Vec<Prefix<S::State>>,
    open: Open,
    /// The smallest C(p) seen at each (depth, state), and its prefix.
    seen: FxHashMap<Key, (f64, usize)>,
    best: Best,
    /// The smallest lower bound among pruned prefixes.
    pruned: f64,
    expanded: u64,
    /// The last lower bound continued at each depth, by the bits of C(p): under a negative
    /// floor every prefix at a depth is continued by the same terms, so prefixes with one
    /// cost so far (the alive cost's survivors, all of them) share one bound.
    continued: Vec<(u64, f64)>,
}

const ROOT: usize = 0;

impl<S: System> ScoreLife<S> {
    /// min_l S(l, x) by branch and bound, certified to `search.tolerance` unless the
    /// budget runs out first. Sequential, so the same on any number of threads; it checks
    /// the [`crate::cancel::Cancel`] it is watched by every 1,024 expansions.
    pub fn min_score(&self, state: &S::State, search: Search) -> ScoreMin {
        let m = self.actions();
        if self.horizon == 0 || self.absorbed(state) {
            return ScoreMin {
                value: 0.0,
                lower: 0.0,
                upper: 0.0,
                certified: true,
                expanded: 0,
                digits: Vec::new(),
                l: 0.0,
            };
        }
        let tails = self.tails();
        let root = Prefix::root(*state);
        let mut bnb = Bnb {
            model: self,
            search,
            tails,
            arena: vec![root],
            open: Open { heap: Vec::new() },
            seen: FxHashMap::default(),
            best: Best {
                value: f64::INFINITY,
                prefix: ROOT,
                last: None,
                zeros: 0,
            },
            pruned: f64::INFINITY,
            expanded: 0,
            continued: vec![(f64::NAN.to_bits(), f64::NAN); self.horizon + 1],
        };
        bnb.arena[ROOT].lower = bnb.tails.lower_bound(self, &bnb.arena[ROOT]);
        bnb.try_zeros(ROOT);
        bnb.open.push(&bnb.arena, ROOT);
        let (lower, certified) = bnb.run();
        let digits = bnb.digits();
        let upper = bnb.best.value;
        ScoreMin {
            value: upper,
            lower,
            upper,
            certified,
            expanded: bnb.expanded,
            l: Life::new(m, &digits, 0).value(),
            digits,
        }
    }
}

impl<S: System> ScoreLife<S> {
    /// The proven lower bounds on tails the search uses for this function.
    fn tails(&self) -> Tails {
        match self.system.tail_table() {
            Some(table) => {
                let values = dp::sweeps(table, self.cost, self.gamma, self.horizon);
                let largest = dp::largest_cost(table, self.cost);
                Tails::Sweeps { values, largest }
            }
            None => Tails::Floor(floor(&self.system, self.cost)),
        }
    }

    /// LB(p), the search's lower bound on S at every life value whose first digits are
    /// `prefix` (a prefix that ends the rollout or reaches the horizon has its value), from
    /// `state`: below every one of those values, bit for bit.
    pub fn prefix_lower_bound(&self, state: &S::State, prefix: &[u8]) -> f64 {
        let mut p = Prefix::root(*state);
        for &a in prefix {
            if p.depth >= self.horizon || self.absorbed(&p.state) {
                return p.total;
            }
            p = p.child(self, ROOT, a);
        }
        if p.depth >= self.horizon || self.absorbed(&p.state) {
            return p.total;
        }
        self.tails().lower_bound(self, &p)
    }
}

impl<S: System> Bnb<'_, S> {
    /// Expands prefixes until the bracket closes or the budget is spent: (lower, certified).
    fn run(&mut self) -> (f64, bool) {
        let tolerance = self.search.tolerance;
        let cancel = Cancel::watched();
        loop {
            let Some(top) = self.live_top() else {
                // every prefix expanded, dropped or pruned
                let lower = self.best.value.min(self.pruned);
                return (lower, self.best.value - lower <= tolerance);
            };
            let lb = self.arena[top].lower;
            if lb >= self.best.value - tolerance {
                let lower = self.best.value.min(lb).min(self.pruned);
                return (lower, self.best.value - lower <= tolerance);
            }
            if self.expanded >= self.search.budget {
                let lower = self.best.value.min(lb).min(self.pruned);
                return (lower, self.best.value - lower <= tolerance);
            }
            self.open.pop(&self.arena);
            self.expand(top);
            if self.expanded.is_multiple_of(STOP_EVERY) {
                cancel.give_up_if_cancelled();
            }
        }
    }

    /// The first open prefix that no other has dominated since it was opened (the
    /// dominated ones are dropped on the way).
    fn live_top(&mut self) -> Option<usize> {
        while let Some(top) = self.open.peek() {
            if self.is_live(top) {
                return Some(top);
            }
            self.open.pop(&self.arena);
        }
        None
    }

    fn is_live(&self, index: usize) -> bool {
        if !self.search.dominance {
            return true;
        }
        let p = &self.arena[index];
        self.seen
            .get(&key(p.depth, &p.state))
            .is_none_or(|&(_, holder)| holder == index)
    }

    /// Steps the prefix's M children: leaves are evaluated, the others dropped when
    /// dominated, pruned when their bound cannot beat the best value by the tolerance,
    /// opened otherwise.
    fn expand(&mut self, index: usize) {
        self.expanded += 1;
        if self.expanded.is_multiple_of(ZEROS_EVERY) {
            self.try_zeros(index);
        }
        let model = self.model;
        let parent = self.arena[index];
        for a in 0..model.actions() {
            let child = parent.child(model, index, a);
            if child.depth >= model.horizon || model.absorbed(&child.state) {
                // a complete sequence: its value is C
                self.offer(child.total, index, Some(a), 0);
                continue;
            }
            let at = self.arena.len();
            if self.search.dominance {
                match self.seen.entry(key(child.depth, &child.state)) {
                    Slot::Occupied(mut held) => {
                        if held.get().0 <= child.total {
                            continue;
                        }
                        held.insert((child.total, at));
                    }
                    Slot::Vacant(slot) => {
                        slot.insert((child.total, at));
                    }
                }
            }
            let lower = self.lower_bound(&child);
            self.arena.push(Prefix { lower, ..child });
            if lower >= self.best.value - self.search.tolerance {
                self.pruned = self.pruned.min(lower);
            } else {
                self.open.push(&self.arena, at);
            }
        }
    }

    /// [`Tails::lower_bound`] of a child, the bound continued under a negative floor taken
    /// from the last prefix at its depth with the same cost so far (the same bits).
    fn lower_bound(&mut self, p: &Prefix<S::State>) -> f64 {
        if !matches!(self.tails, Tails::Floor(b) if b < 0.0) {
            return self.tails.lower_bound(self.model, p);
        }
        let (bits, lower) = self.continued[p.depth];
        if bits == p.total.to_bits() {
            return lower;
        }
        let lower = self.tails.lower_bound(self.model, p);
        self.continued[p.depth] = (p.total.to_bits(), lower);
        lower
    }

    /// Offers a complete sequence's value: the best so far if strictly below it (the first
    /// found wins ties).
    fn offer(&mut self, value: f64, prefix: usize, last: Option<u8>, zeros: usize) {
        if value < self.best.value {
            self.best = Best {
                value,
                prefix,
                last,
                zeros,
            };
        }
    }

    /// The rollout of the prefix followed by zeros, offered as a complete sequence.
    fn try_zeros(&mut self, index: usize) {
        let model = self.model;
        let p = self.arena[index];
        let (mut x, mut total, mut discount) = (p.state, p.total, p.discount);
        let mut zeros = 0;
        for _ in p.depth..model.horizon {
            if model.absorbed(&x) {
                break;
            }
            let (g, next) = model.step(&x, 0);
            total += discount * g;
            discount *= model.gamma;
            x = next;
            zeros += 1;
        }
        self.offer(total, index, None, zeros);
    }

    /// l*'s digits: the best prefix's, its last digit, its zeros.
    fn digits(&self) -> Vec<u8> {
        let mut digits = Vec::new();
        let mut i = self.best.prefix;
        while i != ROOT {
            digits.push(self.arena[i].digit);
            i = self.arena[i].parent;
        }
        digits.reverse();
        digits.extend(self.best.last);
        digits.extend(std::iter::repeat_n(0, self.best.zeros));
        digits
    }
}
