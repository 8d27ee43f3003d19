//! The results tables of docs/systems.md as a regression test. The `global` rows use no random
//! numbers, so their episode lengths are exact; the approximate controller must balance the
//! full 500 steps from at least 16 of the seeds 0..19.

use scorelife_engine::control::Optimizer;
use scorelife_engine::params::{Params, Preset};
use scorelife_engine::systems::{SystemId, cartpole};

fn lengths(base: &Params) -> Vec<usize> {
    (0..20)
        .map(|seed| {
            let params = Params {
                seed,
                ..base.clone()
            };
            let episode = params.run_episode(usize::MAX).expect("episode");
            episode.steps()
        })
        .collect()
}

fn global(replan: usize) -> Params {
    Params {
        optimizer: Optimizer::Global,
        replan,
        ..Preset::ExactPaper.params()
    }
}

#[test]
fn exact_global_replan_10_lengths_are_the_tables() {
    let expected = [
        50, 200, 106, 94, 92, 277, 174, 209, 237, 82, 82, 214, 80, 207, 81, 220, 65, 170, 241, 500,
    ];
    assert_eq!(lengths(&global(10)), expected);
}

#[test]
fn exact_global_replan_1_lengths_are_the_tables() {
    let expected = [
        52, 89, 109, 108, 62, 316, 284, 77, 111, 116, 134, 243, 83, 67, 208, 128, 67, 178, 118, 114,
    ];
    assert_eq!(lengths(&global(1)), expected);
}

/// The paper's four forces under the exact controller with the true minimum: the presets'
/// order for M = 4 (5) and replanning every 5 steps; no random numbers, so exact lengths.
#[test]
fn exact_global_four_forces_lengths_are_the_tables() {
    let four = cartpole::forces(&[-10.0, -5.0, 5.0, 10.0]).expect("the paper's forces");
    let params = Params {
        optimizer: Optimizer::Global,
        ..Preset::ExactPaper.params().with_actions(four)
    };
    assert_eq!((params.order, params.replan), (5, 5));
    let expected = [
        42, 63, 104, 125, 87, 94, 66, 102, 80, 76, 135, 79, 52, 92, 192, 57, 45, 64, 56, 58,
    ];
    assert_eq!(lengths(&params), expected);
}

#[test]
fn approx_paper_balances_500_steps_from_at_least_16_of_20_seeds() {
    let lengths = lengths(&Preset::ApproxPaper.params());
    let full = lengths.iter().filter(|&&n| n == 500).count();
    assert!(full >= 16, "{full}/20 reach 500: {lengths:?}");
}

/// One classic-control row of docs/systems.md: each seed's (length, return, success).
fn classic_runs(params: &Params, seeds: std::ops::Range<u64>) -> Vec<(usize, f64, bool)> {
    seeds
        .map(|seed| {
            let params = Params {
                seed,
                ..params.clone()
            };
            let episode = params.run_episode(usize::MAX).expect("episode");
            (episode.steps(), episode.reward(), episode.succeeded())
        })
        .collect()
}

/// A row's cells as docs/systems.md prints them: mean return, mean length, successes.
fn cells(runs: &[(usize, f64, bool)]) -> (String, String, usize) {
    let n = runs.len() as f64;
    let mean_return = runs.iter().map(|r| r.1).sum::<f64>() / n;
    let mean_length = runs.iter().map(|r| r.0).sum::<usize>() as f64 / n;
    let successes = runs.iter().filter(|r| r.2).count();
    (
        format!("{mean_return:.1}"),
        format!("{mean_length:.1}"),
        successes,
    )
}

/// Checks a row's first seeds against their returns (to the bit), lengths and successes.
fn check_seeds(runs: &[(usize, f64, bool)], returns: &[f64], lengths: &[usize], success: &[bool]) {
    for (i, run) in runs.iter().enumerate() {
        assert_eq!(run.1.to_bits(), returns[i].to_bits(), "seed {i}: {runs:?}");
        assert_eq!(
            (run.0, run.2),
            (lengths[i], success[i]),
            "seed {i}: {runs:?}"
        );
    }
}

fn classic_global(system: SystemId) -> Params {
    Params {
        optimizer: Optimizer::Global,
        ..Preset::ExactPaper.params_on(system)
    }
}

#[test]
fn pendulum_exact_rows_are_the_tables() {
    let exact = Preset::ExactPaper.params_on(SystemId::Pendulum);
    let runs = classic_runs(&exact, 0..20);
    assert_eq!(cells(&runs), ("-1364.6".into(), "200.0".into(), 0));
    let runs = classic_runs(&classic_global(SystemId::Pendulum), 0..20);
    assert_eq!(cells(&runs), ("-1107.9".into(), "200.0".into(), 3));
    let held: Vec<u64> = (0..20).filter(|&s| runs[s as usize].2).collect();
    assert_eq!(held, [1, 6, 16]);
}

/// The approximate rows and the longer lookahead, on their first seeds (all 20 take
/// minutes in the dev profile; `cargo run --release --example classic_results` runs them).
#[test]
fn pendulum_approx_and_lookahead_rows_begin_as_the_tables() {
    let approx = Preset::ApproxPaper.params_on(SystemId::Pendulum);
    check_seeds(
        &classic_runs(&approx, 0..4),
        &[
            -272.3399535134899,
            -2.0147401493272463,
            -271.9030146045599,
            -1499.632672736765,
        ],
        &[200; 4],
        &[true, true, true, false],
    );
    let lookahead = Params {
        gamma: 0.95,
        replan: 2,
        ..classic_global(SystemId::Pendulum)
    };
    check_seeds(
        &classic_runs(&lookahead, 0..3),
        &[-365.00980616221347, -274.77745923364444, -395.5097097627728],
        &[200; 3],
        &[false; 3],
    );
}

