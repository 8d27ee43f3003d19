//! Scores, curves and whole episodes are the same to the bit on any number of threads.

use super::{models, states};
use crate::common::rng;
use scorelife_engine::control::Diagnostics;
use scorelife_engine::curve::Curve;
use scorelife_engine::episode::Episode;
use scorelife_engine::life::Life;
use scorelife_engine::params::{Params, Preset};

fn pool(threads: usize) -> rayon::ThreadPool {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap()
}

fn bits(values: &[f64]) -> Vec<u64> {
    values.iter().map(|v| v.to_bits()).collect()
}

fn curve_bits(curve: &Curve) -> Vec<u64> {
    let mut out = Vec::new();
    out.extend(curve.nodes.iter().flatten().map(|v| v.to_bits()));
    out.extend([curve.faber.a0, curve.faber.a1].map(f64::to_bits));
    out.extend(curve.faber.levels.iter().flatten().map(|v| v.to_bits()));
    out.extend([curve.exact_min.l, curve.exact_min.value].map(f64::to_bits));
    out.extend(
        curve
            .poly
            .coefficients
            .iter()
            .chain(&curve.poly.legendre)
            .map(|v| v.to_bits()),
    );
    out.extend([curve.poly.min.l, curve.poly.min.value].map(f64::to_bits));
    out.extend(curve.samples.iter().flatten().map(|v| v.to_bits()));
    out
}

#[test]
fn scores_and_curves_do_not_depend_on_the_thread_count() {
    let (one, four) = (pool(1), pool(4));
    let mut r = rng(41);
    let lives: Vec<Life> = (0..300).map(|_| Life::random(2, 200, &mut r)).collect();
    for model in models() {
        for state in states() {
            let run = |p: &rayon::ThreadPool| {
                p.install(|| {
                    (
                        bits(&model.node_values(&state, 10)),
                        bits(&model.scores(&lives, &state)),
                    )
                })
            };
            let (a, b) = (run(&one), run(&four));
            assert_eq!(a, b, "{:?}", model.cost);
            // and both equal the plain sequential rollouts
            let sequential: Vec<f64> = lives.iter().map(|l| model.score(l, &state)).collect();
            assert_eq!(a.1, bits(&sequential));
            let nodes: Vec<f64> = Life::nodes(2, 10)
                .iter()
                .map(|l| model.score(l, &state))
                .collect();
            assert_eq!(a.0, bits(&nodes));
        }
    }
    for params in [Params::default(), Preset::ExactPaper.params()] {
        let state = params.initial_state();
        let run =
            |p: &rayon::ThreadPool| p.install(|| curve_bits(&params.curve(&state).expect("curve")));
        let (a, b) = (run(&one), run(&four));
        assert!(!a.is_empty());
        assert_eq!(a, b, "{:?}", params.preset);
    }
}

/// Actions, states, costs and diagnostics of an episode, as bits.
fn episode_bits(params: &Params, steps: usize) -> Vec<u64> {
    let mut controller = params.controller();
    let mut episode = Episode::new(params.model(), params.initial_state());
    episode.run(controller.as_mut(), steps).expect("episode");
    assert!(episode.steps() > 0);
    let mut out = Vec::new();
    for (t, d) in episode.trajectory.iter().zip(&episode.decisions) {
        out.push(u64::from(t.action));
        out.push(u64::from(t.terminated));
        out.extend(t.state.iter().map(|v| v.to_bits()));
        out.push(t.cost.to_bits());
        assert_eq!(t.action, d.action);
        match &d.diagnostics {
            Diagnostics::Approx { q } => out.extend(bits(q)),
            Diagnostics::Exact {
                min,
                planned,
                replanned,
            } => {
                out.extend([min.l, min.value].map(f64::to_bits));
                out.extend(planned.iter().map(|&a| u64::from(a)));
                out.push(u64::from(*replanned));
            }
            Diagnostics::Bound {
                min,
                planned,
                replanned,
            } => {
                out.extend([min.lower, min.upper].map(f64::to_bits));
                out.extend(planned.iter().map(|&a| u64::from(a)));
                out.push(u64::from(*replanned));
            }
            Diagnostics::Dp { value, q } => {
                out.push(value.to_bits());
                out.extend(bits(q));
            }
        }
    }
    out.extend(episode.state.iter().map(|v| v.to_bits()));
    out
}

#[test]
fn episodes_do_not_depend_on_the_thread_count() {
    let (one, four) = (pool(1), pool(4));
    let approx = Params::default();
    let exact = Preset::ExactPaper.params();
    for (params, steps) in [(approx, 30), (exact, 30)] {
        let a = one.install(|| episode_bits(&params, steps));
        let b = four.install(|| episode_bits(&params, steps));
        assert_eq!(a, b, "{:?}", params.preset);
    }
}
