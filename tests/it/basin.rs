//! `--figure basin`: its JSON schema, every cell equal to the single episode from that state
//! (for both controllers), the same maps on 1 and 4 threads, the SVG, and the bad inputs.
//! Grids are small and episodes short so the suite stays quick in the dev profile.

use crate::common::bin;
use scorelife::analysis::basin::{self, Basin, Grid, GridAxis, Var};
use scorelife::engine::coords::Coords;
use scorelife::engine::systems::SystemId;

const X: Var = Var {
    system: SystemId::CartPole,
    index: 0,
};
const THETA: Var = Var {
    system: SystemId::CartPole,
    index: 2,
};
const THETA_DOT: Var = Var {
    system: SystemId::CartPole,
    index: 3,
};
use scorelife::analysis::exact_counterpart;
use scorelife::engine::params::{ControllerKind, Params};
use scorelife::present::svg;
use scorelife::present::theme::Theme;
use serde_json::Value;

/// Cheap approximate-controller flags (the exact one always takes the exact-paper preset).
const QUICK: [&str; 4] = ["--samples", "24", "--horizon", "40"];

fn quick_params(seed: u64, state: Option<[f64; 4]>) -> Params {
    Params {
        samples: 24,
        horizon: 40,
        seed,
        state: state.map(Coords::from),
        ..Params::default()
    }
}

