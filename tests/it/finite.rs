//! The finite systems (CliffWalking-v1, Taxi-v4) on the command line: their JSON, and every
//! flag they refuse with one line and exit 2.

use crate::common::{bin, json};

/// Exit 2, one line on stderr naming `message`, nothing on stdout.
fn fails(args: &[&str], message: &str) {
    let out = bin()
        .args(args)
        .args(["--json", "-"])
        .output()
        .expect("run");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
    assert_eq!(stderr.lines().count(), 1, "{args:?}: {stderr}");
    assert!(stderr.contains(message), "{args:?}: {stderr}");
    assert!(out.stdout.is_empty(), "{args:?}");
}

#[test]
fn a_finite_state_is_its_index_and_its_actions_are_the_digits() {
    let doc = json(&[
        "--system",
        "CliffWalking-v1",
        "--order",
        "3",
        "--samples",
        "20",
    ]);
    assert_eq!(doc["params"]["system"], "CliffWalking-v1");
    assert_eq!(doc["params"]["cost"], "reward");
    assert_eq!(
        doc["params"]["actions"],
        serde_json::json!([0.0, 1.0, 2.0, 3.0])
    );
    // the start, 36, whatever the seed
    assert_eq!(doc["state"], serde_json::json!([36.0]));
    assert_eq!(doc["nodes"].as_array().unwrap().len(), 4usize.pow(3) + 1);
    let doc = json(&[
        "--system",
        "Taxi-v4",
        "--order",
        "2",
        "--samples",
        "20",
        "--state",
        "7",
    ]);
    assert_eq!(doc["state"], serde_json::json!([7.0]));
    assert_eq!(doc["params"]["state"], serde_json::json!([7.0]));
    assert_eq!(doc["nodes"].as_array().unwrap().len(), 6usize.pow(2) + 1);
    // gymnasium's reset(seed=0) of Taxi-v4 (tests/golden/finite_tables.json)
    let doc = json(&["--system", "Taxi-v4", "--order", "2", "--samples", "20"]);
    assert_eq!(doc["state"], serde_json::json!([314.0]));
}

#[test]
fn steps_are_gymnasiums_transitions() {
    // from the start, the exact controller's steps: each state is where the step began
    let doc = json(&[
        "--system",
        "CliffWalking-v1",
        "--controller",
        "exact",
        "--order",
        "4",
        "--steps",
        "3",
    ]);
    let trajectory = doc["trajectory"].as_array().unwrap();
    assert_eq!(trajectory.len(), 3);
    assert_eq!(trajectory[0]["state"], serde_json::json!([36.0]));
    for t in trajectory {
        let cost = t["cost"].as_f64().unwrap();
        // -reward: 1 a step or 100 into the cliff
        assert!(cost == 1.0 || cost == 100.0, "{t}");
    }
}

#[test]
fn what_a_finite_system_does_not_have_is_refused_in_one_line() {
    for system in ["CliffWalking-v1", "Taxi-v4"] {
        let args = ["--system", system, "--cost", "quadratic"];
        fails(&args, "--cost quadratic: expected reward or alive");
        let args = ["--system", system, "--q", "1"];
        fails(&args, "--q 1: expected no weights");
        let args = ["--system", system, "--actions", "0,1"];
        fails(&args, "--actions 0,1: expected no action set");
        for bad in ["-1", "1.5", "x", "1,2", "500", ""] {
            let args = ["--system", system, "--state", bad];
            fails(&args, "expected one integer state index in 0..=");
        }
        // a finite system's basin map is its board: no grid to choose
        let args = ["--system", system, "--figure", "basin", "--cells", "3x3"];
        fails(&args, "--cells 3x3: expected no grid on");
    }
    fails(&["--system", "CliffWalking-v1", "--state", "48"], "0..=47");
    fails(&["--system", "Taxi-v4", "--state", "500"], "0..=499");
    fails(
        &["--system", "Taxi-v4", "--actions", "0,1"],
        "(0 south, 1 north, 2 east, 3 west, 4 pickup, 5 dropoff)",
    );
}

#[test]
fn the_json_has_dynamic_programmings_optimum_on_finite_systems_only() {
    let doc = json(&[
        "--system",
        "CliffWalking-v1",
        "--order",
        "3",
        "--samples",
        "20",
        "--gamma",
        "0.9",
    ]);
    let dp = &doc["dp"];
    let keys: Vec<&String> = dp.as_object().expect("dp").keys().collect();
    assert_eq!(keys, ["here", "life", "policy", "value"]);
    assert_eq!(dp["value"].as_array().unwrap().len(), 48);
    // from the start: up, 11 right, down; 13 steps of cost 1
    let v = dp["here"]["value"].as_f64().unwrap();
    assert!((v - (1.0 - 0.9f64.powi(13)) / 0.1).abs() < 1e-12, "{v}");
    assert_eq!(dp["value"][36].as_f64(), Some(v));
    assert_eq!(dp["policy"][36], 0);
    // S at l_pi*(x) over the horizon: V* itself, the horizon being past the path
    let score = dp["here"]["score"].as_f64().unwrap();
    assert!((score - v).abs() < 1e-12, "{score} vs {v}");
    // the node minimum (digits, then 0 for ever) is above V* at order 3
    assert!(doc["exact_min"]["value"].as_f64().unwrap() > v);
    // nowhere else
    let doc = json(&["--order", "3", "--samples", "20"]);
    assert!(doc.get("dp").is_none());
}

