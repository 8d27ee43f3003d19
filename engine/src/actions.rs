//! An action set given as numbers (the cart-pole's forces in newtons): action i, the digit
//! i of a life value, applies the i-th. What the numbers mean and how large they may be is
//! the system's ([`ActionRules`]).

use crate::life::MAX_BASE;
use serde::{Serialize, Serializer};
use std::fmt;

/// What a system's action values are and how large they may be.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ActionRules {
    /// What the numbers are, for people (`forces in newtons`).
    pub what: &'static str,
    /// What one is called, in the plural (`forces`).
    pub plural: &'static str,
    /// Their unit (`N`).
    pub unit: &'static str,
    /// The largest |value| allowed.
    pub bound: f64,
}

impl ActionRules {
    /// What an action set may be, for error messages.
    pub fn allowed(&self) -> String {
        format!(
            "2 to {MAX_BASE} distinct finite {}, each in -{b}..={b}, separated by commas",
            self.what,
            b = self.bound
        )
    }
}

/// 2..=16 distinct finite numbers, in digit order.
#[derive(Clone, Copy)]
pub struct ActionSet {
    values: [f64; MAX_BASE as usize],
    len: u8,
}

/// Why a list of numbers is not an action set (the text says what is allowed).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("expected {0}")]
pub struct ActionsError(pub String);

impl ActionSet {
    /// Two actions, as a constant.
    pub const fn pair(first: f64, second: f64) -> Self {
        let mut values = [0.0; MAX_BASE as usize];
        values[0] = first;
        values[1] = second;
        Self { values, len: 2 }
    }

    /// The values if they make an action set under `rules`.
    pub fn new(values: &[f64], rules: &ActionRules) -> Result<Self, ActionsError> {
        let allowed = || ActionsError(rules.allowed());
        if !(2..=usize::from(MAX_BASE)).contains(&values.len()) {
            return Err(allowed());
        }
        if values
            .iter()
            .any(|u| !(u.is_finite() && u.abs() <= rules.bound))
        {
            return Err(allowed());
        }
        if values
            .iter()
            .enumerate()
            .any(|(i, u)| values[..i].contains(u))
        {
            return Err(allowed());
        }
        let mut all = [0.0; MAX_BASE as usize];
        all[..values.len()].copy_from_slice(values);
        Ok(Self {
            values: all,
            len: values.len() as u8,
        })
    }

    /// The values, in action order.
    pub fn as_slice(&self) -> &[f64] {
        &self.values[..usize::from(self.len)]
    }

    /// M.
    pub fn len(&self) -> u8 {
        self.len
    }

    pub fn is_empty(&self) -> bool {
        self.len == 0
    }
}

impl PartialEq for ActionSet {
    fn eq(&self, other: &Self) -> bool {
        self.as_slice() == other.as_slice()
    }
}

impl fmt::Debug for ActionSet {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_list().entries(self.as_slice()).finish()
    }
}

/// The values joined by commas, as `--actions` takes them.
impl fmt::Display for ActionSet {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let parts: Vec<String> = self.as_slice().iter().map(ToString::to_string).collect();
        f.write_str(&parts.join(","))
    }
}

impl Serialize for ActionSet {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        self.as_slice().serialize(serializer)
    }
}
