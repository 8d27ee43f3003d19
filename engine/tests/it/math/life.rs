//! Life values: a node's digits, the value correctly rounded against an independent
//! computation, the round trip from f64, and the shift that drops the first digits.

use super::pow2;
use crate::common::rng;
use scorelife_engine::life::Life;
use scorelife_engine::rng::{Pcg64, uniform01};

/// The real number of `digits` then `tail` forever, correctly rounded (to nearest, ties to
/// even), computed independently of `Life::value`: a tail of ones is first turned into the
/// equal finite expansion, then the 53 leading significant bits are rounded with a round
/// bit and a sticky bit.
fn exact_value(digits: &[u8], tail: u8) -> f64 {
    let mut d = digits.to_vec();
    if tail == 1 {
        match d.iter().rposition(|&x| x == 0) {
            None => return 1.0,
            Some(k) => {
                d[k] = 1;
                d.truncate(k + 1);
            }
        }
    }
    let Some(z) = d.iter().position(|&x| x == 1) else {
        return 0.0;
    };
    let bit = |i: usize| u64::from(d.get(i).copied().unwrap_or(0));
    let mut m = 0u64;
    for i in 0..53 {
        m = (m << 1) | bit(z + i);
    }
    let round = bit(z + 53);
    let sticky = d.iter().skip(z + 54).any(|&x| x == 1);
    if round == 1 && (sticky || m & 1 == 1) {
        m += 1;
    }
    m as f64 * pow2(-(z as i32) - 53)
}

fn random_digits(n: usize, rng: &mut Pcg64) -> Vec<u8> {
    (0..n).map(|_| u8::from(uniform01(rng) < 0.5)).collect()
}

#[test]
fn life_nodes_have_the_digits_of_k() {
    for order in [0u32, 1, 5, 12, 24] {
        let nodes = Life::nodes(2, order);
        assert_eq!(nodes.len(), (1usize << order) + 1);
        let step = ((1u64 << order) / 64).max(1);
        for k in (0..1u64 << order).step_by(step as usize) {
            let node = Life::node(2, k, order);
            assert_eq!(node, nodes[k as usize]);
            for i in 0..order {
                assert_eq!(
                    u64::from(node.digit(i as usize)),
                    (k >> (order - 1 - i)) & 1,
                    "node {k}/2^{order} digit {i}"
                );
            }
            for i in order as usize..order as usize + 300 {
                assert_eq!(node.digit(i), 0);
            }
            assert_eq!(node.value(), k as f64 * pow2(-(order as i32)));
        }
        let one = Life::node(2, 1 << order, order);
        assert_eq!(&one, nodes.last().unwrap());
        assert!((0..1000).all(|i| one.digit(i) == 1));
        assert_eq!(one.value(), 1.0);
        assert_eq!(one.shifted(37), one);
    }
}

#[test]
fn life_value_is_correctly_rounded() {
    let mut r = rng(31);
    let check = |digits: Vec<u8>, tail: u8| {
        let want = exact_value(&digits, tail);
        let life = Life::new(2, &digits, tail);
        let got = life.value();
        assert_eq!(
            got.to_bits(),
            want.to_bits(),
            "{got:e} != {want:e} for {} digits {digits:?} tail {tail}",
            digits.len()
        );
    };
    // random lives of every interesting length
    for horizon in [1, 2, 10, 52, 53, 54, 55, 63, 64, 65, 66, 100, 200, 500] {
        for _ in 0..200 {
            let life = Life::random(2, horizon, &mut r);
            let digits = life.prefix(horizon);
            assert!((horizon..horizon + 100).all(|k| life.digit(k) == 0));
            assert_eq!(
                life.value().to_bits(),
                exact_value(&digits, 0).to_bits(),
                "random life {digits:?}"
            );
            check(digits, 0);
        }
    }
    // small values: many leading zeros
    for zeros in [1, 5, 10, 11, 12, 20, 40, 64, 100, 300] {
        for _ in 0..50 {
            let mut digits = vec![0u8; zeros];
            digits.push(1);
            digits.extend(random_digits(120, &mut r));
            check(digits, 0);
        }
    }
    // ties and near ties at the rounding position: 1, 52 digits, then the round digit
    for lead in [0usize, 3, 30] {
        for _ in 0..50 {
            let mut body = vec![0u8; lead];
            body.push(1);
            body.extend(random_digits(52, &mut r));
            for rest in [
                vec![1],
                vec![1, 0, 0, 0],
                vec![1, 0, 0, 1],
                vec![0, 1, 1, 1],
                vec![0; 5],
            ] {
                let mut digits = body.clone();
                digits.extend(rest);
                check(digits.clone(), 0);
                check(digits, 1);
            }
        }
    }
    // a tail of ones after a long prefix
    for length in [0, 1, 10, 53, 54, 60, 64, 65, 70, 120] {
        for _ in 0..50 {
            check(random_digits(length, &mut r), 1);
        }
        check(vec![1; length], 1);
        check(vec![0; length], 1);
    }
}

#[test]
fn life_from_f64_round_trips_dyadic_values() {
    let mut r = rng(32);
    for order in [1u32, 3, 10, 24, 40, 53] {
        for _ in 0..200 {
            let k = r_below(&mut r, 1u64 << order);
            let l = k as f64 * pow2(-(order as i32));
            let life = Life::from_f64(2, l, order as usize);
            assert_eq!(life, Life::node(2, k, order), "{k}/2^{order}");
            assert_eq!(life.value(), l);
            // more digits than needed only add zeros
            assert_eq!(Life::from_f64(2, l, order as usize + 20).value(), l);
        }
    }
    for _ in 0..1000 {
        let l = uniform01(&mut r);
        assert_eq!(Life::from_f64(2, l, 53).value(), l);
    }
    assert_eq!(Life::from_f64(2, 1.0, 10), Life::node(2, 1 << 10, 10));
    assert_eq!(Life::from_f64(2, 1.0, 10).value(), 1.0);
    assert_eq!(Life::from_f64(2, 0.0, 10), Life::node(2, 0, 10));
    assert_eq!(Life::from_f64(2, 0.75, 1).prefix(3), vec![1, 0, 0]);
}

fn r_below(r: &mut Pcg64, n: u64) -> u64 {
    ((uniform01(r) * n as f64) as u64).min(n - 1)
}

#[test]
fn life_shifted_drops_the_first_digits() {
    let mut r = rng(33);
    for _ in 0..200 {
        let length = r_below(&mut r, 150) as usize;
        let tail = u8::from(uniform01(&mut r) < 0.5);
        let digits = random_digits(length, &mut r);
        let life = Life::new(2, &digits, tail);
        for n in [0, 1, 2, 17, length / 2, length, length + 1, length + 40] {
            let shifted = life.shifted(n);
            for k in 0..length + 60 {
                assert_eq!(shifted.digit(k), life.digit(n + k), "shift {n} digit {k}");
            }
            assert_eq!(life.shifted(n).shifted(3), life.shifted(n + 3));
            assert_eq!(
                shifted.value().to_bits(),
                exact_value(&digits[n.min(length)..], tail).to_bits()
            );
        }
        for n in [0, 1, 30, 53, 64, 70, length] {
            let prefix = life.prefix(n);
            assert_eq!(prefix.len(), n);
            assert_eq!(
                life.prefix_value(n).to_bits(),
                exact_value(&prefix, 0).to_bits(),
                "prefix {n}"
            );
        }
    }
}
