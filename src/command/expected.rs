//! A value refused, by what is allowed instead: the reason a flag's parser gives, which the
//! command line shows after the flag and the value (`--gamma 2: expected a number in (0,
//! 1)`). A leaf, so the option types and the parsers of every flag can share it.

/// A value refused: `expected {allowed}`.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("expected {allowed}")]
pub struct Expected {
    /// What the value may be: `an integer in 1..=100000`, `one of approx, exact`.
    pub allowed: String,
}

impl Expected {
    pub fn new(allowed: impl Into<String>) -> Self {
        Self {
            allowed: allowed.into(),
        }
    }
}

/// The reason as text, for the callers that report errors as text.
impl From<Expected> for String {
    fn from(error: Expected) -> Self {
        error.to_string()
    }
}
