//! The numerical building blocks against independent references: the Faber–Schauder
//! expansion, the polynomial fit and its minimum, life values, and thread-count determinism.

use crate::common::{max_abs, rng};
use scorelife_engine::control::Diagnostics;
use scorelife_engine::cost::{Cost, PAPER_Q};
use scorelife_engine::curve::Curve;
use scorelife_engine::episode::Episode;
use scorelife_engine::faber::Faber;
use scorelife_engine::life::Life;
use scorelife_engine::params::{Params, Preset};
use scorelife_engine::poly::{FitError, MAX_DEGREE, Poly};
use scorelife_engine::rng::{Pcg64, uniform, uniform01};
use scorelife_engine::score::ScoreLife;
use scorelife_engine::systems::cartpole::{CartPole, State};

// ---------------------------------------------------------------- helpers

fn quadratic() -> ScoreLife<CartPole> {
    ScoreLife::new(Cost::Quadratic { q: PAPER_Q }, 0.5, 100)
}

fn alive() -> ScoreLife<CartPole> {
    ScoreLife::new(Cost::Alive, 0.8, 200)
}

/// A few states: two gymnasium resets, a moving one, and one close to falling (the alive
/// cost then has many distinct values).
fn states() -> Vec<State> {
    vec![
        CartPole::reset(0),
        CartPole::reset(7),
        [0.3, -0.8, 0.05, 0.6],
        [-0.1, 0.4, 0.18, 1.2],
    ]
}

fn models() -> Vec<ScoreLife<CartPole>> {
    vec![quadratic(), alive()]
}

fn close(a: f64, b: f64, tolerance: f64) -> bool {
    (a - b).abs() <= tolerance
}

/// 2^e for a normal exponent, built from its bits.
fn pow2(e: i32) -> f64 {
    assert!((-1022..=1023).contains(&e));
    f64::from_bits(((e + 1023) as u64) << 52)
}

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

// ---------------------------------------------------------------- Faber–Schauder

#[test]
fn faber_reproduces_every_node_value() {
    for model in models() {
        for state in states() {
            for order in [1u32, 4, 8, 10] {
                let values = model.node_values(&state, order);
                let faber = Faber::from_nodes(2, &values);
                assert_eq!(faber.order(), order as usize);
                let scale = max_abs(&values);
                let n = values.len() - 1;
                for (k, &v) in values.iter().enumerate() {
                    let got = faber.eval(k as f64 / n as f64);
                    assert!(
                        close(got, v, 1e-12 * v.abs().max(1e-3 * scale) + 1e-300),
                        "{:?} order {order} node {k}: {got} != {v}",
                        model.cost
                    );
                }
            }
        }
    }
}

#[test]
fn faber_is_linear_between_adjacent_nodes() {
    for model in models() {
        for state in states() {
            let order = 8u32;
            let values = model.node_values(&state, order);
            let faber = Faber::from_nodes(2, &values);
            let scale = max_abs(&values);
            let width = pow2(-(order as i32));
            for k in 0..values.len() - 1 {
                for f in [0.25, 0.5, 0.75] {
                    let l = k as f64 * width + f * width;
                    let linear = (1.0 - f) * values[k] + f * values[k + 1];
                    let got = faber.eval(l);
                    assert!(
                        close(got, linear, 1e-12 * scale),
                        "node {k} + {f}: {got} != {linear}"
                    );
                }
            }
        }
    }
}

