//! f64 arithmetic written once for one value or for `L` lanes side by side. Lanes are plain
//! arrays operated on element by element, which the compiler turns into vector
//! instructions; each lane gets exactly the IEEE operations of the scalar formula (no
//! reassociation, no fused multiply-add), so its bits are the scalar's.

use std::ops::{Add, Div, Mul, Sub};

/// What a formula over f64 needs: the four operations and constants.
pub trait Real:
    Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Div<Output = Self>
{
    /// The constant `value` (in every lane).
    fn splat(value: f64) -> Self;
}

impl Real for f64 {
    #[inline(always)]
    fn splat(value: f64) -> Self {
        value
    }
}

/// `L` f64 lanes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Lanes<const L: usize>(pub [f64; L]);

impl<const L: usize> Real for Lanes<L> {
    #[inline(always)]
    fn splat(value: f64) -> Self {
        Self([value; L])
    }
}

macro_rules! lanewise {
    ($trait:ident, $method:ident) => {
        impl<const L: usize> $trait for Lanes<L> {
            type Output = Self;
            #[inline(always)]
            fn $method(self, other: Self) -> Self {
                let mut out = self.0;
                for (a, b) in out.iter_mut().zip(other.0) {
                    *a = $trait::$method(*a, b);
                }
                Self(out)
            }
        }
    };
}

lanewise!(Add, add);
lanewise!(Sub, sub);
lanewise!(Mul, mul);
lanewise!(Div, div);

/// `np.clip(x, lo, hi)` of a float as the gymnasium systems use it: `min(max(x, lo), hi)`,
/// compared in that order.
#[inline(always)]
pub fn numpy_clip(x: f64, lo: f64, hi: f64) -> f64 {
    let x = if x > lo { x } else { lo };
    if x < hi { x } else { hi }
}

/// `x ** 2` as numpy computes it for a float64 scalar: libm's `pow(x, 2.0)`, which is not
/// always the correctly rounded `x * x` (the gymnasium systems square numpy scalars). The
/// exponent is hidden from the optimiser, which would otherwise turn the call into `x * x`.
#[inline(always)]
pub fn numpy_square(x: f64) -> f64 {
    x.powf(std::hint::black_box(2.0))
}
