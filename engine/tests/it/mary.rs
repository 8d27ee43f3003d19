//! M-ary action sets: base-M life values, the M-adic Faber–Schauder expansion, the preset
//! orders and the controllers over M actions, against references computed independently.

use crate::common::{self, max_abs, rng};

use num_bigint::BigUint;
use rand_core::Rng;
use scorelife_engine::control::{Approx, Diagnostics, Exact, Optimizer};
use scorelife_engine::cost::{Cost, PAPER_Q};
use scorelife_engine::faber::Faber;
use scorelife_engine::life::Life;
use scorelife_engine::params::{Params, Preset, largest_order};
use scorelife_engine::rng::{Pcg64, uniform01};
use scorelife_engine::score::ScoreLife;
use scorelife_engine::system::System;
use scorelife_engine::systems::cartpole;
use scorelife_engine::systems::cartpole::{CartPole, Forces, State};

const TWO: &[f64] = &[-10.0, 10.0];
const THREE: &[f64] = &[-10.0, 0.0, 10.0];
const FOUR: &[f64] = &[-10.0, -5.0, 5.0, 10.0];

fn forces(u: &[f64]) -> Forces {
    cartpole::forces(u).expect("a valid force set")
}

fn below(r: &mut Pcg64, n: u64) -> u64 {
    ((uniform01(r) * n as f64) as u64).min(n - 1)
}

fn digits(r: &mut Pcg64, m: u8, n: usize) -> Vec<u8> {
    (0..n).map(|_| below(r, u64::from(m)) as u8).collect()
}

/// Models of both costs for a force set.
fn models(u: &[f64]) -> Vec<ScoreLife<CartPole>> {
    let system = CartPole::new(forces(u));
    vec![
        ScoreLife::of(system, Cost::Quadratic { q: PAPER_Q }, 0.5, 60),
        ScoreLife::of(system, Cost::Alive, 0.8, 120),
    ]
}

fn states() -> Vec<State> {
    vec![
        CartPole::reset(0),
        [0.3, -0.8, 0.05, 0.6],
        [-0.1, 0.4, 0.18, 1.2],
    ]
}

// ---------------------------------------------------------------- life values

#[test]
fn nodes_are_the_base_m_digits_of_k() {
    for m in 2u8..=16 {
        let top = largest_order(m, 12);
        for order in 1..=top {
            let count = u64::from(m).pow(order);
            let nodes = Life::nodes(m, order);
            assert_eq!(nodes.len() as u64, count + 1);
            for k in (0..count).step_by((count / 40).max(1) as usize) {
                let node = Life::node(m, k, order);
                assert_eq!(node, nodes[k as usize]);
                let read = (0..order as usize)
                    .fold(0u64, |a, i| a * u64::from(m) + u64::from(node.digit(i)));
                assert_eq!(read, k, "node {k}/{m}^{order}");
                assert!((order as usize..order as usize + 70).all(|i| node.digit(i) == 0));
                // IEEE division of two exact integers is the correctly rounded k / M^n
                assert_eq!(node.value().to_bits(), (k as f64 / count as f64).to_bits());
            }
            let one = Life::node(m, count, order);
            assert!((0..200).all(|i| one.digit(i) == m - 1));
            assert_eq!(one.value(), 1.0);
        }
    }
}

#[test]
fn random_lives_follow_the_drawing_rule() {
    for m in [2u8, 3, 4, 5, 6, 7, 8, 10, 15, 16] {
        for horizon in [1usize, 15, 16, 17, 21, 22, 31, 32, 33, 63, 64, 65, 200] {
            let mut a = rng(u64::from(m) * 1000 + horizon as u64);
            let mut b = a.clone();
            let life = Life::random(m, horizon, &mut a);
            let mut expected = Vec::new();
            if m.is_power_of_two() {
                // b bits a digit, floor(64 / b) digits a draw, most significant first
                let bits = m.trailing_zeros();
                let per = (64 / bits) as usize;
                while expected.len() < horizon {
                    let word = b.next_u64();
                    for i in 0..per.min(horizon - expected.len()) {
                        let shift = 64 - bits * (i as u32 + 1);
                        expected.push(((word >> shift) & (u64::from(m) - 1)) as u8);
                    }
                }
            } else {
                // one draw a digit: floor(u M / 2^64)
                for _ in 0..horizon {
                    let u = BigUint::from(b.next_u64()) * m;
                    expected.push((u >> 64u8).iter_u32_digits().next().unwrap_or(0) as u8);
                }
            }
            assert_eq!(life.prefix(horizon), expected, "M = {m}, horizon {horizon}");
            assert!((horizon..horizon + 70).all(|k| life.digit(k) == 0));
            // the two generators drew the same number of times
            assert_eq!(a.next_u64(), b.next_u64(), "M = {m}, horizon {horizon}");
        }
    }
}

