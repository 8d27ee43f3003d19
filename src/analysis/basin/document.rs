//! The basin map's JSON document, and shards of it joined: a shard (`--shard K/N`) holds
//! some rows of every controller's map and names them in `rows`; [`join`] puts shards of
//! one map together into the document the whole map writes, value for value, so that it
//! prints byte for byte the same.

use super::grid::{Grid, GridAxis, Var};
use super::run::{Basin, Map};
use crate::engine::coords::Coords;
use crate::engine::overrides::Overrides;
use crate::engine::params::Preset;
use serde_json::{Value, json};

/// Why a basin document was refused (read back, or joined from shards).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DocumentError {
    #[error("expected a --figure basin --json document")]
    NotBasin,
    #[error("expected a whole map, not a shard (join the shards first)")]
    Shard,
    #[error("its parameters: {0}")]
    Params(crate::engine::params::ParamError),
    #[error("expected at least one shard")]
    NoShard,
    /// A shard, as named, that is no basin document.
    #[error("{0}: expected a --figure basin --json document")]
    NotShard(String),
    /// A shard of another map than `other` (`this command's map`, or the first shard's).
    #[error("{name}: its map has other parameters than {other}; expected shards of one map")]
    OtherMap { name: String, other: String },
    #[error("{name}: row {row} is in {other} too; expected each shard once")]
    Twice {
        name: String,
        row: usize,
        other: String,
    },
    #[error("{first}: no shard holds row {missing}; expected every shard of the map")]
    Missing { first: String, missing: usize },
}

/// The keys of a controller's entry that hold its cells, one row per y value computed.
const CELL_KEYS: [&str; 3] = ["lengths", "returns", "success"];

impl Basin {
    /// The `--json` document (its schema is in the README); a shard's names its rows.
    pub fn json(&self) -> Value {
        let [x, y] = self.grid.axis_names();
        let axis = |a: &GridAxis, name: &str| json!({"var": name, "lo": a.lo, "hi": a.hi, "values": a.values()});
        let controllers: Vec<Value> = self
            .maps
            .iter()
            .map(|m| {
                let mut params = json!(m.params);
                params["steps"] = json!(self.steps);
                json!({"name": m.name(), "params": params, "lengths": m.lengths, "returns": m.returns, "success": m.success})
            })
            .collect();
        let mut document = json!({
            "figure": "basin",
            "axes": [axis(&self.grid.x, x.0), axis(&self.grid.y, y.0)],
            "base_state": self.grid.base,
            "controllers": controllers,
        });
        if let Some(rows) = &self.rows {
            document["rows"] = json!(rows);
        }
        document
    }

    /// The map a whole document describes (not a shard: [`join`] the shards first), as
    /// computed: its grid, cap and both controllers' parameters and cells, read back so
    /// that [`Basin::json`] gives the same document again (refused otherwise).
    pub fn from_json(document: &Value) -> Result<Self, DocumentError> {
        let unknown = || DocumentError::NotBasin;
        if document.get("rows").is_some() {
            return Err(DocumentError::Shard);
        }
        let entries = document
            .get("controllers")
            .and_then(Value::as_array)
            .ok_or_else(unknown)?;
        let mut maps = Vec::new();
        let mut steps = 0;
        for entry in entries {
            let given: Overrides = entry
                .get("params")
                .cloned()
                .and_then(|p| serde_json::from_value(p).ok())
                .ok_or_else(unknown)?;
            steps = given.steps.unwrap_or(0);
            let params = given
                .params(Preset::ApproxPaper.params())
                .map_err(DocumentError::Params)?;
            let cells = |key: &str| entry.get(key).cloned().ok_or_else(unknown);
            maps.push(Map {
                params,
                lengths: serde_json::from_value(cells("lengths")?).map_err(|_| unknown())?,
                returns: serde_json::from_value(cells("returns")?).map_err(|_| unknown())?,
                success: serde_json::from_value(cells("success")?).map_err(|_| unknown())?,
            });
        }
        let system = maps.first().ok_or_else(unknown)?.params.system;
        let base: Vec<f64> = document
            .get("base_state")
            .cloned()
            .and_then(|b| serde_json::from_value(b).ok())
            .ok_or_else(unknown)?;
        let base = Coords::new(&base).ok_or_else(unknown)?;
        let axis = |i: usize| -> Option<GridAxis> {
            let a = document.get("axes")?.get(i)?;
            Some(GridAxis {
                var: Var::parse(system, a.get("var")?.as_str()?)
                    .unwrap_or(Var { system, index: 0 }),
                lo: a.get("lo")?.as_f64()?,
                hi: a.get("hi")?.as_f64()?,
                cells: a.get("values")?.as_array()?.len(),
            })
        };
        let grid = if system.is_finite() {
            Grid {
                base,
                ..Grid::of(system)
            }
        } else {
            Grid {
                x: axis(0).ok_or_else(unknown)?,
                y: axis(1).ok_or_else(unknown)?,
                base,
            }
        };
        let basin = Basin {
            grid,
            steps,
            maps,
            rows: None,
        };
        if basin.json() != *document {
            return Err(unknown());
        }
        Ok(basin)
    }
}

