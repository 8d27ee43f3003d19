//! The fast paths give the bits of the plain ones: node values from the tree of shared
//! prefixes, batches run side by side in lanes, and random lives drawn into one buffer,
//! against one sequential `score` per life value, for M = 2, 3, 4 and 16.

use rand_core::Rng;
use scorelife_engine::coords::Coords;
use scorelife_engine::cost::{Cost, PAPER_Q};
use scorelife_engine::life::{Life, Lives};
use scorelife_engine::rng::numpy_pcg64;
use scorelife_engine::score::ScoreLife;
use scorelife_engine::systems::cartpole;
use scorelife_engine::systems::cartpole::{CartPole, State};

fn action_sets() -> Vec<(Vec<f64>, u32)> {
    vec![
        (vec![-10.0, 10.0], 9),
        (vec![-10.0, 0.0, 10.0], 5),
        (vec![-10.0, -5.0, 5.0, 10.0], 4),
        ((0..16).map(|i| f64::from(i) - 7.5).collect(), 2),
    ]
}

/// Upright, tilted, already out of bounds (absorbed under the alive cost) and falling.
fn states() -> [State; 4] {
    [
        [0.0; 4],
        [0.01, -0.02, 0.03, 0.04],
        [2.5, 0.0, 0.0, 0.0],
        [0.0, 0.5, 0.15, -1.0],
    ]
}

fn models() -> Vec<ScoreLife<CartPole>> {
    let mut out = Vec::new();
    for (forces, _) in action_sets() {
        let system = CartPole::new(cartpole::forces(&forces).expect("forces"));
        for cost in [Cost::Alive, Cost::Quadratic { q: PAPER_Q }] {
            // horizons below, at and above the orders, and one not a multiple of the lanes
            for horizon in [1, 3, 9, 61] {
                out.push(ScoreLife::of(system, cost, 0.8, horizon));
            }
        }
    }
    out
}

fn bits(values: &[f64]) -> Vec<u64> {
    values.iter().map(|v| v.to_bits()).collect()
}

#[test]
fn node_values_are_one_sequential_rollout_per_node() {
    for model in models() {
        let m = model.actions();
        let top = action_sets()
            .into_iter()
            .find(|(f, _)| f.len() == usize::from(m))
            .map(|(_, order)| order)
            .expect("order");
        for state in states() {
            for order in 1..=top {
                let plain: Vec<f64> = Life::nodes(m, order)
                    .iter()
                    .map(|life| model.score(life, &state))
                    .collect();
                assert_eq!(
                    bits(&model.node_values(&state, order)),
                    bits(&plain),
                    "M {m}, {:?}, H {}, order {order}, {state:?}",
                    model.cost,
                    model.horizon
                );
            }
        }
    }
}

#[test]
fn lives_in_one_buffer_are_the_lives_drawn_one_by_one() {
    for (forces, _) in action_sets() {
        let m = forces.len() as u8;
        for horizon in [1, 31, 64, 65, 200] {
            let lives = Lives::random(m, horizon, 57, &mut numpy_pcg64(11, &[]));
            let mut rng = numpy_pcg64(11, &[]);
            assert_eq!(lives.len(), 57);
            for (i, life) in lives.iter().enumerate() {
                let alone = Life::random(m, horizon, &mut rng);
                assert_eq!(life.prefix(horizon + 3), alone.prefix(horizon + 3), "M {m}");
                assert_eq!(
                    life.value().to_bits(),
                    alone.value().to_bits(),
                    "M {m}, {i}"
                );
            }
        }
    }
}

/// Enough lives to be drawn in parts on rayon: every one, and the stream left behind, as
/// drawn one by one, for every kind of base (whole words, digits across a draw, one draw a
/// digit).
#[test]
fn many_lives_drawn_in_parts_are_the_lives_drawn_one_by_one() {
    for m in [2u8, 3, 4, 5, 8, 16] {
        for (horizon, count) in [(200, 600), (65, 1000), (1, 20_000), (300, 97)] {
            let mut drawn = numpy_pcg64(17, &[]);
            let lives = Lives::random(m, horizon, count, &mut drawn);
            let mut rng = numpy_pcg64(17, &[]);
            for (i, life) in lives.iter().enumerate() {
                let alone = Life::random(m, horizon, &mut rng);
                assert_eq!(
                    life.prefix(horizon + 2),
                    alone.prefix(horizon + 2),
                    "M {m}, H {horizon}, {i}"
                );
            }
            assert_eq!(
                drawn.next_u64(),
                rng.next_u64(),
                "M {m}, H {horizon}: the stream after"
            );
        }
    }
}

