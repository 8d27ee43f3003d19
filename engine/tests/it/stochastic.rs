//! The stochastic finite systems (FrozenLake-v1, FrozenLake8x8-v1, CliffWalkingSlippery-v1)
//! against the tables, reset states and episodes gymnasium itself wrote
//! (tests/golden/generate.py, stochastic_tables.json), and S on distributions against the
//! deterministic code and an explicit enumeration of outcome paths.

use scorelife_engine::bound::Search;
use scorelife_engine::control::{Controller, Decision, Diagnostics};
use scorelife_engine::coords::Coords;
use scorelife_engine::cost::Cost;
use scorelife_engine::dp::{self, Dp};
use scorelife_engine::episode::Episode;
use scorelife_engine::life::Life;
use scorelife_engine::model::Model;
use scorelife_engine::params::{ControllerKind, ParamError, Params};
use scorelife_engine::poly::FitError;
use scorelife_engine::score::ScoreLife;
use scorelife_engine::system::System;
use scorelife_engine::systems::SystemId;
use scorelife_engine::systems::finite::{Table, Tabular};
use scorelife_engine::systems::stochastic::{Dist, Spread, Stochastic};
use serde_json::Value;
use std::sync::Arc;

const STOCHASTIC: [SystemId; 3] = [
    SystemId::FrozenLake,
    SystemId::FrozenLake8x8,
    SystemId::CliffWalkingSlippery,
];

fn golden() -> Value {
    let path = format!(
        "{}/../tests/golden/stochastic_tables.json",
        env!("CARGO_MANIFEST_DIR")
    );
    serde_json::from_str(&std::fs::read_to_string(path).expect("golden file")).expect("golden json")
}

fn systems() -> Vec<(SystemId, Value)> {
    let data = golden();
    let systems = data["systems"].as_array().expect("systems").clone();
    systems
        .into_iter()
        .map(|s| {
            let id = s["id"].as_str().expect("id");
            (SystemId::parse(id).expect("a system of ours"), s)
        })
        .collect()
}

fn table(id: SystemId) -> &'static Table {
    id.table().expect("a finite system")
}

#[test]
fn the_golden_data_is_of_the_slippery_defaults() {
    let ids: Vec<SystemId> = systems().into_iter().map(|(id, _)| id).collect();
    assert_eq!(ids, STOCHASTIC);
    for (id, data) in systems() {
        assert_eq!(data["options"]["is_slippery"], Value::Bool(true), "{id:?}");
        let cap = data["cap"].as_u64().expect("cap") as usize;
        assert_eq!(table(id).max_episode_steps, cap, "{id:?}");
        assert!(!table(id).deterministic, "{id:?}");
    }
}

#[test]
fn every_list_matches_gymnasium_bit_for_bit_in_its_order() {
    for (id, data) in systems() {
        let t = table(id);
        let n = data["states"].as_u64().expect("states") as usize;
        let m = data["actions"].as_u64().expect("actions") as u8;
        assert_eq!((t.states(), t.actions), (n, m), "{id:?}");
        for (s, row) in data["transitions"]
            .as_array()
            .expect("rows")
            .iter()
            .enumerate()
        {
            for (a, list) in row.as_array().expect("row").iter().enumerate() {
                let ours = t.entries(s, a as u8);
                let theirs = list.as_array().expect("list");
                assert_eq!(ours.len(), theirs.len(), "{id:?} P[{s}][{a}]");
                for (o, e) in ours.iter().zip(theirs) {
                    let p = e[0].as_f64().expect("p");
                    assert_eq!(o.p.to_bits(), p.to_bits(), "{id:?} P[{s}][{a}] p");
                    assert_eq!(o.next as u64, e[1].as_u64().expect("next"), "{id:?}");
                    let r = e[2].as_f64().expect("reward");
                    assert_eq!(o.reward.to_bits(), r.to_bits(), "{id:?} P[{s}][{a}] r");
                    assert_eq!(o.terminated, e[3].as_bool().expect("terminated"));
                }
            }
        }
    }
}

