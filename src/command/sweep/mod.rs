//! Many runs from one command (docs/design.md §18): `--sweep NAME=v1,v2,...` makes a grid of
//! parameters, `--seeds` the seeds each point runs, `--jsonl` gets one row per run; `--shard
//! K/N` runs a share of the rows and `--merge` joins the shares into the whole.
//!
//! The flags are read into [`SweepOptions`] by `command::cli` (a grid point is the command
//! line with its swept flags added, read by the same code as any command line); here each
//! run is exactly the lone `--steps CAP` episode of its point's flags.

use crate::command::guard::{self, Estimate};
use crate::command::output::{self, Target};
use crate::command::progress::Progress;
use crate::engine::control::Diagnostics;
use crate::engine::episode::Episode;
use crate::engine::params::Params;
use serde::Serialize;
use serde_json::Value;
use std::collections::BTreeMap;

mod error;
mod merge;

pub use crate::command::mode::{MergeOptions, Shard, SweepOptions};
pub use error::{RowMismatch, SweepError};
pub use merge::merge;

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
