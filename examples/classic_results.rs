//! The classic-control results tables of docs/systems.md: for Pendulum-v1, MountainCar-v0 and
//! Acrobot-v1, 20 episodes each (reset seeds 0..19, to each system's time limit) under the
//! paper's two presets, the exact controller with the true minimum, and the settings beyond
//! them that the tables show: mean return, mean length and the task's own success
//! (`Episode::succeeded`).
//!
//! `cargo run --release --example classic_results [-- SYSTEM...]` prints the tables as
//! Markdown, then each row's lengths and returns per seed (what `engine/tests/it/results.rs`
//! checks). A row's 20 episodes run in parallel; each is deterministic.

use rayon::prelude::*;
use scorelife::engine::control::Optimizer;
use scorelife::engine::params::{Params, Preset};
use scorelife::engine::systems::SystemId;

/// The rows of one system's table: a name and the parameters of its episodes.
fn rows(system: SystemId) -> Vec<(String, Params)> {
    let approx = Preset::ApproxPaper.params_on(system);
    let exact = Preset::ExactPaper.params_on(system);
    let global = Params {
        optimizer: Optimizer::Global,
        ..exact.clone()
    };
    let (order, replan) = (exact.order, exact.replan);
    let mut rows = vec![
        (
            "approx-paper (reward, γ 0.8, H 200, degree 2, 200 samples)".to_string(),
            approx.clone(),
        ),
        (
            format!(
                "exact-paper (reward, γ 0.5, H 100, order {order}, replan {replan}, optimizer paper)"
            ),
            exact.clone(),
        ),
        ("exact, optimizer global".to_string(), global.clone()),
    ];
    let extra = |gamma: f64, horizon: usize, replan: usize| {
        (
            format!("exact, global, γ {gamma}, H {horizon}, replan {replan}"),
            Params {
                gamma,
                horizon,
                replan,
                ..global.clone()
            },
        )
    };
    match system {
        SystemId::Pendulum => {
            rows.push(extra(0.95, 100, 2));
            rows.push(extra(0.95, 200, 1));
        }
        SystemId::MountainCar => {
            rows.push(extra(0.99, 200, 6));
        }
        _ => {}
    }
    rows
}

/// Each seed's (length, return, success) under these parameters.
pub fn episodes(params: &Params) -> Vec<(usize, f64, bool)> {
    (0..20)
        .into_par_iter()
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

fn main() {
    let chosen: Vec<String> = std::env::args().skip(1).collect();
    let mut details = Vec::new();
    for system in [SystemId::Pendulum, SystemId::MountainCar, SystemId::Acrobot] {
        if !chosen.is_empty() && !chosen.iter().any(|c| c == system.id()) {
            continue;
        }
        println!("\n{}\n", system.id());
        println!("| setting | mean return | mean length | success |");
        println!("|---|---|---|---|");
        for (name, params) in rows(system) {
            let runs = episodes(&params);
            let n = runs.len() as f64;
            let mean_return = runs.iter().map(|r| r.1).sum::<f64>() / n;
            let mean_length = runs.iter().map(|r| r.0).sum::<usize>() as f64 / n;
            let successes = runs.iter().filter(|r| r.2).count();
            println!("| {name} | {mean_return:.1} | {mean_length:.1} | {successes}/20 |");
            let lengths: Vec<usize> = runs.iter().map(|r| r.0).collect();
            let returns: Vec<String> = runs.iter().map(|r| format!("{:?}", r.1)).collect();
            let success: Vec<bool> = runs.iter().map(|r| r.2).collect();
            details.push(format!(
                "{} / {name}\n  lengths {lengths:?}\n  returns [{}]\n  success {success:?}",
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
