//! The stochastic finite systems (FrozenLake-v1, FrozenLake8x8-v1, CliffWalkingSlippery-v1)
//! on the command line and in the explorer: their JSON, what they refuse in one line with
//! exit 2, `--figure feedback`, and the board with its occupancy key.

use crate::common::{bin, json};

const STOCHASTIC: [&str; 3] = [
    "FrozenLake-v1",
    "FrozenLake8x8-v1",
    "CliffWalkingSlippery-v1",
];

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
fn bad_input_is_refused_in_one_line() {
    for system in STOCHASTIC {
        let args = ["--system", system, "--cost", "quadratic"];
        fails(&args, "--cost quadratic: expected reward or alive");
        let args = ["--system", system, "--q", "1"];
        fails(&args, "--q 1: expected no weights");
        let args = ["--system", system, "--actions", "0,1"];
        fails(&args, "--actions 0,1: expected no action set");
        for bad in ["-1", "1.5", "x", "1,2", "64", ""] {
            let args = ["--system", system, "--state", bad];
            fails(&args, "expected one integer state index in 0..=");
        }
    }
    // holes and goals: the episode has ended there
    for (system, state) in [
        ("FrozenLake-v1", "5"),
        ("FrozenLake-v1", "15"),
        ("FrozenLake8x8-v1", "19"),
        ("FrozenLake8x8-v1", "63"),
        ("CliffWalkingSlippery-v1", "47"),
    ] {
        fails(
            &["--system", system, "--state", state],
            "expected a state the episode has not ended in",
        );
    }
    fails(&["--system", "FrozenLake-v1", "--state", "16"], "0..=15");
    fails(
        &["--figure", "feedback", "--export", "/nonexistent/x.svg"],
        "--figure feedback: CartPole-v1 has no stochastic table",
    );
}

#[test]
fn the_json_has_v_star_and_a_null_life_on_a_stochastic_table() {
    for system in STOCHASTIC {
        let doc = json(&[
            "--system",
            system,
            "--order",
            "3",
            "--samples",
            "20",
            "--horizon",
            "30",
        ]);
        assert_eq!(doc["params"]["system"], system);
        let dp = &doc["dp"];
        assert!(dp["life"].is_null(), "{system}");
        assert!(dp["here"]["life"].is_null(), "{system}");
        assert!(dp["here"]["score"].is_null(), "{system}");
        let v = dp["here"]["value"].as_f64().expect("V*");
        // no fixed sequence beats the best feedback policy (V_30 is within 0.8^30 of V*)
        let lower = doc["score_min"]["lower"].as_f64().expect("lower");
        let slack = 0.8f64.powi(30) * 100.0 / 0.2;
        assert!(lower >= v - slack, "{system}: {lower} against V* {v}");
    }
}

#[test]
fn a_dp_episode_takes_gymnasiums_draws() {
    // FrozenLake-v1, seed 0, pi*: the states the JSON gives are the table's outcomes, and the
    // same seed gives the same states every time
    let run = || {
        json(&[
            "--system",
            "FrozenLake-v1",
            "--controller",
            "dp",
            "--steps",
            "100",
            "--order",
            "2",
            "--samples",
            "10",
            "--horizon",
            "20",
        ])
    };
    let doc = run();
    let trajectory = doc["trajectory"].as_array().expect("trajectory");
    assert!(!trajectory.is_empty());
    let last = trajectory.last().expect("a step");
    assert!(
        last["terminated"].as_bool().unwrap() || trajectory.len() == 100,
        "{last}"
    );
    assert_eq!(doc["trajectory"], run()["trajectory"]);
}

#[test]
fn the_feedback_figure_draws_every_open_state() {
    let dir = tempfile::tempdir().expect("a temp dir");
    let path = dir.path().join("feedback.svg");
    let out = bin()
        .args([
            "--system",
            "FrozenLake-v1",
            "--figure",
            "feedback",
            "--export",
        ])
        .arg(&path)
        .output()
        .expect("run");
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let svg = std::fs::read_to_string(&path).expect("the figure");
    for text in [
        "open loop against closed loop",
        "V* (closed loop)",
        "success rate",
    ] {
        assert!(svg.contains(text), "{text}");
    }
}

#[test]
fn the_board_shades_the_occupancy_under_the_cursor() {
    use scorelife::engine::params::Preset;
    use scorelife::engine::systems::SystemId;
    let mut params = Preset::ApproxPaper.params_on(SystemId::FrozenLake);
    params.order = 3;
    params.samples = 20;
    params.horizon = 30;
    let app = crate::common::app(params);
    let screen = crate::common::screen(&app, 132, 40);
    for text in ["[@]", "~~~", " G ", "occupancy Σγᵏdₖ ░▒▓█"] {
        assert!(screen.contains(text), "{text}\n{screen}");
    }
    // the shades themselves: the start's cell (the cursor's life begins there) at the top
    use scorelife::engine::life::Life;
    use scorelife::present::systems::{self, Mark};
    let drawing = systems::board_drawing(SystemId::FrozenLake, &app.episode().state);
    let (rows, caption) = systems::board(&drawing);
    let life = Life::new(4, &app.cursor_digits(), 0);
    let occupancy = app
        .params()
        .model()
        .occupancy(&life, &app.episode().state)
        .expect("a stochastic table's occupancy");
    // the start holds the first step's mass and what slips keep there
    assert!(occupancy[0] >= 1.0, "{occupancy:?}");
    let (shades, key) = systems::shade_occupancy(&rows, &occupancy, &caption);
    assert!(key.contains(&caption));
    // the agent's cell is no open ground; every shaded cell has some occupancy
    assert_eq!(rows[0][0].1, Mark::Agent);
    assert_eq!(shades[0][0], None);
    for (s, shade) in shades.iter().flatten().enumerate() {
        assert_eq!(
            shade.is_some(),
            occupancy[s] > 0.0
                && !matches!(rows[s / 4][s % 4].1, Mark::Agent | Mark::Cliff | Mark::Goal),
            "{s}"
        );
    }
}
