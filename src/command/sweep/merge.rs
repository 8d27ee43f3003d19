//! `--merge FILE... --jsonl OUT`: a sweep's shards joined into its whole JSONL, each row
//! checked.

use super::{MergeOptions, RowMismatch, SweepError, SweepOptions};
use crate::command::output::{self, Target};
use serde_json::Value;
use std::collections::BTreeMap;

/// `--merge FILE... --jsonl OUT`: the shards' rows sorted by index, each line as its shard
/// wrote it; refused, naming the file, where a row is not valid, is in two files, is missing,
/// or (with the sweep's flags given) is not the sweep's own.
pub fn merge(options: &MergeOptions) -> Result<(), SweepError> {
    output::remove_temporaries_on_signal()?;
    let target = Target::parse("jsonl", &options.target, None)?;
    let mut rows: BTreeMap<usize, (String, usize)> = BTreeMap::new();
    for (f, file) in options.files.iter().enumerate() {
        let path = || file.clone();
        let text = std::fs::read_to_string(file).map_err(|error| SweepError::Unreadable {
            path: path(),
            error,
        })?;
        if !text.is_empty() && !text.ends_with('\n') {
            return Err(SweepError::Incomplete(path()));
        }
        for (n, line) in text.lines().enumerate() {
            let line_number = n + 1;
            let value: Value = serde_json::from_str(line).map_err(|_| SweepError::NotRow {
                path: path(),
                line: line_number,
            })?;
            let Some(index) = value.get("index").and_then(Value::as_u64) else {
                return Err(SweepError::NoIndex {
                    path: path(),
                    line: line_number,
                });
            };
            let index = index as usize;
            if let Some(sweep) = &options.sweep {
                check_row(sweep, index, &value).map_err(|why| SweepError::NotThisSweep {
                    path: path(),
                    line: line_number,
                    why,
                })?;
            }
            if let Some((_, other)) = rows.insert(index, (line.to_string(), f)) {
                return Err(SweepError::RowTwice {
                    path: path(),
                    index,
                    other: options.files[other].clone(),
                });
            }
        }
    }
    let expected = options
        .sweep
        .as_ref()
        .map_or(rows.len(), SweepOptions::runs);
    if let Some(missing) = (0..expected).find(|i| !rows.contains_key(i)) {
        return Err(SweepError::Missing {
            first: options.files[0].clone(),
            missing,
        });
    }
    let mut lines = target.lines("jsonl")?;
    for (line, _) in rows.values() {
        lines.write_line(format!("{line}\n").as_bytes())?;
    }
    Ok(lines.finish()?)
}

/// Whether a merged row is the sweep's row `index`: its parameters and seed the grid's.
fn check_row(sweep: &SweepOptions, index: usize, row: &Value) -> Result<(), RowMismatch> {
    if index >= sweep.runs() {
        return Err(RowMismatch::Beyond {
            index,
            runs: sweep.runs(),
        });
    }
    let (params, cap) = sweep.run_params(index);
    let mut expected = serde_json::json!(params);
    expected["steps"] = serde_json::json!(cap);
    if row.get("params") != Some(&expected) || row.get("seed") != Some(&params.seed.into()) {
        return Err(RowMismatch::OtherParams(index));
    }
    Ok(())
}