#[test]
fn a_batch_is_one_sequential_rollout_per_job() {
    for model in models() {
        let m = model.actions();
        let lives = Lives::random(m, model.horizon, 203, &mut numpy_pcg64(5, &[]));
        let states = states();
        // jobs from every state, interleaved, so neighbouring lanes end at different steps
        let batch = model.batch(lives.len(), |i| (lives.get(i), states[i % states.len()]));
        let plain: Vec<f64> = lives
            .iter()
            .enumerate()
            .map(|(i, life)| model.score(&life, &states[i % states.len()]))
            .collect();
        assert_eq!(bits(&batch), bits(&plain), "M {m}, {:?}", model.cost);
    }
}

/// Each classic-control system's lanes (its libm calls of all lanes first, the pendulum's
/// reward before its step, the acrobot's tip height once for its reward and termination,
/// four lanes where rollouts seldom end) against one sequential rollout per life value,
/// under every cost, in batches and node values, from states that reach the speed clip, the
/// wall, the wrap, an unwrapped pendulum angle far from zero, and the goal.
#[test]
fn classic_control_lanes_are_one_sequential_rollout_per_life() {
    use scorelife_engine::coords::Coords;
    use scorelife_engine::system::System;
    use scorelife_engine::systems::acrobot::Acrobot;
    use scorelife_engine::systems::mountaincar::MountainCar;
    use scorelife_engine::systems::pendulum::{self, Pendulum};

    /// How many (cost, horizon, state) cases had rollouts ending at different steps.
    fn check<S: System>(system: S, states: &[S::State]) -> usize {
        let dim = system.spec().dim();
        let q = Coords::new(&[1.0, 0.5, 2.0, 0.25][..dim]).expect("weights");
        let mut uneven = 0;
        for cost in [Cost::Reward, Cost::Alive, Cost::Quadratic { q }] {
            for horizon in [1, 7, 61, 200] {
                let model = ScoreLife::of(system, cost, 0.9, horizon);
                let m = model.actions();
                let lives = Lives::random(m, horizon, 37, &mut numpy_pcg64(3, &[]));
                for state in states {
                    let plain: Vec<f64> = lives.iter().map(|l| model.score(&l, state)).collect();
                    let batch = model.batch(lives.len(), |i| (lives.get(i), *state));
                    let what = format!("{}, {cost:?}, H {horizon}, {state:?}", system.spec().id);
                    assert_eq!(bits(&batch), bits(&plain), "{what}");
                    let order = if m == 2 { 6 } else { 4 };
                    let nodes: Vec<f64> = Life::nodes(m, order)
                        .iter()
                        .map(|life| model.score(life, state))
                        .collect();
                    assert_eq!(
                        bits(&model.node_values(state, order)),
                        bits(&nodes),
                        "{what}, order {order}"
                    );
                    let ends_early = |life: Life<&[u64]>| {
                        let mut x = *state;
                        (0..horizon).any(|k| {
                            let absorbed = model.absorbed(&x);
                            x = model.step(&x, life.digit(k)).1;
                            absorbed
                        })
                    };
                    uneven += usize::from(lives.iter().any(ends_early));
                }
            }
        }
        uneven
    }

    let three = pendulum::torques(&[-2.0, 0.0, 2.0]).expect("torques");
    for system in [Pendulum::default(), Pendulum::new(three)] {
        check(
            system,
            &[
                [0.0, 0.0],
                [3.0, -7.9],
                [-2.5, 8.0],
                [50.0, 1.0],
                [-1e6, 0.3],
            ],
        );
    }
    let car = [[-0.5, 0.0], [-1.2, -0.07], [0.45, 0.05], [0.49, 0.0]];
    assert!(
        check(MountainCar, &car) > 0,
        "no car rollout reached the flag"
    );
    let acrobot = [
        [0.0; 4],
        [0.1, -0.1, 0.2, -0.3],
        [3.1, 0.0, 4.0 * std::f64::consts::PI, -28.0],
        [2.6, 0.4, 2.0, 3.0],
    ];
    assert!(
        check(Acrobot, &acrobot) > 0,
        "no acrobot rollout reached the line"
    );
}

