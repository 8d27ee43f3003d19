//! The stochastic tables' heavy paths (targets on an idle machine): FrozenLake8x8-v1's
//! order-8 nodes (65,537 lives carried on distributions, H 200) within 1 s; value iteration
//! with expectations on each of the three within 10 ms; a dp episode of 200 steps (each
//! taking the environment's draw) within 1 ms.

use criterion::{Criterion, criterion_group, criterion_main};
use scorelife::engine::cost::Cost;
use scorelife::engine::dp::Dp;
use scorelife::engine::params::{ControllerKind, Params};
use scorelife::engine::systems::SystemId;
use scorelife::engine::systems::stochastic::{Dist, Stochastic};
use std::hint::black_box;

const STOCHASTIC: [SystemId; 3] = [
    SystemId::FrozenLake,
    SystemId::FrozenLake8x8,
    SystemId::CliffWalkingSlippery,
];

fn lake_nodes(c: &mut Criterion) {
    let id = SystemId::FrozenLake8x8;
    let params = Params::default().on(id);
    let model = id.model(id.default_actions(), Cost::Reward, 0.8, 200);
    let start = params.initial_state();
    let mut group = c.benchmark_group("stochastic");
    group.sample_size(10);
    group.bench_function("FrozenLake8x8 nodes (order 8, H 200)", |b| {
        b.iter(|| black_box(model.node_values(&start, 8)))
    });
    // the same values by the generic tree, each node's tail carried on the whole table
    let table = id.table().expect("finite");
    let stochastic = Stochastic::new(table, Cost::Reward, 0.8, 200);
    let point = Dist::point(table, start.to_array::<1>()[0] as usize);
    group.bench_function("FrozenLake8x8 nodes by the generic tree", |b| {
        b.iter(|| black_box(stochastic.score.tree_node_values(&point, 8)))
    });
    group.finish();
}

fn value_iteration(c: &mut Criterion) {
    let mut group = c.benchmark_group("stochastic");
    for id in STOCHASTIC {
        let table = id.table().expect("finite");
        group.bench_function(format!("{} value iteration (gamma 0.8)", id.id()), |b| {
            b.iter(|| black_box(Dp::solve(table, Cost::Reward, 0.8)))
        });
    }
    group.finish();
}

fn dp_episode(c: &mut Criterion) {
    let mut group = c.benchmark_group("stochastic");
    // FrozenLake8x8 (cap 200): 200 steps of pi*, episode after episode from seeds 0, 1, ...
    // (an episode that ends early is followed by the next seed's)
    let params = Params {
        controller: ControllerKind::Dp,
        ..Params::default().on(SystemId::FrozenLake8x8)
    };
    // solved once beforehand, as a run's controller finds it
    let _ = params.dp();
    group.bench_function("FrozenLake8x8 dp episode (200 steps)", |b| {
        b.iter(|| {
            let mut steps = 0;
            let mut seed = 0;
            while steps < 200 {
                let at = Params {
                    seed,
                    ..params.clone()
                };
                steps += black_box(at.run_episode(200 - steps).expect("an episode")).steps();
                seed += 1;
            }
            steps
        })
    });
    group.finish();
}

criterion_group!(benches, lake_nodes, value_iteration, dp_episode);
criterion_main!(benches);
