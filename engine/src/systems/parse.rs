//! The system's lists as typed (`--q`, `--state`, `--actions`): read, or refused with what
//! was typed (the parameters' error says it, as it says a list it refuses itself).

use super::SystemId;
use crate::actions::ActionSet;
use crate::coords::Coords;

/// A list typed for `parameter` that this system does not allow.
#[derive(Debug, Clone, PartialEq)]
pub struct ListError {
    /// The parameter's name (`q`, `state`, `actions`).
    pub parameter: &'static str,
    /// The text as typed.
    pub value: String,
    pub system: SystemId,
}

/// The numbers of a comma-separated list, if each is a finite number.
fn numbers(text: &str) -> Option<Vec<f64>> {
    text.split(',')
        .map(|part| part.trim().parse::<f64>().ok().filter(|v| v.is_finite()))
        .collect()
}

impl SystemId {
    /// `parameter` given as `text`, a list this system does not allow.
    fn list_error(self, parameter: &'static str, text: &str) -> ListError {
        ListError {
            parameter,
            value: text.into(),
            system: self,
        }
    }

    /// `--q` as typed: one finite non-negative weight per coordinate.
    pub fn parse_q(self, text: &str) -> Result<Coords, ListError> {
        let error = || self.list_error("q", text);
        if self.is_finite() {
            return Err(error());
        }
        let q = numbers(text).ok_or_else(error)?;
        if q.len() != self.spec().dim() || q.iter().any(|w| *w < 0.0) {
            return Err(error());
        }
        Coords::new(&q).ok_or_else(error)
    }

    /// `--state` as typed: one finite number per coordinate.
    pub fn parse_state(self, text: &str) -> Result<Coords, ListError> {
        let error = || self.list_error("state", text);
        if let Some(table) = self.table() {
            let s = text.trim().parse::<usize>().ok();
            return match s.filter(|&s| s < table.states()) {
                Some(s) => Ok(Coords::of([s as f64])),
                None => Err(error()),
            };
        }
        let x = numbers(text).ok_or_else(error)?;
        if x.len() != self.spec().dim() || self.out_of_bounds(&x).is_some() {
            return Err(error());
        }
        Coords::new(&x).ok_or_else(error)
    }

    /// `--actions` as typed: the system's action values.
    pub fn parse_actions(self, text: &str) -> Result<ActionSet, ListError> {
        let error = || self.list_error("actions", text);
        if self.fixed_actions().is_some() {
            return Err(error());
        }
        let values: Vec<f64> = text
            .split(',')
            .map(|part| part.trim().parse::<f64>().ok())
            .collect::<Option<_>>()
            .ok_or_else(error)?;
        ActionSet::new(&values, &self.action_rules()).map_err(|_| error())
    }
}

impl SystemId {
    /// The first coordinate outside the range the environment keeps it in, if any.
    pub fn out_of_bounds(self, state: &[f64]) -> Option<f64> {
        state
            .iter()
            .zip(self.state_bounds())
            .find(|(v, range)| range.is_some_and(|r| !r.contains(**v)))
            .map(|(v, _)| *v)
    }
}
