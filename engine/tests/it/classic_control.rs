//! Pendulum-v1, MountainCar-v0 and Acrobot-v1 against data written by gymnasium itself
//! (tests/golden/classic_control.py): reset states, trajectories, rewards, termination and
//! the time limit, every f64 to the bit.

use scorelife_engine::control::{Decision, Diagnostics};
use scorelife_engine::coords::Coords;
use scorelife_engine::cost::Cost;
use scorelife_engine::episode::Episode;
use scorelife_engine::system::System;
use scorelife_engine::systems::SystemId;
use scorelife_engine::systems::acrobot::Acrobot;
use scorelife_engine::systems::mountaincar::MountainCar;
use scorelife_engine::systems::pendulum::{self, Pendulum};
use serde_json::Value;
use std::sync::OnceLock;

fn golden() -> &'static Value {
    static DATA: OnceLock<Value> = OnceLock::new();
    DATA.get_or_init(|| {
        let path = format!(
            "{}/../tests/golden/classic_control.json",
            env!("CARGO_MANIFEST_DIR")
        );
        serde_json::from_str(&std::fs::read_to_string(path).expect("golden file"))
            .expect("golden json")
    })
}

fn system(id: &str) -> &'static Value {
    &golden()["systems"][id]
}

fn numbers(value: &Value) -> Vec<f64> {
    serde_json::from_value(value.clone()).expect("numbers")
}

fn bits(values: &[f64]) -> Vec<u64> {
    values.iter().map(|v| v.to_bits()).collect()
}

fn array<const N: usize>(value: &Value) -> [f64; N] {
    let v = numbers(value);
    assert_eq!(v.len(), N, "{value}");
    std::array::from_fn(|i| v[i])
}

/// Every reset state of seeds 0..99, to the bit.
fn check_resets<const N: usize>(id: &str, reset: impl Fn(u64) -> [f64; N]) {
    let states = system(id)["reset"].as_array().expect("reset");
    assert_eq!(states.len(), 100, "{id}");
    for (seed, want) in states.iter().enumerate() {
        let want: [f64; N] = array(want);
        let got = reset(seed as u64);
        assert_eq!(
            bits(&got),
            bits(&want),
            "{id} seed {seed}: {got:?} != {want:?}"
        );
    }
}

/// Every trajectory: each state after each step, its reward and its termination, to the
/// bit; returns how many steps were checked.
fn check_trajectories<S, const N: usize>(id: &str, make: impl Fn(&Value) -> S) -> usize
where
    S: System<State = [f64; N]>,
{
    let cases = system(id)["trajectories"].as_array().expect("trajectories");
    assert!(cases.len() >= 7, "{id}");
    let mut checked = 0;
    for case in cases {
        let name = case["name"].as_str().unwrap_or("?");
        let s = make(case);
        let mut x: [f64; N] = array(&case["initial"]);
        let actions = case["actions"].as_array().expect("actions");
        let states = case["states"].as_array().expect("states");
        let rewards = numbers(&case["rewards"]);
        let terminated = case["terminated"].as_array().expect("terminated");
        assert!(actions.len() >= 300, "{id} {name}");
        for (k, action) in actions.iter().enumerate() {
            let action = action.as_u64().expect("digit") as u8;
            let next = s.step(&x, action);
            let want: [f64; N] = array(&states[k]);
            assert_eq!(
                bits(&next),
                bits(&want),
                "{id} {name} step {k}: {next:?} != {want:?}"
            );
            let reward = s.reward(&x, action, &next);
            assert_eq!(
                reward.to_bits(),
                rewards[k].to_bits(),
                "{id} {name} step {k}: reward {reward} != {}",
                rewards[k]
            );
            assert_eq!(
                s.terminated(&next),
                terminated[k].as_bool().expect("bool"),
                "{id} {name} step {k}"
            );
            x = next;
            checked += 1;
        }
    }
    checked
}

/// gymnasium's TimeLimit: an episode that never terminates stops after the system's cap.
fn check_time_limit(id: &str, action: u8) {
    let limit = &system(id)["time_limit"];
    let system = SystemId::parse(id).expect("an id");
    let model = system.model(system.default_actions(), Cost::Reward, 0.9, 10);
    let mut episode = Episode::new(model.clone(), model.reset(0));
    while !episode.done() {
        episode.apply(Decision {
            action,
            diagnostics: Diagnostics::Approx { q: vec![] },
            elapsed: Default::default(),
        });
    }
    assert_eq!(
        episode.steps() as u64,
        limit["steps"].as_u64().unwrap(),
        "{id}"
    );
    assert_eq!(episode.truncated(), limit["truncated"].as_bool().unwrap());
    assert_eq!(episode.terminated, limit["terminated"].as_bool().unwrap());
}

