//! A second system, as small as can be, run through every generic path of the engine: node
//! values, random samples, the rollout lanes (both kernels), both controllers through the
//! erased `Model`/`Controller` seam, and an episode. Nothing here knows the cart-pole, so
//! these tests fail if the generic code leans on it. Each reference is computed here, by a
//! plain loop over the system's own `step`, not by the engine's code under test.

use scorelife_engine::control::{Approx, Controller, Decision, Diagnostics, Exact, Optimizer};
use scorelife_engine::coords::Coords;
use scorelife_engine::cost::Cost;
use scorelife_engine::episode::Episode;
use scorelife_engine::faber::Faber;
use scorelife_engine::life::{Life, Lives};
use scorelife_engine::model::{Model, Planners};
use scorelife_engine::poly::{FitError, Poly};
use scorelife_engine::rng::numpy_pcg64;
use scorelife_engine::score::ScoreLife;
use scorelife_engine::system::{Coordinate, Spec, System};
use std::sync::Arc;

/// A cart on a rail, three accelerations (-1, 0, +1 m/s^2), explicit Euler; off the rail
/// (|p| > 1) ends the episode, 40 steps truncate it.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Rail;

const DT: f64 = 0.1;

static SPEC: Spec = Spec {
    id: "Rail-v0",
    coordinates: &[
        Coordinate {
            name: "p",
            short: "p",
            symbol: "p",
            unit: "m",
            limit: Some(1.0),
        },
        Coordinate {
            name: "v",
            short: "v",
            symbol: "v",
            unit: "m/s",
            limit: None,
        },
    ],
    tau: DT,
};

impl System for Rail {
    type State = [f64; 2];

    fn spec(&self) -> &'static Spec {
        &SPEC
    }
    fn state(&self, coords: &Coords) -> [f64; 2] {
        coords.to_array()
    }
    fn actions(&self) -> u8 {
        3
    }
    fn step(&self, &[p, v]: &[f64; 2], action: u8) -> [f64; 2] {
        let v = v + DT * (f64::from(action) - 1.0);
        [p + DT * v, v]
    }
    fn terminated(&self, state: &[f64; 2]) -> bool {
        state[0].abs() > 1.0
    }
    /// 2 a step on the left half, 1 on the right: a reward that is not the step count.
    fn reward(&self, _: &[f64; 2], _: u8, next: &[f64; 2]) -> f64 {
        if next[0] < 0.0 { 2.0 } else { 1.0 }
    }
    fn least_reward_cost(&self) -> f64 {
        -2.0
    }
    fn max_episode_steps(&self) -> usize {
        40
    }
    fn reset(&self, seed: u64) -> [f64; 2] {
        [(seed % 7) as f64 * 0.1 - 0.3, 0.0]
    }
    fn action_label(&self, action: u8) -> String {
        ["back", "coast", "ahead"][usize::from(action)].into()
    }
}

fn quadratic() -> ScoreLife<Rail> {
    ScoreLife::of(
        Rail,
        Cost::Quadratic {
            q: [3.0, 0.5].into(),
        },
        0.9,
        60,
    )
}

fn alive() -> ScoreLife<Rail> {
    ScoreLife::of(Rail, Cost::Alive, 0.8, 60)
}

/// The negated reward: -2 a step on the left half, -1 on the right.
fn reward() -> ScoreLife<Rail> {
    ScoreLife::of(Rail, Cost::Reward, 0.85, 60)
}

/// S by a plain loop: the stage cost of each step, the rollout stopping at termination only
/// under the alive and reward costs.
fn reference(model: &ScoreLife<Rail>, digit: impl Fn(usize) -> u8, x: [f64; 2]) -> f64 {
    let (mut x, mut total, mut discount) = (x, 0.0, 1.0);
    for k in 0..model.horizon {
        if !matches!(model.cost, Cost::Quadratic { .. }) && Rail.terminated(&x) {
            break;
        }
        let action = digit(k);
        let next = Rail.step(&x, action);
        let g = match model.cost {
            Cost::Quadratic { q } => q[0] * next[0] * next[0] + q[1] * next[1] * next[1],
            Cost::Alive => -1.0,
            Cost::Reward => -Rail.reward(&x, action, &next),
        };
        total += discount * g;
        discount *= model.gamma;
        x = next;
    }
    total
}

