//! The certified minimum of S (branch and bound on life-value prefixes), on the workloads
//! whose whole-process targets README states: the cart-pole under exact-paper's quadratic
//! cost (gamma 0.5, H 100) from seed 0's state and at gamma 0.8 from (0.01, 0.02, 0.03,
//! 0.04) to tolerance 1e-9; Taxi from state 314 at gamma 0.9, H 60; CliffWalking's every
//! state at gamma 0.9, H 100 (the bound figure's panel); and the default-budget search of a
//! plain approx-paper `--json` run, which spends its budget.

use criterion::{Criterion, criterion_group, criterion_main};
use scorelife::engine::bound::Search;
use scorelife::engine::coords::Coords;
use scorelife::engine::params::{CostKind, Params, Preset};
use scorelife::engine::systems::SystemId;
use std::hint::black_box;
use std::time::Duration;

/// A budget that certifies every workload here.
const AMPLE: u64 = 1 << 21;

fn search(params: &Params, budget: u64) -> Search {
    Search::new(params.tolerance, budget)
}

fn cart_pole(c: &mut Criterion) {
    let mut group = c.benchmark_group("certified minimum, cart-pole");
    group
        .sample_size(10)
        .measurement_time(Duration::from_secs(8));
    let exact = Preset::ExactPaper.params();
    let model = exact.model();
    let seed0 = model.reset(0);
    group.bench_function("exact-paper from seed 0 (gamma 0.5, H 100)", |b| {
        b.iter(|| black_box(model.min_score(&seed0, search(&exact, AMPLE))))
    });
    let rough = Params {
        gamma: 0.8,
        ..exact.clone()
    };
    let model = rough.model();
    let state = Coords::of([0.01, 0.02, 0.03, 0.04]);
    group.bench_function("gamma 0.8 from (0.01, 0.02, 0.03, 0.04)", |b| {
        b.iter(|| black_box(model.min_score(&state, search(&rough, AMPLE))))
    });
    let approx = Preset::ApproxPaper.params();
    let model = approx.model();
    let seed0 = model.reset(0);
    group.bench_function("approx-paper from seed 0, default budget (spent)", |b| {
        b.iter(|| black_box(model.min_score(&seed0, approx.search())))
    });
    group.finish();
}

fn finite(c: &mut Criterion) {
    let mut group = c.benchmark_group("certified minimum, finite systems");
    group.sample_size(10);
    let taxi = Params {
        gamma: 0.9,
        horizon: 60,
        cost: CostKind::Reward,
        ..Preset::ApproxPaper.params_on(SystemId::Taxi)
    };
    let model = taxi.model();
    let s314 = Coords::of([314.0]);
    group.bench_function("Taxi from 314 (gamma 0.9, H 60)", |b| {
        b.iter(|| black_box(model.min_score(&s314, search(&taxi, AMPLE))))
    });
    let cliff = Params {
        gamma: 0.9,
        horizon: 100,
        ..Preset::ApproxPaper.params_on(SystemId::CliffWalking)
    };
    let model = cliff.model();
    group.bench_function("CliffWalking, all 48 states (gamma 0.9, H 100)", |b| {
        b.iter(|| {
            for s in 0..48 {
                black_box(model.min_score(&Coords::of([f64::from(s)]), search(&cliff, AMPLE)));
            }
        })
    });
    group.finish();
}

criterion_group!(benches, cart_pole, finite);
criterion_main!(benches);
