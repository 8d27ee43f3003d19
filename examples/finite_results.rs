//! The finite-systems table of docs/systems.md: dynamic programming's pi* beside the paper's
//! two presets and the exact controller with the true minimum, on Taxi-v4 from reset seeds
//! 0..19 and on CliffWalking-v1 from its fixed start and four other states (its reset is
//! always the start): mean return, mean length and the goal reached (the episode
//! terminated), and how many episodes matched DP's return.
//!
//! `cargo run --release --example finite_results` prints the tables as Markdown, then each
//! row's lengths and returns per episode (what `engine/tests/it/results.rs` checks).

use rayon::prelude::*;
use scorelife::engine::control::Optimizer;
use scorelife::engine::coords::Coords;
use scorelife::engine::params::{ControllerKind, Params, Preset};
use scorelife::engine::systems::SystemId;

/// The rows of a table: a name and the parameters of its episodes.
fn rows(system: SystemId) -> Vec<(String, Params)> {
    let approx = Preset::ApproxPaper.params_on(system);
    let exact = Preset::ExactPaper.params_on(system);
    let (order, replan) = (exact.order, exact.replan);
    vec![
        (
            "dp (value iteration's π*, γ 0.8)".to_string(),
            Params {
                controller: ControllerKind::Dp,
                ..approx.clone()
            },
        ),
        (
            format!(
                "approx-paper (γ {}, H {}, degree 2, 200 samples)",
                approx.gamma, approx.horizon
            ),
            approx,
        ),
        (
            format!(
                "exact-paper (γ {}, H {}, order {order}, replan {replan}, optimizer paper)",
                exact.gamma, exact.horizon
            ),
            exact.clone(),
        ),
        (
            "exact, optimizer global".to_string(),
            Params {
                optimizer: Optimizer::Global,
                ..exact
            },
        ),
    ]
}

/// The episodes of a table: Taxi's seeds 0..19; CliffWalking's start and four states.
pub fn starts(system: SystemId) -> Vec<(u64, Option<Coords>)> {
    match system {
        SystemId::CliffWalking => [36.0, 24.0, 12.0, 0.0, 35.0]
            .into_iter()
            .map(|s| (0, Some(Coords::of([s]))))
            .collect(),
        _ => (0..20).map(|seed| (seed, None)).collect(),
    }
}

/// Each episode's (length, return, goal reached) under these parameters.
pub fn episodes(system: SystemId, params: &Params) -> Vec<(usize, f64, bool)> {
    starts(system)
        .into_par_iter()
        .map(|(seed, state)| {
            let params = Params {
                seed,
                state,
                ..params.clone()
            };
            let episode = params.run_episode(usize::MAX).expect("episode");
            (episode.steps(), episode.reward(), episode.succeeded())
        })
        .collect()
}

fn main() {
    let mut details = Vec::new();
    for system in [SystemId::CliffWalking, SystemId::Taxi] {
        println!("\n{}\n", system.id());
        println!("| controller | mean return | mean length | goal reached | DP's return |");
        println!("|---|---|---|---|---|");
        let mut optimum = Vec::new();
        for (i, (name, params)) in rows(system).into_iter().enumerate() {
            let runs = episodes(system, &params);
            if i == 0 {
                optimum = runs.iter().map(|r| r.1).collect();
            }
            let n = runs.len() as f64;
            let mean_return = runs.iter().map(|r| r.1).sum::<f64>() / n;
            let mean_length = runs.iter().map(|r| r.0).sum::<usize>() as f64 / n;
            let goals = runs.iter().filter(|r| r.2).count();
            let matched = runs
                .iter()
                .zip(&optimum)
                .filter(|(r, o)| r.1 == **o)
                .count();
            println!(
                "| {name} | {mean_return:.1} | {mean_length:.1} | {goals}/{} | {matched}/{} |",
                runs.len(),
                runs.len()
            );
            let lengths: Vec<usize> = runs.iter().map(|r| r.0).collect();
            let returns: Vec<String> = runs.iter().map(|r| format!("{:?}", r.1)).collect();
            details.push(format!(
                "{} / {name}\n  lengths {lengths:?}\n  returns [{}]",
                system.id(),
                returns.join(", ")
            ));
        }
    }
    println!();
    for d in details {
        println!("{d}");
    }
}
