//! Many runs from one command (docs/design.md §18): `--sweep NAME=v1,v2,...` makes a grid of
//! parameters, `--seeds` the seeds each point runs, `--jsonl` gets one row per run; `--shard
//! K/N` runs a share of the rows and `--merge` joins the shares into the whole.
//!
//! A grid point is the command line with its swept flags added, read by the same code as
//! any command line, and its run is exactly the lone `--steps CAP` episode of those flags.

use crate::analysis::FigureName;
use crate::analysis::basin::episode_steps;
use crate::command::cli::{Cli, PARAMS_FLAGS, one_line};
use crate::command::expected::Expected;
use crate::command::guard::{self, Estimate};
use crate::command::mode::Mode;
use crate::command::output::{self, Target};
use crate::command::progress::Progress;
use crate::engine::control::Diagnostics;
use crate::engine::episode::Episode;
use crate::engine::params::Params;
use clap::Parser;
use serde::Serialize;
use serde_json::Value;
use std::collections::BTreeMap;
use std::path::PathBuf;

mod error;
mod merge;

pub use error::{RowMismatch, SweepError, SweepFlagError};
pub use merge::merge;

/// The parameters a sweep may vary, by flag name: those a `--params` file may hold, less
/// `seed` and `steps` (the seeds are `--seeds`, the cap is one for all runs).
pub const SWEPT: &[&str] = PARAMS_FLAGS.split_at(PARAMS_FLAGS.len() - 2).0;

/// The flags whose one value is a comma list: their swept values are separated by `;`.
const LISTS: [&str; 3] = ["actions", "q", "state"];

/// The seeds of a sweep that names none (as Slurm writes the range).
const DEFAULT_SEEDS: &str = "0-19";

/// `--shard K/N`: the K-th of N shares of the work.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    pub k: usize,
    pub n: usize,
}

impl Shard {
    /// Whether run (or row) `index` is this shard's.
    pub fn takes(&self, index: usize) -> bool {
        index % self.n == self.k - 1
    }
}

pub fn parse_shard(text: &str) -> Result<Shard, Expected> {
    let allowed = || Expected::new("K/N with integers 1 <= K <= N");
    let (k, n) = text.split_once('/').ok_or_else(allowed)?;
    let number = |t: &str| t.trim().parse::<usize>().map_err(|_| allowed());
    let (k, n) = (number(k)?, number(n)?);
    if k < 1 || k > n {
        return Err(allowed());
    }
    Ok(Shard { k, n })
}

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

/// A sweep: the grid's points, each run from every seed.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepOptions {
    /// One per grid point, in grid order (the first `--sweep` slowest).
    pub points: Vec<Params>,
    pub seeds: Vec<u64>,
    /// `--steps` as given (0: each system's own limit).
    pub steps: usize,
    /// The `--jsonl` target (`-` for stdout).
    pub target: String,
    pub shard: Option<Shard>,
}

impl SweepOptions {
    pub fn runs(&self) -> usize {
        self.points.len() * self.seeds.len()
    }

    /// Run `index`'s parameters (its seed among them) and its episode's cap.
    pub fn run_params(&self, index: usize) -> (Params, usize) {
        let point = &self.points[index / self.seeds.len()];
        let params = Params {
            seed: self.seeds[index % self.seeds.len()],
            ..point.clone()
        };
        let cap = episode_steps(&params, self.steps);
        (params, cap)
    }

    /// The indexes this command runs (its shard's, or all), ascending.
    pub fn indexes(&self) -> Vec<usize> {
        (0..self.runs())
            .filter(|&i| self.shard.is_none_or(|s| s.takes(i)))
            .collect()
    }
}

/// `--merge FILE...`: shards joined into one output.
#[derive(Debug, Clone, PartialEq)]
pub struct MergeOptions {
    pub files: Vec<PathBuf>,
    /// The sweep the shards were run with, when its flags are given beside `--merge`: each
    /// row is then checked against it.
    pub sweep: Option<SweepOptions>,
    pub target: String,
}

/// One run's row, its keys in this order.
#[derive(Debug, Serialize)]
struct Row {
    index: usize,
    /// As `--json` writes them (`steps` the cap).
    params: Value,
    seed: u64,
    length: usize,
    #[serde(rename = "return")]
    reward: f64,
    discounted: f64,
    success: bool,
    terminated: bool,
    truncated: bool,
    budget_hits: usize,
}

/// The JSON text of a run's row (no newline): the episode of `params` to `cap` steps.
pub fn row(index: usize, params: &Params, cap: usize) -> Result<String, SweepError> {
    let episode = params
        .run_episode(cap)
        .map_err(|error| SweepError::Run { index, error })?;
    let mut json = serde_json::json!(params);
    json["steps"] = serde_json::json!(cap);
    let row = Row {
        index,
        params: json,
        seed: params.seed,
        length: episode.steps(),
        reward: episode.reward(),
        discounted: discounted(&episode, params.gamma),
        success: episode.succeeded_within(cap),
        terminated: episode.terminated,
        truncated: !episode.terminated && episode.steps() >= cap,
        budget_hits: budget_hits(&episode),
    };
    serde_json::to_string(&row).map_err(SweepError::Encode)
}

