//! Episode length on seeds 0..19 for any flags of the binary, e.g.
//! `cargo run --release --example sweep -- --preset exact-paper --optimizer global --gamma 0.9`.
//! The 20 episodes run in parallel (each is deterministic, so the lengths do not depend on it).

use clap::Parser;
use rayon::prelude::*;
use scorelife::command::cli::{Cli, flag_error};
use scorelife::engine::params::Params;
use std::time::Instant;

fn main() {
    let cli = Cli::parse();
    let base = cli
        .params()
        .unwrap_or_else(|e| panic!("{}", flag_error(&e)));
    let start = Instant::now();
    let lengths: Vec<usize> = (0..20u64)
        .into_par_iter()
        .map(|seed| {
            let params = Params {
                seed,
                ..base.clone()
            };
            params.run_episode(usize::MAX).expect("episode").steps()
        })
        .collect();
    let ms = start.elapsed().as_secs_f64() * 1e3 / lengths.iter().sum::<usize>() as f64;
    let full = lengths.iter().filter(|&&n| n == 500).count();
    println!("{full}/20 at 500 · {ms:.3} ms/decision · {lengths:?}");
}