#[test]
fn mountaincar_rows_are_the_tables() {
    let exact = Preset::ExactPaper.params_on(SystemId::MountainCar);
    assert_eq!(
        cells(&classic_runs(&exact, 0..20)),
        ("-200.0".into(), "200.0".into(), 0)
    );
    let global = classic_global(SystemId::MountainCar);
    let runs = classic_runs(&global, 0..20);
    assert_eq!(cells(&runs), ("-160.1".into(), "160.1".into(), 7));
    let lengths: Vec<usize> = runs.iter().map(|r| r.0).collect();
    assert_eq!(
        lengths,
        [
            200, 200, 200, 200, 84, 88, 200, 200, 200, 86, 84, 200, 200, 86, 87, 200, 200, 87, 200,
            200
        ]
    );
    let far = Params {
        gamma: 0.99,
        horizon: 200,
        ..global
    };
    let runs = classic_runs(&far, 0..20);
    assert_eq!(cells(&runs), ("-147.0".into(), "147.0".into(), 10));
    // the reward is -1 a step: a return is minus the length
    assert!(
        runs.iter()
            .all(|r| r.1 == -(r.0 as f64) && r.2 == (r.0 < 200))
    );
    let approx = Preset::ApproxPaper.params_on(SystemId::MountainCar);
    check_seeds(
        &classic_runs(&approx, 0..3),
        &[-200.0; 3],
        &[200; 3],
        &[false; 3],
    );
}

/// The acrobot's exact rows on their first seeds: the hanging acrobot never gets its tip
/// above the line, so each episode runs to the limit at -1 a step.
#[test]
fn acrobot_exact_rows_begin_as_the_tables() {
    let exact = Preset::ExactPaper.params_on(SystemId::Acrobot);
    check_seeds(&classic_runs(&exact, 0..1), &[-500.0], &[500], &[false]);
    let global = classic_global(SystemId::Acrobot);
    check_seeds(
        &classic_runs(&global, 0..2),
        &[-500.0; 2],
        &[500; 2],
        &[false; 2],
    );
}

/// The finite-systems table of docs/systems.md (examples/finite_results.rs): each episode's
/// length and return from CliffWalking's start and four states, or from Taxi's seeds 0..19.
fn finite_runs(params: &Params, starts: &[(u64, Option<f64>)]) -> (Vec<usize>, Vec<f64>) {
    starts
        .iter()
        .map(|&(seed, state)| {
            let params = Params {
                seed,
                state: state.map(|s| scorelife_engine::coords::Coords::of([s])),
                ..params.clone()
            };
            let episode = params.run_episode(usize::MAX).expect("episode");
            (episode.steps(), episode.reward())
        })
        .unzip()
}

fn finite_rows(system: SystemId) -> [Params; 4] {
    use scorelife_engine::params::ControllerKind;
    let approx = Preset::ApproxPaper.params_on(system);
    let exact = Preset::ExactPaper.params_on(system);
    [
        Params {
            controller: ControllerKind::Dp,
            ..approx.clone()
        },
        approx,
        exact.clone(),
        Params {
            optimizer: Optimizer::Global,
            ..exact
        },
    ]
}

#[test]
fn cliffwalking_rows_are_the_table() {
    let starts: Vec<(u64, Option<f64>)> = [36.0, 24.0, 12.0, 0.0, 35.0]
        .into_iter()
        .map(|s| (0, Some(s)))
        .collect();
    let [dp, approx, exact, global] = finite_rows(SystemId::CliffWalking);
    // pi* walks the shortest safe path: a return of minus its length
    assert_eq!(
        finite_runs(&dp, &starts),
        (
            vec![13, 12, 13, 14, 1],
            vec![-13.0, -12.0, -13.0, -14.0, -1.0]
        )
    );
    assert_eq!(
        finite_runs(&approx, &starts),
        (vec![500; 5], vec![-500.0; 5])
    );
    assert_eq!(
        finite_runs(&exact, &starts),
        (vec![500; 5], vec![-995.0; 5])
    );
    assert_eq!(
        finite_runs(&global, &starts),
        (
            vec![500, 500, 500, 500, 1],
            vec![-500.0, -500.0, -500.0, -500.0, -1.0]
        )
    );
}

#[test]
fn taxi_rows_are_the_table() {
    let starts: Vec<(u64, Option<f64>)> = (0..20).map(|seed| (seed, None)).collect();
    let [dp, approx, _exact, global] = finite_rows(SystemId::Taxi);
    let (lengths, returns) = finite_runs(&dp, &starts);
    assert_eq!(
        lengths,
        [
            15, 12, 10, 12, 13, 10, 10, 11, 15, 15, 7, 16, 16, 15, 16, 15, 15, 11, 13, 8
        ]
    );
    // -1 a step and +20 for the delivery: 21 minus the length
    assert!(
        lengths
            .iter()
            .zip(&returns)
            .all(|(&l, &r)| r == 21.0 - l as f64)
    );
    assert_eq!(
        finite_runs(&global, &starts),
        (vec![200; 20], vec![-200.0; 20])
    );
    // approx-paper: the first seeds (the exact-paper row is not checked: 20 long episodes)
    assert_eq!(
        finite_runs(&approx, &starts[3..6]),
        (vec![29, 200, 31], vec![-8.0, -200.0, -10.0])
    );
}
