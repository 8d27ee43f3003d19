//! Dynamic programming on the finite systems against numpy's (tests/golden/dp.py,
//! dp_optimum.json), and the paper's claims where the optimum is known: S at l_pi*(x) is
//! V*(x) up to the discarded tail, the node minimum is never below V* and reaches it once
//! the order covers the optimal path, and the life values solve L = A L + C.

use proptest::prelude::*;
use scorelife_engine::coords::Coords;
use scorelife_engine::cost::Cost;
use scorelife_engine::dp::{self, Dp};
use scorelife_engine::model::Model;
use scorelife_engine::systems::SystemId;
use scorelife_engine::systems::finite::Table;
use serde_json::Value;
use std::sync::Arc;

const FINITE: [SystemId; 2] = [SystemId::CliffWalking, SystemId::Taxi];

fn golden() -> Value {
    let path = format!(
        "{}/../tests/golden/dp_optimum.json",
        env!("CARGO_MANIFEST_DIR")
    );
    serde_json::from_str(&std::fs::read_to_string(path).expect("golden file")).expect("golden json")
}

fn table(id: SystemId) -> &'static Table {
    id.table().expect("a finite system")
}

fn model(id: SystemId, gamma: f64, horizon: usize) -> Arc<dyn Model> {
    id.model(table(id).action_set(), Cost::Reward, gamma, horizon)
}

/// The largest |g| of any transition: the bound on what one step of a tail can add.
fn largest_cost(t: &Table) -> f64 {
    t.outcomes.iter().fold(0.0f64, |m, o| m.max(o.reward.abs()))
}

/// How far S over a horizon H can be from S over all time: gamma^H max|g| / (1 - gamma),
/// plus rounding (a few ulps of each of H terms).
fn tail_bound(t: &Table, gamma: f64, horizon: usize) -> f64 {
    let g = largest_cost(t);
    gamma.powi(horizon as i32) * g / (1.0 - gamma) + 1e-12 * g * horizon as f64
}

#[test]
fn value_iteration_policy_and_life_values_are_numpys() {
    let data = golden();
    let cases = data["cases"].as_array().expect("cases");
    assert_eq!(cases.len(), 10);
    for case in cases {
        let id = SystemId::parse(case["id"].as_str().expect("id")).expect("ours");
        let gamma = case["gamma"].as_f64().expect("gamma");
        let what = format!("{} gamma {gamma}", id.id());
        let got = Dp::solve(table(id), Cost::Reward, gamma);
        assert!(got.converged, "{what}");
        assert_eq!(
            got.sweeps as u64,
            case["sweeps"].as_u64().expect("sweeps"),
            "{what}"
        );
        let values: Vec<u64> = case["value"]
            .as_array()
            .expect("value")
            .iter()
            .map(|v| v.as_f64().expect("f64").to_bits())
            .collect();
        let ours: Vec<u64> = got.value.iter().map(|v| v.to_bits()).collect();
        assert_eq!(ours, values, "{what}: V* bit for bit");
        let policy: Vec<u8> = case["policy"]
            .as_array()
            .expect("policy")
            .iter()
            .map(|a| a.as_u64().expect("action") as u8)
            .collect();
        assert_eq!(got.policy, policy, "{what}: pi*");
        // two LU solves (LAPACK's and nalgebra's) agree to rounding, not to the bit
        let life = got
            .life
            .as_ref()
            .expect("life values on a deterministic table");
        for (s, l) in case["life"].as_array().expect("life").iter().enumerate() {
            let l = l.as_f64().expect("f64");
            assert!(
                (life[s] - l).abs() <= 1e-14,
                "{what}: l_pi*({s}) {} vs {l}",
                life[s]
            );
        }
    }
}

#[test]
fn score_at_the_optimal_life_value_is_the_optimal_cost_to_go() {
    for id in FINITE {
        let t = table(id);
        for (gamma, horizon) in [(0.8, 200), (0.95, 30), (0.99, 60)] {
            let dp = Dp::solve(t, Cost::Reward, gamma);
            let m = model(id, gamma, horizon);
            let bound = tail_bound(t, gamma, horizon);
            for s in 0..t.states() {
                let here = dp.here(t, m.as_ref(), s);
                let (Some(score), Some(life)) = (here.score, here.life) else {
                    panic!("{}: a deterministic table has life values", id.id());
                };
                assert!(
                    (score - dp.value[s]).abs() <= bound,
                    "{} gamma {gamma} H {horizon} s {s}: S(l_pi*) {} vs V* {} (bound {bound})",
                    id.id(),
                    score,
                    dp.value[s]
                );
                // the f64 life value is the policy's digits, to rounding (which can move
                // its digits: 0.0030 in base 6 may come out as 0.00255...)
                let digits = crate::common::exact_value(t.actions, &dp.path(t, s, 40), 0);
                assert!((life - digits).abs() <= 1e-15, "{} s {s}", id.id());
            }
        }
    }
}