#[test]
fn faber_eval_equals_the_literal_sum_of_all_hats() {
    let mut r = rng(11);
    for model in models() {
        for state in states() {
            for order in [1u32, 3, 7, 10] {
                let values = model.node_values(&state, order);
                let faber = Faber::from_nodes(2, &values);
                let mass = faber.a0.abs()
                    + faber.a1.abs()
                    + faber.levels.iter().flatten().map(|a| a.abs()).sum::<f64>();
                let n = values.len() - 1;
                let points: Vec<f64> = (0..200)
                    .map(|_| uniform01(&mut r))
                    .chain((0..=n).step_by((n / 8).max(1)).map(|k| k as f64 / n as f64))
                    .chain([0.0, 1.0])
                    .collect();
                for l in points {
                    let mut reference = faber.a0 + faber.a1 * l;
                    for (j, level) in faber.levels.iter().enumerate() {
                        for (i, &alpha) in level.iter().enumerate() {
                            reference += alpha * Faber::hat(2, i, j, l);
                        }
                    }
                    let got = faber.eval(l);
                    assert!(
                        close(got, reference, 1e-12 * mass),
                        "order {order} l {l}: {got} != {reference}"
                    );
                }
            }
        }
    }
}

#[test]
fn faber_hats_are_unit_tents_on_their_support() {
    let mut r = rng(12);
    for j in 0..8usize {
        let width = pow2(-(j as i32));
        for i in 0..1usize << j {
            let (left, right) = (i as f64 * width, (i + 1) as f64 * width);
            assert_eq!(Faber::hat(2, i, j, (left + right) / 2.0), 1.0);
            assert_eq!(Faber::hat(2, i, j, left), 0.0);
            assert_eq!(Faber::hat(2, i, j, right), 0.0);
            for _ in 0..20 {
                let l = uniform01(&mut r);
                let expected = if l <= left || l >= right {
                    0.0
                } else {
                    1.0 - (2.0 * (l - left) / width - 1.0).abs()
                };
                assert!(
                    close(Faber::hat(2, i, j, l), expected, 1e-12 * (j as f64).exp2()),
                    "hat {i},{j} at {l}"
                );
            }
        }
    }
}

#[test]
fn faber_derivative_is_the_right_slope_of_the_interpolant() {
    let mut r = rng(13);
    for model in models() {
        for state in states() {
            for order in [1u32, 5, 9] {
                let values = model.node_values(&state, order);
                let faber = Faber::from_nodes(2, &values);
                let n = values.len() - 1;
                let intervals = n as f64;
                let mass =
                    faber.a1.abs() + faber.levels.iter().flatten().map(|a| a.abs()).sum::<f64>();
                let tolerance = 1e-12 * intervals * (max_abs(&values) + mass);
                let slope = |k: usize| (values[k + 1] - values[k]) * intervals;
                for k in 0..n {
                    let got = faber.derivative(k as f64 / intervals);
                    assert!(
                        close(got, slope(k), tolerance),
                        "order {order} node {k}: {got} != {}",
                        slope(k)
                    );
                }
                for _ in 0..300 {
                    let l = uniform01(&mut r);
                    let k = ((l * intervals).floor() as usize).min(n - 1);
                    let got = faber.derivative(l);
                    assert!(
                        close(got, slope(k), tolerance),
                        "order {order} l {l}: {got} != {}",
                        slope(k)
                    );
                }
            }
        }
    }
}

