//! The coefficient spectrum: how fast the Faber–Schauder coefficients shrink with the
//! level, against the γ^j decay the theory predicts.
//!
//! The expansion and its coefficients: docs/design.md §4.

use super::{FigureName, cost_label, fmt_state, state_units};
use crate::engine::faber::Faber;
use crate::engine::params::Params;
use crate::present::figure::{Axis, Kind, Panel, Role, Series, Sheet, padded_bounds};
use serde::Serialize;

/// The coefficient spectrum of one expansion: per level j, max_i |alpha_ij|. Level j's hats
/// are M^-(j+1) wide, so a Hölder exponent h shows as a decay like M^(-h j).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Spectrum {
    /// M, the expansion's base.
    pub base: u8,
    pub levels: Vec<f64>,
    /// gamma^j, scaled to meet the measured spectrum at level 0.
    pub predicted: Vec<f64>,
    /// log(1/gamma) / log(M): the Hölder exponent a gamma^j decay implies (meaningful for
    /// gamma > 1/M).
    pub holder: f64,
    /// The decay exponent fitted to the measured levels: max|alpha_j| ~ M^(-fitted j).
    pub fitted: f64,
}

impl Spectrum {
    /// Why no decay was fitted (fewer than two levels with a coefficient other than 0),
    /// or None where it was.
    pub fn unfitted(&self) -> Option<&'static str> {
        if self.fitted.is_finite() {
            None
        } else if self.levels.iter().all(|v| *v == 0.0) {
            Some("S is flat: every coefficient is 0, no decay to fit")
        } else {
            Some("too few levels with a coefficient to fit a decay")
        }
    }

    pub fn of(faber: &Faber, gamma: f64) -> Self {
        let levels: Vec<f64> = faber
            .levels
            .iter()
            .map(|l| l.iter().fold(0.0f64, |m, a| m.max(a.abs())))
            .collect();
        let first = levels.first().copied().unwrap_or(1.0);
        let predicted = (0..levels.len())
            .map(|j| first * gamma.powi(j as i32))
            .collect();
        let points: Vec<(f64, f64)> = levels
            .iter()
            .enumerate()
            .filter(|(_, v)| **v > 0.0)
            .map(|(j, v)| (j as f64, v.log2()))
            .collect();
        let n = points.len() as f64;
        let (mx, my) = points
            .iter()
            .fold((0.0, 0.0), |(a, b), (x, y)| (a + x / n, b + y / n));
        let (sxy, sxx) = points.iter().fold((0.0, 0.0), |(a, b), (x, y)| {
            (a + (x - mx) * (y - my), b + (x - mx) * (x - mx))
        });
        // log2 M is 1 for M = 2: the same numbers as a binary spectrum
        let bits = f64::from(faber.base).log2();
        let fitted = if sxx > 0.0 {
            -sxy / sxx / bits
        } else {
            f64::NAN
        };
        Self {
            base: faber.base,
            levels,
            predicted,
            holder: (1.0 / gamma).log2() / bits,
            fitted,
        }
    }

    pub fn panel(&self, gamma: f64) -> Panel {
        let log = |v: &[f64]| -> Vec<[f64; 2]> {
            v.iter()
                .enumerate()
                .filter(|(_, y)| **y > 0.0)
                .map(|(j, y)| [j as f64, y.log10()])
                .collect()
        };
        let series = vec![
            Series::new(
                "max |α_ij| at level j",
                Role::Faber,
                Kind::Line,
                log(&self.levels),
            ),
            Series::new(
                format!("γ^j (γ = {gamma})"),
                Role::Reference,
                Kind::Line,
                log(&self.predicted),
            ),
        ];
        let y = padded_bounds(series.iter().flat_map(|s| s.points.iter().map(|p| p[1])));
        let m = self.base;
        let holder = match (gamma * f64::from(m) > 1.0, m) {
            (true, 2) => format!("Hölder exponent log2(1/γ) = {:.3}", self.holder),
            (true, _) => format!("Hölder exponent log(1/γ)/log {m} = {:.3}", self.holder),
            (false, _) => format!("γ ≤ 1/{m}: Lipschitz-like decay"),
        };
        let decay = match self.unfitted() {
            None => format!("fitted decay {m}^(-{:.3} j)", self.fitted),
            Some(why) => why.to_string(),
        };
        Panel {
            title: format!("coefficient spectrum · {holder} · {decay}"),
            x: Axis {
                label: "level j".into(),
                bounds: [0.0, self.levels.len().saturating_sub(1).max(1) as f64],
            },
            y: Axis {
                label: "log10 max |α_ij|".into(),
                bounds: y,
            },
            series,
            heatmap: None,
        }
    }
}

/// The `spectrum` figure: the spectrum of the initial state's function.
pub(super) fn sheet(params: &Params) -> Sheet {
    let x = params.initial_state();
    let faber = Faber::from_nodes(params.base(), &params.model().node_values(&x, params.order));
    Sheet {
        title: format!(
            "{} · x = {} · {} · γ {} · {units}",
            FigureName::Spectrum
                .heading("the Faber–Schauder coefficients' decay per level against γ^j"),
            fmt_state(&x),
            cost_label(params),
            params.gamma,
            units = state_units(params)
        ),
        columns: 1,
        panels: vec![Spectrum::of(&faber, params.gamma).panel(params.gamma)],
    }
}