/// The base-3 digits of node k of order n, then zeros (digit 2 forever for k = 3^n).
fn node_digit(k: usize, n: u32) -> impl Fn(usize) -> u8 {
    let count = 3usize.pow(n);
    move |i| {
        if k == count {
            2
        } else if i < n as usize {
            (k / 3usize.pow(n - 1 - i as u32) % 3) as u8
        } else {
            0
        }
    }
}

const STARTS: [[f64; 2]; 3] = [[0.0, 0.0], [-0.4, 0.3], [0.9, 0.2]];

#[test]
fn node_values_are_the_plain_rollouts_bit_for_bit() {
    for model in [quadratic(), alive(), reward()] {
        for x in STARTS {
            let order = 5;
            let values = model.node_values(&x, order);
            assert_eq!(values.len(), 3usize.pow(order) + 1);
            for (k, v) in values.iter().enumerate() {
                let expected = reference(&model, node_digit(k, order), x);
                assert_eq!(v.to_bits(), expected.to_bits(), "{:?} node {k}", model.cost);
            }
        }
    }
}

#[test]
fn random_samples_in_lanes_are_the_plain_rollouts_bit_for_bit() {
    for model in [quadratic(), alive(), reward()] {
        let lives = Lives::random(3, model.horizon, 301, &mut numpy_pcg64(5, &[]));
        for x in STARTS {
            let batch = Model::sample_scores(&model, &lives, &Coords::from(x));
            for (i, v) in batch.iter().enumerate() {
                let life = lives.get(i);
                let expected = reference(&model, |k| life.digit(k), x);
                assert_eq!(v.to_bits(), expected.to_bits(), "{:?} life {i}", model.cost);
            }
        }
    }
}

#[test]
fn the_erased_model_gives_the_typed_numbers() {
    let typed = quadratic();
    let erased: Arc<dyn Model> = Arc::new(typed);
    let x = [-0.4, 0.3];
    assert_eq!(erased.spec().id, "Rail-v0");
    assert_eq!(erased.actions(), 3);
    assert_eq!(erased.reset(9), Coords::from(Rail.reset(9)));
    assert_eq!(
        erased.node_values(&Coords::from(x), 4),
        typed.node_values(&x, 4)
    );
    let (g, next) = erased.step(&Coords::from(x), 2);
    let (tg, tnext) = typed.step(&x, 2);
    assert_eq!((g.to_bits(), next), (tg.to_bits(), Coords::from(tnext)));
    let life = Life::node(3, 17, 4);
    let (phi, psi, xn) = erased.prefix(&life, &Coords::from(x), 3);
    let (tphi, tpsi, txn) = typed.prefix(&life, &x, 3);
    assert_eq!((phi, psi, xn), (tphi, tpsi, Coords::from(txn)));
    assert_eq!(erased.with_horizon(7).horizon(), 7);
}

#[test]
fn the_exact_controller_plans_the_smallest_node_and_runs_its_digits() {
    let model = quadratic();
    let x = [-0.4, 0.3];
    let order = 4;
    let values: Vec<f64> = (0..=3usize.pow(order))
        .map(|k| reference(&model, node_digit(k, order), x))
        .collect();
    let best = (0..values.len()).fold(0, |b, k| if values[k] < values[b] { k } else { b });
    let mut exact = Exact::new(model, order, 3, Optimizer::Global, numpy_pcg64(0, &[]));
    let planned: Vec<u8> = (0..3).map(node_digit(best, order)).collect();
    // through the erased seam, one decision after another
    let mut erased: Box<dyn Controller> =
        Arc::new(model).exact(order, 3, Optimizer::Global, numpy_pcg64(0, &[]));
    let mut state = x;
    for (step, &digit) in planned.iter().enumerate() {
        let typed = exact.decide(&state).expect("a decision");
        let other = erased.decide(&Coords::from(state)).expect("a decision");
        assert_eq!(typed.action, digit);
        assert_eq!(other.action, typed.action);
        let Diagnostics::Exact { min, replanned, .. } = typed.diagnostics else {
            panic!("an exact decision");
        };
        assert_eq!(min.value, values[best]);
        assert_eq!(replanned, step == 0);
        state = Rail.step(&state, typed.action);
    }
    let (k, min) = Faber::global_min(&values);
    assert_eq!((k, min.value), (best, values[best]));
}