#[test]
fn random_digits_are_uniform() {
    for m in [3u8, 4, 5, 8] {
        let mut r = rng(7);
        let mut counts = vec![0usize; usize::from(m)];
        for _ in 0..200 {
            let life = Life::random(m, 200, &mut r);
            for d in life.prefix(200) {
                counts[usize::from(d)] += 1;
            }
        }
        let mean = 40_000.0 / f64::from(m);
        for (d, &c) in counts.iter().enumerate() {
            // 6 standard deviations of a binomial count
            assert!(
                (c as f64 - mean).abs() < 6.0 * mean.sqrt(),
                "M = {m}: digit {d} drawn {c} times, expected about {mean}"
            );
        }
    }
}

#[test]
fn values_are_correctly_rounded_in_every_base() {
    let mut r = rng(41);
    for m in 2u8..=16 {
        let check = |digits: &[u8], tail: u8| {
            let want = common::exact_value(m, digits, tail);
            let got = Life::new(m, digits, tail).value();
            assert_eq!(
                got.to_bits(),
                want.to_bits(),
                "M = {m}: {got:e} != {want:e} for {digits:?} then {tail} forever"
            );
        };
        for length in [
            0usize, 1, 2, 5, 20, 33, 34, 40, 41, 53, 54, 64, 65, 81, 82, 130, 300,
        ] {
            for _ in 0..12 {
                let d = digits(&mut r, m, length);
                let tail = below(&mut r, u64::from(m)) as u8;
                for t in [0, m - 1, tail] {
                    check(&d, t);
                }
            }
            check(&vec![m - 1; length], m - 1);
            check(&vec![m - 1; length], 0);
            check(&vec![0; length], 0);
            // (the reference stops at the normal range: 2^-900 and above)
            if length as f64 * f64::from(m).log2() < 900.0 {
                check(&vec![0; length], 1);
            }
        }
        // many leading zeros: the fixed-point shortcut cannot decide, the exact path does
        for zeros in [10usize, 30, 60, 100, 200] {
            for _ in 0..4 {
                let mut d = vec![0u8; zeros];
                d.push(1 + below(&mut r, u64::from(m - 1)) as u8);
                d.extend(digits(&mut r, m, 60));
                check(&d, 0);
                check(&d, m - 1);
            }
        }
        // random lives, and prefixes of them
        for horizon in [1usize, 50, 200] {
            let life = Life::random(m, horizon, &mut r);
            assert_eq!(
                life.value().to_bits(),
                common::exact_value(m, &life.prefix(horizon), 0).to_bits()
            );
            for n in [0, 1, horizon / 2, horizon] {
                assert_eq!(
                    life.prefix_value(n).to_bits(),
                    common::exact_value(m, &life.prefix(n), 0).to_bits()
                );
            }
        }
    }
}

/// The base-M digits of p / M^n (p < M^n) as n digits.
fn digits_of(m: u8, p: &BigUint, n: usize) -> Vec<u8> {
    let mut rest = p.clone();
    let mut out = vec![0u8; n];
    for d in out.iter_mut().rev() {
        *d = (&rest % m).iter_u32_digits().next().unwrap_or(0) as u8;
        rest /= m;
    }
    out
}

#[test]
fn exact_ties_round_to_even() {
    // a finite base-M expansion is a dyadic midpoint only when M is even: 0.5 + j 2^-54
    // needs M^n divisible by 2^54
    for m in [6u8, 10, 12, 14] {
        let twos = m.trailing_zeros() as usize;
        let n = 54usize.div_ceil(twos);
        let whole = BigUint::from(m).pow(n as u32);
        let unit = &whole >> 54u8;
        let half = &whole >> 1u8;
        let at = |j: u32, nudge: i8| {
            let p = &half + &unit * j;
            let p = match nudge {
                1 => p + 1u8,
                -1 => p - 1u8,
                _ => p,
            };
            Life::new(m, &digits_of(m, &p, n), 0).value()
        };
        let ulp = f64::EPSILON / 2.0; // the spacing of f64 in [0.5, 1)
        // 0.5 + 2^-54 lies halfway between 0.5 (even) and 0.5 + 2^-53 (odd)
        assert_eq!(at(1, 0), 0.5, "M = {m}");
        assert_eq!(at(1, 1), 0.5 + ulp, "M = {m}");
        assert_eq!(at(1, -1), 0.5, "M = {m}");
        // 0.5 + 3 2^-54 lies halfway between 0.5 + 2^-53 (odd) and 0.5 + 2^-52 (even)
        assert_eq!(at(3, 0), 0.5 + 2.0 * ulp, "M = {m}");
        assert_eq!(at(3, -1), 0.5 + ulp, "M = {m}");
    }
}

