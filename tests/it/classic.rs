//! Pendulum-v1, MountainCar-v0 and Acrobot-v1 on the command line: `--system` for each,
//! flags read against the system (its coordinates and their ranges, its torques, its fixed
//! actions), and the JSON document in the system's coordinates.

use crate::common::{bin, json};
use serde_json::Value;

fn numbers(value: &Value) -> Vec<f64> {
    serde_json::from_value(value.clone()).expect("numbers")
}

#[test]
fn each_system_writes_its_id_coordinates_actions_and_costs() {
    let cases: &[(&str, usize, &[f64])] = &[
        ("Pendulum-v1", 2, &[-2.0, 2.0]),
        ("MountainCar-v0", 2, &[0.0, 1.0, 2.0]),
        ("Acrobot-v1", 4, &[-1.0, 0.0, 1.0]),
    ];
    for &(id, dim, actions) in cases {
        let doc = json(&[
            "--system",
            id,
            "--order",
            "3",
            "--samples",
            "20",
            "--horizon",
            "30",
            "--steps",
            "4",
        ]);
        let params = &doc["params"];
        assert_eq!(params["system"], id);
        assert_eq!(params["cost"], "reward", "{id}");
        assert_eq!(numbers(&params["actions"]), actions, "{id}");
        assert_eq!(numbers(&params["q"]), vec![1.0; dim], "{id}");
        assert_eq!(numbers(&doc["state"]).len(), dim, "{id}");
        let trajectory = doc["trajectory"].as_array().expect("trajectory");
        assert_eq!(trajectory.len(), 4, "{id}");
        for step in trajectory {
            assert_eq!(numbers(&step["state"]).len(), dim, "{id}");
            let cost = step["cost"].as_f64().expect("cost");
            match id {
                // g = -r: the pendulum's costs are its reward's terms, positive
                "Pendulum-v1" => assert!(cost > 0.0, "{id} {cost}"),
                _ => assert_eq!(cost, 1.0, "{id}"),
            }
        }
        let m = actions.len() as u32;
        assert_eq!(
            doc["nodes"].as_array().expect("nodes").len() as u32,
            m.pow(3) + 1
        );
    }
}

/// DESIGN's rule for the presets on these systems: each keeps its numbers (γ, horizon, the
/// order rule for M actions, degree, samples, controller, optimizer, replanning) and its
/// cost becomes `reward`, whichever order the flags come in.
#[test]
fn the_presets_keep_their_numbers_with_the_reward_cost() {
    for (id, order) in [
        ("Pendulum-v1", 10),
        ("MountainCar-v0", 6),
        ("Acrobot-v1", 6),
    ] {
        for (preset, controller, gamma, horizon, optimizer) in [
            ("approx-paper", "approx", 0.8, 200, "global"),
            ("exact-paper", "exact", 0.5, 100, "paper"),
        ] {
            for args in [
                ["--preset", preset, "--system", id],
                ["--system", id, "--preset", preset],
            ] {
                let doc = json(&[&args[..], &["--steps", "1"]].concat());
                let params = &doc["params"];
                let what = format!("{args:?}");
                assert_eq!(params["system"], id, "{what}");
                assert_eq!(params["cost"], "reward", "{what}");
                assert_eq!(params["controller"], controller, "{what}");
                assert_eq!(params["gamma"].as_f64(), Some(gamma), "{what}");
                assert_eq!(params["horizon"].as_u64(), Some(horizon), "{what}");
                assert_eq!(params["order"].as_u64(), Some(order), "{what}");
                assert_eq!(params["replan"].as_u64(), Some(order.min(10)), "{what}");
                assert_eq!(params["degree"].as_u64(), Some(2), "{what}");
                assert_eq!(params["samples"].as_u64(), Some(200), "{what}");
                assert_eq!(params["optimizer"], optimizer, "{what}");
                assert_eq!(
                    doc["trajectory"].as_array().map(Vec::len),
                    Some(1),
                    "{what}"
                );
            }
        }
    }
}