/// S has a jump at every dyadic point (digits then zeros on the right, then ones on the
/// left), so the interpolants converge in mean, not uniformly: next to a node c of order
/// <= n the order-n ramp spans 2^-n but the order-14 one only 2^-14, and the sup distance
/// stays near (1 - 2^(n-14)) times the largest such jump. The test checks the mean distance
/// (which must fall steadily) and bounds the sup distance by the oscillation of the fine
/// node values over each order-n interval (both interpolants lie inside that range).
#[test]
fn faber_expansions_converge_to_the_finest_one() {
    const FINE: u32 = 14;
    for model in models() {
        for state in states() {
            let fine_values = model.node_values(&state, FINE);
            let fine = Faber::from_nodes(2, &fine_values);
            let grid: Vec<f64> = (0..=1usize << 16).map(|k| k as f64 * pow2(-16)).collect();
            let fine_on_grid: Vec<f64> = grid.iter().map(|&l| fine.eval(l)).collect();
            let scale = max_abs(&fine_values);
            let mut means = Vec::new();
            for order in 2..=12u32 {
                // the order-n nodes are the order-14 nodes k 2^(14-n): same digits, same values
                let values = model.node_values(&state, order);
                let stride = 1usize << (FINE - order);
                for (k, v) in values.iter().enumerate() {
                    assert_eq!(
                        v.to_bits(),
                        fine_values[k * stride].to_bits(),
                        "order {order} node {k}"
                    );
                }
                let coarse = Faber::from_nodes(2, &values);
                let distance: Vec<f64> = grid
                    .iter()
                    .zip(&fine_on_grid)
                    .map(|(&l, &f)| (coarse.eval(l) - f).abs())
                    .collect();
                let sup = distance.iter().copied().fold(0.0f64, f64::max);
                let oscillation = fine_values
                    .windows(stride + 1)
                    .step_by(stride)
                    .map(|w| {
                        w.iter().copied().fold(f64::NEG_INFINITY, f64::max)
                            - w.iter().copied().fold(f64::INFINITY, f64::min)
                    })
                    .fold(0.0f64, f64::max);
                assert!(
                    sup <= oscillation + 1e-12 * scale,
                    "order {order}: sup {sup} > oscillation {oscillation}"
                );
                means.push(distance.iter().sum::<f64>() / distance.len() as f64);
            }
            let label = format!("{:?} at {state:?}: mean distances {means:?}", model.cost);
            if fine_values.iter().all(|&v| v == fine_values[0]) {
                assert!(
                    means.iter().all(|&d| d <= 1e-12 * scale),
                    "constant S: {label}"
                );
                continue;
            }
            for w in means.windows(2) {
                assert!(w[1] <= w[0] * (1.0 + 1e-9), "not non-increasing: {label}");
            }
            assert!(
                means[10] <= 0.1 * means[0],
                "order 12 is not much closer than order 2: {label}"
            );
        }
    }
}

#[test]
fn faber_global_min_is_the_minimum_over_a_dense_grid() {
    for model in models() {
        for state in states() {
            for order in [2u32, 6, 10] {
                let values = model.node_values(&state, order);
                let faber = Faber::from_nodes(2, &values);
                let (k, min) = Faber::global_min(&values);
                let n = values.len() - 1;
                assert_eq!(min.value.to_bits(), values[k].to_bits());
                assert_eq!(min.l, k as f64 / n as f64);
                // ties: the smallest l wins
                assert!(
                    values[..k].iter().all(|&v| v > min.value),
                    "node {k} is not the first minimum"
                );
                assert!(values.iter().all(|&v| v >= min.value));
                let scale = max_abs(&values);
                let grid_min = (0..=8 * n)
                    .map(|i| faber.eval(i as f64 / (8 * n) as f64))
                    .fold(f64::INFINITY, f64::min);
                assert!(
                    close(grid_min, min.value, 1e-12 * scale),
                    "grid min {grid_min} != {}",
                    min.value
                );
            }
        }
    }
    // explicit ties
    let (k, min) = Faber::global_min(&[3.0, 1.0, 2.0, 1.0, 5.0]);
    assert_eq!((k, min.l, min.value), (1, 0.25, 1.0));
    let (k, min) = Faber::global_min(&[-1.0, -1.0, -1.0]);
    assert_eq!((k, min.l, min.value), (0, 0.0, -1.0));
    let (k, min) = Faber::global_min(&[2.0, 2.0, 0.5]);
    assert_eq!((k, min.l, min.value), (2, 1.0, 0.5));
}

