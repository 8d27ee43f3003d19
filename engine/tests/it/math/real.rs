//! The real arithmetic's fast paths (`real::numpy_square`, `real::fmod_positive`) are
//! libm's pow and fmod to the bit.

use crate::common::rng;
use scorelife_engine::rng::uniform;

/// numpy's scalar `x ** 2` without pow where pow provably returns `x * x`: the same bits as
/// libm's pow on every value tried, among them many where pow is not `x * x` (so the
/// fallback is what gives them), tiny, huge and special values outside the fast range.
#[test]
fn numpy_square_is_libms_pow_to_the_bit() {
    use scorelife_engine::real::{libm_square, numpy_square};
    let mut rng = rng(11);
    let mut values = vec![
        0.0,
        -0.0,
        f64::NAN,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::MIN_POSITIVE,
        5e-324,
        f64::MAX,
        1e154,
        1e-160,
        (2.0f64).powi(20),
        (2.0f64).powi(-20),
        std::f64::consts::PI,
    ];
    for _ in 0..1_500_000 {
        values.push(uniform(&mut rng, -8.0, 8.0));
    }
    for _ in 0..500_000 {
        // log-uniform over [2^-30, 2^30], both signs
        let exponent = uniform(&mut rng, -30.0, 30.0);
        let sign = if uniform(&mut rng, 0.0, 1.0) < 0.5 {
            1.0
        } else {
            -1.0
        };
        values.push(sign * (2.0f64).powf(exponent));
    }
    let mut not_product = 0;
    for &x in &values {
        let pow = libm_square(x);
        assert_eq!(numpy_square(x).to_bits(), pow.to_bits(), "{x:e}");
        not_product += usize::from(pow.to_bits() != (x * x).to_bits());
    }
    assert!(
        not_product > 100,
        "{not_product} values where pow is not x * x"
    );
}

/// The fmod without the call where |a| < 2b is libm's fmod (`%`) to the bit, the ends of
/// each range included.
#[test]
fn fmod_positive_is_libms_fmod_to_the_bit() {
    use scorelife_engine::real::fmod_positive;
    let b = 2.0 * std::f64::consts::PI;
    let mut rng = rng(12);
    let mut values = vec![
        0.0,
        -0.0,
        b,
        -b,
        2.0 * b,
        -2.0 * b,
        f64::NAN,
        f64::INFINITY,
        1e300,
    ];
    for edge in [b, -b, 2.0 * b, -2.0 * b] {
        values.extend([edge.next_up(), edge.next_down()]);
    }
    for _ in 0..300_000 {
        values.push(uniform(&mut rng, -5.0 * b, 5.0 * b));
    }
    for &a in &values {
        assert_eq!(fmod_positive(a, b).to_bits(), (a % b).to_bits(), "{a:e}");
    }
}
