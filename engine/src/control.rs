//! The paper's two controllers. Each decision carries its diagnostics for the screen.
//!
//! Both controllers as decided: docs/design.md §6.

use crate::bound::{ScoreMin, Search};
use crate::coords::Coords;
use crate::faber::{Faber, Minimum};
use crate::life::{Life, Lives};
use crate::poly::{FitError, Poly};
use crate::rng::Pcg64;
use crate::score::ScoreLife;
use crate::system::System;
use rayon::prelude::*;
use serde::Serialize;
use std::collections::VecDeque;
use std::time::{Duration, Instant};

/// How the exact controller finds l* on the expansion.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Optimizer {
    /// The smallest node value: the true minimum of the expansion.
    Global,
    /// Algorithm 3: gradient descent from a random start.
    Paper,
}

/// What a decision was based on.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "kebab-case", tag = "kind")]
pub enum Diagnostics {
    /// Q(a) = g(x, a) + gamma min S_poly(., f(x, a)) for each of the M actions.
    Approx { q: Vec<f64> },
    /// The plan the action was taken from: l*, its value, the digits still to execute
    /// (this action first) and whether it was made at this step.
    Exact {
        min: Minimum,
        planned: Vec<u8>,
        replanned: bool,
    },
    /// The plan the action was taken from: the certified search's l* (or the best life
    /// found when its budget ran out), the digits still to execute (this action first) and
    /// whether it was made at this step.
    Bound {
        min: ScoreMin,
        planned: Vec<u8>,
        replanned: bool,
    },
    /// Dynamic programming on a finite system: V*(x) and Q(x, a) under V* for each action.
    Dp { value: f64, q: Vec<f64> },
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Decision {
    pub action: u8,
    pub diagnostics: Diagnostics,
    /// Compute time of this decision.
    #[serde(skip)]
    pub elapsed: Duration,
}

/// Decides actions on states given as coordinates, so a front end can hold one without
/// knowing the system; each implementation converts them to its system's typed state.
pub trait Controller: Send {
    /// The action (a digit in 0..M) to take in `state`.
    fn decide(&mut self, state: &Coords) -> Result<Decision, FitError>;
}

/// The approximate controller (paper eq. 30): a one-step lookahead on polynomial fits.
pub struct Approx<S: System> {
    pub model: ScoreLife<S>,
    pub degree: usize,
    pub samples: usize,
    pub rng: Pcg64,
    /// The next decision's lives, drawn while this one's rollouts ran.
    ahead: Option<Box<Ahead>>,
}

/// Lives drawn ahead from a copy of the stream, with the stream before and after them: they
/// are taken only where drawing now would give the same lives (same stream, base, horizon
/// and count), so a stream set anew or other parameters simply draw afresh.
struct Ahead {
    before: Pcg64,
    after: Pcg64,
    lives: Lives,
}

impl<S: System> Approx<S> {
    pub fn new(model: ScoreLife<S>, degree: usize, samples: usize, rng: Pcg64) -> Self {
        Self {
            model,
            degree,
            samples,
            rng,
            ahead: None,
        }
    }

    /// `count` lives from the stream: the ones drawn ahead where they are these, else drawn
    /// now.
    fn draw(&mut self, count: usize) -> Lives {
        let (base, horizon) = (self.model.actions(), self.model.horizon);
        if let Some(ahead) = self.ahead.take()
            && ahead.before == self.rng
            && ahead.lives.are(base, horizon, count)
        {
            self.rng = ahead.after;
            return ahead.lives;
        }
        Lives::random(base, horizon, count, &mut self.rng)
    }