#[test]
fn from_f64_gives_the_exact_digits_of_l() {
    let mut r = rng(43);
    for m in [2u8, 3, 4, 5, 7, 10, 16] {
        for _ in 0..200 {
            let l = uniform01(&mut r) * if below(&mut r, 4) == 0 { 1e-9 } else { 1.0 };
            let n = 1 + below(&mut r, 40) as usize;
            let life = Life::from_f64(m, l, n);
            // reference: l = a / 2^s exactly; digit k is floor(M^(k+1) a / 2^s) mod M
            let (mantissa, exponent, _) = decode(l);
            let a = BigUint::from(mantissa);
            let s = -i64::from(exponent) as u64;
            for k in 0..n {
                let scaled = (&a * BigUint::from(m).pow(k as u32 + 1)) >> s;
                let want = (scaled % m).iter_u32_digits().next().unwrap_or(0) as u8;
                assert_eq!(life.digit(k), want, "M = {m}, l = {l:e}, digit {k}");
            }
            assert!((n..n + 20).all(|k| life.digit(k) == 0));
            // the digits are the floor: their value is at most l, and within M^-n of it
            assert!(life.value() <= l);
            // (value() rounds the digits' real number, by at most half a unit of l's size)
            let gap = f64::from(m).powi(-(n as i32)) * (1.0 + 1e-12) + f64::EPSILON * l;
            assert!(l - life.value() <= gap);
        }
        assert_eq!(
            Life::from_f64(m, 1.0, 7),
            Life::node(m, u64::from(m).pow(7), 7)
        );
        assert_eq!(Life::from_f64(m, 0.0, 7), Life::node(m, 0, 7));
    }
    // for M = 4 the nodes k / 4^n are dyadic, so their f64 gives their digits back
    for k in 0..256u64 {
        let life = Life::from_f64(4, k as f64 / 256.0, 4);
        assert_eq!(life, Life::node(4, k, 4));
    }
}

/// (mantissa, exponent, sign) with l = mantissa 2^exponent.
fn decode(l: f64) -> (u64, i16, i8) {
    let bits = l.to_bits();
    let exponent = ((bits >> 52) & 0x7ff) as i16;
    let mantissa = if exponent == 0 {
        (bits & 0xf_ffff_ffff_ffff) << 1
    } else {
        (bits & 0xf_ffff_ffff_ffff) | 0x10_0000_0000_0000
    };
    (mantissa, exponent - 1075, 1)
}

#[test]
fn shifted_drops_the_first_digits_in_every_base() {
    let mut r = rng(44);
    for m in [3u8, 4, 8, 13] {
        for _ in 0..40 {
            let length = below(&mut r, 150) as usize;
            let tail = below(&mut r, u64::from(m)) as u8;
            let d = digits(&mut r, m, length);
            let life = Life::new(m, &d, tail);
            for n in [0, 1, 17, length / 2, length, length + 5] {
                let shifted = life.shifted(n);
                for k in 0..length + 40 {
                    assert_eq!(shifted.digit(k), life.digit(n + k));
                }
                assert_eq!(shifted.base(), m);
            }
        }
    }
}

// ---------------------------------------------------------------- M-adic Faber–Schauder

fn node_sets() -> Vec<(u8, u32, Vec<f64>)> {
    let mut out = Vec::new();
    for (u, orders) in [(TWO, [1u32, 4, 8]), (THREE, [1, 3, 5]), (FOUR, [1, 2, 4])] {
        for model in models(u) {
            for state in states() {
                for order in orders {
                    out.push((model.actions(), order, model.node_values(&state, order)));
                }
            }
        }
    }
    out
}

