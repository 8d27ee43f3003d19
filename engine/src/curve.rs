//! The Score-life curve of one state: what the explorer draws and `--json` writes.

use crate::coords::Coords;
use crate::dp::Here;
use crate::faber::{Faber, Minimum};
use crate::life::{Life, Lives};
use crate::model::Model;
use crate::poly::{FitError, Poly};
use crate::rng::{Stream, stream};
use serde::Serialize;

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Curve {
    /// The state the curve belongs to.
    pub state: Coords,
    /// [l, S(l, x)] at the M^order + 1 nodes.
    pub nodes: Vec<[f64; 2]>,
    pub faber: Faber,
    /// The minimum of the expansion: the smallest node (its `order` digits, then action 0
    /// for ever), not the minimum of S where that tail of zeros costs more.
    pub exact_min: Minimum,
    /// The nodes equal bit for bit to the smallest, the reported one included: a minimum
    /// shared by several nodes is not one life value.
    pub exact_ties: usize,
    pub poly: Poly,
    /// S at the polynomial's own minimiser (a rollout of the first H base-M digits of its
    /// l, exactly), beside the fit's value there.
    pub poly_score: f64,
    /// [l, S(l, x)] at random life values (the Monte-Carlo view).
    pub samples: Vec<[f64; 2]>,
    /// Dynamic programming's optimum at the state, on a finite system (`--json` writes it
    /// whole as `dp`).
    #[serde(skip)]
    pub optimum: Option<Here>,
}

/// What a curve takes besides S(l, x) itself (its system, cost, γ, horizon and action set are
/// the [`Model`]'s): the expansion's order, the fit's degree and samples, and the seed whose
/// curve stream draws the samples.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct CurveSpec {
    pub order: u32,
    pub degree: usize,
    pub samples: usize,
    pub seed: u64,
}

impl Curve {
    /// Nodes, expansion, samples and fit of `model` at `state`. The samples come from the
    /// seed's curve stream drawn afresh, so a curve depends only on the parameters and the
    /// state ([`crate::params::Params::curve`] takes them from a session's parameters, and
    /// adds the optimum on a finite system).
    pub fn compute(model: &dyn Model, spec: CurveSpec, state: &Coords) -> Result<Self, FitError> {
        let values = model.node_values(state, spec.order);
        let intervals = (values.len() - 1) as f64;
        let nodes = values
            .iter()
            .enumerate()
            .map(|(k, &v)| [k as f64 / intervals, v])
            .collect();
        let (_, exact_min) = Faber::global_min(&values);
        let exact_ties = values
            .iter()
            .filter(|v| v.to_bits() == exact_min.value.to_bits())
            .count();

        let m = model.actions();
        let mut rng = stream(spec.seed, Stream::Curve);
        let lives = Lives::random(m, model.horizon(), spec.samples, &mut rng);
        let ls: Vec<f64> = lives.iter().map(|life| life.value()).collect();
        let ys = model.sample_scores(&lives, state);
        let poly = Poly::fit(&ls, &ys, spec.degree)?;
        let samples = ls.iter().zip(&ys).map(|(&l, &y)| [l, y]).collect();
        let poly_life = Life::from_f64(m, poly.min.l, model.horizon());
        let poly_score = model.score(&poly_life, state);

        Ok(Self {
            state: *state,
            nodes,
            faber: Faber::from_nodes(m, &values),
            exact_min,
            exact_ties,
            poly,
            poly_score,
            samples,
            optimum: None,
        })
    }
}
