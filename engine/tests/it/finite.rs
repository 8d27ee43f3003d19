//! CliffWalking-v1 and Taxi-v4 against the tables and reset states gymnasium itself wrote
//! (tests/golden/generate.py, finite_tables.json): every (state, action) and seeds 0..99.

use scorelife_engine::coords::Coords;
use scorelife_engine::system::System;
use scorelife_engine::systems::SystemId;
use scorelife_engine::systems::finite::Tabular;
use serde_json::Value;

fn golden() -> Value {
    let path = format!(
        "{}/../tests/golden/finite_tables.json",
        env!("CARGO_MANIFEST_DIR")
    );
    serde_json::from_str(&std::fs::read_to_string(path).expect("golden file")).expect("golden json")
}

fn systems() -> Vec<(SystemId, Value)> {
    let data = golden();
    let systems = data["systems"].as_array().expect("systems").clone();
    assert_eq!(systems.len(), 2);
    systems
        .into_iter()
        .map(|s| {
            let id = s["id"].as_str().expect("id");
            (SystemId::parse(id).expect("a system of ours"), s)
        })
        .collect()
}

fn tabular(id: SystemId) -> Tabular {
    Tabular {
        table: id.table().expect("a finite system"),
    }
}

#[test]
fn the_golden_data_is_of_the_deterministic_defaults() {
    let ids: Vec<SystemId> = systems().into_iter().map(|(id, _)| id).collect();
    assert_eq!(ids, [SystemId::CliffWalking, SystemId::Taxi]);
    for (id, data) in systems() {
        let options = data["options"].as_object().expect("options");
        assert!(!options.is_empty(), "{id:?}");
        assert!(
            options.values().all(|v| v == &Value::Bool(false)),
            "{id:?}: {options:?}"
        );
    }
}

#[test]
fn every_transition_matches_gymnasium_bit_for_bit() {
    for (id, data) in systems() {
        let system = tabular(id);
        let table = id.table().expect("table");
        let n = data["states"].as_u64().expect("states") as usize;
        let m = data["actions"].as_u64().expect("actions") as u8;
        assert_eq!(table.states(), n, "{id:?}");
        assert_eq!(system.actions(), m, "{id:?}");
        let transitions = data["transitions"].as_array().expect("transitions");
        assert_eq!(transitions.len(), n);
        let mut terminal = vec![false; n];
        let mut terminating = 0;
        for (s, row) in transitions.iter().enumerate() {
            let x = [s as f64];
            for (a, entry) in row.as_array().expect("row").iter().enumerate() {
                let a = a as u8;
                let next = entry[0].as_u64().expect("next") as usize;
                let reward = entry[1].as_f64().expect("reward");
                let terminated = entry[2].as_bool().expect("terminated");
                let got = system.step(&x, a);
                assert_eq!(got, [next as f64], "{id:?} P[{s}][{a}] next");
                assert_eq!(
                    system.reward(&x, a, &got).to_bits(),
                    reward.to_bits(),
                    "{id:?} P[{s}][{a}] reward"
                );
                if terminated {
                    terminal[next] = true;
                    terminating += 1;
                }
            }
        }
        // termination is a state's here (the states a transition terminates into) and a
        // transition's in gymnasium: the two agree on every transition from a state an
        // episode can reach (from a reset state, by transitions that do not terminate)
        let reachable = reachable(transitions, &data["reset_states"], n, id);
        let mut disagreements = 0;
        for (s, row) in transitions.iter().enumerate() {
            for (a, entry) in row.as_array().expect("row").iter().enumerate() {
                let next = system.step(&[s as f64], a as u8);
                let terminated = entry[2].as_bool().expect("terminated");
                if system.terminated(&next) != terminated {
                    assert!(!reachable[s], "{id:?} P[{s}][{a}] terminated");
                    disagreements += 1;
                }
            }
        }
        // only Taxi has unreachable states (the passenger already at its destination)
        assert_eq!(disagreements > 0, id == SystemId::Taxi, "{id:?}");
        assert!(terminating > 0, "{id:?} has a goal");
        let ours: Vec<bool> = (0..n).map(|s| system.terminated(&[s as f64])).collect();
        assert_eq!(
            ours, terminal,
            "{id:?}: terminal = the states a transition terminates into"
        );
    }
}

/// The states an episode can visit: those gymnasium's reset gives for seeds 0..99 and the
/// ones its initial distribution allows (every state with probability > 0), then every state
/// a non-terminating transition leads to.
fn reachable(transitions: &[Value], resets: &Value, n: usize, id: SystemId) -> Vec<bool> {
    let table = id.table().expect("table");
    let mut seen = vec![false; n];
    let mut todo: Vec<usize> = (0..n).filter(|&s| table.initial[s] > 0.0).collect();
    for s in resets.as_array().expect("resets") {
        let s = s.as_u64().expect("index") as usize;
        assert!(
            table.initial[s] > 0.0,
            "{id:?}: reset {s} has probability 0"
        );
        todo.push(s);
    }
    while let Some(s) = todo.pop() {
        if std::mem::replace(&mut seen[s], true) {
            continue;
        }
        for entry in transitions[s].as_array().expect("row") {
            if !entry[2].as_bool().expect("terminated") {
                todo.push(entry[0].as_u64().expect("next") as usize);
            }
        }
    }
    seen
}

#[test]
fn reset_states_match_gymnasium_for_seeds_0_to_99() {
    for (id, data) in systems() {
        let want = data["reset_states"].as_array().expect("reset states");
        assert_eq!(want.len(), 100);
        let model = id.model(
            id.default_actions(),
            scorelife_engine::cost::Cost::Reward,
            0.9,
            10,
        );
        for (seed, want) in want.iter().enumerate() {
            let want = want.as_u64().expect("index") as f64;
            assert_eq!(tabular(id).reset(seed as u64), [want], "{id:?} seed {seed}");
            assert_eq!(
                model.reset(seed as u64),
                Coords::from([want]),
                "{id:?} seed {seed}"
            );
        }
    }
}

#[test]
fn time_limits_are_gymnasiums_where_it_has_one() {
    for (id, data) in systems() {
        let limit = tabular(id).max_episode_steps();
        match data["max_episode_steps"].as_u64() {
            Some(gymnasium) => assert_eq!(limit as u64, gymnasium, "{id:?}"),
            // CliffWalking-v1 has none: ours is the decided 500
            None => assert_eq!((id, limit), (SystemId::CliffWalking, 500)),
        }
    }
}
