//! The heavy paths of the engine, against their targets (2-core machine): exact-paper plan
//! <= 2 ms, order-12 nodes (H 200) <= 20 ms, approx decision <= 0.5 ms, approx episode
//! <= 0.5 s, order-20 expansion at 1,000 points <= 1 ms. The `action sets` group runs the
//! exact plan and the approximate decision for the paper's four forces beside gymnasium's
//! two, each at its presets' order (10 for M = 2, 5 for M = 4); the `workloads` group the
//! three workloads benches/compare.sh also times, with four actions too (forces -10, -5, 5,
//! 10 N). The `classic control` group: one approx-paper decision on the pendulum and the
//! mountain car (<= 1 ms) and the acrobot (<= 10 ms), from each one's reset(0) state.

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use scorelife::engine::control::{Approx, Exact, Optimizer};
use scorelife::engine::coords::Coords;
use scorelife::engine::cost::{Cost, PAPER_Q};
use scorelife::engine::faber::Faber;
use scorelife::engine::params::{Params, Preset};
use scorelife::engine::rng::{Stream, stream};
use scorelife::engine::score::ScoreLife;
use scorelife::engine::systems::cartpole::CartPole;
use scorelife::engine::systems::{SystemId, cartpole};
use std::hint::black_box;
use std::time::Duration;

/// The cart-pole's S(l, x) with these parameters, typed (the controllers' own code).
fn typed_model(params: &Params) -> ScoreLife<CartPole> {
    ScoreLife::of(
        CartPole::new(params.actions),
        params.cost_fn(),
        params.gamma,
        params.horizon,
    )
}

fn exact_paper_plan(c: &mut Criterion) {
    let params = Preset::ExactPaper.params();
    let state = CartPole::reset(0);
    let mut exact = Exact::new(
        typed_model(&params),
        params.order,
        params.replan,
        params.optimizer,
        stream(0, Stream::Controller),
    );
    c.bench_function("exact-paper plan (order 10, H 100)", |b| {
        b.iter(|| black_box(exact.plan(&state)))
    });
}

fn node_values(c: &mut Criterion) {
    let origin = [0.0; 4];
    let mut group = c.benchmark_group("node values, quadratic, origin");
    for (order, horizon) in [
        (8, 200),
        (10, 200),
        (12, 200),
        (12, 50),
        (12, 100),
        (12, 400),
    ] {
        let model = ScoreLife::new(Cost::Quadratic { q: PAPER_Q }, 0.5, horizon);
        group.bench_with_input(
            BenchmarkId::new(format!("order {order}"), format!("H {horizon}")),
            &order,
            |b, &order| b.iter(|| black_box(model.node_values(&origin, order))),
        );
    }
    group.finish();
}

fn approx(c: &mut Criterion) {
    let params = Preset::ApproxPaper.params();
    let state = CartPole::reset(0);
    let mut controller = Approx::new(
        typed_model(&params),
        params.degree,
        params.samples,
        stream(0, Stream::Controller),
    );
    c.bench_function("approx-paper decision", |b| {
        b.iter(|| black_box(controller.decide(&state).expect("fit")))
    });
    let mut group = c.benchmark_group("episodes");
    group
        .sample_size(10)
        .measurement_time(Duration::from_secs(8));
    group.bench_function("approx-paper episode (500 steps, seed 0)", |b| {
        b.iter(|| {
            let episode = params.run_episode(usize::MAX).expect("episode");
            assert_eq!(episode.steps(), 500);
        })
    });
    group.finish();
}

