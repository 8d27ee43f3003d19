//! The sweep and merge flags read into their mode (docs/design.md §18): the grid of
//! `--sweep`, the seeds each point runs, the shard and the files to merge, refused where
//! nothing can take them. Each grid point is the command line with its swept flags added,
//! read by the same clap struct as any command line.

use super::{Cli, CliError, PARAMS_FLAGS, flag_error, one_line};
use crate::analysis::FigureName;
use crate::command::mode::{MergeOptions, Mode, SweepOptions};
use crate::command::output;
use crate::engine::params::ParamError;
use clap::Parser;
use std::path::PathBuf;

/// The parameters a sweep may vary, by flag name: those a `--params` file may hold, less
/// `seed` and `steps` (the seeds are `--seeds`, the cap is one for all runs).
pub const SWEPT: &[&str] = PARAMS_FLAGS.split_at(PARAMS_FLAGS.len() - 2).0;

/// The flags whose one value is a comma list: their swept values are separated by `;`.
const LISTS: [&str; 3] = ["actions", "q", "state"];

/// The seeds of a sweep that names none (as Slurm writes the range).
const DEFAULT_SEEDS: &str = "0-19";

/// `--seeds A-B` (inclusive) or `--seeds s1,s2,...`.
pub fn parse_seeds(text: &str) -> Result<Vec<u64>, SweepFlagError> {
    let fail = || SweepFlagError::Seeds(text.to_string());
    let number = |t: &str| t.trim().parse::<u64>().map_err(|_| fail());
    if let Some((a, b)) = text.split_once('-') {
        let (a, b) = (number(a)?, number(b)?);
        if a > b {
            return Err(fail());
        }
        return Ok((a..=b).collect());
    }
    text.split(',').map(number).collect()
}

/// The sweep's or merge's mode, if the flags ask for one; the shard and merge flags where
/// nothing can take them are an error.
pub fn mode(cli: &Cli) -> Result<Option<Mode>, SweepFlagError> {
    let sweep_flag = sweep_flag(cli);
    if !cli.merge.is_empty() {
        return merge_mode(cli, sweep_flag);
    }
    let Some(flag) = sweep_flag else {
        if let Some(shard) = cli.shard
            && cli.figure != Some(FigureName::Basin)
        {
            return Err(SweepFlagError::ShardAlone {
                k: shard.k,
                n: shard.n,
            });
        }
        return Ok(None);
    };
    refuse_others(cli, &flag)?;
    let Some(target) = cli.jsonl.clone() else {
        return Err(SweepFlagError::NoJsonl(flag));
    };
    let options = sweep_options(cli, target)?;
    Ok(Some(Mode::Sweep(options)))
}

/// The first sweep flag given, as the errors name it.
fn sweep_flag(cli: &Cli) -> Option<String> {
    if let Some(first) = cli.sweep.first() {
        return Some(format!("--sweep {first}"));
    }
    if let Some(seeds) = &cli.seeds {
        return Some(format!("--seeds {seeds}"));
    }
    cli.jsonl.as_ref().map(|t| format!("--jsonl {t}"))
}

/// A sweep's merge; None for a basin merge (`--json`/`--export`, no `--jsonl`), which the
/// basin's own flags make.
fn merge_mode(cli: &Cli, sweep_flag: Option<String>) -> Result<Option<Mode>, SweepFlagError> {
    let files = cli.merge.clone();
    let first = files[0].display().to_string();
    if let Some(shard) = cli.shard {
        return Err(SweepFlagError::ShardMerge {
            k: shard.k,
            n: shard.n,
        });
    }
    for file in &files {
        if !file.is_file() {
            return Err(SweepFlagError::NotAFile(file.clone()));
        }
    }
    if let Some(target) = cli.jsonl.clone() {
        if let Some(other) = [
            ("--json", cli.json.is_some()),
            ("--export", cli.export.is_some()),
        ]
        .iter()
        .find(|(_, given)| *given)
        {
            return Err(SweepFlagError::JsonlBeside {
                first,
                other: other.0,
            });
        }
        let sweep = match sweep_flag
            .as_deref()
            .filter(|_| !cli.sweep.is_empty() || cli.seeds.is_some())
        {
            Some(flag) => {
                refuse_others(cli, flag)?;
                Some(sweep_options(cli, target.clone())?)
            }
            None => None,
        };
        let written: Vec<PathBuf> = files.clone();
        if target != "-" {
            let out = PathBuf::from(&target);
            if let Some(file) = written.iter().find(|f| output::same_file(f, &out)) {
                return Err(SweepFlagError::MergeOverwritten {
                    target,
                    merged: file.clone(),
                });
            }
        }
        return Ok(Some(Mode::Merge(MergeOptions {
            files,
            sweep,
            target,
        })));
    }
    if cli.json.is_some() || cli.export.is_some() {
        if let Some(flag) = sweep_flag {
            return Err(SweepFlagError::SweepBesideBasinMerge(flag));
        }
        return Ok(None);
    }
    Err(SweepFlagError::MergeWithoutOutput(first))
}

