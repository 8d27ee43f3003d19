//! The `--json` document (DESIGN.md section 3).

use crate::curve::Curve;
use crate::episode::Episode;
use crate::params::Params;
use serde_json::{Value, json};

pub fn json(params: &Params, episode: &Episode, curve: &Curve) -> Value {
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
