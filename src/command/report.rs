//! The `--json` document (its schema is in docs/design.md).

use crate::engine::curve::Curve;
use crate::engine::episode::Episode;
use crate::engine::params::Params;
use serde_json::{Value, json};

/// The document for a curve computed after `steps` requested controller steps (`params`
/// gains `steps`, so the document says how its `state` was reached).
pub fn json(params: &Params, steps: usize, episode: &Episode, curve: &Curve) -> Value {
    let mut params = json!(params);
    params["steps"] = json!(steps);
    json!({
        "params": params,
        "state": curve.state,
        "nodes": curve.nodes,
        "faber": curve.faber,
        "exact_min": curve.exact_min,
        "poly": curve.poly,
        "samples": curve.samples,
        "trajectory": episode.trajectory,
    })
}
