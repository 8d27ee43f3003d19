//! DP's optimum beside the Score-life function of the same table: V*, pi* and l_pi* at a
//! state with S at l_pi* (the JSON `dp` object, a curve's optimum), and `--controller dp`.
//! Here rather than in `dp`, which value iteration alone needs (the bound search's tails
//! included), so that `dp` stays below the controllers and the model.

use crate::control::{Controller, Decision, Diagnostics};
use crate::coords::Coords;
use crate::dp::{Dp, Here, Report};
use crate::finite::{Table, index};
use crate::model::Model;
use crate::poly::FitError;
use std::sync::Arc;
use std::time::Instant;

impl Dp {
    /// The optimum at state `s`, with S at l_pi*(s) under `model` (the same table's).
    pub fn here(&self, table: &'static Table, model: &dyn Model, s: usize) -> Here {
        let state = Coords::of([s as f64]);
        let life = self.life.as_ref().map(|life| life[s]);
        let score = life.map(|_| {
            let digits = self.life_digits(table, s, model.horizon());
            model.scores_with(1, &state, &|_| digits.clone())[0]
        });
        Here {
            life,
            score,
            value: self.value[s],
        }
    }

    /// The `dp` object at state `s`.
    pub fn report(&self, table: &'static Table, model: &dyn Model, s: usize) -> Report {
        Report {
            here: self.here(table, model, s),
            life: self.life.clone(),
            policy: self.policy.clone(),
            value: self.value.clone(),
        }
    }
}

/// `--controller dp`: the action pi*(x).
pub struct DpController {
    pub table: &'static Table,
    pub dp: Arc<Dp>,
}

impl Controller for DpController {
    fn decide(&mut self, state: &Coords) -> Result<Decision, FitError> {
        let start = Instant::now();
        let s = index(&state.to_array(), self.table.states());
        let q = self.dp.q_values(self.table, s);
        Ok(Decision {
            action: self.dp.policy[s],
            diagnostics: Diagnostics::Dp {
                value: self.dp.value[s],
                q,
            },
            elapsed: start.elapsed(),
        })
    }
}
