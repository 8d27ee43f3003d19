//! The `--json` document (its schema is docs/design.md §10), streamed straight into the
//! output: at order 24 the nodes and coefficients alone are hundreds of megabytes, so no
//! `String` or `serde_json::Value` of the whole document is ever built.

use crate::engine::curve::Curve;
use crate::engine::dp::Report;
use crate::engine::episode::Episode;
use crate::engine::params::Params;
use serde::Serialize;
use serde_json::{Value, json};
use std::io::{self, Write};

/// The document's top level. Keys are alphabetical, as a `serde_json::Value` map orders
/// them, and so are the keys of every object inside: the small parts go through a `Value`,
/// the large ones are written directly in the same order. The bytes are what the document
/// was when it was built whole.
#[derive(Serialize)]
struct Document<'a> {
    /// Dynamic programming's optimum, on the finite systems only.
    #[serde(skip_serializing_if = "Option::is_none")]
    dp: Option<Report>,
    exact_min: Value,
    faber: Faber<'a>,
    nodes: &'a [[f64; 2]],
    params: Value,
    poly: Value,
    samples: &'a [[f64; 2]],
    state: Value,
    trajectory: Value,
}

/// `faber`: {a0, a1, levels}.
#[derive(Serialize)]
struct Faber<'a> {
    a0: f64,
    a1: f64,
    levels: &'a [Vec<f64>],
}

/// Writes the document for a curve computed after `steps` requested controller steps
/// (`params` gains `steps`, so the document says how its `state` was reached), then a
/// newline.
pub fn write_json(
    out: &mut dyn Write,
    params: &Params,
    steps: usize,
    episode: &Episode,
    curve: &Curve,
) -> io::Result<()> {
    let dp = params.dp_report(&curve.state);
    let mut params = json!(params);
    params["steps"] = json!(steps);
    let document = Document {
        dp,
        exact_min: json!(curve.exact_min),
        faber: Faber {
            a0: curve.faber.a0,
            a1: curve.faber.a1,
            levels: &curve.faber.levels,
        },
        nodes: &curve.nodes,
        params,
        poly: json!(curve.poly),
        samples: &curve.samples,
        state: json!(curve.state),
        trajectory: json!(episode.trajectory),
    };
    serde_json::to_writer(&mut *out, &document).map_err(io::Error::from)?;
    out.write_all(b"\n")
}
