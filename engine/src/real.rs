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
/// always the correctly rounded `x * x` (85 in 100,000 draws in [-8, 8] differ here), so the
/// bits are pow's. pow is slow, though, and it returns `p = x * x` wherever the exact x² lies
/// far enough from the midpoint between p and its neighbour: glibc's pow (Arm's, since 2.28)
/// rounds once an approximation within 0.009 ULP + |2 ln x| · 1.3·2⁻⁶⁸ relative of x² (its
/// documented bounds: 0.509 ULP for its exp, 1.3·2⁻⁶⁸ for its log), at most 0.0101 ULP for
/// |x| in [2⁻²⁰, 2²⁰]. So where the exact error of p (Dekker's product, exact there) is at
/// least 1/32 of a spacing from that midpoint, p is pow's result; only the rest (one in
/// sixteen) calls pow. Tested against pow on millions of values (engine/tests/it/lanes.rs).
#[inline(always)]
pub fn numpy_square(x: f64) -> f64 {
    let p = x * x;
    if (SQUARE_FAST_MIN..=SQUARE_FAST_MAX).contains(&x.abs()) {
        // the spacing below p (the smaller of its two, for a power of two)
        let below = p - f64::from_bits(p.to_bits() - 1);
        if square_error(x, p).abs() <= below * (15.0 / 32.0) {
            return p;
        }
    }
    libm_square(x)
}

/// The |x| whose square [`numpy_square`] may take without calling pow.
const SQUARE_FAST_MIN: f64 = 1.0 / (1u64 << 20) as f64;
const SQUARE_FAST_MAX: f64 = (1u64 << 20) as f64;

/// libm's `pow(x, 2.0)` itself. The exponent is hidden from the optimiser, which would
/// otherwise turn the call into `x * x`.
#[inline(never)]
pub fn libm_square(x: f64) -> f64 {
    x.powf(std::hint::black_box(2.0))
}

/// x² - p exactly, for p = fl(x * x) (Dekker's product with Veltkamp's split: every
/// operation exact for |x| in [2⁻²⁰, 2²⁰]).
#[inline(always)]
fn square_error(x: f64, p: f64) -> f64 {
    let c = 134_217_729.0 * x; // 2^27 + 1
    let hi = c - (c - x);
    let lo = x - hi;
    ((hi * hi - p) + 2.0 * hi * lo) + lo * lo
}

/// `a % b` (libm's fmod, whose result is always exact) for b > 0, without the call where
/// |a| < 2b: there it is a, a - b or a + b, each exact (Sterbenz).
#[inline(always)]
pub fn fmod_positive(a: f64, b: f64) -> f64 {
    if a.abs() < b {
        a
    } else if a >= b && a < 2.0 * b {
        a - b
    } else if a < -b && a > -2.0 * b {
        a + b
    } else {
        a % b
    }
}