/// A rollout stops once no later term can change its total: its bits are those of the
/// rollout run to the horizon, written out here without that stop, on every continuous
/// system and cost with a bound, at gammas where the stop comes early, late and never; in
/// `score`, in batches and in node values. And the stop does come: some totals are final
/// long before the horizon.
#[test]
fn settled_rollouts_are_the_rollouts_run_to_the_horizon() {
    use scorelife_engine::life::Digits;
    use scorelife_engine::system::System;
    use scorelife_engine::systems::acrobot::Acrobot;
    use scorelife_engine::systems::mountaincar::MountainCar;
    use scorelife_engine::systems::pendulum::Pendulum;

    /// S(l, x) without the stop: every step to the horizon or to absorption. Returns it
    /// and whether its total was final 10 steps or more before the horizon.
    fn to_horizon<S: System>(
        model: &ScoreLife<S>,
        life: &impl Digits,
        x: &S::State,
    ) -> (f64, bool) {
        let (mut x, mut total, mut discount, mut changed) = (*x, 0.0f64, 1.0, 0);
        for k in 0..model.horizon {
            if model.absorbed(&x) {
                return (total, false);
            }
            let (g, next) = model.step(&x, life.digit(k));
            let before = total;
            total += discount * g;
            if before.to_bits() != total.to_bits() {
                changed = k;
            }
            discount *= model.gamma;
            x = next;
        }
        (total, changed + 10 < model.horizon)
    }

    fn check<S: System>(system: S, costs: &[Cost], states: &[S::State]) -> usize {
        let mut early = 0;
        for &cost in costs {
            // 0.86 to 0.9: the last terms of 300 near the spacing of their totals, where
            // a loosened rule stops too early
            for gamma in [0.3, 0.8, 0.86, 0.87, 0.88, 0.89, 0.9, 0.95, 1.0] {
                let model = ScoreLife::of(system, cost, gamma, 300);
                let m = model.actions();
                let lives = Lives::random(m, model.horizon, 41, &mut numpy_pcg64(9, &[]));
                for state in states {
                    let what = format!("{}, {cost:?}, gamma {gamma}, {state:?}", system.spec().id);
                    let full: Vec<(f64, bool)> = lives
                        .iter()
                        .map(|l| to_horizon(&model, &l, state))
                        .collect();
                    early += full.iter().filter(|(_, e)| *e).count();
                    let full: Vec<f64> = full.iter().map(|(v, _)| *v).collect();
                    let alone: Vec<f64> = lives.iter().map(|l| model.score(&l, state)).collect();
                    assert_eq!(bits(&alone), bits(&full), "score, {what}");
                    let batch = model.batch(lives.len(), |i| (lives.get(i), *state));
                    assert_eq!(bits(&batch), bits(&full), "batch, {what}");
                    let order = if m == 2 { 5 } else { 3 };
                    let nodes: Vec<f64> = Life::nodes(m, order)
                        .iter()
                        .map(|l| to_horizon(&model, l, state).0)
                        .collect();
                    assert_eq!(
                        bits(&model.node_values(state, order)),
                        bits(&nodes),
                        "nodes, {what}"
                    );
                }
            }
        }
        early
    }

    // quadratic costs, the paper's weights and others (a zero, a large one, two only)
    let quadratic = |q: [f64; 4]| Cost::Quadratic { q: Coords::of(q) };
    let cartpole = CartPole::default();
    let pushes = CartPole::new(cartpole::forces(&[-30.0, 0.0, 5.0, 70.0]).unwrap());
    let cartpole_states = [
        [0.0, 0.0, 0.01, 0.0],
        [0.5, -0.3, -0.05, 0.4],
        [-3.0, 8.0, 2.0, -15.0],
    ];
    let early = check(
        cartpole,
        &[
            Cost::Alive,
            Cost::Reward,
            Cost::Quadratic { q: PAPER_Q },
            quadratic([0.0, 0.5, 100.0, 3.0]),
        ],
        &cartpole_states,
    ) + check(pushes, &[Cost::Quadratic { q: PAPER_Q }], &cartpole_states)
        + check(
            Pendulum::default(),
            &[Cost::Reward, Cost::Alive, quadratic([1.0, 0.1, 0.0, 0.0])],
            &[[0.0, 0.0], [3.0, -7.9], [50.0, 8.0]],
        )
        + check(
            MountainCar,
            &[Cost::Reward, Cost::Alive, quadratic([1.0, 100.0, 0.0, 0.0])],
            &[[-0.5, 0.0], [0.45, 0.05]],
        )
        + check(
            Acrobot,
            &[Cost::Reward, Cost::Alive, quadratic([1.0, 1.0, 0.1, 0.1])],
            &[[0.0; 4], [2.6, 0.4, 2.0, 3.0], [0.1, 0.0, 30.0, -50.0]],
        );
    assert!(
        early > 100,
        "only {early} totals were final before the horizon"
    );
}