#[test]
fn levels_hold_m_minus_1_times_m_to_the_j_coefficients() {
    for (m, order, values) in node_sets() {
        let faber = Faber::from_nodes(m, &values);
        assert_eq!(faber.order(), order as usize);
        let sizes: Vec<usize> = faber.levels.iter().map(Vec::len).collect();
        let expected: Vec<usize> = (0..order)
            .map(|j| usize::from(m - 1) * usize::from(m).pow(j))
            .collect();
        assert_eq!(sizes, expected);
        assert_eq!(faber.a0, values[0]);
        assert_eq!(faber.a1, values[values.len() - 1] - values[0]);
        // each coefficient is its node's value minus the level-j interpolation there
        let n = values.len() - 1;
        let mm = usize::from(m);
        for (j, level) in faber.levels.iter().enumerate() {
            let stride = n / mm.pow(j as u32);
            for (index, &alpha) in level.iter().enumerate() {
                let (i, r) = (index / (mm - 1), index % (mm - 1) + 1);
                let (left, right) = (values[i * stride], values[(i + 1) * stride]);
                let t = r as f64 / m as f64;
                let node = values[i * stride + r * stride / mm];
                let want = node - ((1.0 - t) * left + t * right);
                assert!((alpha - want).abs() <= 1e-12 * max_abs(&values));
            }
        }
    }
}

#[test]
fn the_interpolant_equals_the_node_values_at_the_nodes() {
    for (m, order, values) in node_sets() {
        let faber = Faber::from_nodes(m, &values);
        let scale = max_abs(&values).max(1e-300);
        let n = values.len() - 1;
        for (k, &v) in values.iter().enumerate() {
            let got = faber.eval(k as f64 / n as f64);
            assert!(
                (got - v).abs() <= 1e-12 * scale,
                "M = {m} order {order} node {k}: {got} != {v}"
            );
        }
    }
}

#[test]
fn the_interpolant_is_linear_between_adjacent_nodes() {
    for (m, order, values) in node_sets() {
        let faber = Faber::from_nodes(m, &values);
        let scale = max_abs(&values).max(1e-300);
        let n = values.len() - 1;
        for k in 0..n {
            for f in [0.1, 0.25, 0.5, 0.9] {
                let l = (k as f64 + f) / n as f64;
                let linear = (1.0 - f) * values[k] + f * values[k + 1];
                let got = faber.eval(l);
                assert!(
                    (got - linear).abs() <= 1e-11 * scale,
                    "M = {m} order {order}, between nodes {k} and {}: {got} != {linear}",
                    k + 1
                );
            }
        }
    }
}

#[test]
fn evaluation_in_o_order_equals_the_sum_of_all_hats() {
    let mut r = rng(45);
    for (m, order, values) in node_sets() {
        let faber = Faber::from_nodes(m, &values);
        let mass = faber.a0.abs()
            + faber.a1.abs()
            + faber.levels.iter().flatten().map(|a| a.abs()).sum::<f64>();
        let n = values.len() - 1;
        let points: Vec<f64> = (0..100)
            .map(|_| uniform01(&mut r))
            .chain((0..=n).map(|k| k as f64 / n as f64))
            .collect();
        for l in points {
            let mut naive = faber.a0 + faber.a1 * l;
            for (j, level) in faber.levels.iter().enumerate() {
                for (index, &alpha) in level.iter().enumerate() {
                    naive += alpha * Faber::hat(m, index, j, l);
                }
            }
            let got = faber.eval(l);
            assert!(
                (got - naive).abs() <= 1e-12 * mass.max(1e-300),
                "M = {m} order {order} at {l}: {got} != {naive}"
            );
        }
    }
}

#[test]
fn hats_are_unit_tents_around_their_nodes() {
    for m in [2u8, 3, 4, 5] {
        let mm = usize::from(m);
        for j in 0..4usize {
            let fine = (m as f64).powi(j as i32 + 1);
            for index in 0..(mm - 1) * mm.pow(j as u32) {
                let node = index / (mm - 1) * mm + index % (mm - 1) + 1;
                let c = node as f64 / fine;
                let h = 1.0 / fine;
                assert!((Faber::hat(m, index, j, c) - 1.0).abs() <= 1e-12);
                for outside in [c - h, c + h, c - 1.5 * h, c + 3.0 * h, 0.0, 1.0] {
                    assert!(Faber::hat(m, index, j, outside).abs() <= 1e-12);
                }
                for f in [0.25, 0.5, 0.75] {
                    assert!((Faber::hat(m, index, j, c - f * h) - (1.0 - f)).abs() <= 1e-12);
                    assert!((Faber::hat(m, index, j, c + f * h) - (1.0 - f)).abs() <= 1e-12);
                }
            }
        }
    }
}

