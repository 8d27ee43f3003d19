//! A sweep against the same runs made one after another: 40 approx-paper cart-pole
//! episodes (seeds 0..39, each to gymnasium's 500 steps) as `--seeds 0-39 --jsonl` runs them
//! (`sweep::run_rows`: one thread per run, as many runs at once as rayon has threads) and
//! as 40 lone episodes back to back in one process (each one's rollouts spread over rayon's
//! threads, as a lone `--steps 500` run spreads them). The target: the sweep within 1.5 ×
//! the lone runs' time. Before timing, every row of the sweep is checked against the lone
//! run of its seed, so both sides do the same work.
//!
//!     cargo bench -p scorelife-benches --bench sweep -- --warm-up-time 1 --measurement-time 30
//!
//! Each side takes about 2 s an iteration on an idle 2-core machine (40 episodes of about
//! 55 ms of two cores each); criterion's 10 samples take a minute or so a side.

use criterion::{Criterion, criterion_group, criterion_main};
use scorelife::command::sweep::{self, SweepOptions};
use scorelife::engine::params::{Params, Preset};
use std::hint::black_box;
use std::time::Duration;

const SEEDS: u64 = 40;

fn options() -> SweepOptions {
    SweepOptions {
        points: vec![Preset::ApproxPaper.params()],
        seeds: (0..SEEDS).collect(),
        steps: 0,
        target: "-".into(),
        shard: None,
    }
}

/// The lone runs' rows, one after another, each run with all of rayon's threads.
fn lone(options: &SweepOptions) -> Vec<String> {
    (0..options.runs())
        .map(|i| {
            let (params, cap): (Params, usize) = options.run_params(i);
            sweep::row(i, &params, cap).expect("a row")
        })
        .collect()
}

/// The sweep's rows, one thread per run.
fn swept(options: &SweepOptions) -> Vec<String> {
    let mut rows = Vec::new();
    sweep::run_rows(options, 0, |_, row| {
        rows.push(row);
        Ok(())
    })
    .expect("the sweep");
    rows
}

fn sweep_against_lone_runs(c: &mut Criterion) {
    let options = options();
    assert_eq!(
        swept(&options),
        lone(&options),
        "the same rows, the same work"
    );
    let mut group = c.benchmark_group("40 approx-paper cart-pole episodes");
    group
        .sample_size(10)
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(30));
    group.bench_function("lone, back to back", |b| {
        b.iter(|| black_box(lone(&options)))
    });
    group.bench_function("as a sweep (one thread per run)", |b| {
        b.iter(|| black_box(swept(&options)))
    });
    group.finish();
}

criterion_group!(benches, sweep_against_lone_runs);
criterion_main!(benches);
