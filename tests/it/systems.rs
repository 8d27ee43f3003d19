//! Every system is itself everywhere: its parameters survive `--json` then `--params` and a
//! typed value; its basin maps count success by its own task's rule; no match on systems
//! lets one fall into another's arm.

use crate::common::bin;
use scorelife::analysis::basin::{Basin, Cancel, Grid, GridAxis};
use scorelife::command::cli::{Cli, PARAMS_FLAGS};
use scorelife::engine::coords::Coords;
use scorelife::engine::params::{Params, Preset};
use scorelife::engine::systems::SystemId;
use scorelife::engine::systems::pendulum::angle_normalize;
use std::path::Path;

/// Small settings on `system`: a few nodes and samples, short rollouts.
fn small_on(system: SystemId) -> Params {
    let mut params = Preset::ApproxPaper.params_on(system);
    params.order = 2;
    params.replan = 2;
    params.samples = 12;
    params.horizon = 20;
    params
}

fn write_json(path: &Path, args: &[&str]) -> Vec<u8> {
    let path = path.to_str().expect("utf-8 path");
    let out = bin()
        .args(args)
        .args(["--json", path])
        .output()
        .expect("run");
    crate::common::assert_success(&out);
    std::fs::read(path).expect("written")
}

#[test]
fn json_then_params_is_the_same_document_on_every_system() {
    let dir = tempfile::tempdir().expect("temp dir");
    for system in SystemId::ALL {
        let args = [
            "--system",
            system.id(),
            "--order",
            "2",
            "--samples",
            "12",
            "--horizon",
            "20",
            "--steps",
            "3",
            "--seed",
            "5",
        ];
        let first = dir.path().join(format!("{}-first.json", system.id()));
        let again = dir.path().join(format!("{}-again.json", system.id()));
        let before = write_json(&first, &args);
        let after = write_json(&again, &["--params", first.to_str().expect("utf-8")]);
        assert!(
            before == after,
            "{}: the documents differ:\n{}\n{}",
            system.id(),
            String::from_utf8_lossy(&before),
            String::from_utf8_lossy(&after)
        );
    }
}

#[test]
fn a_typed_value_is_taken_on_every_system() {
    let keep: Vec<&str> = PARAMS_FLAGS.into_iter().filter(|k| *k != "steps").collect();
    for system in SystemId::ALL {
        let params = small_on(system);
        for (flag, text) in [("gamma", "0.7"), ("seed", "9"), ("horizon", "15")] {
            let next = Cli::params_with(&params, &keep, flag, text)
                .unwrap_or_else(|e| panic!("{} {flag} {text}: {e}", system.id()));
            let expected = match flag {
                "gamma" => Params {
                    gamma: 0.7,
                    ..params.clone()
                },
                "seed" => Params {
                    seed: 9,
                    ..params.clone()
                },
                _ => Params {
                    horizon: 15,
                    ..params.clone()
                },
            };
            assert_eq!(next, expected, "{} {flag} {text}", system.id());
        }
        // a preset typed anew keeps the system and its own actions
        let next = Cli::params_with(
            &params,
            &["system", "actions", "state", "seed"],
            "preset",
            "exact-paper",
        )
        .unwrap_or_else(|e| panic!("{} preset: {e}", system.id()));
        assert_eq!(next.system, system);
        assert_eq!(next.actions, system.default_actions());
    }
}

/// The task's rule, written out here apart from the engine's: the cart-pole's episode
/// lasts to the cap; the pendulum is within 0.2 rad of upright (normalised) in each of its
/// last 50 states, an episode of fewer than 50 steps failing; a frozen lake ends its
/// episode with reward 1 (at the goal, not in a hole); every other system ends its episode
/// (terminates) on or before the cap.
fn task_done(params: &Params, state: Coords, cap: usize) -> bool {
    let episode = Params {
        state: Some(state),
        ..params.clone()
    }
    .run_episode(cap)
    .expect("episode");
    match params.system {
        SystemId::CartPole => episode.steps() == cap,
        SystemId::Pendulum => {
            let states: Vec<&Coords> = episode.states().collect();
            episode.steps() >= 50
                && states[states.len() - 50..]
                    .iter()
                    .all(|s| angle_normalize(s[0]).abs() <= 0.2)
        }
        SystemId::FrozenLake | SystemId::FrozenLake8x8 => {
            episode.terminated && episode.trajectory.last().is_some_and(|t| t.reward == 1.0)
        }
        SystemId::MountainCar
        | SystemId::Acrobot
        | SystemId::CliffWalking
        | SystemId::Taxi
        | SystemId::CliffWalkingSlippery => episode.terminated && episode.steps() <= cap,
    }
}