#[test]
fn faber_paper_min_is_in_range_deterministic_and_consistent() {
    for model in models() {
        for state in states() {
            let values = model.node_values(&state, 10);
            let faber = Faber::from_nodes(2, &values);
            for seed in 0..40 {
                let a = faber.paper_min(&mut rng(seed));
                let b = faber.paper_min(&mut rng(seed));
                assert!((0.0..1.0).contains(&a.l), "l* = {} is outside [0, 1)", a.l);
                assert_eq!(
                    (a.l.to_bits(), a.value.to_bits()),
                    (b.l.to_bits(), b.value.to_bits())
                );
                assert_eq!(a.value.to_bits(), faber.eval(a.l).to_bits());
            }
        }
    }
    // a steep slope into l = 1 is clamped below 1
    let faber = Faber::from_nodes(2, &[0.0, -50.0, -100.0]);
    for seed in 0..20 {
        let m = faber.paper_min(&mut rng(seed));
        assert!(m.l < 1.0 && m.l >= 0.0);
        assert_eq!(m.value, faber.eval(m.l));
    }
}

// ---------------------------------------------------------------- polynomial fit

fn horner(coefficients: &[f64], l: f64) -> f64 {
    coefficients.iter().rev().fold(0.0, |acc, &c| acc * l + c)
}

#[test]
fn poly_recovers_known_polynomials() {
    let mut r = rng(21);
    for degree in 0..=MAX_DEGREE {
        for _ in 0..5 {
            let truth: Vec<f64> = (0..=degree).map(|_| uniform(&mut r, -1.0, 1.0)).collect();
            let ls: Vec<f64> = (0..200).map(|_| uniform01(&mut r)).collect();
            let ys: Vec<f64> = ls.iter().map(|&l| horner(&truth, l)).collect();
            let poly = Poly::fit(&ls, &ys, degree).expect("fit");
            assert_eq!(poly.degree, degree);
            assert_eq!(poly.coefficients.len(), degree + 1);
            // the power basis on [0, 1] is ill conditioned: the observed error grows like
            // 5^degree (2.7e-8 at degree 12); the fitted values stay near rounding
            let coefficient_tolerance = 1e-14 * 5f64.powi(degree as i32);
            for (k, (got, want)) in poly.coefficients.iter().zip(&truth).enumerate() {
                assert!(
                    close(*got, *want, coefficient_tolerance),
                    "degree {degree} coefficient {k}: {got} != {want}"
                );
            }
            for l in ls
                .iter()
                .copied()
                .chain((0..=100).map(|i| i as f64 / 100.0))
            {
                let (got, want) = (poly.eval(l), horner(&truth, l));
                assert!(
                    close(got, want, 1e-13),
                    "degree {degree} at {l}: {got} != {want}"
                );
                let power = horner(&poly.coefficients, l);
                assert!(
                    close(power, want, 1e-12),
                    "degree {degree} power form at {l}: {power} != {want}"
                );
            }
        }
    }
}

/// The minimum of p over [0, 1] from a grid of 10^5 intervals, each discrete local minimum
/// refined by golden-section search on its two neighbouring cells.
fn reference_min(poly: &Poly) -> (f64, f64) {
    const N: usize = 100_000;
    let values: Vec<f64> = (0..=N).map(|i| poly.eval(i as f64 / N as f64)).collect();
    let grid_min = values.iter().copied().fold(f64::INFINITY, f64::min);
    let mut refined = grid_min;
    for i in 0..=N {
        let left = if i > 0 { values[i - 1] } else { f64::INFINITY };
        let right = if i < N { values[i + 1] } else { f64::INFINITY };
        if values[i] <= left && values[i] <= right {
            let (mut a, mut b) = (
                (i.max(1) - 1) as f64 / N as f64,
                ((i + 1).min(N)) as f64 / N as f64,
            );
            let phi = (5f64.sqrt() - 1.0) / 2.0;
            for _ in 0..60 {
                let (c, d) = (b - phi * (b - a), a + phi * (b - a));
                if poly.eval(c) < poly.eval(d) {
                    b = d;
                } else {
                    a = c;
                }
            }
            refined = refined.min(poly.eval((a + b) / 2.0));
        }
    }
    (grid_min, refined)
}