#[test]
fn the_initial_state_is_gymnasiums_reset_of_the_seed() {
    // seed 0: the numbers tests/golden/classic_control.json holds for each system
    let golden: Value = serde_json::from_str(
        &std::fs::read_to_string("tests/golden/classic_control.json").expect("golden"),
    )
    .expect("json");
    for id in ["Pendulum-v1", "MountainCar-v0", "Acrobot-v1"] {
        let doc = json(&[
            "--system",
            id,
            "--order",
            "2",
            "--samples",
            "10",
            "--seed",
            "3",
        ]);
        let want = numbers(&golden["systems"][id]["reset"][3]);
        let got = numbers(&doc["state"]);
        assert_eq!(
            got.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
            want.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
            "{id}"
        );
    }
}

#[test]
fn a_state_and_torques_are_taken_where_the_system_allows_them() {
    let doc = json(&[
        "--system",
        "Pendulum-v1",
        "--actions",
        "-2,-0.5,1,2",
        "--state",
        "3.1,-7.5",
        "--order",
        "2",
        "--samples",
        "10",
    ]);
    assert_eq!(numbers(&doc["params"]["actions"]), [-2.0, -0.5, 1.0, 2.0]);
    assert_eq!(numbers(&doc["state"]), [3.1, -7.5]);
    let doc = json(&[
        "--system",
        "MountainCar-v0",
        "--state",
        "-1.2,0.07",
        "--q",
        "1,100",
        "--cost",
        "quadratic",
        "--order",
        "2",
        "--samples",
        "10",
    ]);
    assert_eq!(numbers(&doc["params"]["q"]), [1.0, 100.0]);
    assert_eq!(doc["params"]["cost"], "quadratic");
}

fn refused(args: &[&str]) -> String {
    let out = bin()
        .args(args)
        .args(["--json", "-"])
        .output()
        .expect("run");
    assert_eq!(out.status.code(), Some(2), "{args:?}");
    assert!(out.stdout.is_empty(), "{args:?}");
    let err = String::from_utf8_lossy(&out.stderr).to_string();
    assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
    assert!(!err.contains("panicked"), "{err}");
    err.trim_end().to_string()
}

#[test]
fn bad_input_on_these_systems_is_one_line_and_exit_status_2() {
    let p = ["--system", "Pendulum-v1"];
    let m = ["--system", "MountainCar-v0"];
    let a = ["--system", "Acrobot-v1"];
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (
            [&p[..], &["--actions", "-3,2"]].concat(),
            "--actions -3,2: expected 2 to 16 distinct finite torques in newton-metres, each in -2..=2, separated by commas",
        ),
        (
            [&p[..], &["--state", "0,9"]].concat(),
            "--state 0,9: expected two finite numbers th,thd (thd in -8..=8)",
        ),
        (
            [&p[..], &["--state", "0,1,2,3"]].concat(),
            "--state 0,1,2,3: expected two finite numbers th,thd (thd in -8..=8)",
        ),
        (
            [&p[..], &["--q", "1,1,1,1"]].concat(),
            "--q 1,1,1,1: expected two finite non-negative weights a,b",
        ),
        (
            [&m[..], &["--actions", "0,1,2"]].concat(),
            "--actions 0,1,2: expected no action set: MountainCar-v0's actions are fixed (0 push left, 1 no push, 2 push right)",
        ),
        (
            [&m[..], &["--state", "-1.3,0"]].concat(),
            "--state -1.3,0: expected two finite numbers pos,vel (pos in -1.2..=0.6, vel in -0.07..=0.07)",
        ),
        ([&m[..], &["--state", "0,0.08"]].concat(), "--state 0,0.08"),
        (
            [&a[..], &["--actions", "-1,1"]].concat(),
            "--actions -1,1: expected no action set: Acrobot-v1's actions are fixed (torques -1, 0, +1 N·m)",
        ),
        (
            [&a[..], &["--state", "0,0,0,30"]].concat(),
            "--state 0,0,0,30: expected four finite numbers th1,th2,dth1,dth2 (th1 in -π..=π, th2 in -π..=π, dth1 in -4π..=4π, dth2 in -9π..=9π)",
        ),
        (
            [&a[..], &["--state", "3.2,0,0,0"]].concat(),
            "--state 3.2,0,0,0",
        ),
        // the flags are read against the chosen system whatever their order
        (
            vec!["--actions", "0,1,2", "--system", "MountainCar-v0"],
            "--actions 0,1,2: expected no action set: MountainCar-v0's actions are fixed",
        ),
        (
            vec!["--state", "0,0", "--system", "Acrobot-v1"],
            "--state 0,0: expected four finite numbers th1,th2,dth1,dth2",
        ),
        (
            [&p[..], &["--actions", "-2,2.01"]].concat(),
            "--actions -2,2.01: expected 2 to 16 distinct finite torques",
        ),
        (
            [&p[..], &["--state", "nan,0"]].concat(),
            "--state nan,0: expected two finite numbers th,thd",
        ),
        (
            [&m[..], &["--state", "-0.5"]].concat(),
            "--state -0.5: expected two",
        ),
        (
            [&a[..], &["--state", "0,0,13,0"]].concat(),
            "--state 0,0,13,0: expected four",
        ),
        (
            vec!["--system", "Pendulum"],
            "--system Pendulum: expected one of CartPole-v1, Pendulum-v1, MountainCar-v0, Acrobot-v1",
        ),
    ];
    for (args, want) in cases {
        let err = refused(&args);
        let line = err.strip_prefix("error: ").unwrap_or(&err);
        assert!(line.starts_with(want), "{args:?}: {err}");
    }
}