#[test]
fn reset_states_match_gymnasium_for_seeds_0_to_99() {
    for (id, data) in systems() {
        let model = id.model(id.default_actions(), Cost::Reward, 0.8, 10);
        for (seed, s) in data["reset_states"]
            .as_array()
            .expect("resets")
            .iter()
            .enumerate()
        {
            let want = s.as_u64().expect("index") as f64;
            assert_eq!(
                model.reset(seed as u64),
                Coords::of([want]),
                "{id:?} {seed}"
            );
        }
    }
}

/// Plays the recorded actions in order.
struct Replay {
    actions: Vec<u8>,
    next: usize,
}

impl Controller for Replay {
    fn decide(&mut self, _: &Coords) -> Result<Decision, FitError> {
        let action = self.actions[self.next];
        self.next += 1;
        Ok(Decision {
            action,
            diagnostics: Diagnostics::Approx { q: vec![] },
            elapsed: Default::default(),
        })
    }
}

#[test]
fn episodes_take_gymnasiums_own_draws_for_seeds_0_to_99() {
    for (id, data) in systems() {
        let model = id.model(id.default_actions(), Cost::Reward, 0.8, 10);
        for e in data["episodes"].as_array().expect("episodes") {
            let seed = e["seed"].as_u64().expect("seed");
            let ints = |key: &str| -> Vec<u64> {
                e[key]
                    .as_array()
                    .expect("list")
                    .iter()
                    .map(|v| v.as_u64().expect("int"))
                    .collect()
            };
            let bools = |key: &str| -> Vec<bool> {
                e[key]
                    .as_array()
                    .expect("list")
                    .iter()
                    .map(|v| v.as_bool().expect("bool"))
                    .collect()
            };
            let actions: Vec<u8> = ints("actions").iter().map(|&a| a as u8).collect();
            let mut episode = Episode::seeded(Arc::clone(&model), model.reset(seed), seed);
            let mut replay = Replay {
                actions: actions.clone(),
                next: 0,
            };
            episode
                .run(&mut replay, actions.len() + 5)
                .expect("an episode");
            assert_eq!(episode.steps(), actions.len(), "{id:?} seed {seed}");
            let states: Vec<u64> = episode.states().skip(1).map(|s| s[0] as u64).collect();
            assert_eq!(states, ints("states"), "{id:?} seed {seed}");
            let rewards: Vec<f64> = episode.trajectory.iter().map(|t| t.reward).collect();
            let want: Vec<f64> = e["rewards"]
                .as_array()
                .expect("rewards")
                .iter()
                .map(|r| r.as_f64().expect("reward"))
                .collect();
            assert_eq!(rewards, want, "{id:?} seed {seed}");
            let terminated: Vec<bool> = episode.trajectory.iter().map(|t| t.terminated).collect();
            let truncated: Vec<bool> = episode.trajectory.iter().map(|t| t.truncated).collect();
            assert_eq!(terminated, bools("terminated"), "{id:?} seed {seed}");
            assert_eq!(truncated, bools("truncated"), "{id:?} seed {seed}");
            // the success rule: FrozenLake's ends with reward 1, the cliff's terminates
            let success = match id {
                SystemId::CliffWalkingSlippery => *terminated.last().expect("a step"),
                _ => want.last() == Some(&1.0),
            };
            assert_eq!(episode.succeeded(), success, "{id:?} seed {seed}");
        }
    }
}

/// Random life values of `m` digits and `horizon` length from one seed.
fn lives(m: u8, horizon: usize, count: usize, seed: u64) -> Vec<Life> {
    let mut rng = scorelife_engine::rng::numpy_pcg64(seed, &[7]);
    (0..count)
        .map(|_| Life::random(m, horizon, &mut rng))
        .collect()
}