/// The outputs of one run, and `--seed`, have no place in a sweep.
fn refuse_others(cli: &Cli, flag: &str) -> Result<(), SweepFlagError> {
    let refused = [
        ("--export", cli.export.is_some()),
        ("--json", cli.json.is_some()),
        ("--script", cli.script.is_some()),
        ("--snapshot", cli.snapshot.is_some()),
        ("--figure", cli.figure.is_some()),
        ("--seed", cli.seed.is_some()),
    ];
    if let Some((other, _)) = refused.iter().find(|(_, given)| *given) {
        let why = if *other == "--seed" {
            "the seeds of a sweep are --seeds A-B or a list"
        } else {
            "a sweep writes its rows with --jsonl"
        };
        return Err(SweepFlagError::Beside {
            flag: flag.to_string(),
            other,
            why,
        });
    }
    Ok(())
}

/// The grid, the seeds and the target, every value checked before any work.
fn sweep_options(cli: &Cli, target: String) -> Result<SweepOptions, SweepFlagError> {
    // each swept name with its values, as typed and as read by the flag's parser
    let mut axes: Vec<(String, Vec<(String, Cli)>)> = Vec::new();
    for text in &cli.sweep {
        let (name, values) = text.split_once('=').unwrap_or((text, ""));
        if !SWEPT.contains(&name) {
            return Err(SweepFlagError::UnknownName { text: text.clone() });
        }
        if values.trim().is_empty() {
            return Err(SweepFlagError::NoValues {
                text: text.clone(),
                name: name.to_string(),
            });
        }
        if axes.iter().any(|(n, _)| n == name) {
            return Err(SweepFlagError::Twice {
                text: text.clone(),
                name: name.to_string(),
            });
        }
        if cli.clone().set_flag_from(name, cli) == Some(true) {
            return Err(SweepFlagError::AlsoFlag {
                text: text.clone(),
                name: name.to_string(),
            });
        }
        let separator = if LISTS.contains(&name) { ';' } else { ',' };
        let parsed = values
            .split(separator)
            .map(|value| {
                Cli::try_parse_from(["scorelife-tui", &format!("--{name}={value}")])
                    .map(|parsed| (value.to_string(), parsed))
                    .map_err(|e| {
                        let reason = one_line(&e)
                            .unwrap_or_else(|| format!("--{name} {value}: expected a value"));
                        SweepFlagError::Value {
                            text: text.clone(),
                            reason,
                        }
                    })
            })
            .collect::<Result<Vec<_>, _>>()?;
        axes.push((name.to_string(), parsed));
    }
    let seeds = parse_seeds(cli.seeds.as_deref().unwrap_or(DEFAULT_SEEDS))?;
    let steps = cli
        .overrides()
        .map_err(SweepFlagError::Param)?
        .steps
        .unwrap_or(0);
    // the grid: every combination, the last axis fastest
    let mut combos: Vec<Vec<usize>> = vec![Vec::new()];
    for (_, values) in &axes {
        combos = combos
            .into_iter()
            .flat_map(|c| {
                (0..values.len()).map(move |v| {
                    let mut c = c.clone();
                    c.push(v);
                    c
                })
            })
            .collect();
    }
    let points = combos
        .iter()
        .map(|combo| {
            let mut point = cli.clone();
            for ((name, values), &v) in axes.iter().zip(combo) {
                point.set_flag_from(name, &values[v].1);
            }
            point.params_line().map_err(|e| {
                let at: Vec<String> = axes
                    .iter()
                    .zip(combo)
                    .map(|((name, values), &v)| format!("{name}={}", values[v].0))
                    .collect();
                if at.is_empty() {
                    SweepFlagError::Flags(Box::new(e))
                } else {
                    SweepFlagError::Point {
                        at: at.join(" "),
                        error: Box::new(e),
                    }
                }
            })
        })
        .collect::<Result<Vec<_>, _>>()?;
    cli.check_common(&points[0])
        .map_err(|e| SweepFlagError::Flags(Box::new(e)))?;
    Ok(SweepOptions {
        points,
        seeds,
        steps,
        target,
        shard: cli.shard,
    })
}