fn run_json(args: &[&str]) -> Value {
    let out = bin().args(args).output().expect("run");
    crate::common::assert_success(&out);
    // stderr is not a terminal here: no progress bar, nothing at all
    assert!(
        out.stderr.is_empty(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("json")
}

use basin::Cancel;

/// A grid across the edge of the balancing region: some cells fall at once, some last.
fn edge_grid(base: [f64; 4]) -> Grid {
    Grid {
        x: GridAxis {
            var: THETA,
            lo: -0.18,
            hi: 0.18,
            cells: 3,
        },
        y: GridAxis {
            var: THETA_DOT,
            lo: -1.5,
            hi: 1.5,
            cells: 2,
        },
        base: base.into(),
    }
}

#[test]
fn json_follows_the_documented_schema() {
    let doc = run_json(&[
        "--figure",
        "basin",
        "--basin-x",
        "x_dot:-1:1",
        "--basin-y",
        "theta:-0.1:0.15",
        "--cells",
        "3x4",
        "--steps",
        "6",
        "--state",
        "0.5,0,0,0.25",
        "--seed",
        "2",
        "--samples",
        "24",
        "--horizon",
        "40",
        "--json",
        "-",
    ]);
    let keys = |v: &Value| {
        let mut k: Vec<String> = v.as_object().expect("object").keys().cloned().collect();
        k.sort();
        k
    };
    assert_eq!(keys(&doc), ["axes", "base_state", "controllers", "figure"]);
    assert_eq!(doc["figure"], "basin");
    let axes = doc["axes"].as_array().expect("axes");
    assert_eq!(axes.len(), 2);
    for (axis, (var, lo, hi, n)) in axes
        .iter()
        .zip([("x_dot", -1.0, 1.0, 3), ("theta", -0.1, 0.15, 4)])
    {
        assert_eq!(keys(axis), ["hi", "lo", "values", "var"]);
        assert_eq!(axis["var"], var);
        assert_eq!(axis["lo"].as_f64(), Some(lo));
        assert_eq!(axis["hi"].as_f64(), Some(hi));
        let values: Vec<f64> = axis["values"]
            .as_array()
            .expect("values")
            .iter()
            .map(|v| v.as_f64().expect("number"))
            .collect();
        let expected: Vec<f64> = (0..n)
            .map(|i| lo + (hi - lo) * i as f64 / (n - 1) as f64)
            .collect();
        assert_eq!(
            values, expected,
            "{var}: lo + (hi - lo) i / (n - 1), bit for bit"
        );
    }
    // the coordinates that do not vary come from --state
    assert_eq!(doc["base_state"], serde_json::json!([0.5, 0.0, 0.0, 0.25]));
    let controllers = doc["controllers"].as_array().expect("controllers");
    let names: Vec<&str> = controllers
        .iter()
        .map(|c| c["name"].as_str().expect("name"))
        .collect();
    assert_eq!(names, ["approx", "exact"]);
    for c in controllers {
        assert_eq!(keys(c), ["lengths", "name", "params", "returns", "success"]);
        let lengths = c["lengths"].as_array().expect("lengths");
        // the cart-pole's task: the episode lasts to the cap, 6 steps here
        let success: Vec<Vec<bool>> =
            serde_json::from_value(c["success"].clone()).expect("rows of booleans");
        let reached: Vec<Vec<bool>> = lengths
            .iter()
            .map(|row| {
                let row = row.as_array().expect("row");
                row.iter().map(|l| l.as_u64() == Some(6)).collect()
            })
            .collect();
        assert_eq!(success, reached, "success is lasting all 6 steps");
        assert_eq!(lengths.len(), 4, "one row per y value");
        for row in lengths {
            let row = row.as_array().expect("row");
            assert_eq!(row.len(), 3, "one entry per x value");
            for l in row {
                let l = l.as_u64().expect("integer");
                assert!((1..=6).contains(&l), "length {l} outside 1..=steps");
            }
        }
        assert_eq!(c["params"]["seed"], 2);
        assert_eq!(c["params"]["steps"], 6);
    }
    // the approximate run takes the flags given; the exact one is exact-paper's, with the
    // horizon given (system, cost, gamma and horizon apply to both)
    let approx = &controllers[0]["params"];
    assert_eq!(approx["controller"], "approx");
    assert_eq!(approx["samples"], 24);
    assert_eq!(approx["horizon"], 40);
    let exact = &controllers[1]["params"];
    assert_eq!(exact["controller"], "exact");
    assert_eq!(exact["preset"], "exact-paper");
    assert_eq!(exact["horizon"], 40);
    assert_eq!(exact["samples"], 200);
    assert_eq!(exact["gamma"], 0.5);
    assert_eq!(exact["optimizer"], "paper");
}

#[test]
fn every_cell_is_the_episode_from_its_state() {
    let steps = 25;
    let params = quick_params(3, Some([0.1, 0.0, 0.0, 0.0]));
    let grid = edge_grid(Grid::base_of(&params).to_array());
    let map = Basin::compute(
        &basin::controllers(&params),
        grid,
        steps,
        &|_, _| {},
        &Cancel::NEVER,
    )
    .expect("basin");
    assert_eq!(map.maps.len(), 2);
    let mut seen = std::collections::BTreeSet::new();
    for (row, ys) in grid.y.values().iter().enumerate() {
        for (col, xs) in grid.x.values().iter().enumerate() {
            let state = grid.state(col, row);
            assert_eq!(state, [0.1, 0.0, *xs, *ys]);
            let single = |p: &Params| {
                Params {
                    state: Some(state),
                    ..p.clone()
                }
                .run_episode(steps)
                .expect("episode")
                .steps()
            };
            let approx = Params {
                controller: ControllerKind::Approx,
                ..params.clone()
            };
            assert_eq!(
                map.maps[0].lengths[row][col],
                single(&approx),
                "approx at {state:?}"
            );
            assert_eq!(
                map.maps[1].lengths[row][col],
                single(&exact_counterpart(&params)),
                "exact at {state:?}"
            );
            seen.insert(map.maps[0].lengths[row][col]);
            seen.insert(map.maps[1].lengths[row][col]);
        }
    }
    // the grid crosses the basin's edge: early falls and full runs both occur
    assert!(seen.contains(&steps), "{seen:?}");
    assert!(seen.iter().any(|&l| l < steps), "{seen:?}");
}

#[test]
fn cells_agree_with_the_command_line_episode() {
    // `--state <cell> --seed S --steps K` for both controllers, as a user would check a cell
    let doc = run_json(
        &[
            &[
                "--figure",
                "basin",
                "--basin-x",
                "theta:-0.18:0.18",
                "--basin-y",
            ][..],
            &[
                "theta_dot:-1.5:1.5",
                "--cells",
                "3x2",
                "--steps",
                "25",
                "--seed",
                "5",
            ],
            &QUICK,
            &["--json", "-"],
        ]
        .concat(),
    );
    let xs = doc["axes"][0]["values"].as_array().expect("x").clone();
    let ys = doc["axes"][1]["values"].as_array().expect("y").clone();
    for (row, col) in [(0, 0), (0, 1), (1, 2)] {
        let state = format!("0,0,{},{}", xs[col], ys[row]);
        let base = [
            "--state", &state, "--seed", "5", "--steps", "25", "--json", "-",
        ];
        let approx = run_json(&[&base[..], &QUICK].concat());
        let exact = run_json(&[&base[..], &["--preset", "exact-paper"]].concat());
        for (i, single) in [approx, exact].iter().enumerate() {
            let length = single["trajectory"].as_array().expect("trajectory").len();
            assert_eq!(
                doc["controllers"][i]["lengths"][row][col].as_u64(),
                Some(length as u64),
                "{} at {state}",
                doc["controllers"][i]["name"]
            );
        }
    }
}

#[test]
fn the_same_maps_on_one_and_four_threads() {
    let params = quick_params(1, None);
    let grid = edge_grid([0.0; 4]);
    let on = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("pool")
            .install(|| {
                Basin::compute(
                    &basin::controllers(&params),
                    grid,
                    20,
                    &|_, _| {},
                    &Cancel::NEVER,
                )
                .expect("basin")
            })
    };
    assert_eq!(on(1), on(4));
}

#[test]
fn progress_counts_every_cell_and_cancel_stops() {
    let params = quick_params(0, None);
    let grid = edge_grid([0.0; 4]);
    let seen = std::sync::Mutex::new(Vec::new());
    Basin::compute(
        &basin::controllers(&params),
        grid,
        3,
        &|done, total| seen.lock().unwrap().push((done, total)),
        &Cancel::NEVER,
    )
    .expect("basin");
    let mut seen = seen.into_inner().unwrap();
    seen.sort();
    let expected: Vec<(usize, usize)> = (1..=12).map(|d| (d, 12)).collect();
    assert_eq!(seen, expected, "both controllers' 6 cells, each once");
    let result = Basin::compute(
        &basin::controllers(&params),
        grid,
        3,
        &|_, _| {},
        &Cancel::cancelled(),
    );
    assert_eq!(result, Err(scorelife::analysis::Error::Cancelled));
}

#[test]
fn svg_has_both_maps_their_fractions_and_a_colour_bar() {
    let params = quick_params(0, None);
    let grid = edge_grid([0.0; 4]);
    let map = Basin::compute(
        &basin::controllers(&params),
        grid,
        25,
        &|_, _| {},
        &Cancel::NEVER,
    )
    .expect("basin");
    let theme = Theme::builtin("light").expect("light");
    let text = svg::render_sheet(&map.sheet(), &theme, 1000, 600).expect("svg");
    let doc = roxmltree::Document::parse(&text).expect("valid XML");
    let texts: Vec<String> = doc
        .descendants()
        .filter(|n| n.has_tag_name("text"))
        .filter_map(|n| n.text().map(|t| t.trim().to_string()))
        .collect();
    for (i, name) in ["approximate controller", "exact controller"]
        .iter()
        .enumerate()
    {
        let reaching = map.maps[i].successes();
        let title = format!("{name}: {reaching}/6 cells reach 25");
        assert!(
            texts.iter().any(|t| t.starts_with(&title)),
            "{title} in {texts:?}"
        );
    }
    assert!(texts.iter().any(|t| t.contains("reset box")));
    assert_eq!(
        texts
            .iter()
            .filter(|t| *t == "episode length (steps)")
            .count(),
        2,
        "a colour bar per map"
    );
    assert!(texts.iter().any(|t| t == "θ̇ (rad/s)") && texts.iter().any(|t| t == "θ (rad)"));
    // the lowest and highest colours of the scale are both used by the bars
    let fills: Vec<String> = doc
        .descendants()
        .filter(|n| n.has_tag_name("rect"))
        .filter_map(|n| n.attribute("fill").map(str::to_uppercase))
        .collect();
    let hex = |c: scorelife::present::theme::Color| {
        let (r, g, b) = c.rgb();
        format!("#{r:02X}{g:02X}{b:02X}")
    };
    for end in [0.0, 1.0] {
        let colour = hex(theme.heat(end));
        assert!(fills.contains(&colour), "{colour} among the rects");
    }
    // 6 cells a map plus the bars' strips
    assert!(fills.len() >= 2 * 6 + 2 * 32, "{} rects", fills.len());
}

#[test]
fn bad_basin_flags_are_one_line_errors_and_write_nothing() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("basin.svg");
    let out = out.to_str().expect("utf-8");
    let cases: [(&[&str], &str); 14] = [
        (
            &["--figure", "basin", "--basin-x", "phi:-1:1"],
            "--basin-x phi:-1:1: expected VAR:LO:HI",
        ),
        (
            &["--figure", "basin", "--basin-y", "theta:1:1"],
            "--basin-y theta:1:1: expected",
        ),
        (
            &["--figure", "basin", "--basin-y", "theta:0.2:-0.2"],
            "--basin-y theta:0.2:-0.2",
        ),
        (
            &["--figure", "basin", "--basin-x", "x:nan:1"],
            "--basin-x x:nan:1",
        ),
        (
            &["--figure", "basin", "--basin-x", "x:-inf:1"],
            "--basin-x x:-inf:1",
        ),
        (&["--figure", "basin", "--basin-x", "x:0"], "--basin-x x:0"),
        (
            &["--figure", "basin", "--cells", "1x21"],
            "--cells 1x21: expected WxH, each an integer in 2..=200",
        ),
        (
            &["--figure", "basin", "--cells", "21x201"],
            "--cells 21x201",
        ),
        (&["--figure", "basin", "--cells", "21"], "--cells 21"),
        (&["--figure", "basin", "--cells", "-3x4"], "--cells -3x4"),
        (
            &["--basin-x", "x:-1:1"],
            "--basin-x x:-1:1: expected --figure basin beside it",
        ),
        (
            &["--figure", "episodes", "--cells", "5x5"],
            "--cells 5x5: expected --figure basin beside it",
        ),
        (
            &[
                "--figure",
                "basin",
                "--basin-x",
                "theta:-1:1",
                "--basin-y",
                "theta:-1:1",
            ],
            "--basin-y theta: expected another variable",
        ),
        (
            &[
                "--figure",
                "basin",
                "--basin-y",
                "x_dot:-1:1",
                "--state",
                "0,0,0",
            ],
            "--state",
        ),
    ];
    for (args, message) in cases {
        let output = bin()
            .args(args)
            .args(["--export", out])
            .output()
            .expect("run");
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert_eq!(output.status.code(), Some(2), "{args:?}: {stderr}");
        assert!(stderr.contains(message), "{args:?}: {stderr}");
        assert_eq!(stderr.lines().count(), 1, "{args:?}: one line: {stderr}");
        assert!(!std::path::Path::new(out).exists(), "{args:?} wrote a file");
    }
    // a basin flag with no output at all, and --figure basin without a target
    let output = bin()
        .args(["--cells", "5x5", "--json", "-"])
        .output()
        .expect("run");
    assert_eq!(output.status.code(), Some(2));
    assert!(output.stdout.is_empty());
    let output = bin().args(["--figure", "basin"]).output().expect("run");
    assert_eq!(output.status.code(), Some(2));
    assert!(
        String::from_utf8_lossy(&output.stderr)
            .contains("--figure basin: expected --export FILE.svg or --json FILE beside it")
    );
}