#[test]
fn a_one_entry_table_gives_the_deterministic_codes_bits() {
    // CliffWalking's 48 states fit a distribution (Taxi's 500 do not)
    for id in [SystemId::CliffWalking] {
        let t = table(id);
        for cost in [Cost::Reward, Cost::Alive] {
            let plain = ScoreLife::of(Tabular { table: t }, cost, 0.9, 60);
            let spread = Stochastic::new(t, cost, 0.9, 60);
            for s in (0..t.states()).step_by(7) {
                let x = Coords::of([s as f64]);
                let ls = lives(t.actions, 60, 20, s as u64);
                let a = plain.scores(&ls, &[s as f64]);
                let b = Model::scores(&spread, &ls, &x);
                let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                assert_eq!(bits(&a), bits(&b), "{id:?} {cost:?} s {s}");
                let a = plain.node_values(&[s as f64], 4);
                let b = Model::node_values(&spread, &x, 4);
                assert_eq!(bits(&a), bits(&b), "{id:?} {cost:?} s {s} nodes");
            }
        }
        // value iteration through the lists: today's V* to the bit
        let dp = Dp::solve(t, Cost::Reward, 0.9);
        assert!(dp.life.is_some());
    }
}

/// S by enumerating every outcome path of the first `horizon` digits, in exact rational
/// arithmetic's stand-in: f64 products along each path, summed path by path (a different
/// order than the distribution's, so the two agree to rounding only).
fn enumerate(t: &Table, s: usize, digits: &[u8], gamma: f64) -> f64 {
    fn walk(
        t: &Table,
        s: usize,
        digits: &[u8],
        k: usize,
        weight: f64,
        discount: f64,
        gamma: f64,
    ) -> f64 {
        if k == digits.len() || t.terminal[s] {
            return 0.0;
        }
        t.entries(s, digits[k])
            .iter()
            .map(|o| {
                let w = weight * o.p;
                let here = w * discount * -o.reward;
                let later = if o.terminated || t.terminal[o.next as usize] {
                    0.0
                } else {
                    walk(
                        t,
                        o.next as usize,
                        digits,
                        k + 1,
                        w,
                        discount * gamma,
                        gamma,
                    )
                };
                here + later
            })
            .sum()
    }
    walk(t, s, digits, 0, 1.0, 1.0, gamma)
}

#[test]
fn mass_never_grows_beyond_rounding_and_costs_match_an_enumeration_of_paths() {
    for id in STOCHASTIC {
        let t = table(id);
        let spread = Spread {
            table: t,
            alive: false,
        };
        for s in 0..t.states() {
            if t.terminal[s] {
                continue;
            }
            for (i, life) in lives(t.actions, 8, 4, s as u64).iter().enumerate() {
                // the mass of each step's distribution: at most the last one's, up to a few ulps
                let mut d = Dist::point(t, s);
                let mut mass = d.mass();
                for k in 0..8 {
                    d = spread.step(&d, life.digit(k));
                    let now = d.mass();
                    assert!(
                        now <= mass * (1.0 + 4.0 * f64::EPSILON),
                        "{id:?} s {s} step {k}"
                    );
                    mass = now;
                }
                let digits: Vec<u8> = (0..8).map(|k| life.digit(k)).collect();
                let model = Stochastic::new(t, Cost::Reward, 0.9, 8);
                let ours =
                    Model::scores(&model, std::slice::from_ref(life), &Coords::of([s as f64]))[0];
                let theirs = enumerate(t, s, &digits, 0.9);
                let scale = theirs.abs().max(1.0);
                assert!(
                    (ours - theirs).abs() <= 1e-12 * scale,
                    "{id:?} s {s} life {i}: {ours} against {theirs}"
                );
            }
        }
    }
}

#[test]
fn the_certified_lower_bound_is_at_least_the_horizons_closed_loop_optimum() {
    for id in [SystemId::FrozenLake, SystemId::CliffWalkingSlippery] {
        let t = table(id);
        let horizon = 12;
        let model = Stochastic::new(t, Cost::Reward, 0.8, horizon);
        let v = dp::sweeps(t, Cost::Reward, 0.8, horizon);
        let largest = dp::largest_cost(t, Cost::Reward);
        let margin = 1e-12 * largest * 5.0;
        for (s, &v_h) in v[horizon].iter().enumerate() {
            let x = Coords::of([s as f64]);
            let min = model.min_score(&x, Search::new(1e-9, 4096));
            assert!(min.lower <= min.upper, "{id:?} s {s}");
            if t.terminal[s] {
                assert_eq!((min.lower, min.upper), (0.0, 0.0));
                continue;
            }
            assert!(
                min.lower >= v_h - margin,
                "{id:?} s {s}: lower {} below V_H {v_h}",
                min.lower
            );
            // the best found is one rollout's value: S at its digits
            let digits = Life::new(t.actions, &min.digits, 0);
            let at = Model::scores_with(&model, 1, &x, &|_| digits.clone())[0];
            assert_eq!(at.to_bits(), min.upper.to_bits(), "{id:?} s {s}");
        }
    }
}