/// pi*'s steps from `s` until a terminal state (None if it never gets there in `limit`).
fn path_length(dp: &Dp, t: &Table, s: usize, limit: usize) -> Option<usize> {
    let mut x = s;
    for k in 0..=limit {
        if t.terminal[x] {
            return Some(k);
        }
        x = t.outcome(x, dp.policy[x]).next as usize;
    }
    None
}

#[test]
fn the_node_minimum_is_never_below_v_star_and_reaches_it_with_the_optimal_path() {
    for (id, order) in [(SystemId::CliffWalking, 6), (SystemId::Taxi, 4)] {
        let t = table(id);
        let (gamma, horizon) = (0.9, 60);
        let dp = Dp::solve(t, Cost::Reward, gamma);
        let m = model(id, gamma, horizon);
        let bound = tail_bound(t, gamma, horizon);
        let mut reached = 0;
        for s in (0..t.states()).filter(|&s| !t.terminal[s]) {
            let nodes = m.node_values(&Coords::of([s as f64]), order);
            let min = nodes.iter().copied().fold(f64::INFINITY, f64::min);
            assert!(
                min >= dp.value[s] - bound,
                "{} s {s}: node minimum {min} below V* {}",
                id.id(),
                dp.value[s]
            );
            if path_length(&dp, t, s, order as usize).is_some() {
                reached += 1;
                assert!(
                    (min - dp.value[s]).abs() <= bound,
                    "{} s {s}: order {order} covers pi*'s path, node minimum {min} vs V* {}",
                    id.id(),
                    dp.value[s]
                );
            }
        }
        // the second claim was checked somewhere
        assert!(reached >= 5, "{}: {reached} states", id.id());
    }
}

#[test]
fn cliffwalking_v_star_is_the_shortest_safe_walk() {
    // from the start (36) the optimal walk is up, 11 steps right, down: 13 steps of cost 1
    let t = table(SystemId::CliffWalking);
    let gamma: f64 = 0.9;
    let dp = Dp::solve(t, Cost::Reward, gamma);
    let expected = (1.0 - gamma.powi(13)) / (1.0 - gamma);
    assert!((dp.value[36] - expected).abs() < 1e-12, "{}", dp.value[36]);
    assert_eq!(
        dp.path(t, 36, 14),
        [0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 2, 0]
    );
    // the goal is the one terminal state and its policy is 0
    assert_eq!(t.terminal.iter().filter(|&&x| x).count(), 1);
    assert!(t.terminal[47]);
    assert_eq!(dp.policy[47], 0);
}

fn residual(t: &Table, policy: &[u8], life: &[f64]) -> f64 {
    let (a, c) = dp::life_system(t, policy);
    let l = nalgebra::DVector::from_column_slice(life);
    (&a * &l + &c - &l).amax()
}

#[test]
fn life_values_of_pi_star_solve_l_equals_a_l_plus_c() {
    for id in FINITE {
        let t = table(id);
        let dp = Dp::solve(t, Cost::Reward, 0.95);
        let life = dp
            .life
            .as_ref()
            .expect("life values on a deterministic table");
        let r = residual(t, &dp.policy, life);
        assert!(r <= 1e-15, "{}: residual {r}", id.id());
        assert!(life.iter().all(|l| (0.0..=1.0).contains(l)));
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    /// Any deterministic policy's life values solve the §3.2 system, and each one's first
    /// digit is the policy's action there.
    #[test]
    fn any_policys_life_values_solve_the_system(seed in any::<u64>(), taxi in any::<bool>()) {
        let t = table(if taxi { SystemId::Taxi } else { SystemId::CliffWalking });
        let mut x = seed;
        let policy: Vec<u8> = (0..t.states())
            .map(|s| {
                x = x.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
                if t.terminal[s] { 0 } else { ((x >> 33) % u64::from(t.actions)) as u8 }
            })
            .collect();
        let life = dp::policy_life(t, &policy).expect("I - A is never singular");
        prop_assert!(residual(t, &policy, &life) <= 1e-15);
        for s in 0..t.states() {
            let first = scorelife_engine::life::Life::from_f64(t.actions, life[s], 1).prefix(1)[0];
            // a value just below a digit boundary can round up onto it
            let near = (life[s] * f64::from(t.actions)).fract();
            prop_assert!(first == policy[s] || !(1e-9..=1.0 - 1e-9).contains(&near));
        }
    }
}

#[test]
fn pi_star_reaches_the_goal_from_every_start_state() {
    for id in FINITE {
        let t = table(id);
        let dp = Dp::solve(t, Cost::Reward, 0.95);
        for s in (0..t.states()).filter(|&s| t.initial[s] > 0.0) {
            let steps = path_length(&dp, t, s, 200).expect("pi* reaches the goal");
            assert!(steps <= 20, "{} s {s}: {steps} steps", id.id());
        }
    }
}