#[test]
fn the_derivative_is_the_right_slope_of_the_interpolant() {
    let mut r = rng(46);
    for (m, order, values) in node_sets() {
        let faber = Faber::from_nodes(m, &values);
        let n = values.len() - 1;
        let intervals = n as f64;
        let mass = faber.a1.abs() + faber.levels.iter().flatten().map(|a| a.abs()).sum::<f64>();
        let tolerance = 1e-11 * intervals * (max_abs(&values) + mass).max(1e-300);
        let slope = |k: usize| (values[k + 1] - values[k]) * intervals;
        for _ in 0..200 {
            let l = uniform01(&mut r);
            let k = ((l * intervals).floor() as usize).min(n - 1);
            // away from the nodes, where rounding could put l in the other interval
            let f = l * intervals - k as f64;
            if !(1e-9..1.0 - 1e-9).contains(&f) {
                continue;
            }
            let got = faber.derivative(l);
            assert!(
                (got - slope(k)).abs() <= tolerance,
                "M = {m} order {order} at {l}: {got} != {}",
                slope(k)
            );
        }
    }
}

#[test]
fn a_lower_order_reads_every_m_th_node() {
    for u in [THREE, FOUR] {
        let model = &models(u)[0];
        let m = usize::from(model.actions());
        for state in states() {
            let fine = model.node_values(&state, 4);
            let coarse = model.node_values(&state, 3);
            for (k, v) in coarse.iter().enumerate() {
                assert_eq!(v.to_bits(), fine[k * m].to_bits(), "M = {m} node {k}");
            }
        }
    }
}

#[test]
fn optimizers_work_on_the_m_adic_expansion() {
    for (m, order, values) in node_sets() {
        let faber = Faber::from_nodes(m, &values);
        let (k, min) = Faber::global_min(&values);
        let n = values.len() - 1;
        assert_eq!(min.l, k as f64 / n as f64);
        assert!(values[..k].iter().all(|&v| v > min.value));
        let grid = (0..=4 * n)
            .map(|i| faber.eval(i as f64 / (4 * n) as f64))
            .fold(f64::INFINITY, f64::min);
        assert!(
            grid >= min.value - 1e-12 * max_abs(&values),
            "M = {m} order {order}"
        );
        for seed in 0..3 {
            let found = faber.paper_min(&mut rng(seed));
            assert!((0.0..1.0).contains(&found.l));
            assert_eq!(found.value.to_bits(), faber.eval(found.l).to_bits());
        }
    }
}

// ---------------------------------------------------------------- presets and forces

#[test]
fn preset_orders_follow_the_number_of_actions() {
    let orders: Vec<u32> = (2u8..=16).map(|m| largest_order(m, 10)).collect();
    assert_eq!(orders, [10, 6, 5, 4, 3, 3, 3, 3, 3, 2, 2, 2, 2, 2, 2]);
    for (u, order, replan) in [(TWO, 10, 10), (THREE, 6, 6), (FOUR, 5, 5)] {
        for preset in [Preset::ApproxPaper, Preset::ExactPaper] {
            let params = preset.params().with_actions(forces(u));
            assert_eq!((params.order, params.replan), (order, replan));
            assert_eq!(params.actions.as_slice(), u);
            params.validate().expect("valid");
        }
    }
    // M^order <= 2^24
    let four = Preset::ExactPaper.params().with_actions(forces(FOUR));
    assert_eq!(four.max_order(), 12);
    let too_fine = Params {
        order: 13,
        ..four.clone()
    };
    let error = too_fine.validate().expect_err("4^13 > 2^24");
    assert_eq!(error.parameter(), "order");
    assert_eq!(error.value(), "13");
    assert!(error.to_string().contains("1..=12"), "{error}");
    assert!(Params { order: 12, ..four }.validate().is_ok());
    // two actions keep today's parameters exactly
    assert_eq!(
        Preset::ExactPaper
            .params()
            .with_actions(cartpole::GYMNASIUM_FORCES),
        Preset::ExactPaper.params()
    );
}

#[test]
fn force_sets_are_checked() {
    assert!(cartpole::forces(&[1.0]).is_err());
    assert!(cartpole::forces(&[]).is_err());
    let seventeen: Vec<f64> = (0..17).map(f64::from).collect();
    assert!(cartpole::forces(&seventeen).is_err());
    assert!(cartpole::forces(&seventeen[..16]).is_ok());
    assert!(cartpole::forces(&[1.0, 2.0, 1.0]).is_err());
    assert!(cartpole::forces(&[0.0, -0.0]).is_err());
    assert!(cartpole::forces(&[1.0, f64::NAN]).is_err());
    assert!(cartpole::forces(&[1.0, f64::INFINITY]).is_err());
    assert!(cartpole::forces(&[-100.0, 100.0]).is_ok());
    assert!(cartpole::forces(&[-100.5, 100.0]).is_err());
    assert_eq!(forces(FOUR).to_string(), "-10,-5,5,10");
    assert_eq!(serde_json_list(forces(THREE)), "[-10.0,0.0,10.0]");
}