#[test]
fn the_dp_controller_walks_the_optimal_path() {
    let doc = json(&[
        "--system",
        "CliffWalking-v1",
        "--controller",
        "dp",
        "--order",
        "2",
        "--samples",
        "20",
        "--steps",
        "20",
    ]);
    assert_eq!(doc["params"]["controller"], "dp");
    let trajectory = doc["trajectory"].as_array().unwrap();
    // 13 steps to the goal, then the episode is over
    assert_eq!(trajectory.len(), 13);
    let actions: Vec<u64> = trajectory
        .iter()
        .map(|t| t["action"].as_u64().unwrap())
        .collect();
    assert_eq!(actions, [0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 2]);
    assert_eq!(trajectory[12]["terminated"], true);
    assert_eq!(doc["state"], serde_json::json!([47.0]));
    // Taxi from seed 0: delivered, every step cost 1 but the delivery's -20
    let doc = json(&[
        "--system",
        "Taxi-v4",
        "--controller",
        "dp",
        "--order",
        "2",
        "--samples",
        "20",
        "--steps",
        "200",
    ]);
    let trajectory = doc["trajectory"].as_array().unwrap();
    let last = trajectory.last().unwrap();
    assert_eq!(last["terminated"], true);
    assert_eq!(last["cost"].as_f64(), Some(-20.0));
    assert!(trajectory.len() < 20, "{}", trajectory.len());
}

#[test]
fn dynamic_programming_on_a_continuous_system_is_refused_in_one_line() {
    for system in ["CartPole-v1", "Pendulum-v1", "MountainCar-v0", "Acrobot-v1"] {
        fails(
            &["--system", system, "--controller", "dp"],
            "--controller dp: expected approx, exact or bound on",
        );
        let dir = tempfile::tempdir().expect("temp dir");
        let target = dir.path().join("dp.svg");
        let out = bin()
            .args(["--system", system, "--figure", "dp", "--export"])
            .arg(&target)
            .output()
            .expect("run");
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{stderr}");
        assert_eq!(stderr.lines().count(), 1, "{stderr}");
        assert!(stderr.contains("--figure dp"), "{stderr}");
        assert!(stderr.contains(system), "{stderr}");
        assert!(!target.exists());
    }
}

#[test]
fn the_dp_figure_sets_v_star_against_the_node_minimum() {
    let dir = tempfile::tempdir().expect("temp dir");
    let target = dir.path().join("dp.svg");
    let out = bin()
        .args([
            "--system",
            "CliffWalking-v1",
            "--figure",
            "dp",
            "--order",
            "4",
        ])
        .args(["--samples", "50", "--export"])
        .arg(&target)
        .output()
        .expect("run");
    crate::common::assert_success(&out);
    let svg = std::fs::read_to_string(&target).expect("svg");
    for text in [
        "V* (value iteration)",
        "node min, order 4",
        "approx min_a Q",
        "below V*: 0",
        "V* = 4.7251 not reached by order 12",
        "13 steps",
    ] {
        assert!(svg.contains(text), "{text}");
    }
    // V* and the node minima set the y-range (costs of at least 0.8 here); the approximate
    // controller's fits, whose min_a Q falls far below any cost, sit on the edge, counted
    let edge = parenthesised(&svg, "approx min_a Q (").expect("the outliers are counted");
    assert!(
        edge.contains(" below") && edge.ends_with(", at the edge)"),
        "{edge}"
    );
}

/// The text from `start` to the next closing parenthesis.
fn parenthesised(text: &str, start: &str) -> Option<String> {
    let from = text.find(start)?;
    let to = text[from..].find(')')?;
    Some(text[from..from + to + 1].to_string())
}

/// The explorer on a finite system under `controller`, after `steps` steps, with the board
/// showing DP's V* and pi* (`v`).
fn explorer_with_optimum(id: &str, controller: &str, steps: usize) -> scorelife::tui::App {
    use scorelife::engine::params::{ControllerKind, Preset};
    use scorelife::engine::systems::SystemId;
    use scorelife::tui::Action;
    let system = SystemId::parse(id).expect("an id");
    let mut params = Preset::ApproxPaper.params_on(system);
    params.order = 4;
    params.samples = 40;
    params.horizon = 60;
    params.controller = match controller {
        "dp" => ControllerKind::Dp,
        "exact" => ControllerKind::Exact,
        _ => ControllerKind::Approx,
    };
    let mut app = crate::common::app(params);
    crate::common::press(&mut app, &[Action::ToggleOptimum]);
    crate::common::press(&mut app, &vec![Action::Step; steps]);
    app
}