fn check_minimum(poly: &Poly, label: &str) -> bool {
    let (grid_min, refined) = reference_min(poly);
    let scale = (0..=100)
        .map(|i| poly.eval(i as f64 / 100.0).abs())
        .fold(1.0f64, f64::max);
    let min = poly.min;
    assert!((0.0..=1.0).contains(&min.l), "{label}: l* = {}", min.l);
    assert_eq!(min.value.to_bits(), poly.eval(min.l).to_bits(), "{label}");
    assert!(
        min.value <= grid_min + 1e-12 * scale,
        "{label}: {} > grid min {grid_min}",
        min.value
    );
    assert!(
        close(min.value, refined, 1e-9 * scale),
        "{label}: {} != refined min {refined}",
        min.value
    );
    min.l > 1e-6 && min.l < 1.0 - 1e-6
}

#[test]
fn poly_minimum_agrees_with_a_dense_grid() {
    let mut r = rng(22);
    let mut interior = 0;
    let mut total = 0;
    for degree in 0..=MAX_DEGREE {
        for trial in 0..4 {
            // random Legendre coefficients: wiggly, often with interior minima
            let legendre: Vec<f64> = (0..=degree).map(|_| uniform(&mut r, -1.0, 1.0)).collect();
            let poly = Poly::from_legendre(legendre).expect("a well-scaled polynomial");
            interior += usize::from(check_minimum(
                &poly,
                &format!("legendre degree {degree} trial {trial}"),
            ));
            total += 1;
        }
        // fitted to the exact samples of a polynomial with roots in (0, 1): for even degree
        // it is positive at both ends and negative inside, so its minimum is interior
        if degree >= 2 {
            let roots: Vec<f64> = (0..degree).map(|_| uniform(&mut r, 0.05, 0.95)).collect();
            let product = |l: f64| roots.iter().map(|&root| 4.0 * (l - root)).product::<f64>();
            let ls: Vec<f64> = (0..200).map(|i| (i as f64 + 0.5) / 200.0).collect();
            let ys: Vec<f64> = ls.iter().map(|&l| product(l)).collect();
            let poly = Poly::fit(&ls, &ys, degree).expect("fit");
            let inside = check_minimum(&poly, &format!("roots degree {degree}"));
            if degree % 2 == 0 {
                assert!(
                    inside,
                    "degree {degree} with roots {roots:?}: minimum at {}",
                    poly.min.l
                );
            }
        }
        // a parabola with its vertex inside
        if degree == 2 {
            for _ in 0..10 {
                let c = uniform(&mut r, 0.1, 0.9);
                let poly = Poly::fit(
                    &[0.0, 0.5, 1.0],
                    &[c * c, (0.5 - c) * (0.5 - c), (1.0 - c) * (1.0 - c)],
                    2,
                )
                .expect("fit");
                assert!(check_minimum(&poly, "parabola"));
                assert!(close(poly.min.l, c, 1e-12), "vertex {} != {c}", poly.min.l);
            }
        }
    }
    assert!(
        interior * 4 >= total,
        "only {interior} of {total} random cases had an interior minimum"
    );
}

#[test]
fn poly_fit_errors() {
    let ls: Vec<f64> = (0..50).map(|i| i as f64 / 49.0).collect();
    let ys: Vec<f64> = ls.iter().map(|l| l * l).collect();
    assert_eq!(Poly::fit(&ls, &ys, 13), Err(FitError::DegreeTooHigh(13)));
    assert_eq!(Poly::fit(&ls, &ys, 40), Err(FitError::DegreeTooHigh(40)));
    assert!(Poly::fit(&ls, &ys, MAX_DEGREE).is_ok());
    for degree in 0..=MAX_DEGREE {
        for samples in 0..=degree {
            assert_eq!(
                Poly::fit(&ls[..samples], &ys[..samples], degree),
                Err(FitError::TooFewSamples { degree, samples }),
                "degree {degree}, {samples} samples"
            );
        }
        // degree + 1 distinct points spread over [0, 1] determine the polynomial
        let spread: Vec<f64> = (0..=degree)
            .map(|i| i as f64 / degree.max(1) as f64)
            .collect();
        assert!(
            Poly::fit(&spread, &spread, degree).is_ok(),
            "degree {degree}"
        );
    }
    // the same l repeated does not determine a line
    assert_eq!(
        Poly::fit(&[0.3; 10], &[1.0; 10], 1),
        Err(FitError::Singular(1))
    );
}

