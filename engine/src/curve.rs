//! The Score-life curve of one state: what the explorer draws and `--json` writes.

use crate::coords::Coords;
use crate::faber::{Faber, Minimum};
use crate::life::Lives;
use crate::params::Params;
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
    /// The minimum of the expansion (the smallest node).
    pub exact_min: Minimum,
    pub poly: Poly,
    /// [l, S(l, x)] at random life values (the Monte-Carlo view).
    pub samples: Vec<[f64; 2]>,
}

impl Curve {
    /// Nodes, expansion, samples and fit at `state`. The samples come from the seed's curve
    /// stream drawn afresh, so a curve depends only on the parameters and the state.
    pub fn compute(params: &Params, state: &Coords) -> Result<Self, FitError> {
        let model = params.model();
        let values = model.node_values(state, params.order);
        let intervals = (values.len() - 1) as f64;
        let nodes = values
            .iter()
            .enumerate()
            .map(|(k, &v)| [k as f64 / intervals, v])
            .collect();
        let (_, exact_min) = Faber::global_min(&values);

        let m = params.base();
        let mut rng = stream(params.seed, Stream::Curve);
        let lives = Lives::random(m, params.horizon, params.samples, &mut rng);
        let ls: Vec<f64> = lives.iter().map(|life| life.value()).collect();
        let ys = model.sample_scores(&lives, state);
        let poly = Poly::fit(&ls, &ys, params.degree)?;
        let samples = ls.iter().zip(&ys).map(|(&l, &y)| [l, y]).collect();

        Ok(Self {
            state: *state,
            nodes,
            faber: Faber::from_nodes(m, &values),
            exact_min,
            poly,
            samples,
        })
    }
}