#[test]
fn axis_values_and_cells() {
    let axis = GridAxis {
        var: X,
        lo: -0.3,
        hi: 0.7,
        cells: 11,
    };
    let values = axis.values();
    assert_eq!(values.len(), 11);
    assert_eq!(values[0], -0.3);
    assert_eq!(values[10], 0.7);
    assert_eq!(values[3], -0.3 + 1.0 * 3.0 / 10.0);
    let grid = Grid::default();
    assert_eq!((grid.x.cells, grid.y.cells), (21, 21));
    assert_eq!(grid.states().len(), 441);
    // row-major, y outer: the second state moves along x
    let states = grid.states();
    assert_eq!(states[1], grid.state(1, 0));
    assert_eq!(states[21], grid.state(0, 1));
    assert_eq!(grid.cell_of(&grid.state(4, 7)), Some((7, 4)));
    assert_eq!(grid.cell_of(&[0.0, 0.0, 0.0, 0.0]), Some((10, 10)));
    assert_eq!(grid.cell_of(&[0.0, 0.0, 0.5, 0.0]), None);
    assert_eq!(
        GridAxis::parse_range(SystemId::CartPole, "theta_dot:-2:2.5"),
        Ok((THETA_DOT, -2.0, 2.5))
    );
    assert!(GridAxis::parse_range(SystemId::CartPole, "theta:2:-2").is_err());
    assert_eq!(basin::episode_steps(&Params::default(), 0), 500);
    assert_eq!(basin::episode_steps(&Params::default(), 900), 500);
    assert_eq!(basin::episode_steps(&Params::default(), 30), 30);
}

