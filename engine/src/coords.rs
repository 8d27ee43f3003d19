//! A state as the code above a system sees it: its coordinates, at most [`MAX_DIM`] of them.
//!
//! Each system keeps its own typed state for its rollouts; the controllers, episodes,
//! curves and front ends hold the same numbers as `Coords`, a small copyable vector, so
//! they need not know which system is running. Converting between the two copies the f64s
//! and changes no bit.

use serde::{Serialize, Serializer};
use std::fmt;
use std::ops::Deref;

/// The most coordinates a state has (the cart-pole's four).
pub const MAX_DIM: usize = 4;

/// Up to [`MAX_DIM`] numbers; unused places are zero (so a fixed-size read past the end,
/// as [`Coords::to_array`] does, sees zeros).
#[derive(Clone, Copy, Default)]
pub struct Coords {
    values: [f64; MAX_DIM],
    len: u8,
}

impl Coords {
    /// The numbers, or None if there are more than [`MAX_DIM`].
    pub fn new(values: &[f64]) -> Option<Self> {
        if values.len() > MAX_DIM {
            return None;
        }
        let mut all = [0.0; MAX_DIM];
        all[..values.len()].copy_from_slice(values);
        Some(Self {
            values: all,
            len: values.len() as u8,
        })
    }

    /// `n` zeros.
    pub fn zeros(n: usize) -> Self {
        Self {
            values: [0.0; MAX_DIM],
            len: n.min(MAX_DIM) as u8,
        }
    }

    /// The first `N` numbers as an array (zeros past the end): a system's typed state.
    #[inline]
    pub fn to_array<const N: usize>(&self) -> [f64; N] {
        std::array::from_fn(|i| if i < MAX_DIM { self.values[i] } else { 0.0 })
    }

    /// The same coordinates with the one at `index` replaced.
    pub fn with(mut self, index: usize, value: f64) -> Self {
        if index < usize::from(self.len) {
            self.values[index] = value;
        }
        self
    }
}

impl Coords {
    /// The numbers of an array, in a constant too.
    pub const fn of<const N: usize>(values: [f64; N]) -> Self {
        const { assert!(N <= MAX_DIM, "a state has at most MAX_DIM coordinates") };
        let mut all = [0.0; MAX_DIM];
        let mut i = 0;
        while i < N {
            all[i] = values[i];
            i += 1;
        }
        Self {
            values: all,
            len: N as u8,
        }
    }
}

impl<const N: usize> From<[f64; N]> for Coords {
    fn from(values: [f64; N]) -> Self {
        Self::of(values)
    }
}

impl Deref for Coords {
    type Target = [f64];
    #[inline]
    fn deref(&self) -> &[f64] {
        &self.values[..usize::from(self.len)]
    }
}

impl AsRef<[f64]> for Coords {
    fn as_ref(&self) -> &[f64] {
        self
    }
}

impl PartialEq for Coords {
    fn eq(&self, other: &Self) -> bool {
        **self == **other
    }
}

impl<const N: usize> PartialEq<[f64; N]> for Coords {
    fn eq(&self, other: &[f64; N]) -> bool {
        **self == other[..]
    }
}

impl fmt::Debug for Coords {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_list().entries(self.iter()).finish()
    }
}

/// A list of numbers, as `--json` writes a state.
impl Serialize for Coords {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        (**self).serialize(serializer)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn coordinates_round_trip_and_compare_by_their_numbers() {
        let x = Coords::from([1.0, -0.0, 3.5]);
        assert_eq!(&*x, &[1.0, -0.0, 3.5]);
        assert_eq!(x.to_array::<3>(), [1.0, -0.0, 3.5]);
        assert_eq!(x.to_array::<4>(), [1.0, -0.0, 3.5, 0.0]);
        assert_eq!(Coords::new(&[1.0, -0.0, 3.5]), Some(x));
        assert_ne!(Coords::from([1.0, 0.0]), Coords::from([1.0, 0.0, 0.0]));
        assert_eq!(Coords::new(&[0.0; 5]), None);
        assert_eq!(x.with(1, 2.0), [1.0, 2.0, 3.5]);
        assert_eq!(x.with(3, 2.0), x);
        assert_eq!(format!("{x:?}"), "[1.0, -0.0, 3.5]");
    }
}
