//! The `--json` document (its schema is docs/design.md §10), streamed straight into the
//! output: at order 24 the nodes and coefficients alone are hundreds of megabytes, so no
//! `String` or `serde_json::Value` of the whole document is ever built.

use crate::engine::bound::ScoreMin;
use crate::engine::control::{Decision, Diagnostics};
use crate::engine::curve::Curve;
use crate::engine::dp::Report;
use crate::engine::episode::Episode;
use crate::engine::episode::Transition;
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
    score_min: &'a ScoreMin,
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
/// (`params` gains `steps`, so the document says how its `state` was reached), with the
/// certified minimum of S at its state, then a newline.
pub fn write_json(
    out: &mut dyn Write,
    params: &Params,
    steps: usize,
    episode: &Episode,
    curve: &Curve,
    score_min: &ScoreMin,
) -> io::Result<()> {
    let dp = params.dp_report(&curve.state);
    let mut params = json!(params);
    params["steps"] = json!(steps);
    let document = Document {
        dp,
        exact_min: json!({
            "l": curve.exact_min.l,
            "value": curve.exact_min.value,
            "ties": curve.exact_ties,
        }),
        faber: Faber {
            a0: curve.faber.a0,
            a1: curve.faber.a1,
            levels: &curve.faber.levels,
        },
        nodes: &curve.nodes,
        params,
        poly: poly(curve),
        samples: &curve.samples,
        score_min,
        state: json!(curve.state),
        trajectory: trajectory(&episode.trajectory, &episode.decisions),
    };
    serde_json::to_writer(&mut *out, &document).map_err(io::Error::from)?;
    out.write_all(b"\n")
}

/// `poly`: the fit, its minimum carrying both the fit's value there and S there.
fn poly(curve: &Curve) -> Value {
    let mut poly = json!(curve.poly);
    poly["min"]["score"] = json!(curve.poly_score);
    poly
}

/// `trajectory`: each step with what its decision saw: the exact and bound controllers'
/// `plan` on the steps that planned (null between replans; the exact one has no bracket),
/// the approximate controller's `q`.
fn trajectory(steps: &[Transition], decisions: &[Decision]) -> Value {
    let rows = steps.iter().enumerate().map(|(i, step)| {
        let mut row = json!(step);
        match decisions.get(i).map(|d| &d.diagnostics) {
            Some(Diagnostics::Approx { q }) => row["q"] = json!(q),
            Some(Diagnostics::Exact { min, replanned, .. }) => {
                row["plan"] = if *replanned {
                    json!({
                        "l": min.l,
                        "value": min.value,
                        "lower": null,
                        "upper": null,
                        "certified": null,
                        "expanded": null,
                    })
                } else {
                    Value::Null
                };
            }
            Some(Diagnostics::Bound { min, replanned, .. }) => {
                row["plan"] = if *replanned {
                    json!({
                        "l": min.l,
                        "value": min.value,
                        "lower": min.lower,
                        "upper": min.upper,
                        "certified": min.certified,
                        "expanded": min.expanded,
                    })
                } else {
                    Value::Null
                };
            }
            Some(Diagnostics::Dp { .. }) | None => {}
        }
        row
    });
    Value::Array(rows.collect())
}
