//! The stochastic results table of docs/systems.md: on FrozenLake-v1, FrozenLake8x8-v1 and
//! CliffWalkingSlippery-v1, from gymnasium's reset with seeds 0..99 (each episode taking the
//! environment's draws of its seed), the success rate (the task's rule) and the mean return
//! (gymnasium's rewards summed) of dynamic programming's pi*, the bound controller with
//! replan 1 and 10, and the paper's two presets.
//!
//! `cargo run --release --example stochastic_results` prints the table as Markdown; name
//! systems to run only theirs, `--rows dp,bound1,bound10,approx,exact` for some rows only,
//! `--seeds N` for seeds 0..N-1 (100 by default; the seeds column says how many). The
//! bound controller with replan 1 is a stationary policy (one search a state, the first
//! digit of its l*): it runs as that policy, searched once a state, the same decisions.
//! Replan 10 searches anew every 10 steps from wherever the agent is, and takes long.

use rayon::prelude::*;
use scorelife::analysis::feedback::{Policy, replan_one_policy};
use scorelife::engine::control::Controller;
use scorelife::engine::params::{ControllerKind, Params, Preset};
use scorelife::engine::systems::SystemId;

/// The rows of a table: a name, the parameters, and a stationary policy where the
/// controller is one.
fn rows(system: SystemId, keep: &dyn Fn(&str) -> bool) -> Vec<(String, Params, Option<Vec<u8>>)> {
    let approx = Preset::ApproxPaper.params_on(system);
    let exact = Preset::ExactPaper.params_on(system);
    let bound = |replan| Params {
        controller: ControllerKind::Bound,
        replan,
        ..approx.clone()
    };
    let one = bound(1);
    let policy = if keep("bound1") {
        replan_one_policy(&one)
    } else {
        Vec::new()
    };
    let all = vec![
        (
            "dp",
            format!("dp (π*, γ {})", approx.gamma),
            Params {
                controller: ControllerKind::Dp,
                ..approx.clone()
            },
            None,
        ),
        (
            "bound1",
            format!("bound, replan 1 (γ {}, H {})", approx.gamma, approx.horizon),
            one,
            Some(policy),
        ),
        (
            "bound10",
            format!(
                "bound, replan 10 (γ {}, H {})",
                approx.gamma, approx.horizon
            ),
            bound(10),
            None,
        ),
        (
            "approx",
            format!(
                "approx-paper (γ {}, H {}, degree 2, 200 samples)",
                approx.gamma, approx.horizon
            ),
            approx.clone(),
            None,
        ),
        (
            "exact",
            format!(
                "exact-paper (γ {}, H {}, order {}, replan {}, optimizer paper)",
                exact.gamma, exact.horizon, exact.order, exact.replan
            ),
            exact,
            None,
        ),
    ];
    all.into_iter()
        .filter(|(key, ..)| keep(key))
        .map(|(_, name, params, policy)| (name, params, policy))
        .collect()
}

/// Each seed's (return, success) under these parameters.
fn episodes(params: &Params, policy: Option<&Vec<u8>>, seeds: u64) -> Vec<(f64, bool)> {
    (0..seeds)
        .into_par_iter()
        .map(|seed| {
            let params = Params {
                seed,
                ..params.clone()
            };
            let mut controller: Box<dyn Controller> = match policy {
                Some(p) => Box::new(Policy(p.clone())),
                None => params.controller(),
            };
            let mut episode = params.new_episode();
            episode
                .run(controller.as_mut(), usize::MAX)
                .expect("an episode");
            (episode.reward(), episode.succeeded())
        })
        .collect()
}

fn main() {
    let mut only: Vec<String> = Vec::new();
    let mut wanted: Option<Vec<String>> = None;
    let mut seeds = 100;
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        match arg.as_str() {
            "--rows" => {
                wanted = args
                    .next()
                    .map(|r| r.split(',').map(String::from).collect())
            }
            "--seeds" => match args.next().and_then(|n| n.parse().ok()) {
                Some(n) if n > 0 => seeds = n,
                _ => {
                    eprintln!("error: --seeds: expected a positive integer");
                    std::process::exit(2);
                }
            },
            _ => only.push(arg),
        }
    }
    let keep = |key: &str| wanted.as_ref().is_none_or(|w| w.iter().any(|k| k == key));
    println!("| system | controller | seeds | success rate | mean return |");
    println!("|---|---|---|---|---|");
    for system in [
        SystemId::FrozenLake,
        SystemId::FrozenLake8x8,
        SystemId::CliffWalkingSlippery,
    ] {
        if !only.is_empty() && !only.iter().any(|o| o == system.id()) {
            continue;
        }
        for (name, params, policy) in rows(system, &keep) {
            let runs = episodes(&params, policy.as_ref(), seeds);
            let n = runs.len() as f64;
            let success = runs.iter().filter(|r| r.1).count() as f64 / n;
            let mean = runs.iter().map(|r| r.0).sum::<f64>() / n;
            println!(
                "| {} | {name} | {seeds} | {success:.2} | {mean:.2} |",
                system.id()
            );
        }
    }
}