/// A small grid on each system: around upright for the pendulum (so that some cells may
/// hold it), near the flag for the car, the board for the finite systems.
fn grid_on(system: SystemId, params: &Params) -> Grid {
    let mut grid = Grid {
        base: Grid::base_of(params),
        ..Grid::of(system)
    };
    if system.is_finite() {
        return grid;
    }
    let narrow = |axis: GridAxis, lo: f64, hi: f64| GridAxis {
        lo,
        hi,
        cells: 2,
        ..axis
    };
    let (x, y) = match system {
        SystemId::Pendulum => ((-0.05, 0.05), (-0.1, 0.1)),
        SystemId::MountainCar => ((0.3, 0.45), (0.0, 0.05)),
        SystemId::CartPole
        | SystemId::Acrobot
        | SystemId::CliffWalking
        | SystemId::Taxi
        | SystemId::FrozenLake
        | SystemId::FrozenLake8x8
        | SystemId::CliffWalkingSlippery => (
            (grid.x.lo / 4.0, grid.x.hi / 4.0),
            (grid.y.lo / 4.0, grid.y.hi / 4.0),
        ),
    };
    grid.x = narrow(grid.x, x.0, x.1);
    grid.y = narrow(grid.y, y.0, y.1);
    grid
}

#[test]
fn every_systems_basin_map_counts_success_by_its_tasks_rule() {
    for system in SystemId::ALL {
        let mut params = small_on(system);
        params.horizon = 10;
        // the pendulum needs 50 steps to be held at all
        let cap = if system == SystemId::Pendulum { 55 } else { 12 };
        let grid = grid_on(system, &params);
        let map = Basin::compute(
            &scorelife::analysis::basin::controllers(&params),
            grid,
            cap,
            &|_, _| {},
            &Cancel::NEVER,
        )
        .expect("map");
        let mut any = false;
        for m in &map.maps {
            for (row, successes) in m.success.iter().enumerate() {
                for (col, &success) in successes.iter().enumerate() {
                    let expected = task_done(&m.params, grid.state(col, row), cap);
                    assert_eq!(
                        success,
                        expected,
                        "{} {} cell ({col}, {row})",
                        system.id(),
                        m.name()
                    );
                    any |= success;
                }
            }
            assert_eq!(
                m.successes(),
                m.success.iter().flatten().filter(|&&s| s).count()
            );
        }
        // the maps' titles say what succeeded, in the system's words
        let sheet = map.sheet();
        let goal = scorelife::present::systems::success_words(system, cap);
        for panel in &sheet.panels {
            assert!(
                panel.title.contains(&goal),
                "{}: {}",
                system.id(),
                panel.title
            );
        }
        // each grid shows some success on the systems whose small map can have one
        if [SystemId::MountainCar, SystemId::CliffWalking].contains(&system) {
            assert!(any, "{}: no cell succeeded", system.id());
        }
    }
}

