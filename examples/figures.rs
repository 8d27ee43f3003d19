//! Regenerates the documentation's figures: `cargo run --release --example figures` writes
//! docs/figures/NAME.svg for every `--figure NAME`, with the paper's parameters, exactly as
//! `scorelife-tui --figure NAME --export docs/figures/NAME.svg` does, and the two basin maps
//! (`basin.svg`: the default θ × θ̇ grid; `basin-x-theta.svg`: x × θ), about a minute each,
//! `dp.svg`: `--figure dp` on Taxi-v4 at state 328, and `feedback.svg`: `--figure feedback` on
//! FrozenLake-v1.

use scorelife::analysis::basin::{self, Basin, Grid, GridAxis, Var};
use scorelife::analysis::{self, FIGURES, FigureName};
use scorelife::command::output::write_file;
use scorelife::engine::coords::Coords;
use scorelife::engine::systems::SystemId;
use scorelife::present::svg;
use scorelife::present::theme::Theme;
use std::path::Path;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let folder = Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/figures");
    std::fs::create_dir_all(&folder).map_err(|e| format!("{}: {e}", folder.display()))?;
    let theme = Theme::builtin("light").ok_or("the light theme is built in")?;
    for (name, figure) in FIGURES {
        let sheet = analysis::build(figure, &figure.defaults(), figure.default_steps())
            .map_err(|e| e.to_string())?;
        let svg = svg::render_sheet(&sheet, &theme, 1200, 900)?;
        let path = folder.join(format!("{name}.svg"));
        write_file("export", &path, svg.as_bytes())?;
        println!("{}", path.display());
    }
    let dp = scorelife::engine::params::Params {
        state: Some(Coords::of([328.0])),
        ..FigureName::Dp.defaults().on(SystemId::Taxi)
    };
    let sheet = analysis::build(FigureName::Dp, &dp, 0).map_err(|e| e.to_string())?;
    let path = folder.join("dp.svg");
    write_file(
        "export",
        &path,
        svg::render_sheet(&sheet, &theme, 1200, 900)?.as_bytes(),
    )?;
    println!("{}", path.display());
    // open loop against closed loop on the 4 x 4 frozen lake
    let feedback = FigureName::Feedback.defaults().on(SystemId::FrozenLake);
    let sheet = analysis::build(FigureName::Feedback, &feedback, 0).map_err(|e| e.to_string())?;
    let path = folder.join("feedback.svg");
    write_file(
        "export",
        &path,
        svg::render_sheet(&sheet, &theme, 1200, 900)?.as_bytes(),
    )?;
    println!("{}", path.display());
    let x_theta = Grid {
        x: GridAxis {
            var: Var::parse(SystemId::CartPole, "x").expect("a coordinate"),
            lo: -2.4,
            hi: 2.4,
            cells: 21,
        },
        y: GridAxis {
            var: Var::parse(SystemId::CartPole, "theta").expect("a coordinate"),
            lo: -0.2,
            hi: 0.2,
            cells: 21,
        },
        base: Coords::of([0.0; 4]),
    };
    for (name, grid) in [("basin", Grid::default()), ("basin-x-theta", x_theta)] {
        let params = FigureName::Basin.defaults();
        let map = Basin::compute(
            &basin::pair_of(&params),
            grid,
            0,
            &|_, _| {},
            &basin::Cancel::NEVER,
        )
        .map_err(|e| e.to_string())?;
        let svg = svg::render_sheet(&map.sheet(), &theme, 1200, 900)?;
        let path = folder.join(format!("{name}.svg"));
        write_file("export", &path, svg.as_bytes())?;
        println!("{}", path.display());
    }
    Ok(())
}
