//! Episode length on seeds 0..19 for any flags of the binary, e.g.
//! `cargo run --release --example sweep -- --preset exact-paper --optimizer global --gamma 0.9`.

use clap::Parser;
use scorelife::command::cli::Cli;
use scorelife::engine::params::Params;
use std::time::Instant;

fn main() {
    let cli = Cli::parse();
    let base = cli.params().unwrap_or_else(|e| panic!("{e}"));
    let start = Instant::now();
    let mut lengths = Vec::new();
    for seed in 0..20 {
        let params = Params {
            seed,
            ..base.clone()
        };
        let episode = params.run_episode(usize::MAX).expect("episode");
        lengths.push(episode.steps());
    }
    let ms = start.elapsed().as_secs_f64() * 1e3 / lengths.iter().sum::<usize>() as f64;
    let full = lengths.iter().filter(|&&n| n == 500).count();
    println!("{full}/20 at 500 · {ms:.3} ms/decision · {lengths:?}");
}