/// A match on systems written with `SystemId::` arms must name them all: a `_ =>` arm in
/// the same match would take a new system silently. Scans the crate's sources.
#[test]
fn no_match_on_systems_has_a_default_arm() {
    let mut offenders = Vec::new();
    for root in ["src", "engine/src"] {
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).join(root);
        for path in rust_files(&root) {
            let text = std::fs::read_to_string(&path).expect("source");
            let lines: Vec<&str> = text.lines().collect();
            for (i, line) in lines.iter().enumerate() {
                if !line.trim_start().starts_with("_ =>") {
                    continue;
                }
                let indent = line.len() - line.trim_start().len();
                // the arms before it at its own indentation, up to the match's opening
                let arms = lines[..i].iter().rev().take_while(|l| {
                    let t = l.trim_start();
                    t.is_empty() || l.len() - t.len() >= indent
                });
                if arms.into_iter().any(|l| {
                    let t = l.trim_start();
                    l.len() - t.len() == indent && t.contains("SystemId::")
                }) {
                    offenders.push(format!("{}:{}", path.display(), i + 1));
                }
            }
        }
    }
    assert!(
        offenders.is_empty(),
        "default arms on systems: {offenders:?}"
    );
}

fn rust_files(dir: &Path) -> Vec<std::path::PathBuf> {
    let mut files = Vec::new();
    for entry in std::fs::read_dir(dir).expect("folder").flatten() {
        let path = entry.path();
        if path.is_dir() {
            files.extend(rust_files(&path));
        } else if path.extension().is_some_and(|e| e == "rs") {
            files.push(path);
        }
    }
    files
}

#[test]
fn every_system_answers_for_itself() {
    for system in SystemId::ALL {
        let d = system.descriptor();
        assert_eq!(SystemId::parse(d.spec.id), Some(system));
        assert_eq!(system.default_q().len(), d.spec.dim(), "{}", system.id());
        let finite = system.is_finite();
        assert_eq!(d.reset_box.is_empty(), finite, "{}", system.id());
        if !finite {
            assert_eq!(d.reset_box.len(), d.spec.dim(), "{}", system.id());
            // every reset state lies in the reset box
            for seed in 0..20 {
                let state = system
                    .model(
                        system.default_actions(),
                        scorelife::engine::cost::Cost::Alive,
                        0.5,
                        1,
                    )
                    .reset(seed);
                for (v, r) in state.iter().zip(d.reset_box) {
                    assert!(
                        r.lo <= *v && *v <= r.hi,
                        "{} seed {seed}: {v} outside {}",
                        system.id(),
                        r.text
                    );
                }
            }
        }
        assert_eq!(system.basin_axes().is_none(), finite, "{}", system.id());
        assert!(d.step_cost > 0.0);
    }
    let names: std::collections::BTreeSet<&str> = SystemId::ALL
        .iter()
        .map(|s| scorelife::present::systems::name(*s))
        .collect();
    assert_eq!(names.len(), SystemId::ALL.len(), "each system its own name");
}

#[test]
fn figure_titles_name_each_systems_own_quantities_and_actions() {
    use scorelife::analysis::{FigureName, build};
    for system in SystemId::ALL {
        let params = small_on(system);
        let episodes = build(FigureName::Episodes, &params, 3).expect("episodes");
        let origin = build(FigureName::Origin, &params, 0).expect("origin");
        let titles: Vec<&str> = episodes
            .panels
            .iter()
            .chain(&origin.panels)
            .map(|p| p.title.as_str())
            .chain([origin.title.as_str()])
            .collect();
        let first = &scorelife::present::systems::quantities(system)[0];
        assert!(
            titles.iter().any(|t| t.contains(first.title)),
            "{}: {titles:?}",
            system.id()
        );
        for title in &titles {
            let cart = system == SystemId::CartPole;
            assert!(
                cart || !(title.contains("cart position") || title.contains("pole angle")),
                "{}: {title}",
                system.id()
            );
            assert!(
                cart || !title.contains("push") || system == SystemId::MountainCar,
                "{}: {title}",
                system.id()
            );
            // no empty unit left dangling, no index written as a real number
            assert!(!title.contains(" )"), "{}: {title}", system.id());
            assert!(
                !(system.is_finite() && title.contains(".0000")),
                "{}: {title}",
                system.id()
            );
        }
    }
}