// ---------------------------------------------------------------- life values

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

// ---------------------------------------------------------------- determinism

fn pool(threads: usize) -> rayon::ThreadPool {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap()
}

fn bits(values: &[f64]) -> Vec<u64> {
    values.iter().map(|v| v.to_bits()).collect()
}

fn curve_bits(curve: &Curve) -> Vec<u64> {
    let mut out = Vec::new();
    out.extend(curve.nodes.iter().flatten().map(|v| v.to_bits()));
    out.extend([curve.faber.a0, curve.faber.a1].map(f64::to_bits));
    out.extend(curve.faber.levels.iter().flatten().map(|v| v.to_bits()));
    out.extend([curve.exact_min.l, curve.exact_min.value].map(f64::to_bits));
    out.extend(
        curve
            .poly
            .coefficients
            .iter()
            .chain(&curve.poly.legendre)
            .map(|v| v.to_bits()),
    );
    out.extend([curve.poly.min.l, curve.poly.min.value].map(f64::to_bits));
    out.extend(curve.samples.iter().flatten().map(|v| v.to_bits()));
    out
}

#[test]
fn scores_and_curves_do_not_depend_on_the_thread_count() {
    let (one, four) = (pool(1), pool(4));
    let mut r = rng(41);
    let lives: Vec<Life> = (0..300).map(|_| Life::random(2, 200, &mut r)).collect();
    for model in models() {
        for state in states() {
            let run = |p: &rayon::ThreadPool| {
                p.install(|| {
                    (
                        bits(&model.node_values(&state, 10)),
                        bits(&model.scores(&lives, &state)),
                    )
                })
            };
            let (a, b) = (run(&one), run(&four));
            assert_eq!(a, b, "{:?}", model.cost);
            // and both equal the plain sequential rollouts
            let sequential: Vec<f64> = lives.iter().map(|l| model.score(l, &state)).collect();
            assert_eq!(a.1, bits(&sequential));
            let nodes: Vec<f64> = Life::nodes(2, 10)
                .iter()
                .map(|l| model.score(l, &state))
                .collect();
            assert_eq!(a.0, bits(&nodes));
        }
    }
    for params in [Params::default(), Preset::ExactPaper.params()] {
        let state = params.initial_state();
        let run =
            |p: &rayon::ThreadPool| p.install(|| curve_bits(&params.curve(&state).expect("curve")));
        let (a, b) = (run(&one), run(&four));
        assert!(!a.is_empty());
        assert_eq!(a, b, "{:?}", params.preset);
    }
}

