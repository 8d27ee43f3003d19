//! The bound controller's table in docs/systems.md: the certified minimum of S over the horizon
//! from the current state, its first `replan` digits executed, on all six systems. Per row:
//! mean return (gymnasium's rewards summed), mean length, the task's success, the plans whose
//! search spent its budget before certifying, and the mean prefixes expanded a plan.
//!
//! `cargo run --release --example bound_results [-- SYSTEM...]` prints the table as
//! Markdown, then each row's lengths per episode.

use rayon::prelude::*;
use scorelife::engine::control::Diagnostics;
use scorelife::engine::coords::Coords;
use scorelife::engine::params::{ControllerKind, Params, Preset};
use scorelife::engine::systems::SystemId;

/// One row: its name, its parameters (the bound controller's) and its episodes' starts.
struct Row {
    name: String,
    params: Params,
    starts: Vec<(u64, Option<Coords>)>,
}

fn seeds(n: u64) -> Vec<(u64, Option<Coords>)> {
    (0..n).map(|seed| (seed, None)).collect()
}

fn bound(params: Params, replan: usize) -> Params {
    Params {
        controller: ControllerKind::Bound,
        replan,
        ..params
    }
}

fn rows(system: SystemId) -> Vec<Row> {
    let approx = Preset::ApproxPaper.params_on(system);
    let exact = Preset::ExactPaper.params_on(system);
    let describe = |p: &Params, replan: usize| {
        format!(
            "bound, {} (γ {}, H {}), replan {replan}",
            p.cost.name(),
            p.gamma,
            p.horizon
        )
    };
    match system {
        SystemId::CartPole => vec![
            Row {
                name: format!("exact-paper's {}", describe(&exact, 10)),
                params: bound(exact.clone(), 10),
                starts: seeds(20),
            },
            Row {
                name: format!("approx-paper's {}", describe(&approx, 10)),
                params: bound(approx.clone(), 10),
                starts: seeds(20),
            },
        ],
        SystemId::CliffWalking => {
            // the start and four other states (its reset is always the start)
            let starts: Vec<(u64, Option<Coords>)> = [36.0, 24.0, 12.0, 0.0, 35.0]
                .into_iter()
                .map(|s| (0, Some(Coords::of([s]))))
                .collect();
            vec![
                Row {
                    name: describe(&approx, 10),
                    params: bound(approx.clone(), 10),
                    starts: starts.clone(),
                },
                Row {
                    name: describe(&approx, 1),
                    params: bound(approx, 1),
                    starts,
                },
            ]
        }
        // the acrobot's searches step rk4: five seeds keep the row to minutes
        SystemId::Acrobot => vec![Row {
            name: describe(&approx, 10),
            params: bound(approx, 10),
            starts: seeds(5),
        }],
        _ => vec![Row {
            name: describe(&approx, 10),
            params: bound(approx, 10),
            starts: seeds(20),
        }],
    }
}

/// (length, return, success, plans, plans not certified, prefixes expanded) of an episode.
fn episode(
    params: &Params,
    seed: u64,
    state: Option<Coords>,
) -> (usize, f64, bool, usize, usize, u64) {
    let params = Params {
        seed,
        state,
        ..params.clone()
    };
    let episode = params.run_episode(usize::MAX).expect("episode");
    let (mut plans, mut spent, mut expanded) = (0, 0, 0);
    for decision in &episode.decisions {
        if let Diagnostics::Bound {
            min,
            replanned: true,
            ..
        } = &decision.diagnostics
        {
            plans += 1;
            spent += usize::from(!min.certified);
            expanded += min.expanded;
        }
    }
    (
        episode.steps(),
        episode.reward(),
        episode.succeeded(),
        plans,
        spent,
        expanded,
    )
}

fn main() {
    let wanted: Vec<String> = std::env::args().skip(1).collect();
    let mut details = Vec::new();
    println!(
        "| system | setting | episodes | mean return | mean length | success | plans not certified | mean prefixes a plan |"
    );
    println!("|---|---|---|---|---|---|---|---|");
    for system in SystemId::ALL {
        if !wanted.is_empty() && !wanted.iter().any(|w| w == system.id()) {
            continue;
        }
        for row in rows(system) {
            let runs: Vec<_> = row
                .starts
                .par_iter()
                .map(|(seed, state)| episode(&row.params, *seed, *state))
                .collect();
            let n = runs.len() as f64;
            let mean_return = runs.iter().map(|r| r.1).sum::<f64>() / n;
            let mean_length = runs.iter().map(|r| r.0).sum::<usize>() as f64 / n;
            let success = runs.iter().filter(|r| r.2).count();
            let plans: usize = runs.iter().map(|r| r.3).sum();
            let spent: usize = runs.iter().map(|r| r.4).sum();
            let expanded: u64 = runs.iter().map(|r| r.5).sum();
            println!(
                "| {} | {} | {} | {mean_return:.1} | {mean_length:.1} | {success}/{} | {spent}/{plans} | {:.0} |",
                system.id(),
                row.name,
                runs.len(),
                runs.len(),
                expanded as f64 / plans.max(1) as f64
            );
            let lengths: Vec<usize> = runs.iter().map(|r| r.0).collect();
            details.push(format!(
                "{} / {}: lengths {lengths:?}",
                system.id(),
                row.name
            ));
        }
    }
    println!();
    for d in details {
        println!("{d}");
    }
}