fn serde_json_list(f: Forces) -> String {
    serde_json::to_string(&f).expect("json")
}

#[test]
fn a_zero_force_pushes_as_gymnasium_does() {
    // gymnasium computes -force_mag for action 0, so a zero push is -0.0; the steps agree
    // with a push of +0.0 in value, and with gymnasium's to the bit (golden.rs)
    let system = CartPole::new(forces(THREE));
    assert_eq!(system.actions(), 3);
    assert_eq!(system.action_label(1), "0");
    assert_eq!(system.action_label(3 - 1), "10");
    let x = [0.01, -0.02, 0.03, 0.04];
    let pushed = system.step(&x, 1);
    let two = CartPole::default();
    // -10 and +10 are digits 0 and 2 here, 0 and 1 for gymnasium's two
    assert_eq!(system.step(&x, 0), two.step(&x, 0));
    assert_eq!(system.step(&x, 2), two.step(&x, 1));
    assert_ne!(pushed, two.step(&x, 0));
}

// ---------------------------------------------------------------- controllers

#[test]
fn the_approximate_controller_weighs_all_m_actions() {
    for u in [THREE, FOUR] {
        let system = CartPole::new(forces(u));
        let model = ScoreLife::of(system, Cost::Alive, 0.8, 100);
        let mut controller = Approx::new(model, 2, 50, rng(3));
        for state in states() {
            let decision = controller.decide(&state).expect("fit");
            let Diagnostics::Approx { q } = &decision.diagnostics else {
                panic!("not an approx decision");
            };
            assert_eq!(q.len(), u.len());
            let best = q.iter().copied().fold(f64::INFINITY, f64::min);
            let first = q.iter().position(|&v| v == best).expect("a minimum");
            assert_eq!(usize::from(decision.action), first);
        }
        // every next state fallen: all Q(a) = -1, and the lowest action wins the tie
        let fallen = [0.0, 0.0, 0.5, 0.0];
        let decision = controller.decide(&fallen).expect("fit");
        assert_eq!(decision.action, 0);
        assert_eq!(
            decision.diagnostics,
            Diagnostics::Approx {
                q: vec![-1.0; u.len()]
            }
        );
    }
}

#[test]
fn the_exact_controller_executes_base_m_digits() {
    for (u, order) in [(THREE, 4u32), (FOUR, 4)] {
        let system = CartPole::new(forces(u));
        let m = system.actions();
        let model = ScoreLife::of(system, Cost::Quadratic { q: PAPER_Q }, 0.5, 60);
        let state = CartPole::reset(2);
        let mut exact = Exact::new(model, order, 3, Optimizer::Global, rng(0));
        let values = model.node_values(&state, order);
        let (k, min) = Faber::global_min(&values);
        let (planned_min, digits) = exact.plan(&state);
        assert_eq!(planned_min, min);
        assert_eq!(digits, Life::node(m, k as u64, order).prefix(3));
        // the paper's optimizer: the digits of its l*
        let mut paper = Exact::new(model, order, 3, Optimizer::Paper, rng(0));
        let (found, digits) = paper.plan(&state);
        assert_eq!(digits, Life::from_f64(m, found.l, 3).prefix(3));
        assert!(digits.iter().all(|&d| d < m));
    }
}

#[test]
fn episodes_step_with_the_chosen_forces() {
    for (u, controller) in [(THREE, "approx"), (FOUR, "exact")] {
        let base = if controller == "approx" {
            Preset::ApproxPaper.params()
        } else {
            Preset::ExactPaper.params()
        };
        let params = Params {
            samples: 40,
            horizon: 60,
            ..base.with_actions(forces(u))
        };
        let episode = params.run_episode(12).expect("episode");
        assert_eq!(episode.steps(), 12);
        let system = CartPole::new(params.actions);
        let mut x: State = params.initial_state().to_array();
        for t in &episode.trajectory {
            assert!(usize::from(t.action) < u.len());
            assert_eq!(t.state, x);
            x = system.step(&x, t.action);
        }
        assert_eq!(episode.state, x);
    }
}