#[test]
fn the_figures_and_the_export_follow_the_system() {
    for id in ["Pendulum-v1", "MountainCar-v0", "Acrobot-v1"] {
        let out = bin()
            .args([
                "--system",
                id,
                "--order",
                "3",
                "--samples",
                "20",
                "--horizon",
                "20",
            ])
            .args(["--steps", "3", "--export", "-"])
            .output()
            .expect("run");
        assert!(
            out.status.success(),
            "{id}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let svg = String::from_utf8_lossy(&out.stdout);
        assert!(svg.starts_with("<svg"), "{id}");
        let name = match id {
            "Pendulum-v1" => "pendulum · step 3",
            "MountainCar-v0" => "mountain car · step 3",
            _ => "acrobot · step 3",
        };
        assert!(svg.contains(name), "{id}");
    }
}

/// The explorer on a system: its first screen after two steps, and its basin map, small
/// (order 5, 40 samples, horizon 40) so that the test runs fast.
fn explorer_on(id: &str) -> scorelife::tui::App {
    use scorelife::engine::params::Preset;
    use scorelife::engine::systems::SystemId;
    let system = SystemId::parse(id).expect("an id");
    let mut params = Preset::ApproxPaper.params_on(system);
    params.order = 5;
    params.replan = 5;
    params.samples = 40;
    params.horizon = 40;
    let mut app = crate::common::app(params);
    crate::common::press(
        &mut app,
        &[scorelife::tui::Action::Step, scorelife::tui::Action::Step],
    );
    app
}

#[test]
fn pendulum_explorer_screen() {
    let app = explorer_on("Pendulum-v1");
    assert_eq!(app.episode().steps(), 2);
    crate::common::assert_snapshot!(crate::common::screen(&app, 120, 40));
}

#[test]
fn mountaincar_explorer_screen() {
    let app = explorer_on("MountainCar-v0");
    assert_eq!(app.episode().steps(), 2);
    crate::common::assert_snapshot!(crate::common::screen(&app, 120, 40));
}

#[test]
fn acrobot_explorer_screen() {
    let app = explorer_on("Acrobot-v1");
    assert_eq!(app.episode().steps(), 2);
    crate::common::assert_snapshot!(crate::common::screen(&app, 120, 40));
}

#[test]
fn the_basin_figure_follows_the_system_s_coordinates() {
    let out = bin()
        .args([
            "--system",
            "MountainCar-v0",
            "--figure",
            "basin",
            "--cells",
            "3x3",
        ])
        .args([
            "--order",
            "2",
            "--samples",
            "10",
            "--horizon",
            "10",
            "--steps",
            "5",
        ])
        .args(["--json", "-"])
        .output()
        .expect("run");
    crate::common::assert_success(&out);
    let doc: Value = serde_json::from_slice(&out.stdout).expect("json");
    assert_eq!(doc["axes"][0]["var"], "position");
    assert_eq!(doc["axes"][1]["var"], "velocity");
    let values = numbers(&doc["axes"][0]["values"]);
    // values[i] = lo + (hi - lo) i / (n - 1), in f64
    let (lo, hi) = (-1.2f64, 0.6f64);
    let want: Vec<f64> = (0..3)
        .map(|i| lo + (hi - lo) * f64::from(i) / 2.0)
        .collect();
    assert_eq!(values, want);
    assert_eq!(numbers(&doc["base_state"]).len(), 2);
}
