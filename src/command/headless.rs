//! The headless modes: compute once from the flags, write the result, exit.

use crate::analysis::{self, FigureName};
use crate::command::cli::Cli;
use crate::command::output::{self, Target};
use crate::command::report;
use crate::engine::curve::Curve;
use crate::engine::episode::Episode;
use crate::engine::params::Params;
use crate::present::figure::Window;
use crate::present::svg;
use crate::present::theme::Theme;

/// The episode after `--steps` controller steps and the curve at the state it reached.
pub fn run_episode(params: &Params, steps: usize) -> Result<(Episode, Curve), String> {
    let episode = params.run_episode(steps).map_err(|e| e.to_string())?;
    let curve = Curve::compute(params, &episode.state).map_err(|e| e.to_string())?;
    Ok((episode, curve))
}

/// `--json`: every target is checked before the computation starts.
pub fn json(cli: &Cli, params: &Params, target: &str) -> Result<(), String> {
    let target = Target::parse("json", target, None)?;
    let (episode, curve) = run_episode(params, cli.steps)?;
    write_json(&target, cli, params, &episode, &curve)
}

fn write_json(
    target: &Target,
    cli: &Cli,
    params: &Params,
    episode: &Episode,
    curve: &Curve,
) -> Result<(), String> {
    let mut text = serde_json::to_string(&report::json(params, cli.steps, episode, curve))
        .map_err(|e| format!("--json: cannot encode: {e}"))?;
    text.push('\n');
    target.write("json", text.as_bytes())
}

/// The `--export` path and theme, checked before any computation.
fn export_target(cli: &Cli, path: &std::path::Path) -> Result<Theme, String> {
    output::check_file("export", path, Some("svg"))?;
    output::check_writable("export", path)?;
    Theme::load(cli.theme.as_deref().unwrap_or(EXPORT_THEME))
}

/// The theme an exported figure uses when `--theme` is not given: made for paper.
pub const EXPORT_THEME: &str = "light";

/// `--figure NAME --export FILE.svg`: one of the paper's figures as SVG. `--steps` (when
/// not given) takes the figure's own default.
pub fn figure(cli: &Cli, params: &Params, name: FigureName) -> Result<(), String> {
    let Some(path) = &cli.export else {
        return Err(format!(
            "--figure {}: expected --export FILE.svg beside it",
            name.name()
        ));
    };
    let theme = export_target(cli, path)?;
    let steps = if cli.steps == 0 {
        name.default_steps()
    } else {
        cli.steps
    };
    let sheet = analysis::build(name, params, steps)?;
    let svg = svg::render_sheet(&sheet, &theme, cli.width, cli.height)
        .map_err(|e| format!("--export {}: {e}", path.display()))?;
    output::write_atomic("export", path, svg.as_bytes())
}

/// `--export` (and `--json` beside it): the path, the folder and the theme are checked
/// before the computation starts; the figure is written atomically.
pub fn export(cli: &Cli, params: &Params) -> Result<(), String> {
    let Some(path) = &cli.export else {
        return Ok(());
    };
    let theme = export_target(cli, path)?;
    let json = cli
        .json
        .as_deref()
        .map(|t| Target::parse("json", t, None))
        .transpose()?;
    let (episode, curve) = run_episode(params, cli.steps)?;
    let figure = svg::render(
        params,
        &episode,
        &curve,
        Window::default(),
        &theme,
        cli.width,
        cli.height,
    )
    .map_err(|e| format!("--export {}: {e}", path.display()))?;
    if let Some(target) = json {
        write_json(&target, cli, params, &episode, &curve)?;
    }
    output::write_atomic("export", path, figure.as_bytes())
}