#[test]
fn the_approximate_controller_weighs_every_action() {
    let model = alive();
    let mut approx = Approx::new(model, 2, 40, numpy_pcg64(3, &[]));
    let mut erased = Arc::new(model).approx(2, 40, numpy_pcg64(3, &[]));
    // the first decision by hand: the 3 x 40 lives drawn in action order, a quadratic fit of
    // the plain rollouts from each f(x, a), Q(a) = g + gamma min S_poly
    let x = STARTS[0];
    let lives = Lives::random(3, model.horizon, 3 * 40, &mut numpy_pcg64(3, &[]));
    let expected: Vec<f64> = (0..3u8)
        .map(|a| {
            let next = Rail.step(&x, a);
            let (ls, ys): (Vec<f64>, Vec<f64>) = (0..40)
                .map(|i| {
                    let life = lives.get(usize::from(a) * 40 + i);
                    (life.value(), reference(&model, |k| life.digit(k), next))
                })
                .unzip();
            let min = Poly::fit(&ls, &ys, 2).expect("a fit").min.value;
            -1.0 + model.gamma * min
        })
        .collect();
    for (i, x) in STARTS.into_iter().enumerate() {
        let typed = approx.decide(&x).expect("a fit");
        let other = erased.decide(&Coords::from(x)).expect("a fit");
        assert_eq!(
            (typed.action, &typed.diagnostics),
            (other.action, &other.diagnostics)
        );
        let Diagnostics::Approx { q } = &typed.diagnostics else {
            panic!("an approximate decision");
        };
        assert_eq!(q.len(), 3);
        let best = (0..3).fold(0, |b, a| if q[a] < q[b] { a } else { b });
        assert_eq!(usize::from(typed.action), best);
        if i == 0 {
            assert_eq!(q, &expected);
        }
    }
}

#[test]
fn an_episode_follows_the_system_ends_and_sums_its_rewards() {
    let model: Arc<dyn Model> = Arc::new(alive());
    // from the right end, always ahead: off the rail after a few steps (terminated)
    let start = [0.9, 0.2];
    let mut episode = Episode::new(Arc::clone(&model), Coords::from(start));
    let mut exact = Arc::new(alive()).exact(2, 2, Optimizer::Global, numpy_pcg64(0, &[]));
    // whatever it picks, the episode must follow the system
    episode.run(exact.as_mut(), 100).expect("an episode");
    let mut x = start;
    let mut reward = 0.0;
    for t in &episode.trajectory {
        assert_eq!(t.state, Coords::from(x));
        let next = Rail.step(&x, t.action);
        assert_eq!(t.terminated, Rail.terminated(&next));
        assert_eq!(t.cost, -1.0);
        reward += Rail.reward(&x, t.action, &next);
        x = next;
    }
    assert_eq!(episode.state, Coords::from(x));
    assert_eq!(episode.reward(), reward);
    assert!(episode.done());
    assert!(episode.terminated || episode.steps() == 40);
    if !episode.terminated {
        assert!(episode.truncated());
    }
    // from the middle, coasting never leaves the rail: truncated at the system's 40 steps
    struct Coast;
    impl Controller for Coast {
        fn decide(&mut self, _: &Coords) -> Result<Decision, FitError> {
            Ok(Decision {
                action: 1,
                diagnostics: Diagnostics::Approx { q: vec![] },
                elapsed: Default::default(),
            })
        }
    }
    let mut episode = Episode::new(model, Coords::from([0.0, 0.0]));
    episode.run(&mut Coast, 100).expect("an episode");
    assert_eq!(episode.steps(), 40);
    assert!(episode.truncated() && !episode.terminated);
    assert_eq!(episode.reward(), 40.0);
}

#[test]
fn the_certified_minimum_on_the_rail_is_the_enumerated_one() {
    // nothing in the search knows the cart-pole: the rail under all three costs, with its
    // own floor (-2 a step under the reward cost) and a start near the edge where lives end
    let states = [[0.0, 0.0], [0.9, 0.2], [-0.95, -0.1]];
    for model in [quadratic(), alive(), reward()] {
        crate::bound::check_against_enumeration(model, &states);
    }
}
