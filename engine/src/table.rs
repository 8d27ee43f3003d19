//! A finite system's table: gymnasium's `P[s][a]`, each action's list of outcomes (the
//! probability, the next state, the reward, whether the transition terminates), with what
//! people are told of it. The [`crate::system::System`] trait's finite paths read it; the
//! finite systems build it (`finite`).

use crate::actions::{ActionRules, ActionSet};
use crate::life::MAX_BASE;
use crate::rng::{numpy_pcg64, uniform01};
use crate::spec::Spec;

/// One entry of gymnasium's `P[s][a]`: `(p, next, reward, terminated)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Outcome {
    pub p: f64,
    pub next: u32,
    pub reward: f64,
    pub terminated: bool,
}

/// A finite system's whole table and what people are told of it.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    pub spec: &'static Spec,
    /// M, the number of actions.
    pub actions: u8,
    /// Every entry of every list, `P[s][a]` at `outcomes[starts[s * M + a]..starts[s * M + a + 1]]`.
    pub outcomes: Vec<Outcome>,
    /// Where each list starts in `outcomes` (N M + 1 offsets).
    pub starts: Vec<u32>,
    /// Whether every list has one entry (of probability 1).
    pub deterministic: bool,
    /// Whether some transition terminates into the state (an absorbing one).
    pub terminal: Vec<bool>,
    /// gymnasium's `initial_state_distrib`, which `reset` samples.
    pub initial: Vec<f64>,
    /// The TimeLimit an episode is cut off at.
    pub max_episode_steps: usize,
    /// The actions' names, in digit order.
    pub labels: &'static [&'static str],
}

impl Table {
    /// A table of `states` states from gymnasium's one outcome of each (state, action).
    pub fn build(
        spec: &'static Spec,
        states: usize,
        labels: &'static [&'static str],
        outcome: impl Fn(usize, u8) -> Outcome,
        initial: Vec<f64>,
        max_episode_steps: usize,
    ) -> Self {
        Self::build_lists(
            spec,
            states,
            labels,
            |s, a| vec![outcome(s, a)],
            initial,
            max_episode_steps,
        )
    }

    /// A table of `states` states from gymnasium's list `P[s][a]` of each (state, action).
    pub fn build_lists(
        spec: &'static Spec,
        states: usize,
        labels: &'static [&'static str],
        list: impl Fn(usize, u8) -> Vec<Outcome>,
        initial: Vec<f64>,
        max_episode_steps: usize,
    ) -> Self {
        let actions = labels.len() as u8;
        let mut outcomes = Vec::with_capacity(states * labels.len());
        let mut starts = Vec::with_capacity(states * labels.len() + 1);
        let mut terminal = vec![false; states];
        for s in 0..states {
            for a in 0..actions {
                starts.push(outcomes.len() as u32);
                for o in list(s, a) {
                    if o.terminated {
                        terminal[o.next as usize] = true;
                    }
                    outcomes.push(o);
                }
            }
        }
        starts.push(outcomes.len() as u32);
        let deterministic =
            starts.windows(2).all(|w| w[1] == w[0] + 1) && outcomes.iter().all(|o| o.p == 1.0);
        Self {
            spec,
            actions,
            outcomes,
            starts,
            deterministic,
            terminal,
            initial,
            max_episode_steps,
            labels,
        }
    }

    /// N, the number of states.
    pub fn states(&self) -> usize {
        self.terminal.len()
    }

    /// The (first) outcome of action `a` in state `s`: the only one on a deterministic table.
    #[inline]
    pub fn outcome(&self, s: usize, a: u8) -> &Outcome {
        &self.outcomes[self.starts[s * usize::from(self.actions) + usize::from(a)] as usize]
    }

    /// gymnasium's list `P[s][a]`, in its order.
    #[inline]
    pub fn entries(&self, s: usize, a: u8) -> &[Outcome] {
        let i = s * usize::from(self.actions) + usize::from(a);
        &self.outcomes[self.starts[i] as usize..self.starts[i + 1] as usize]
    }

    /// The most entries of one list.
    pub fn widest(&self) -> usize {
        self.starts
            .windows(2)
            .map(|w| (w[1] - w[0]) as usize)
            .max()
            .unwrap_or(1)
    }

    /// gymnasium's `categorical_sample` of `P[s][a]` with the draw `u` (numpy's `random()`):
    /// the first entry whose cumulative probability (summed left to right, as `np.cumsum`)
    /// exceeds u, the first one if none does (`np.argmax` of all-false).
    pub fn sample(&self, s: usize, a: u8, u: f64) -> &Outcome {
        let list = self.entries(s, a);
        let mut sum = 0.0;
        for o in list {
            sum += o.p;
            if sum > u {
                return o;
            }
        }
        &list[0]
    }

    /// gymnasium's `categorical_sample(initial_state_distrib, np_random)` after
    /// `reset(seed=seed)`: the first state whose cumulative probability (summed left to
    /// right, as `np.cumsum`) exceeds one `random()` draw (0 if none does, as `np.argmax`
    /// of all-false).
    pub fn reset(&self, seed: u64) -> usize {
        let mut rng = numpy_pcg64(seed, &[]);
        let u = uniform01(&mut rng);
        let mut sum = 0.0;
        for (s, p) in self.initial.iter().enumerate() {
            sum += p;
            if sum > u {
                return s;
            }
        }
        0
    }

    /// The system's action set: the digits themselves, 0..M-1 (fixed).
    pub fn action_set(&self) -> ActionSet {
        let digits: Vec<f64> = (0..self.actions).map(f64::from).collect();
        ActionSet::new(&digits, &FIXED_RULES).expect("2..=16 distinct digits")
    }
}

/// A finite system's actions are its digits, 0..M-1, and cannot be chosen.
pub const FIXED_RULES: ActionRules = ActionRules {
    what: "action digits",
    plural: "actions",
    unit: "",
    bound: MAX_BASE as f64,
};
