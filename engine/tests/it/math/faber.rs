//! The Faber–Schauder expansion: it interpolates the node values, is the literal sum of its
//! hats, converges, and its minima (global and the paper's) agree with dense grids.

use super::{close, models, pow2, states};
use crate::common::{max_abs, rng};
use scorelife_engine::faber::Faber;
use scorelife_engine::rng::uniform01;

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