#[test]
fn the_heat_scale_comes_from_the_theme() {
    use scorelife::present::theme::{Ansi, Color};
    let light = Theme::builtin("light").expect("light");
    assert_eq!(light.heat(0.0), light.heat[0]);
    assert_eq!(light.heat(1.0), *light.heat.last().expect("stops"));
    assert_eq!(light.heat(-3.0), light.heat(0.0), "clamped");
    // halfway between two RGB stops is their mean
    let two = Theme {
        heat: vec![Color::Rgb(0, 100, 200), Color::Rgb(100, 200, 0)],
        ..light.clone()
    };
    assert_eq!(two.heat(0.5), Color::Rgb(50, 150, 100));
    // a 16-colour theme snaps to its nearest stop
    let ansi = Theme::builtin("ansi").expect("ansi");
    assert_eq!(ansi.heat(0.0), Color::Ansi(Ansi::Red));
    assert_eq!(ansi.heat(1.0), Color::Ansi(Ansi::LightGreen));
    assert!(ansi.heat.contains(&ansi.heat(0.37)));
    // a theme file without `heat` gets viridis; one stop is an error naming the key
    let text = include_str!("../../themes/light.toml");
    let without: String = text
        .lines()
        .filter(|l| !l.starts_with("heat"))
        .map(|l| format!("{l}\n"))
        .collect();
    let parsed = Theme::parse("mine.toml", &without).expect("parses");
    assert_eq!(parsed.heat, scorelife::present::theme::viridis());
    let one = format!("{without}heat = [\"#000000\"]\n");
    let error = Theme::parse("mine.toml", &one)
        .expect_err("one stop")
        .to_string();
    assert!(
        error.contains("heat") && error.contains("two or more"),
        "{error}"
    );
}