/// A finite system's trajectory is one panel, its state's index, and its board stands
/// beside it, whole, on the smallest terminal too; a continuous system keeps its two panels.
#[test]
fn a_finite_system_shows_its_board_beside_one_index_panel() {
    use scorelife::present::systems;
    for system in SystemId::ALL {
        let quantities = systems::quantities(system);
        assert_eq!(
            quantities.len(),
            if system.is_finite() { 1 } else { 2 },
            "{}",
            system.id()
        );
        let titles: std::collections::BTreeSet<&str> = quantities.iter().map(|q| q.title).collect();
        assert_eq!(
            titles.len(),
            quantities.len(),
            "{}: a panel twice",
            system.id()
        );
        if !system.is_finite() {
            continue;
        }
        let app = crate::common::app(small_on(system));
        let drawing = systems::board_drawing(system, &app.episode().state);
        let (rows, _) = systems::board(&drawing);
        let line = |row: &Vec<(String, systems::Mark)>| -> String {
            row.iter().map(|(t, _)| t.as_str()).collect()
        };
        for (width, height) in [(132, 40), (80, 24)] {
            let screen = crate::common::screen(&app, width, height);
            assert_eq!(
                screen.matches("━ s · step").count(),
                1,
                "{} {width}x{height}: one index panel\n{screen}",
                system.id()
            );
            // every open row of the board, whole (a frame of walls may give way)
            for row in rows
                .iter()
                .filter(|r| r.iter().any(|(_, m)| *m != systems::Mark::Wall))
            {
                let text = line(row);
                assert!(
                    screen.contains(&text),
                    "{} {width}x{height}: {text:?}\n{screen}",
                    system.id()
                );
            }
        }
    }
}

/// Every system of the registry has its own presentation: its own name, reward, success
/// and action words; its own action set first among those the explorer cycles through;
/// letters and names for each of its actions where it has them; a drawing of its own kind
/// (a board exactly on the finite systems) and panels no other continuous system shares.
#[test]
fn every_system_has_its_own_presentation() {
    use scorelife::present::systems::{self, Drawing, presentation};
    use std::collections::BTreeSet;
    let distinct = |what: &str, words: Vec<String>| {
        let set: BTreeSet<&String> = words.iter().collect();
        assert_eq!(set.len(), words.len(), "{what} shared: {words:?}");
    };
    let each = |f: fn(SystemId) -> String| SystemId::ALL.into_iter().map(f).collect::<Vec<_>>();
    distinct("names", each(|s| systems::name(s).to_string()));
    distinct("rewards", each(|s| systems::reward_rule(s).to_string()));
    distinct("successes", each(|s| systems::success_words(s, 500)));
    distinct(
        "trajectory panels",
        SystemId::ALL
            .into_iter()
            .filter(|s| !s.is_finite())
            .flat_map(|s| systems::quantities(s).iter().map(|q| q.title.to_string()))
            .collect(),
    );
    for system in SystemId::ALL {
        let p = presentation(system);
        let own = system.default_actions();
        let count = own.as_slice().len();
        assert_eq!(
            p.action_sets.first().copied(),
            Some(own.as_slice()),
            "{}",
            system.id()
        );
        if let Some(letters) = p.action_letters {
            assert_eq!(letters.len(), count, "{}", system.id());
        }
        if let Some(names) = p.action_names {
            assert_eq!(names.len(), count, "{}", system.id());
        }
        let model = system.model(own, scorelife::engine::cost::Cost::Alive, 0.5, 1);
        let words: Vec<String> = (0..count as u8)
            .map(|a| systems::action_title(system, true, a, &model.action_label(a)))
            .collect();
        distinct(&format!("{} action words", system.id()), words);
        let state = model.reset(0);
        let drawing = systems::drawing(system, &state);
        assert_eq!(
            matches!(drawing, Drawing::Board(_)),
            system.is_finite(),
            "{}",
            system.id()
        );
        assert_eq!(p.board.is_some(), system.is_finite(), "{}", system.id());
        assert!(!p.quantities.is_empty(), "{}", system.id());
        for q in p.quantities {
            assert!(q.index < system.spec().dim(), "{} {}", system.id(), q.title);
        }
    }
}