#[test]
fn the_generator_ran_where_numpy_computes_as_libm() {
    let data = golden();
    assert_eq!(data["gymnasium"], "1.4.0");
    assert_eq!(data["numpy"], "2.4.6");
    for check in ["sin", "cos", "pow2"] {
        assert_eq!(data["libm_check"][check], true, "{check}");
    }
    assert!(data["numpy_simd"]["baseline"].as_array().is_some());
}

#[test]
fn pendulum_resets_match_gymnasium_for_seeds_0_to_99() {
    check_resets("Pendulum-v1", Pendulum::reset);
}

#[test]
fn mountaincar_resets_match_gymnasium_for_seeds_0_to_99() {
    check_resets("MountainCar-v0", MountainCar::reset);
}

#[test]
fn acrobot_resets_match_gymnasium_as_float32_for_seeds_0_to_99() {
    check_resets("Acrobot-v1", Acrobot::reset);
    // the reset is float32's: every coordinate survives the round trip
    for seed in 0..100 {
        for v in Acrobot::reset(seed) {
            assert_eq!(f64::from(v as f32), v);
        }
    }
}

#[test]
fn pendulum_trajectories_match_gymnasium_to_the_bit() {
    let checked = check_trajectories("Pendulum-v1", |case| {
        let torques = numbers(&case["torques"]);
        Pendulum::new(pendulum::torques(&torques).expect("torques"))
    });
    assert!(checked >= 3000);
}

#[test]
fn mountaincar_trajectories_match_gymnasium_to_the_bit() {
    let checked = check_trajectories("MountainCar-v0", |_| MountainCar);
    assert!(checked >= 2000);
}

#[test]
fn acrobot_trajectories_match_gymnasium_to_the_bit() {
    let checked = check_trajectories("Acrobot-v1", |_| Acrobot);
    assert!(checked >= 3000);
}

#[test]
fn the_golden_cases_reach_the_clip_the_wall_the_wrap_and_the_goal() {
    let cases = |id: &str| system(id)["trajectories"].as_array().unwrap().clone();
    let states = |case: &Value| -> Vec<Vec<f64>> {
        case["states"]
            .as_array()
            .unwrap()
            .iter()
            .map(numbers)
            .collect()
    };
    let pendulum_clipped = cases("Pendulum-v1")
        .iter()
        .flat_map(states)
        .filter(|s| s[1].abs() == pendulum::MAX_SPEED)
        .count();
    assert!(pendulum_clipped > 10);
    let walls = cases("MountainCar-v0")
        .iter()
        .flat_map(states)
        .filter(|s| s[0] == -1.2 && s[1] == 0.0)
        .count();
    assert!(walls >= 2);
    let acrobot = cases("Acrobot-v1");
    let bounded = acrobot
        .iter()
        .flat_map(states)
        .filter(|s| s[2].abs() == 4.0 * std::f64::consts::PI)
        .count();
    assert!(bounded >= 1);
    for id in ["MountainCar-v0", "Acrobot-v1"] {
        let reached = cases(id)
            .iter()
            .filter(|c| {
                c["terminated"]
                    .as_array()
                    .unwrap()
                    .contains(&Value::Bool(true))
            })
            .count();
        assert!(reached >= 2, "{id}");
    }
}

#[test]
fn episodes_stop_at_gymnasiums_time_limits() {
    check_time_limit("Pendulum-v1", 0);
    check_time_limit("MountainCar-v0", 1);
    check_time_limit("Acrobot-v1", 1);
}

#[test]
fn the_reward_cost_is_the_negated_reward_and_absorbs_at_the_goal() {
    // MountainCar: 1 a step until the flag, then nothing; Acrobot: 0 on the terminating step
    let system = SystemId::MountainCar;
    let model = system.model(system.default_actions(), Cost::Reward, 0.9, 10);
    let near = Coords::from([0.49, 0.05]);
    let (g, next) = model.step(&near, 2);
    assert_eq!(g, 1.0);
    assert!(model.terminated(&next));
    assert!(model.absorbed(&next));
    let acrobot =
        SystemId::Acrobot.model(SystemId::Acrobot.default_actions(), Cost::Reward, 0.9, 10);
    let (g, _) = acrobot.step(&Coords::from([0.0, 0.0, 0.0, 0.0]), 1);
    assert_eq!(g, 1.0);
    let top = Coords::from([3.0, 0.0, 0.0, 0.0]);
    let (g, next) = acrobot.step(&top, 1);
    assert!(acrobot.terminated(&next));
    assert_eq!(g, 0.0);
}