#[test]
fn cliffwalking_explorer_marks_the_optimum_and_draws_pi_star() {
    let app = explorer_with_optimum("CliffWalking-v1", "dp", 3);
    assert_eq!(app.episode().steps(), 3);
    let screen = crate::common::screen(&app, 132, 40);
    // the chart's DP marker and readout, pi*'s arrows on the board, V* at the agent
    for text in ["★ DP l_π*", "DP     V*", "min−V*", "→  →  →", "· π* right"] {
        assert!(screen.contains(text), "{text}\n{screen}");
    }
    crate::common::assert_snapshot!(screen);
}

#[test]
fn taxi_explorer_under_each_controller() {
    for controller in ["dp", "exact", "approx"] {
        let app = explorer_with_optimum("Taxi-v4", controller, 2);
        assert_eq!(app.episode().steps(), 2, "{controller}");
        let screen = crate::common::screen(&app, 132, 40);
        assert!(screen.contains("passenger"), "{controller}\n{screen}");
        assert!(screen.contains("π* "), "{controller}\n{screen}");
        if controller == "dp" {
            crate::common::assert_snapshot!(screen);
        }
    }
}

#[test]
fn a_finite_basin_map_is_every_cell_of_the_board() {
    let doc = json(&[
        "--system",
        "CliffWalking-v1",
        "--figure",
        "basin",
        "--steps",
        "30",
        "--order",
        "3",
        "--samples",
        "20",
    ]);
    assert_eq!(doc["axes"][0]["var"], "column");
    assert_eq!(doc["axes"][1]["var"], "row");
    assert_eq!(doc["axes"][0]["values"].as_array().unwrap().len(), 12);
    assert_eq!(doc["axes"][1]["values"].as_array().unwrap().len(), 4);
    assert_eq!(doc["base_state"], serde_json::json!([36.0]));
    for controller in doc["controllers"].as_array().unwrap() {
        let lengths = controller["lengths"].as_array().unwrap();
        assert_eq!(lengths.len(), 4);
        // the cell at row r, column c is the episode from state 12 r + c, run on its own
        for (row, col) in [(0, 0), (2, 11), (3, 0)] {
            let state = (12 * row + col).to_string();
            let params = &controller["params"];
            let single = json(&[
                "--system",
                "CliffWalking-v1",
                "--state",
                &state,
                "--controller",
                params["controller"].as_str().unwrap(),
                "--preset",
                params["preset"].as_str().unwrap(),
                "--order",
                &params["order"].to_string(),
                "--replan",
                &params["replan"].to_string(),
                "--samples",
                &params["samples"].to_string(),
                "--optimizer",
                params["optimizer"].as_str().unwrap(),
                "--steps",
                "30",
            ]);
            let steps = single["trajectory"].as_array().unwrap().len() as u64;
            assert_eq!(lengths[row][col].as_u64(), Some(steps), "{state}");
        }
    }
    // Taxi: the taxi's 25 cells, the passenger and destination those of --state
    use scorelife::engine::systems::taxi::{decode, encode};
    let base = encode(2, 2, 1, 3);
    let doc = json(&[
        "--system",
        "Taxi-v4",
        "--state",
        &base.to_string(),
        "--figure",
        "basin",
        "--steps",
        "5",
        "--order",
        "2",
        "--samples",
        "20",
    ]);
    assert_eq!(doc["axes"][0]["values"].as_array().unwrap().len(), 5);
    assert_eq!(doc["axes"][1]["values"].as_array().unwrap().len(), 5);
    assert_eq!(decode(base), (2, 2, 1, 3));
    let lengths = doc["controllers"][0]["lengths"].as_array().unwrap();
    assert_eq!(lengths.len(), 5);
    assert!(lengths.iter().all(|row| row.as_array().unwrap().len() == 5));
    // each cell is the taxi there, with the base's passenger and destination
    use scorelife::analysis::basin::Grid;
    use scorelife::engine::coords::Coords;
    use scorelife::engine::systems::SystemId;
    let grid = Grid {
        base: Coords::of([base as f64]),
        ..Grid::of(SystemId::Taxi)
    };
    for row in 0..5 {
        for col in 0..5 {
            let s = encode(row, col, 1, 3) as f64;
            assert_eq!(grid.state(col, row), Coords::of([s]));
            assert_eq!(grid.cell_of(&[s]), Some((row, col)));
        }
    }
    // a state with another passenger is on no cell of this map
    assert_eq!(grid.cell_of(&[encode(0, 0, 2, 3) as f64]), None);
}

#[test]
fn b_opens_the_board_basin_map_on_a_finite_system() {
    use scorelife::engine::params::Preset;
    use scorelife::engine::systems::SystemId;
    use scorelife::tui::Action;
    let mut params = Preset::ApproxPaper.params_on(SystemId::CliffWalking);
    params.order = 3;
    params.samples = 20;
    params.horizon = 20;
    let mut app = crate::common::app(params);
    crate::common::press(&mut app, &[Action::Basin]);
    let screen = crate::common::screen(&app, 132, 40);
    assert!(screen.contains("basin map"), "{screen}");
    assert!(screen.contains("column"), "{screen}");
    assert!(!screen.contains("no basin map"), "{screen}");
}