#[test]
fn a_basin_map_writes_each_episodes_return_beside_its_length() {
    // the pendulum, where a return is not minus a length
    let out = bin()
        .args([
            "--system",
            "Pendulum-v1",
            "--figure",
            "basin",
            "--cells",
            "3x2",
        ])
        .args([
            "--steps",
            "15",
            "--order",
            "3",
            "--samples",
            "20",
            "--json",
            "-",
        ])
        .output()
        .expect("run");
    crate::common::assert_success(&out);
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).expect("json");
    let axes = doc["axes"].as_array().expect("axes");
    let (xs, ys) = (axes[0]["values"].clone(), axes[1]["values"].clone());
    for controller in doc["controllers"].as_array().expect("controllers") {
        let returns = controller["returns"].as_array().expect("returns");
        let lengths = controller["lengths"].as_array().expect("lengths");
        assert_eq!(returns.len(), 2);
        for (row, cells) in returns.iter().enumerate() {
            for (col, r) in cells.as_array().expect("row").iter().enumerate() {
                // the return of the episode `--state` x,y runs on its own, to the bit
                let state = format!("{},{}", xs[col], ys[row]);
                let params = &controller["params"];
                let single = crate::common::json(&[
                    "--system",
                    "Pendulum-v1",
                    "--state",
                    &state,
                    "--controller",
                    params["controller"].as_str().expect("controller"),
                    "--preset",
                    params["preset"].as_str().expect("preset"),
                    "--order",
                    &params["order"].to_string(),
                    "--replan",
                    &params["replan"].to_string(),
                    "--optimizer",
                    params["optimizer"].as_str().expect("optimizer"),
                    "--samples",
                    &params["samples"].to_string(),
                    "--steps",
                    "15",
                ]);
                let trajectory = single["trajectory"].as_array().expect("trajectory");
                let reward = trajectory
                    .iter()
                    .fold(0.0, |sum, t| sum + -t["cost"].as_f64().expect("cost"));
                assert_eq!(r.as_f64(), Some(reward), "{state}");
                assert!(reward < 0.0, "{state}");
                assert_eq!(lengths[row][col].as_u64(), Some(trajectory.len() as u64));
            }
        }
    }
}