    /// min over [0, 1] of the fitted S_poly at each state (0 for absorbed states), with the
    /// random life values drawn in state order so the numbers never depend on threads.
    pub fn cost_to_go(&mut self, states: &[S::State]) -> Result<Vec<f64>, FitError> {
        let n = self.samples;
        let count = states.len() * n;
        let lives = self.draw(count);
        // the rollouts of the states that are not absorbed, all in one batch
        let open: Vec<usize> = (0..states.len())
            .filter(|&i| !self.model.absorbed(&states[i]))
            .collect();
        let from: Vec<(usize, S::State)> = open.iter().map(|&i| (i, states[i])).collect();
        // beside the rollouts, on the thread that would wait for the last of them: the
        // lives' real values (read off the words for M = 2, 4, 16, but a few 128-bit
        // divisions each for other M, which are worth rayon's threads) and the next
        // decision's lives
        let model = &self.model;
        let before = self.rng.clone();
        let (values, (ls, ahead)) = rayon::join(
            || model.batch_of_lives(&lives, n, &from),
            || {
                let value = |j: usize| lives.get(j).value();
                let ls: Vec<f64> = if model.actions().is_power_of_two() {
                    (0..lives.len()).map(value).collect()
                } else {
                    (0..lives.len()).into_par_iter().map(value).collect()
                };
                let mut after = before.clone();
                let lives = Lives::random(model.actions(), model.horizon, count, &mut after);
                let ahead = Ahead {
                    before,
                    after,
                    lives,
                };
                (ls, ahead)
            },
        );
        self.ahead = Some(Box::new(ahead));
        let mut chunks = values.chunks(n);
        states
            .iter()
            .enumerate()
            .map(|(i, x)| {
                if self.model.absorbed(x) {
                    return Ok(0.0);
                }
                let ys = chunks.next().unwrap_or_default();
                Ok(Poly::fit(&ls[i * n..(i + 1) * n], ys, self.degree)?
                    .min
                    .value)
            })
            .collect()
    }
}

impl<S: System> Approx<S> {
    /// The decision at a typed state.
    pub fn decide(&mut self, state: &S::State) -> Result<Decision, FitError> {
        let start = Instant::now();
        let steps: Vec<(f64, S::State)> = (0..self.model.actions())
            .map(|a| self.model.step(state, a))
            .collect();
        let next: Vec<S::State> = steps.iter().map(|(_, x)| *x).collect();
        let to_go = self.cost_to_go(&next)?;
        let q: Vec<f64> = steps
            .iter()
            .zip(&to_go)
            .map(|((g, _), j)| g + self.model.gamma * j)
            .collect();
        let action = (1..q.len()).fold(0, |best, a| if q[a] < q[best] { a } else { best }) as u8;
        Ok(Decision {
            action,
            diagnostics: Diagnostics::Approx { q },
            elapsed: start.elapsed(),
        })
    }
}

/// The exact controller: minimise the order-n expansion, execute the first `replan` digits.
pub struct Exact<S: System> {
    pub model: ScoreLife<S>,
    pub order: u32,
    pub replan: usize,
    pub optimizer: Optimizer,
    pub rng: Pcg64,
    plan: VecDeque<u8>,
    last: Minimum,
}

impl<S: System> Exact<S> {
    pub fn new(
        model: ScoreLife<S>,
        order: u32,
        replan: usize,
        optimizer: Optimizer,
        rng: Pcg64,
    ) -> Self {
        Self {
            model,
            order,
            replan,
            optimizer,
            rng,
            plan: VecDeque::new(),
            last: Minimum { l: 0.0, value: 0.0 },
        }
    }

    /// l* at `state` and the digits it encodes.
    pub fn plan(&mut self, state: &S::State) -> (Minimum, Vec<u8>) {
        let m = self.model.actions();
        let values = self.model.node_values(state, self.order);
        match self.optimizer {
            Optimizer::Global => {
                let (k, min) = Faber::global_min(&values);
                (min, Life::node(m, k as u64, self.order).prefix(self.replan))
            }
            Optimizer::Paper => {
                let min = Faber::from_nodes(m, &values).paper_min(&mut self.rng);
                (
                    min,
                    Life::from_f64(m, min.l, self.replan).prefix(self.replan),
                )
            }
        }
    }
}

impl<S: System> Controller for Approx<S> {
    fn decide(&mut self, state: &Coords) -> Result<Decision, FitError> {
        let state = self.model.system.state(state);
        Approx::decide(self, &state)
    }
}

impl<S: System> Exact<S> {
    /// The decision at a typed state.
    pub fn decide(&mut self, state: &S::State) -> Result<Decision, FitError> {
        let start = Instant::now();
        let replanned = self.plan.is_empty();
        if replanned {
            let (min, digits) = self.plan(state);
            self.last = min;
            self.plan = digits.into();
        }
        let planned: Vec<u8> = self.plan.iter().copied().collect();
        let action = self.plan.pop_front().unwrap_or(0);
        Ok(Decision {
            action,
            diagnostics: Diagnostics::Exact {
                min: self.last,
                planned,
                replanned,
            },
            elapsed: start.elapsed(),
        })
    }
}

impl<S: System> Controller for Exact<S> {
    fn decide(&mut self, state: &Coords) -> Result<Decision, FitError> {
        let state = self.model.system.state(state);
        Exact::decide(self, &state)
    }
}

/// The bound controller: the certified minimum of S over the horizon from the current
/// state ([`crate::bound`]), its first `replan` digits executed, then a search anew.
pub struct Bound<S: System> {
    pub model: ScoreLife<S>,
    pub search: Search,
    pub replan: usize,
    plan: VecDeque<u8>,
    last: Option<ScoreMin>,
}

impl<S: System> Bound<S> {
    pub fn new(model: ScoreLife<S>, search: Search, replan: usize) -> Self {
        Self {
            model,
            search,
            replan,
            plan: VecDeque::new(),
            last: None,
        }
    }

    /// The decision at a typed state.
    pub fn decide(&mut self, state: &S::State) -> Decision {
        let start = Instant::now();
        let replanned = self.plan.is_empty() || self.last.is_none();
        let min = match self.last.take() {
            Some(min) if !replanned => min,
            _ => {
                let min = self.model.min_score(state, self.search);
                // past the digits S reads (its rollout ended), zeros
                let digits = min.digits.iter().copied().chain(std::iter::repeat(0));
                self.plan = digits.take(self.replan).collect();
                min
            }
        };
        let planned: Vec<u8> = self.plan.iter().copied().collect();
        let action = self.plan.pop_front().unwrap_or(0);
        self.last = Some(min.clone());
        Decision {
            action,
            diagnostics: Diagnostics::Bound {
                min,
                planned,
                replanned,
            },
            elapsed: start.elapsed(),
        }
    }
}

impl<S: System> Controller for Bound<S> {
    fn decide(&mut self, state: &Coords) -> Result<Decision, FitError> {
        let state = self.model.system.state(state);
        Ok(Bound::decide(self, &state))
    }
}
