//! The approximate method's polynomial S_poly(l) of degree d, fitted by least squares.
//!
//! The fit is solved in the Legendre basis on t = 2l - 1 (well conditioned up to degree 12;
//! the monomials on [0, 1] are not) with nalgebra's SVD, then also reported in the power basis.
//!
//! The fit and its minimum as decided: docs/design.md §7.

use crate::faber::Minimum;
use nalgebra::linalg::Schur;
use nalgebra::{DMatrix, DVector};
use serde::Serialize;

pub const MAX_DEGREE: usize = 12;

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Poly {
    pub degree: usize,
    /// Coefficients of P_0(2l-1) .. P_d(2l-1).
    #[serde(skip)]
    pub legendre: Vec<f64>,
    /// Coefficients of 1, l, l^2, ... (lowest first).
    pub coefficients: Vec<f64>,
    pub min: Minimum,
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FitError {
    #[error("degree {degree} needs more than {samples} samples")]
    TooFewSamples { degree: usize, samples: usize },
    #[error("degree {0} is above the largest supported degree {MAX_DEGREE}")]
    DegreeTooHigh(usize),
    #[error("the samples do not determine a polynomial of degree {0}")]
    Singular(usize),
    /// The critical points of the fit could not be found: its coefficients are too large
    /// (or not finite) for the eigenvalues of its companion matrix to converge.
    #[error("the minimum of the degree-{0} fit cannot be found: its coefficients are too large")]
    Unsolvable(usize),
}

/// QR sweeps the companion matrix's eigenvalues may take (each a few n^2 operations); far
/// more than any well-scaled polynomial of degree <= 12 needs, and a bound on any other.
const MAX_SWEEPS: usize = 10_000;

/// P_0(t) .. P_d(t) by Bonnet's recurrence.
fn legendre_values(t: f64, degree: usize, out: &mut [f64]) {
    out[0] = 1.0;
    if degree >= 1 {
        out[1] = t;
    }
    for k in 1..degree {
        out[k + 1] = ((2 * k + 1) as f64 * t * out[k] - k as f64 * out[k - 1]) / (k + 1) as f64;
    }
}

/// Power-basis coefficients (in `x`) of P_0 .. P_d composed with the linear map t = a + b x.
fn legendre_in_power_basis(degree: usize, a: f64, b: f64) -> Vec<Vec<f64>> {
    let mut polys: Vec<Vec<f64>> = vec![vec![1.0], vec![a, b]];
    for k in 1..degree {
        let (pk, pk1) = (&polys[k], &polys[k - 1]);
        let mut next = vec![0.0; k + 2];
        for (n, &c) in pk.iter().enumerate() {
            let scaled = (2 * k + 1) as f64 * c;
            next[n] += scaled * a;
            next[n + 1] += scaled * b;
        }
        for (n, &c) in pk1.iter().enumerate() {
            next[n] -= k as f64 * c;
        }
        next.iter_mut().for_each(|c| *c /= (k + 1) as f64);
        polys.push(next);
    }
    polys.truncate(degree + 1);
    polys
}

fn combine(basis: &[Vec<f64>], weights: &[f64]) -> Vec<f64> {
    let mut out = vec![0.0; weights.len()];
    for (poly, &w) in basis.iter().zip(weights) {
        for (n, &c) in poly.iter().enumerate() {
            out[n] += w * c;
        }
    }
    out
}

/// Real roots in [lo, hi] of a power-basis polynomial, from its companion matrix; None if
/// its eigenvalues do not converge (coefficients too large or not finite).
fn real_roots(coefficients: &[f64], lo: f64, hi: f64) -> Option<Vec<f64>> {
    let scale = coefficients.iter().fold(0.0f64, |m, c| m.max(c.abs()));
    let mut c = coefficients.to_vec();
    while c.len() > 1 && c.last().is_some_and(|&top| top.abs() <= 1e-14 * scale) {
        c.pop();
    }
    let n = c.len() - 1;
    if n == 0 {
        return Some(Vec::new());
    }
    let lead = c[n];
    let companion = DMatrix::from_fn(n, n, |row, col| {
        if col == n - 1 {
            -c[row] / lead
        } else if row == col + 1 {
            1.0
        } else {
            0.0
        }
    });
    if companion.iter().any(|v| !v.is_finite()) {
        return None;
    }
    let schur = Schur::try_new(companion, f64::EPSILON, MAX_SWEEPS)?;
    let roots = schur
        .complex_eigenvalues()
        .iter()
        .filter(|z| z.im.abs() <= 1e-7 * (1.0 + z.re.abs()))
        .map(|z| z.re)
        .filter(|&r| (lo - 1e-9..=hi + 1e-9).contains(&r))
        .map(|r| r.clamp(lo, hi))
        .collect();
    Some(roots)
}

impl Poly {
    /// Least-squares fit of degree `degree` to (l_i, y_i).
    pub fn fit(ls: &[f64], ys: &[f64], degree: usize) -> Result<Self, FitError> {
        if degree > MAX_DEGREE {
            return Err(FitError::DegreeTooHigh(degree));
        }
        if ls.len() <= degree {
            return Err(FitError::TooFewSamples {
                degree,
                samples: ls.len(),
            });
        }
        let mut design = DMatrix::zeros(ls.len(), degree + 1);
        let mut row = [0.0; MAX_DEGREE + 1];
        for (i, &l) in ls.iter().enumerate() {
            legendre_values(2.0 * l - 1.0, degree, &mut row);
            for (k, &p) in row[..=degree].iter().enumerate() {
                design[(i, k)] = p;
            }
        }
        let rhs = DVector::from_column_slice(ys);
        let svd = design.svd(true, true);
        let largest = svd.singular_values.max();
        if svd.singular_values.min() <= 1e-12 * largest || !largest.is_finite() {
            return Err(FitError::Singular(degree));
        }
        let solution = svd
            .solve(&rhs, 0.0)
            .map_err(|_| FitError::Singular(degree))?;
        Self::from_legendre(solution.as_slice().to_vec())
    }

    /// The polynomial with these Legendre coefficients, its power form and its minimum.
    pub fn from_legendre(legendre: Vec<f64>) -> Result<Self, FitError> {
        let degree = legendre.len() - 1;
        let coefficients = combine(&legendre_in_power_basis(degree, -1.0, 2.0), &legendre);
        let mut poly = Self {
            degree,
            legendre,
            coefficients,
            min: Minimum { l: 0.0, value: 0.0 },
        };
        poly.min = poly.minimum().ok_or(FitError::Unsolvable(degree))?;
        Ok(poly)
    }

    /// S_poly(l), evaluated in the Legendre form.
    pub fn eval(&self, l: f64) -> f64 {
        let mut values = [0.0; MAX_DEGREE + 1];
        legendre_values(2.0 * l - 1.0, self.degree, &mut values);
        self.legendre.iter().zip(&values).map(|(c, p)| c * p).sum()
    }

    /// The exact minimum over [0, 1]: the endpoints and the real critical points (None if
    /// those cannot be found).
    fn minimum(&self) -> Option<Minimum> {
        let mut candidates = vec![0.0, 1.0];
        match self.degree {
            0 | 1 => {}
            2 => {
                let (b, a) = (self.coefficients[1], self.coefficients[2]);
                if a != 0.0 {
                    candidates.push((-b / (2.0 * a)).clamp(0.0, 1.0));
                }
            }
            _ => {
                // critical points in t = 2l - 1, where the power basis is well scaled
                let in_t = combine(
                    &legendre_in_power_basis(self.degree, 0.0, 1.0),
                    &self.legendre,
                );
                let derivative: Vec<f64> = in_t
                    .iter()
                    .enumerate()
                    .skip(1)
                    .map(|(n, c)| n as f64 * c)
                    .collect();
                candidates.extend(
                    real_roots(&derivative, -1.0, 1.0)?
                        .into_iter()
                        .map(|t| (t + 1.0) / 2.0),
                );
            }
        }
        let min = candidates
            .into_iter()
            .map(|l| Minimum {
                l,
                value: self.eval(l),
            })
            .fold(
                Minimum {
                    l: f64::NAN,
                    value: f64::INFINITY,
                },
                |best, m| {
                    if m.value < best.value || (m.value == best.value && m.l < best.l) {
                        m
                    } else {
                        best
                    }
                },
            );
        Some(min)
    }
}
