//! The cart-pole's results table of docs/systems.md: episode length per seed (0..19) for the
//! paper's settings.
//!
//! `cargo run --release --example paper_results` prints it as Markdown. A row's 20 episodes run
//! in parallel; each is deterministic, so only the timing column depends on the machine.

use rayon::prelude::*;
use scorelife::engine::control::Optimizer;
use scorelife::engine::params::{ControllerKind, Params, Preset};
use scorelife::engine::systems::cartpole;
use std::time::Instant;

struct Row {
    name: &'static str,
    params: Params,
}

fn rows() -> Vec<Row> {
    let approx = Preset::ApproxPaper.params();
    let exact = Preset::ExactPaper.params();
    // the paper's §3 action set: four forces, with the presets' order for M = 4 (5, replan 5)
    let four = cartpole::forces(&[-10.0, -5.0, 5.0, 10.0]).expect("the paper's forces");
    vec![
        Row {
            name: "approx-paper (alive, γ 0.8, H 200, degree 2)",
            params: approx.clone(),
        },
        Row {
            name: "approx, degree 4",
            params: Params {
                degree: 4,
                ..approx
            },
        },
        Row {
            name: "exact-paper (quadratic, γ 0.5, H 100, order 10, optimizer paper)",
            params: exact.clone(),
        },
        Row {
            name: "exact, optimizer global, replan 10",
            params: Params {
                optimizer: Optimizer::Global,
                controller: ControllerKind::Exact,
                ..exact.clone()
            },
        },
        Row {
            name: "exact, optimizer global, replan 1",
            params: Params {
                optimizer: Optimizer::Global,
                replan: 1,
                ..exact.clone()
            },
        },
        // beyond the paper: a longer effective lookahead (gamma 0.8) and frequent replanning
        Row {
            name: "exact, global, γ 0.8, replan 2",
            params: Params {
                optimizer: Optimizer::Global,
                gamma: 0.8,
                replan: 2,
                ..exact.clone()
            },
        },
        Row {
            name: "exact, global, γ 0.8, H 200, replan 1",
            params: Params {
                optimizer: Optimizer::Global,
                gamma: 0.8,
                horizon: 200,
                replan: 1,
                ..exact.clone()
            },
        },
        Row {
            name: "exact, global, γ 0.75, H 200, replan 2",
            params: Params {
                optimizer: Optimizer::Global,
                gamma: 0.75,
                horizon: 200,
                replan: 2,
                ..exact.clone()
            },
        },
        Row {
            name: "approx, 400 samples",
            params: Params {
                samples: 400,
                ..approx
            },
        },
        Row {
            name: "approx, alive, γ 0.9",
            params: Params {
                gamma: 0.9,
                ..approx.clone()
            },
        },
        Row {
            name: "approx-paper, forces -10,-5,5,10 N",
            params: approx.with_actions(four),
        },
        Row {
            name: "exact-paper, forces -10,-5,5,10 N (order 5, replan 5)",
            params: exact.with_actions(four),
        },
        Row {
            name: "exact, optimizer global, forces -10,-5,5,10 N (order 5, replan 5)",
            params: Params {
                optimizer: Optimizer::Global,
                ..exact.with_actions(four)
            },
        },
    ]
}

fn main() {
    let seeds: Vec<u64> = (0..20).collect();
    println!(
        "| setting | {} | reaching 500 | mean ms / decision |",
        seeds
            .iter()
            .map(|s| format!("s{s}"))
            .collect::<Vec<_>>()
            .join(" | ")
    );
    println!("|---|{}---|---|", "---|".repeat(seeds.len()));
    for row in rows() {
        let start = Instant::now();
        let lengths: Vec<usize> = seeds
            .par_iter()
            .map(|&seed| {
                let params = Params {
                    seed,
                    ..row.params.clone()
                };
                params.run_episode(usize::MAX).expect("episode").steps()
            })
            .collect();
        let decisions: usize = lengths.iter().sum();
        let ms = start.elapsed().as_secs_f64() * 1e3 / decisions as f64;
        let full = lengths.iter().filter(|&&n| n == 500).count();
        println!(
            "| {} | {} | {full}/20 | {ms:.3} |",
            row.name,
            lengths
                .iter()
                .map(ToString::to_string)
                .collect::<Vec<_>>()
                .join(" | ")
        );
    }
}
