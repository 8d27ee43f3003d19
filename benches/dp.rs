//! The finite systems' heavy paths: node values on CliffWalking at order 12 (16,777,217
//! nodes, horizon 100; target 1 s on 2 cores) and dynamic programming on Taxi-v4 (value
//! iteration and the §3.2 solve over 500 states; target 50 ms together).

use criterion::{Criterion, criterion_group, criterion_main};
use scorelife::engine::coords::Coords;
use scorelife::engine::cost::Cost;
use scorelife::engine::dp::{self, Dp};
use scorelife::engine::score::ScoreLife;
use scorelife::engine::systems::SystemId;
use scorelife::engine::systems::finite::Tabular;
use std::hint::black_box;

fn cliffwalking_nodes(c: &mut Criterion) {
    let id = SystemId::CliffWalking;
    let table = id.table().expect("finite");
    let model = id.model(table.action_set(), Cost::Reward, 0.8, 100);
    let start = Coords::of([36.0]);
    let mut group = c.benchmark_group("finite");
    group.sample_size(10);
    group.bench_function("CliffWalking nodes (order 12, H 100)", |b| {
        b.iter(|| black_box(model.node_values(&start, 12)))
    });
    // the same nodes by the previous engine: the tree of prefixes, tails stepped node by node
    let typed = ScoreLife::of(Tabular { table }, Cost::Reward, 0.8, 100);
    group.bench_function(
        "CliffWalking nodes (order 12, H 100), prefix tree alone",
        |b| b.iter(|| black_box(typed.tree_node_values(&[36.0], 12))),
    );
    group.finish();
}

fn taxi_dp(c: &mut Criterion) {
    let table = SystemId::Taxi.table().expect("finite");
    let mut group = c.benchmark_group("finite");
    group.bench_function("Taxi value iteration + §3.2 solve (gamma 0.8)", |b| {
        b.iter(|| black_box(Dp::solve(table, Cost::Reward, 0.8)))
    });
    let optimum = Dp::solve(table, Cost::Reward, 0.8);
    group.bench_function("Taxi §3.2 solve alone", |b| {
        b.iter(|| black_box(dp::policy_life(table, &optimum.policy)))
    });
    group.finish();
}

criterion_group!(benches, cliffwalking_nodes, taxi_dp);
criterion_main!(benches);