/// sum_k gamma^k g_k over the steps taken, in step order.
fn discounted(episode: &Episode, gamma: f64) -> f64 {
    let mut discount = 1.0;
    let mut sum = 0.0;
    for step in &episode.trajectory {
        sum += discount * step.cost;
        discount *= gamma;
    }
    sum
}

/// The bound controller's plans that its budget left uncertified.
fn budget_hits(episode: &Episode) -> usize {
    episode
        .decisions
        .iter()
        .filter(|d| {
            matches!(&d.diagnostics, Diagnostics::Bound { min, replanned: true, .. } if !min.certified)
        })
        .count()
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

/// Before the work: the memory every thread's run needs at once is refused if it is not
/// there, and a sweep of minutes says so.
fn before_work(options: &SweepOptions, indexes: &[usize]) -> Result<(), SweepError> {
    let threads = rayon::current_num_threads().min(indexes.len()).max(1) as f64;
    let mut total = Estimate {
        steps: 0.0,
        bytes: 0.0,
    };
    let mut worst: Option<Params> = None;
    for &i in indexes {
        let (params, cap) = options.run_params(i);
        let one = Estimate::episode(&params, cap);
        if one.bytes > total.bytes || worst.is_none() {
            worst = Some(params.clone());
        }
        total = total.then(one);
    }
    total.bytes *= threads;
    if let Some(params) = &worst {
        total
            .check_memory(&guard::memory_flags(params))
            .map_err(SweepError::Memory)?;
    }
    if let Some(note) = guard::note(&total) {
        eprintln!("{note}");
    }
    Ok(())
}

/// `--sweep`/`--seeds --jsonl`: every run of the shard in parallel ([`run_rows`]), the rows
/// written in index order as they are ready.
pub fn run(options: &SweepOptions) -> Result<(), SweepError> {
    output::remove_temporaries_on_signal()?;
    let target = Target::parse("jsonl", &options.target, None)?;
    let indexes = options.indexes();
    before_work(options, &indexes)?;
    let mut lines = target.lines("jsonl")?;
    let progress = Progress::new("runs");
    let mut done = 0;
    let written = run_rows(options, 0, |_, mut line| {
        line.push('\n');
        lines.write_line(line.as_bytes())?;
        done += 1;
        progress.update(done, indexes.len());
        Ok(())
    });
    progress.finish();
    written?;
    Ok(lines.finish()?)
}

/// The runs of `options` this shard takes ([`SweepOptions::indexes`]: all of them without
/// a shard), `threads` at a time (0: as many as rayon's pool has, one per core), one
/// thread per run: each worker runs its runs on a rayon pool of one thread of its own, so a
/// run's own parallel parts (its rollouts) stay on that thread and the work is exactly a
/// lone run's. `sink` gets each row (its index and its JSON text, as [`row`] makes it, no
/// newline) in index order, as soon as it and every row before it are ready; an error of
/// `sink` or of a run stops the runs not yet started and is returned.
pub fn run_rows(
    options: &SweepOptions,
    threads: usize,
    mut sink: impl FnMut(usize, String) -> Result<(), SweepError>,
) -> Result<(), SweepError> {
    use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
    let indexes = options.indexes();
    let threads = match threads {
        0 => rayon::current_num_threads(),
        n => n,
    }
    .clamp(1, indexes.len().max(1));
    let next = AtomicUsize::new(0);
    let stop = AtomicBool::new(false);
    let (sender, receiver) = std::sync::mpsc::channel::<(usize, Result<String, SweepError>)>();
    std::thread::scope(|scope| {
        for _ in 0..threads {
            let sender = sender.clone();
            let (indexes, next, stop) = (&indexes, &next, &stop);
            scope.spawn(move || {
                let work = || {
                    while !stop.load(Ordering::Relaxed) {
                        let Some(&i) = indexes.get(next.fetch_add(1, Ordering::Relaxed)) else {
                            break;
                        };
                        let (params, cap) = options.run_params(i);
                        // a send fails once the writer has stopped (an error)
                        if sender.send((i, row(i, &params, cap))).is_err() {
                            break;
                        }
                    }
                };
                match rayon::ThreadPoolBuilder::new().num_threads(1).build() {
                    Ok(pool) => pool.install(work),
                    Err(_) => work(),
                }
            });
        }
        drop(sender);
        let mut ready = BTreeMap::new();
        let mut written = 0;
        let result = (|| {
            for (i, row) in &receiver {
                ready.insert(i, row);
                while let Some(row) = indexes.get(written).and_then(|i| ready.remove(i)) {
                    sink(indexes[written], row?)?;
                    written += 1;
                }
            }
            Ok(())
        })();
        if result.is_err() {
            stop.store(true, Ordering::Relaxed);
        }
        drop(receiver);
        result
    })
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
