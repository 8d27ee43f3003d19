//! The polynomial fit: it recovers known polynomials, its minimum agrees with a dense
//! grid refined by golden-section search, and bad fits are errors.

use super::close;
use crate::common::rng;
use scorelife_engine::poly::{FitError, MAX_DEGREE, Poly};
use scorelife_engine::rng::{uniform, uniform01};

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