/// [`System::step_bound`] bounds every step it claims to: states drawn in boxes of all
/// sizes (their corners too), carried 60 steps under random actions beside the boxes'
/// bounds, each coordinate at most its bound, on every continuous system.
#[test]
fn step_bounds_bound_the_steps() {
    use scorelife_engine::system::System;
    use scorelife_engine::systems::acrobot::{self, Acrobot};
    use scorelife_engine::systems::mountaincar::MountainCar;
    use scorelife_engine::systems::pendulum::Pendulum;

    fn check<S: System>(system: S, boxes: &[S::State], seed: u64)
    where
        S::State: AsMut<[f64]>,
    {
        let mut rng = numpy_pcg64(seed, &[]);
        let mut unit = || (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
        let mut carried = 0;
        for bounds in boxes {
            for draw in 0..200 {
                // a corner, or a point inside
                let mut x = *bounds;
                for c in x.as_mut() {
                    let r = unit();
                    *c *= if draw % 4 == 0 {
                        r.round() * 2.0 - 1.0
                    } else {
                        r * 2.0 - 1.0
                    };
                }
                let mut b = *bounds;
                for step in 0..60 {
                    let Some(next) = system.step_bound(&b) else {
                        break;
                    };
                    let action = (unit() * f64::from(system.actions())) as u8;
                    x = system.step(&x, action.min(system.actions() - 1));
                    b = next;
                    // an infinite bound claims nothing (a later term under it never settles)
                    for (v, m) in x.as_ref().iter().zip(b.as_ref()) {
                        assert!(
                            v.abs() <= *m || *m == f64::INFINITY,
                            "{}: step {step} from the box {bounds:?}: {x:?} beyond {b:?}",
                            system.spec().id
                        );
                    }
                    carried += 1;
                }
            }
        }
        assert!(
            carried > 1000,
            "{}: only {carried} steps bounded",
            system.spec().id
        );
    }

    let cartpole_boxes = [
        [0.0; 4],
        [0.05, 0.05, 0.05, 0.05],
        [2.4, 3.0, 0.21, 3.0],
        [50.0, 30.0, 10.0, 20.0],
        [1e3, 1e3, 1e3, 1e3],
        [1e-300, 1e-300, 1e-300, 1e-300],
    ];
    check(CartPole::default(), &cartpole_boxes, 1);
    let pushes = CartPole::new(cartpole::forces(&[-30.0, 0.0, 5.0, 70.0]).unwrap());
    check(pushes, &cartpole_boxes, 2);
    check(
        Pendulum::default(),
        &[[0.0, 0.0], [3.2, 8.0], [1e4, 100.0]],
        3,
    );
    check(MountainCar, &[[1.2, 0.07], [0.5, 0.0], [10.0, 1.0]], 4);
    let box_ = [
        std::f64::consts::PI,
        std::f64::consts::PI,
        acrobot::MAX_VEL_1,
        acrobot::MAX_VEL_2,
    ];
    check(Acrobot, &[box_, [0.1, 0.1, 0.1, 0.1]], 5);
    // outside its box the acrobot claims nothing
    assert_eq!(Acrobot.step_bound(&[0.0, 0.0, 1e300, 0.0]), None);
}

/// Lives from a few states with their first digits' steps shared (`batch_of_lives`, the
/// approximate controller's batch): each value is the lone rollout's, with blocks of lives
/// skipped, states that end within the shared prefix and ones that never end, on every
/// continuous system.
#[test]
fn lives_sharing_their_first_steps_are_lone_rollouts() {
    use scorelife_engine::system::System;
    use scorelife_engine::systems::acrobot::Acrobot;
    use scorelife_engine::systems::mountaincar::MountainCar;
    use scorelife_engine::systems::pendulum::Pendulum;

    fn check<S: System>(system: S, costs: &[Cost], states: [S::State; 2]) {
        for &cost in costs {
            for (per, horizon) in [(200, 200), (37, 60), (5, 3), (1, 10)] {
                let model = ScoreLife::of(system, cost, 0.8, horizon);
                let m = model.actions();
                let lives = Lives::random(m, horizon, 3 * per, &mut numpy_pcg64(21, &[]));
                let from = [(0, states[0]), (2, states[1])];
                let shared = model.batch_of_lives(&lives, per, &from);
                let alone: Vec<f64> = from
                    .iter()
                    .flat_map(|&(block, x)| {
                        let lives = &lives;
                        (0..per).map(move |j| model.score(&lives.get(block * per + j), &x))
                    })
                    .collect();
                let what = format!("{}, {cost:?}, {per} lives, H {horizon}", system.spec().id);
                assert_eq!(bits(&shared), bits(&alone), "{what}");
            }
        }
    }

    // a pole about to fall (ends within the first steps) and one upright
    check(
        CartPole::default(),
        &[Cost::Alive, Cost::Quadratic { q: PAPER_Q }],
        [[2.3, 1.5, 0.2, 1.0], [0.0, 0.0, 0.01, 0.0]],
    );
    check(
        Pendulum::default(),
        &[Cost::Reward],
        [[3.0, -7.9], [0.1, 0.0]],
    );
    check(MountainCar, &[Cost::Reward], [[0.49, 0.06], [-0.5, 0.0]]);
    check(Acrobot, &[Cost::Reward], [[0.0; 4], [2.6, 0.4, 2.0, 3.0]]);
}

/// The finite systems' node values step each state's tail once and add its stored terms:
/// the bits of one sequential `score` per node, from every kind of state (the start, one
/// next to the goal, the goal itself, a cliff cell), at orders below and at the horizon.
#[test]
fn finite_node_values_are_sequential_rollouts() {
    use scorelife_engine::systems::{cliffwalking, taxi};
    for (system, states) in [
        (cliffwalking::system(), vec![36, 35, 47, 40, 0]),
        (taxi::system(), vec![0, 16, 85, 328, 479]),
    ] {
        let m = system.table.actions;
        for cost in [Cost::Reward, Cost::Alive] {
            for (gamma, horizon) in [(0.8, 1), (0.9, 5), (0.95, 37), (0.99, 200)] {
                let model = ScoreLife::of(system, cost, gamma, horizon);
                for &s in &states {
                    let x = [s as f64];
                    for order in [0, 1, 3, 5] {
                        let fast = model.node_values(&x, order);
                        let plain: Vec<f64> = Life::nodes(m, order)
                            .iter()
                            .map(|l| model.score(l, &x))
                            .collect();
                        let bits = |v: &[f64]| v.iter().map(|y| y.to_bits()).collect::<Vec<_>>();
                        assert_eq!(
                            bits(&fast),
                            bits(&plain),
                            "{:?} H {horizon} s {s} order {order}",
                            cost
                        );
                    }
                }
            }
        }
    }
}

/// The approximate controller draws each decision's lives while the one before runs its
/// rollouts; they are the lives drawn at the decision itself: every decision, and the stream
/// left behind, is a fresh controller's on the same stream, also after the stream is set anew,
/// the samples change, or something else draws from the stream between decisions.
#[test]
fn lives_drawn_ahead_are_the_lives_drawn_at_each_decision() {
    use scorelife_engine::control::{Approx, Diagnostics};
    use scorelife_engine::system::System;

    let model = ScoreLife::new(Cost::Alive, 0.8, 200);
    let mut ahead = Approx::new(model, 2, 60, numpy_pcg64(4, &[]));
    let mut x = CartPole::reset(1);
    for step in 0..30u64 {
        match step {
            10 => ahead.rng = numpy_pcg64(9, &[]),
            20 => ahead.samples = 35,
            25 => {
                ahead.rng.next_u64();
            }
            _ => {}
        }
        let mut fresh = Approx::new(model, 2, ahead.samples, ahead.rng.clone());
        let decision = ahead.decide(&x).expect("fit");
        let expected = fresh.decide(&x).expect("fit");
        let q = |d: &Diagnostics| match d {
            Diagnostics::Approx { q } => bits(q),
            other => panic!("not an approximate decision: {other:?}"),
        };
        assert_eq!(
            q(&decision.diagnostics),
            q(&expected.diagnostics),
            "step {step}"
        );
        assert_eq!(ahead.rng, fresh.rng, "the stream after step {step}");
        x = model.system.step(&x, decision.action);
        if model.system.terminated(&x) {
            x = CartPole::reset(step);
        }
    }
}
