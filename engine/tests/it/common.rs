//! What the test modules share: a reference computed independently of the engine, and
//! small helpers.

use num_bigint::BigUint;
use scorelife_engine::rng::{Pcg64, numpy_pcg64};

/// numpy's `PCG64(SeedSequence(seed))`.
pub fn rng(seed: u64) -> Pcg64 {
    numpy_pcg64(seed, &[])
}

/// The largest absolute value (0 for none).
pub fn max_abs(values: &[f64]) -> f64 {
    values.iter().fold(0.0f64, |m, v| m.max(v.abs()))
}

/// The real number of the base-M `digits` followed by `tail` forever, correctly rounded to
/// f64 (to nearest, ties to even), without `Life`: the value is the fraction
/// (P (M - 1) + t) / ((M - 1) M^n) of big integers; its binary digits come from long
/// division, one at a time, until 54 significant ones are known, and the remainder is the
/// sticky bit.
pub fn exact_value(m: u8, digits: &[u8], tail: u8) -> f64 {
    let (mut p, mut q) = (BigUint::from(0u8), BigUint::from(1u8));
    for &d in digits {
        p = p * m + d;
        q *= m;
    }
    let p = p * (m - 1) + tail;
    let q = q * (m - 1);
    let zero = BigUint::from(0u8);
    if p == zero {
        return 0.0;
    }
    if p == q {
        return 1.0;
    }
    let mut bits: Vec<bool> = Vec::new();
    let mut rest = p;
    while bits.iter().skip_while(|&&b| !b).count() < 54 {
        rest <<= 1u8;
        let bit = rest >= q;
        if bit {
            rest -= &q;
        }
        bits.push(bit);
    }
    let z = bits.iter().position(|&b| b).expect("a one");
    let mut mantissa = bits[z..z + 53]
        .iter()
        .fold(0u64, |a, &b| (a << 1) | u64::from(b));
    if bits[z + 53] && (rest != zero || mantissa & 1 == 1) {
        mantissa += 1;
    }
    assert!(z < 960, "the reference handles normal numbers only");
    mantissa as f64 * f64::from_bits(((1023 - 53 - z) as u64) << 52)
}