#[test]
fn value_iteration_reaches_its_fixed_point_and_vstar_is_below_min_s() {
    for id in STOCHASTIC {
        let t = table(id);
        let dp = Dp::solve(t, Cost::Reward, 0.8);
        assert!(dp.converged, "{id:?}");
        assert!(
            dp.life.is_none(),
            "{id:?}: no life values on a stochastic table"
        );
        assert!(Dp::no_life_reason(t).is_some());
        let model = Stochastic::new(t, Cost::Reward, 0.8, 60);
        let s = t.reset(0);
        let min = model.min_score(&Coords::of([s as f64]), Search::default());
        // |V_60 - V*| <= 0.8^60 max |V*|: open loop never beats feedback by more
        let slack = 0.8f64.powi(60) * dp.value.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        assert!(min.lower >= dp.value[s] - slack - 1e-9, "{id:?}");
    }
}

#[test]
fn one_two_and_seven_threads_give_the_same_numbers() {
    let run = |n: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .expect("a pool");
        pool.install(|| {
            let params = Params {
                system: SystemId::FrozenLake8x8,
                ..Params::default().on(SystemId::FrozenLake8x8)
            };
            let x = params.initial_state();
            let model = params.model();
            let nodes = model.node_values(&x, 6);
            let min = model.min_score(&x, Search::new(1e-9, 2000));
            let episode = Params {
                controller: ControllerKind::Approx,
                ..params.clone()
            }
            .run_episode(20)
            .expect("an episode");
            let states: Vec<Coords> = episode.states().copied().collect();
            (nodes, min, states)
        })
    };
    let one = run(1);
    assert_eq!(one, run(2));
    assert_eq!(one, run(7));
}

#[test]
fn a_hole_or_the_goal_is_refused_as_a_state() {
    for (id, bad) in [
        (SystemId::FrozenLake, 5.0),
        (SystemId::FrozenLake, 15.0),
        (SystemId::FrozenLake8x8, 63.0),
        (SystemId::CliffWalkingSlippery, 47.0),
    ] {
        let params = Params {
            state: Some(Coords::of([bad])),
            ..Params::default().on(id)
        };
        assert!(
            matches!(params.validate(), Err(ParamError::Terminal(..))),
            "{id:?} {bad}"
        );
    }
    let params = Params {
        state: Some(Coords::of([16.0])),
        ..Params::default().on(SystemId::FrozenLake)
    };
    assert!(params.validate().is_err());
    let params = Params {
        controller: ControllerKind::Dp,
        ..Params::default().on(SystemId::FrozenLake)
    };
    assert_eq!(params.validate(), Ok(()));
}

#[test]
fn nodes_whose_tails_drop_unrewarded_mass_keep_every_bit() {
    // the node path carries a tail of zeros on the states still rewarded under action 0
    // only: each node still equals S of its life value alone and the generic tree's value
    for id in STOCHASTIC {
        let t = table(id);
        for (gamma, horizon) in [(0.8, 200), (0.99, 40), (1.0, 9)] {
            let model = Stochastic::new(t, Cost::Reward, gamma, horizon);
            for s in (0..t.states()).step_by(5) {
                let x = Coords::of([s as f64]);
                let order = 4;
                let nodes = Model::node_values(&model, &x, order);
                let d = Dist::point(t, s);
                let tree = model.score.tree_node_values(&d, order);
                let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                assert_eq!(bits(&nodes), bits(&tree), "{id:?} gamma {gamma} s {s}");
                for (k, value) in nodes.iter().enumerate() {
                    let alone = model
                        .score
                        .score(&Life::node(t.actions, k as u64, order), &d);
                    assert_eq!(value.to_bits(), alone.to_bits(), "{id:?} s {s} node {k}");
                }
            }
        }
    }
}