/// Actions, states, costs and diagnostics of an episode, as bits.
fn episode_bits(params: &Params, steps: usize) -> Vec<u64> {
    let mut controller = params.controller();
    let mut episode = Episode::new(params.model(), params.initial_state());
    episode.run(controller.as_mut(), steps).expect("episode");
    assert!(episode.steps() > 0);
    let mut out = Vec::new();
    for (t, d) in episode.trajectory.iter().zip(&episode.decisions) {
        out.push(u64::from(t.action));
        out.push(u64::from(t.terminated));
        out.extend(t.state.iter().map(|v| v.to_bits()));
        out.push(t.cost.to_bits());
        assert_eq!(t.action, d.action);
        match &d.diagnostics {
            Diagnostics::Approx { q } => out.extend(bits(q)),
            Diagnostics::Exact {
                min,
                planned,
                replanned,
            } => {
                out.extend([min.l, min.value].map(f64::to_bits));
                out.extend(planned.iter().map(|&a| u64::from(a)));
                out.push(u64::from(*replanned));
            }
            Diagnostics::Bound {
                min,
                planned,
                replanned,
            } => {
                out.extend([min.lower, min.upper].map(f64::to_bits));
                out.extend(planned.iter().map(|&a| u64::from(a)));
                out.push(u64::from(*replanned));
            }
            Diagnostics::Dp { value, q } => {
                out.push(value.to_bits());
                out.extend(bits(q));
            }
        }
    }
    out.extend(episode.state.iter().map(|v| v.to_bits()));
    out
}

#[test]
fn episodes_do_not_depend_on_the_thread_count() {
    let (one, four) = (pool(1), pool(4));
    let approx = Params::default();
    let exact = Preset::ExactPaper.params();
    for (params, steps) in [(approx, 30), (exact, 30)] {
        let a = one.install(|| episode_bits(&params, steps));
        let b = four.install(|| episode_bits(&params, steps));
        assert_eq!(a, b, "{:?}", params.preset);
    }
}

/// Faber–Schauder is a Schauder basis of C([0, 1]): for a continuous function the sup-norm
/// distance between the order-n expansion and a finer one shrinks as n grows. (The
/// Score-life functions jump at dyadic points, so for them it is the mean distance that
/// shrinks; see `faber_expansions_converge_to_the_finest_one`.)
#[test]
fn faber_sup_norm_distance_shrinks_for_a_continuous_function() {
    let f = |l: f64| (7.0 * l).sin() + (l - 1.0 / 3.0).abs() + 0.25 * (40.0 * l).cos();
    let nodes = |order: u32| -> Vec<f64> {
        let n = 1u32 << order;
        (0..=n).map(|k| f(f64::from(k) / f64::from(n))).collect()
    };
    let fine = Faber::from_nodes(2, &nodes(14));
    let grid: Vec<f64> = (0..=20_000).map(|i| f64::from(i) / 20_000.0).collect();
    let distances: Vec<f64> = (1..=12)
        .map(|order| {
            let coarse = Faber::from_nodes(2, &nodes(order));
            grid.iter()
                .map(|&l| (coarse.eval(l) - fine.eval(l)).abs())
                .fold(0.0, f64::max)
        })
        .collect();
    for pair in distances.windows(2).skip(3) {
        assert!(pair[1] <= pair[0] * 1.0001, "{distances:?}");
    }
    assert!(distances[11] < 1e-3 * distances[0], "{distances:?}");
}

/// A fit whose values are too large (or not finite) for its critical points to be found is
/// an error, not an endless eigenvalue iteration.
#[test]
fn a_fit_of_values_too_large_is_an_error() {
    let ls: Vec<f64> = (0..40).map(|i| f64::from(i) / 39.0).collect();
    for (scale, degree) in [(f64::INFINITY, 4), (f64::NAN, 6), (f64::NEG_INFINITY, 12)] {
        let ys: Vec<f64> = ls.iter().map(|l| scale * (l - 0.3) * (l - 0.7)).collect();
        assert_eq!(
            Poly::fit(&ls, &ys, degree),
            Err(FitError::Unsolvable(degree)),
            "scale {scale}, degree {degree}"
        );
    }
    // the same shape, large but finite, is fitted, its minimum inside
    for scale in [1.0, 1e300] {
        let ys: Vec<f64> = ls.iter().map(|l| scale * (l - 0.3) * (l - 0.7)).collect();
        let fit = Poly::fit(&ls, &ys, 4).expect("a fit");
        assert!(
            (fit.min.l - 0.5).abs() < 1e-6,
            "scale {scale}: {:?}",
            fit.min
        );
    }
}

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
