//! The cart-pole and its seeding against data written by gymnasium and numpy themselves
//! (tests/golden/generate.py).

use rand_core::Rng;
use scorelife_engine::rng::SeedSequence;
use scorelife_engine::system::System;
use scorelife_engine::systems::cartpole;
use scorelife_engine::systems::cartpole::{CartPole, State};
use serde_json::Value;

fn golden(name: &str) -> Value {
    let path = format!("{}/../tests/golden/{name}", env!("CARGO_MANIFEST_DIR"));
    serde_json::from_str(&std::fs::read_to_string(path).expect("golden file")).expect("golden json")
}

fn state(value: &Value) -> State {
    let v: Vec<f64> = serde_json::from_value(value.clone()).expect("4 numbers");
    [v[0], v[1], v[2], v[3]]
}

#[test]
fn reset_states_match_gymnasium_exactly_for_seeds_0_to_99() {
    let data = golden("reset_states.json");
    let states = data["states"].as_array().expect("states");
    assert_eq!(states.len(), 100);
    for (seed, expected) in states.iter().enumerate() {
        let expected = state(expected);
        let got = CartPole::reset(seed as u64);
        assert_eq!(
            got.map(f64::to_bits),
            expected.map(f64::to_bits),
            "seed {seed}: {got:?} != {expected:?}"
        );
    }
}

#[test]
fn trajectories_match_gymnasium_for_500_steps() {
    let data = golden("trajectories.json");
    let cases = data["trajectories"].as_array().expect("trajectories");
    assert!(cases.len() >= 6);
    for case in cases {
        let name = case["name"].as_str().unwrap_or("?");
        let mut x = state(&case["initial"]);
        let actions = case["actions"].as_array().expect("actions");
        let states = case["states"].as_array().expect("states");
        let terminated = case["terminated"].as_array().expect("terminated");
        assert_eq!(actions.len(), 500, "{name}");
        for (k, ((a, want), term)) in actions.iter().zip(states).zip(terminated).enumerate() {
            let action = a.as_u64().expect("action") as u8;
            x = CartPole::default().step(&x, action);
            let want = state(want);
            for (got, want) in x.iter().zip(&want) {
                let tolerance = 1e-12 * want.abs().max(1.0);
                assert!(
                    (got - want).abs() <= tolerance,
                    "{name} step {k}: {x:?} != {want:?}"
                );
            }
            assert_eq!(
                CartPole::default().terminated(&x),
                term.as_bool().expect("bool"),
                "{name} step {k}"
            );
        }
    }
}

#[test]
fn physics_is_bit_exact_not_just_close() {
    let data = golden("trajectories.json");
    for case in data["trajectories"].as_array().expect("trajectories") {
        let mut x = state(&case["initial"]);
        for (a, want) in case["actions"]
            .as_array()
            .unwrap()
            .iter()
            .zip(case["states"].as_array().unwrap())
        {
            x = CartPole::default().step(&x, a.as_u64().unwrap() as u8);
            assert_eq!(x.map(f64::to_bits), state(want).map(f64::to_bits));
        }
    }
}

/// Any force set, against gymnasium's own CartPole-v1 pushing with force_mag = |u| and
/// action u > 0: every state of 500 steps equal to the bit, termination included.
#[test]
fn mary_force_sets_match_gymnasium_bit_for_bit() {
    let data = golden("mary_trajectories.json");
    let cases = data["trajectories"].as_array().expect("trajectories");
    let mut sets = Vec::new();
    for case in cases {
        let name = case["name"].as_str().unwrap_or("?");
        let forces: Vec<f64> = serde_json::from_value(case["forces"].clone()).expect("forces");
        let system = CartPole::new(cartpole::forces(&forces).expect("a valid force set"));
        assert_eq!(usize::from(system.actions()), forces.len());
        if !sets.contains(&forces) {
            sets.push(forces.clone());
        }
        let mut x = state(&case["initial"]);
        let actions = case["actions"].as_array().expect("actions");
        assert_eq!(actions.len(), 500, "{name}");
        let mut used = vec![false; forces.len()];
        for (k, ((a, want), term)) in actions
            .iter()
            .zip(case["states"].as_array().expect("states"))
            .zip(case["terminated"].as_array().expect("terminated"))
            .enumerate()
        {
            let digit = a.as_u64().expect("digit") as u8;
            used[usize::from(digit)] = true;
            x = system.step(&x, digit);
            assert_eq!(
                x.map(f64::to_bits),
                state(want).map(f64::to_bits),
                "{name} step {k}: {x:?} != {want:?}"
            );
            assert_eq!(
                system.terminated(&x),
                term.as_bool().expect("bool"),
                "{name} step {k}"
            );
        }
        assert!(
            used.iter().filter(|&&u| u).count() >= 2,
            "{name} uses one force"
        );
    }
    assert_eq!(
        sets,
        [vec![-10.0, -5.0, 5.0, 10.0], vec![-10.0, 0.0, 10.0]],
        "the paper's four forces and three with a zero push"
    );
}

#[test]
fn gymnasium_truncates_cartpole_v1_at_500_steps() {
    let data = golden("trajectories.json");
    assert_eq!(
        data["truncation_step"].as_u64(),
        Some(scorelife_engine::systems::cartpole::MAX_EPISODE_STEPS as u64)
    );
}

#[test]
fn seed_sequence_and_pcg64_match_numpy() {
    let data = golden("pcg64_streams.json");
    let streams = data["streams"].as_array().expect("streams");
    assert!(streams.len() >= 24);
    for entry in streams {
        let seed: u64 = entry["seed"].as_str().unwrap().parse().unwrap();
        let key: Vec<u32> = serde_json::from_value(entry["spawn_key"].clone()).unwrap();
        let seq = SeedSequence::new(seed, &key);
        let u32s: Vec<u32> = serde_json::from_value(entry["state_u32"].clone()).unwrap();
        assert_eq!(seq.generate_u32(4), u32s, "seed {seed} key {key:?}");
        let u64s: Vec<u64> = entry["state_u64"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_str().unwrap().parse().unwrap())
            .collect();
        assert_eq!(seq.generate_u64(4), u64s, "seed {seed} key {key:?}");
        let raw: Vec<u64> = entry["raw"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_str().unwrap().parse().unwrap())
            .collect();
        let mut rng = seq.pcg64();
        let got: Vec<u64> = (0..raw.len()).map(|_| rng.next_u64()).collect();
        assert_eq!(got, raw, "seed {seed} key {key:?}");
    }
}