/// benches/compare.sh's workloads: a 500-step approx-paper episode (seed 0), the exact-paper episode
/// with the global optimizer from seed 1 (300 steps asked, it ends at step 200), the
/// order-14 nodes at horizon 200 from the origin (quadratic); the same with M = 4 (an
/// approx-paper episode of 200 steps, exact-paper global from seed 1, order-7 nodes).
fn workloads(c: &mut Criterion) {
    let four = cartpole::forces(&[-10.0, -5.0, 5.0, 10.0]).expect("forces");
    let approx = Preset::ApproxPaper.params();
    let exact = Params {
        optimizer: Optimizer::Global,
        seed: 1,
        ..Preset::ExactPaper.params()
    };
    let nodes = Params {
        horizon: 200,
        ..Preset::ExactPaper.params()
    };
    let mut group = c.benchmark_group("workloads");
    group
        .sample_size(10)
        .measurement_time(Duration::from_secs(8));
    for (name, params, steps) in [
        (
            "approx-paper episode, 500 steps, seed 0",
            approx.clone(),
            500,
        ),
        (
            "exact-paper global episode, 300 steps, seed 1",
            exact.clone(),
            300,
        ),
        (
            "M = 4 approx-paper episode, 200 steps, seed 0",
            approx.with_actions(four),
            200,
        ),
        (
            "M = 4 exact-paper global episode, 300 steps, seed 1",
            exact.with_actions(four),
            300,
        ),
    ] {
        group.bench_function(name, |b| {
            b.iter(|| black_box(params.run_episode(steps).expect("episode").steps()))
        });
    }
    for (name, params, order) in [
        (
            "order-14 nodes, H 200, origin, quadratic",
            nodes.clone(),
            14,
        ),
        (
            "M = 4 order-7 nodes, H 200, origin, quadratic",
            nodes.with_actions(four),
            7,
        ),
    ] {
        let model = params.model();
        group.bench_function(name, |b| {
            b.iter(|| black_box(model.node_values(&Coords::of([0.0; 4]), order)))
        });
    }
    group.finish();
}

fn faber_eval(c: &mut Criterion) {
    // order 20: 2^20 + 1 node values (synthetic: the cost of evaluation does not depend on them)
    let values: Vec<f64> = (0..=(1u32 << 20))
        .map(|k| (f64::from(k) * 0.618).sin())
        .collect();
    let faber = Faber::from_nodes(2, &values);
    let points: Vec<f64> = (0..1000)
        .map(|i| (f64::from(i) * 0.7548776662).fract())
        .collect();
    c.bench_function("order-20 expansion at 1,000 points", |b| {
        b.iter(|| black_box(points.iter().map(|&l| faber.eval(l)).sum::<f64>()))
    });
}

fn action_sets(c: &mut Criterion) {
    let state = CartPole::reset(0);
    let four = cartpole::forces(&[-10.0, -5.0, 5.0, 10.0]).expect("the paper's forces");
    let mut group = c.benchmark_group("action sets");
    for forces in [cartpole::GYMNASIUM_FORCES, four] {
        let m = forces.len();
        let params = Preset::ExactPaper.params().with_actions(forces);
        let mut exact = Exact::new(
            typed_model(&params),
            params.order,
            params.replan,
            params.optimizer,
            stream(0, Stream::Controller),
        );
        group.bench_function(
            BenchmarkId::new(
                "exact-paper plan",
                format!("M {m}, order {}, H {}", params.order, params.horizon),
            ),
            |b| b.iter(|| black_box(exact.plan(&state))),
        );
        let params = Preset::ApproxPaper.params().with_actions(forces);
        let mut controller = Approx::new(
            typed_model(&params),
            params.degree,
            params.samples,
            stream(0, Stream::Controller),
        );
        group.bench_function(
            BenchmarkId::new("approx-paper decision", format!("M {m}")),
            |b| b.iter(|| black_box(controller.decide(&state).expect("fit"))),
        );
    }
    group.finish();
}

/// One approx-paper decision on each classic-control system, through the session's own
/// controller (the preset on the system: cost `reward`, γ 0.8, H 200, 200 samples, degree 2).
fn classic_control(c: &mut Criterion) {
    let mut group = c.benchmark_group("classic control");
    for system in [SystemId::Pendulum, SystemId::MountainCar, SystemId::Acrobot] {
        let params = Preset::ApproxPaper.params_on(system);
        let state = params.initial_state();
        let mut controller = params.controller();
        group.bench_function(
            BenchmarkId::new("approx-paper decision", system.id()),
            |b| b.iter(|| black_box(controller.decide(&state).expect("fit"))),
        );
        // as the headless modes run it: on a thread of the pool itself
        let pool = rayon::ThreadPoolBuilder::new()
            .build()
            .expect("a rayon pool");
        group.bench_function(
            BenchmarkId::new("approx-paper decision on the pool", system.id()),
            |b| pool.install(|| b.iter(|| black_box(controller.decide(&state).expect("fit")))),
        );
    }
    group.finish();
}

criterion_group!(
    benches,
    classic_control,
    exact_paper_plan,
    node_values,
    approx,
    workloads,
    faber_eval,
    action_sets
);
criterion_main!(benches);
