//! The headless modes: compute once from the flags, write the result, exit.

use crate::cli::Cli;
use crate::curve::Curve;
use crate::episode::Episode;
use crate::output::Target;
use crate::params::Params;
use crate::report;

/// The episode after `--steps` controller steps and the curve at the state it reached.
pub fn run_episode(params: &Params, steps: usize) -> Result<(Episode, Curve), String> {
    let mut episode = Episode::new(params.model(), params.initial_state());
    let mut controller = params.controller();
    episode
        .run(controller.as_mut(), steps)
        .map_err(|e| e.to_string())?;
    let curve = Curve::compute(params, &episode.state).map_err(|e| e.to_string())?;
    Ok((episode, curve))
}

/// `--json`: every target is checked before the computation starts.
pub fn json(cli: &Cli, params: &Params, target: &str) -> Result<(), String> {
    let target = Target::parse("json", target, None)?;
    let (episode, curve) = run_episode(params, cli.steps)?;
    let mut text = serde_json::to_string(&report::json(params, &episode, &curve))
        .map_err(|e| format!("--json: cannot encode: {e}"))?;
    text.push('\n');
    target.write("json", text.as_bytes())
}
