//! Times the default basin map: `cargo run --release --example basin [-- FLAGS]` computes
//! `--figure basin` (21 × 21 cells, both controllers, 500 steps at most) exactly as the
//! binary does, and prints the wall time and the fraction of cells reaching 500 for each
//! controller. Any `--basin-x`/`--basin-y`/`--cells`/controller flag may follow.

use clap::Parser;
use scorelife::analysis::basin::{self, Basin};
use scorelife::command::cli::{Cli, flag_error};
use std::time::Instant;

fn main() -> Result<(), String> {
    let args = std::iter::once("basin".to_string())
        .chain(["--figure".into(), "basin".into()])
        .chain(std::env::args().skip(1));
    let cli = Cli::try_parse_from(args).map_err(|e| e.to_string())?;
    let params = cli.params().map_err(|e| flag_error(&e))?;
    let given = cli.overrides().map_err(|e| flag_error(&e))?;
    let grid = cli.basin_grid(&params)?;
    let start = Instant::now();
    let map = Basin::compute(
        &basin::pair(&params, &basin::Shared::given(&given)).map_err(|e| flag_error(&e))?,
        grid,
        cli.steps.unwrap_or(0),
        &|_, _| {},
        &basin::Cancel::NEVER,
    )
    .map_err(|e| e.to_string())?;
    let elapsed = start.elapsed();
    println!(
        "{} x {} cells ({} vs {}), {} threads: {:.1} s",
        grid.x.cells,
        grid.y.cells,
        grid.x.var.name(),
        grid.y.var.name(),
        rayon::current_num_threads(),
        elapsed.as_secs_f64()
    );
    for m in &map.maps {
        println!(
            "{:>6}: {}/{} cells reach {} ({:.1}%)",
            m.name(),
            m.successes(),
            grid.cells(),
            map.steps,
            100.0 * m.fraction()
        );
    }
    Ok(())
}