/// What a document is a map of: the document without its cells and without `rows`. Two
/// shards of one map have the same header.
pub fn header(document: &Value) -> Value {
    let mut header = document.clone();
    if let Some(object) = header.as_object_mut() {
        object.remove("rows");
    }
    if let Some(entries) = header.get_mut("controllers").and_then(Value::as_array_mut) {
        for entry in entries.iter_mut().filter_map(Value::as_object_mut) {
            for key in CELL_KEYS {
                entry.remove(key);
            }
        }
    }
    header
}

/// The rows a document holds: its `rows`, or every row of its grid where it has none (a
/// whole map); None if it is not a basin document whose controllers hold one row of cells
/// per row named.
fn rows_of(document: &Value) -> Option<Vec<usize>> {
    if document.get("figure")?.as_str()? != "basin" {
        return None;
    }
    let height = document
        .get("axes")?
        .get(1)?
        .get("values")?
        .as_array()?
        .len();
    let rows: Vec<usize> = match document.get("rows") {
        Some(rows) => rows
            .as_array()?
            .iter()
            .map(|r| r.as_u64().map(|r| r as usize))
            .collect::<Option<_>>()?,
        None => (0..height).collect(),
    };
    if rows.iter().any(|&r| r >= height) || rows.windows(2).any(|w| w[0] >= w[1]) {
        return None;
    }
    let entries = document.get("controllers")?.as_array()?;
    let whole = entries.iter().all(|entry| {
        CELL_KEYS.iter().all(|key| {
            entry
                .get(key)
                .and_then(Value::as_array)
                .is_some_and(|cells| cells.len() == rows.len())
        })
    });
    whole.then_some(rows)
}

/// Shards of one map, each named as its errors should name it, joined into the document
/// of the whole map: every row from the shard that holds it, in row order. Refused, naming
/// the shard, where one is no basin document, is of another map than the first (or than
/// `expected`, a header as [`header`] makes it), or holds a row another holds too; and
/// where no shard holds a row.
pub fn join(shards: &[(String, Value)], expected: Option<&Value>) -> Result<Value, DocumentError> {
    let Some((first_name, first)) = shards.first() else {
        return Err(DocumentError::NoShard);
    };
    let wanted = expected.cloned().unwrap_or_else(|| header(first));
    let height = first
        .pointer("/axes/1/values")
        .and_then(Value::as_array)
        .map_or(0, Vec::len);
    // for each row, the shard holding it and its place there
    let mut holder: Vec<Option<(usize, usize)>> = vec![None; height];
    for (s, (name, document)) in shards.iter().enumerate() {
        let rows = rows_of(document).ok_or_else(|| DocumentError::NotShard(name.clone()))?;
        if header(document) != wanted {
            let other = match expected {
                Some(_) => "this command's map".to_string(),
                None => format!("{first_name}'s"),
            };
            return Err(DocumentError::OtherMap {
                name: name.clone(),
                other,
            });
        }
        for (place, &row) in rows.iter().enumerate() {
            if let Some((other, _)) = holder[row] {
                return Err(DocumentError::Twice {
                    name: name.clone(),
                    row,
                    other: shards[other].0.clone(),
                });
            }
            holder[row] = Some((s, place));
        }
    }
    if let Some(missing) = holder.iter().position(Option::is_none) {
        return Err(DocumentError::Missing {
            first: first_name.clone(),
            missing,
        });
    }
    let mut whole = wanted;
    let count = whole
        .get("controllers")
        .and_then(Value::as_array)
        .map_or(0, Vec::len);
    for c in 0..count {
        for key in CELL_KEYS {
            let cells: Vec<Value> = holder
                .iter()
                .flatten()
                .map(|&(s, place)| shards[s].1["controllers"][c][key][place].clone())
                .collect();
            whole["controllers"][c][key] = Value::Array(cells);
        }
    }
    Ok(whole)
}