/// Sweep and merge flags refused before any work: flags that need another beside them or
/// cannot be combined, a swept value, a grid point's parameters.
#[derive(Debug, thiserror::Error)]
pub enum SweepFlagError {
    #[error("--shard {k}/{n}: expected --sweep, --seeds or --figure basin beside it")]
    ShardAlone { k: usize, n: usize },
    /// A sweep flag, as given, without `--jsonl`.
    #[error("{0}: expected --jsonl FILE (or - for stdout) beside it")]
    NoJsonl(String),
    #[error("--shard {k}/{n}: cannot be combined with --merge (which joins the shards)")]
    ShardMerge { k: usize, n: usize },
    #[error("--merge {}: expected a file a shard wrote", .0.display())]
    NotAFile(PathBuf),
    #[error(
        "--merge {first}: cannot write --jsonl and {other} at once (sweep shards are joined \
         into --jsonl, basin shards into --json or --export)"
    )]
    JsonlBeside { first: String, other: &'static str },
    #[error("--jsonl {target}: expected another file than --merge {}", .merged.display())]
    MergeOverwritten { target: String, merged: PathBuf },
    #[error(
        "{0}: cannot be combined with --merge of basin documents (--json or --export); sweep \
         shards are joined into --jsonl"
    )]
    SweepBesideBasinMerge(String),
    #[error(
        "--merge {0}: expected --jsonl FILE (sweep shards) or --json/--export (basin shards) \
         beside it"
    )]
    MergeWithoutOutput(String),
    /// A flag of one run beside a sweep flag: why it has no place.
    #[error("{flag}: cannot be combined with {other} ({why})")]
    Beside {
        flag: String,
        other: &'static str,
        why: &'static str,
    },
    #[error("--sweep {text}: expected NAME=v1,v2,... with NAME one of {}", SWEPT.join(", "))]
    UnknownName { text: String },
    #[error("--sweep {text}: expected at least one value after {name}=")]
    NoValues { text: String, name: String },
    #[error("--sweep {text}: {name} is swept twice")]
    Twice { text: String, name: String },
    #[error("--sweep {text}: --{name} is given as a flag too; expected one of them")]
    AlsoFlag { text: String, name: String },
    /// A swept value its flag refuses: the flag's one line.
    #[error("--sweep {text}: {reason}")]
    Value { text: String, reason: String },
    #[error("--seeds {0}: expected A-B with integers A <= B, or a comma list of seeds")]
    Seeds(String),
    #[error("{}", flag_error(.0))]
    Param(ParamError),
    /// A grid point refused, at its swept values (`gamma=0.5 order=4`).
    #[error("--sweep {at}: {error}")]
    Point { at: String, error: Box<CliError> },
    /// The flags beside the sweep refused as any command line's.
    #[error(transparent)]
    Flags(Box<CliError>),
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_sweep_varies_every_parameter_but_the_seed_and_the_cap() {
        assert_eq!(&PARAMS_FLAGS[SWEPT.len()..], ["seed", "steps"]);
        assert_eq!(SWEPT.len(), 16);
    }
}
