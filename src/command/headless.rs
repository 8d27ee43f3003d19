//! The headless modes: compute once from the flags, write the result, exit.

use crate::analysis;
use crate::analysis::basin::{self, Basin};
use crate::command::guard::{self, Estimate};
use crate::command::mode::{
    BasinMergeOptions, BasinOptions, Drawing, ExploreOptions, ExportOptions, FigureOptions,
    JsonOptions, Mode, ScriptOptions,
};
use crate::command::output::{self, OutputError, Target};
use crate::command::progress::Progress;
use crate::command::report;
use crate::engine::coords::Coords;
use crate::engine::curve::Curve;
use crate::engine::episode::Episode;
use crate::engine::params::Params;
use crate::engine::poly::FitError;
use crate::present::figure::Window;
use crate::present::svg::{self, SvgError};
use crate::present::theme::{Theme, ThemeError};
use std::path::PathBuf;

/// Why a headless mode wrote nothing.
#[derive(Debug, thiserror::Error)]
pub enum HeadlessError {
    /// Values too large: the parameter to blame.
    #[error(transparent)]
    Blame(#[from] Blame),
    #[error(transparent)]
    Fit(FitError),
    #[error(transparent)]
    Analysis(#[from] analysis::Error),
    #[error(transparent)]
    Output(#[from] OutputError),
    #[error(transparent)]
    Theme(#[from] ThemeError),
    /// The work's memory is not there.
    #[error(transparent)]
    Memory(#[from] guard::MemoryError),
    /// The figure cannot be drawn (`--export FILE.svg`).
    #[error("--export {}: {error}", .path.display())]
    Drawing { path: PathBuf, error: SvgError },
    #[error("--json: cannot encode: {0}")]
    Encode(serde_json::Error),
    #[error("--merge {}: cannot read: {error}", .path.display())]
    Unreadable {
        path: PathBuf,
        error: std::io::Error,
    },
    #[error("--merge {}: expected a --figure basin --json document", .0.display())]
    NotBasin(PathBuf),
    /// The shards do not join into one map.
    #[error(transparent)]
    Join(basin::DocumentError),
    /// The joined map cannot be read back (named by the first shard).
    #[error("--merge {}: {error}", .path.display())]
    Whole {
        path: PathBuf,
        error: basin::DocumentError,
    },
}

/// A problem of values too large (`problem`), put on `--q` or `--state` (`flag`, at the
/// values `list`), with what to give instead.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("--{flag} {list}: {problem}; expected {instead}")]
pub struct Blame {
    pub flag: &'static str,
    pub list: String,
    pub problem: String,
    pub instead: &'static str,
}

/// The one line, for the callers that report errors as text.
impl From<HeadlessError> for String {
    fn from(error: HeadlessError) -> Self {
        error.to_string()
    }
}

/// The episode after `--steps` controller steps and the curve at the state it reached.
pub fn run_episode(params: &Params, steps: usize) -> Result<(Episode, Curve), HeadlessError> {
    let progress = Progress::new("steps");
    let episode = params
        .run_episode_observed(steps, |k| progress.update(k, steps))
        .map_err(|e| fit_failure(params, e))?;
    progress.finish();
    let curve = params
        .curve(&episode.state)
        .map_err(|e| fit_failure(params, e))?;
    Ok((episode, curve))
}

/// A fit that failed: values too large for a fit are the state's or the weights' doing,
/// and the error names the parameter to blame.
pub fn fit_failure(params: &Params, error: FitError) -> HeadlessError {
    match error {
        FitError::Unsolvable(degree) => HeadlessError::Blame(blame(
            params,
            &format!("the Score-life values are too large to fit a degree-{degree} polynomial"),
        )),
        e => HeadlessError::Fit(e),
    }
}

/// [`fit_failure`] as its one line.
pub fn fit_error(params: &Params, error: FitError) -> String {
    fit_failure(params, error).to_string()
}

/// Every number `--json` writes is finite: an overflow (a huge `--state` or `--q`) is an
/// error naming the parameter, not a document of `null`s. (A figure draws what is finite
/// and names the series it cannot show.)
pub fn check_finite(params: &Params, episode: &Episode, curve: &Curve) -> Result<(), Blame> {
    let points = curve.nodes.iter().chain(&curve.samples).flatten();
    let steps = episode
        .trajectory
        .iter()
        .flat_map(|t| t.state.iter().chain([&t.cost]));
    let fit = curve.poly.coefficients.iter();
    let levels = curve.faber.levels.iter().flatten();
    if points
        .chain(steps)
        .chain(fit)
        .chain(levels)
        .all(|v| v.is_finite())
    {
        return Ok(());
    }
    Err(blame(
        params,
        "the Score-life values overflow (are not finite)",
    ))
}

/// `problem` as the fault of `--q` (if unit weights give finite values from the same
/// state) or else of `--state`.
fn blame(params: &Params, problem: &str) -> Blame {
    let list = |values: &[f64]| {
        let shown: Vec<String> = values.iter().map(|v| short(*v)).collect();
        shown.join(",")
    };
    // the weights are at fault if unit weights give finite values from the same state
    let unit = Params {
        q: Coords::new(&vec![1.0; params.q.len()]).unwrap_or(params.q),
        ..params.clone()
    };
    let first = crate::engine::life::Life::node(params.base(), 0, params.order);
    let state = params.initial_state();
    let weights_at_fault = params.cost == crate::engine::params::CostKind::Quadratic
        && unit.model().score(&first, &state).is_finite();
    let problem = problem.to_string();
    if weights_at_fault {
        Blame {
            flag: "q",
            list: list(&params.q),
            problem,
            instead: "smaller weights",
        }
    } else {
        Blame {
            flag: "state",
            list: list(&state),
            problem,
            instead: "a state nearer the origin",
        }
    }
}

/// A number as a person would type it: 1e200, not two hundred digits.
fn short(value: f64) -> String {
    if value != 0.0 && !(1e-4..1e16).contains(&value.abs()) {
        format!("{value:e}")
    } else {
        format!("{value}")
    }
}

/// What a mode announces before its work: the estimate its note (a minute or more, or
/// gigabytes) and its memory check are made from. None for the modes that estimate per run
/// (a sweep) or do no rollouts (a merge).
pub fn estimate(mode: &Mode) -> Option<Estimate> {
    match mode {
        Mode::Json(options) => Some(
            Estimate::run(&options.params, options.steps)
                .then(Estimate::json_document(&options.params)),
        ),
        Mode::Export(options) => {
            let run = Estimate::run(&options.params, options.steps);
            Some(match options.json {
                Some(_) => run.then(Estimate::json_document(&options.params)),
                None => run,
            })
        }
        Mode::Figure(options) => Some(Estimate::figure(
            options.name,
            &options.params,
            figure_steps(options),
        )),
        Mode::Basin(options) => Some(Estimate::basin_measured(
            &options.controllers,
            &options.grid,
            options.rows.as_ref().map_or(options.grid.y.cells, Vec::len),
            options.steps,
        )),
        Mode::Explore(ExploreOptions { start, .. }) | Mode::Script(ScriptOptions { start, .. }) => {
            Some(Estimate::run(&start.params, start.steps))
        }
        Mode::Sweep(_) | Mode::Merge(_) | Mode::BasinMerge(_) => None,
    }
}

/// The steps a figure's episodes take: `--steps`, else the figure's own default.
fn figure_steps(options: &FigureOptions) -> usize {
    if options.steps == 0 {
        options.name.default_steps()
    } else {
        options.steps
    }
}

/// The estimate of a mode that has one ([`estimate`]).
fn announced(mode: Mode) -> Estimate {
    estimate(&mode).unwrap_or(Estimate::NOTHING)
}

/// Before the work: work whose memory is not there is refused (a failed allocation would
/// abort half-way), and work of minutes or gigabytes says so on stderr.
fn before_work(params: &Params, estimate: Estimate) -> Result<(), HeadlessError> {
    estimate
        .check_memory(&guard::memory_flags(params))
        .map_err(HeadlessError::Memory)?;
    if let Some(note) = guard::note(&estimate) {
        eprintln!("{note}");
    }
    Ok(())
}

/// `--json`: every target is checked before the computation starts.
pub fn json(options: &JsonOptions) -> Result<(), HeadlessError> {
    output::remove_temporaries_on_signal()?;
    let target = Target::parse("json", &options.target, None)?;
    before_work(&options.params, announced(Mode::Json(options.clone())))?;
    let (episode, curve) = run_episode(&options.params, options.steps)?;
    check_finite(&options.params, &episode, &curve)?;
    write_json(&target, &options.params, options.steps, &episode, &curve)
}

fn write_json(
    target: &Target,
    params: &Params,
    steps: usize,
    episode: &Episode,
    curve: &Curve,
) -> Result<(), HeadlessError> {
    let score_min = params.score_min(&curve.state);
    target.write_with("json", |out| {
        report::write_json(out, params, steps, episode, curve, &score_min)
    })?;
    Ok(())
}

/// The `--export` target and theme, checked before any computation.
fn export_target(
    path: &std::path::Path,
    theme: Option<&str>,
) -> Result<(Target, Theme), HeadlessError> {
    output::remove_temporaries_on_signal()?;
    let target = Target::parse("export", path, Some("svg"))?;
    let theme = Theme::load(theme.unwrap_or(EXPORT_THEME))?;
    Ok((target, theme))
}

/// The theme an exported figure uses when `--theme` is not given: made for paper.
pub const EXPORT_THEME: &str = "light";

/// `--figure NAME --export FILE.svg`: one of the paper's figures as SVG. `--steps` (when
/// not given) takes the figure's own default.
pub fn figure(options: &FigureOptions) -> Result<(), HeadlessError> {
    let FigureOptions { name, path, .. } = options;
    let (target, theme) = export_target(path, options.drawing.theme.as_deref())?;
    let steps = figure_steps(options);
    before_work(&options.params, announced(Mode::Figure(options.clone())))?;
    let progress = Progress::new("steps");
    let sheet = analysis::build_with(*name, &options.params, steps, &|done, total| {
        progress.update(done, total)
    })?;
    progress.finish();
    let svg = svg::render_sheet(
        &sheet,
        &theme,
        options.drawing.width,
        options.drawing.height,
    )
    .map_err(|error| drawing_error(path, error))?;
    Ok(target.write("export", svg.as_bytes())?)
}

fn drawing_error(path: &std::path::Path, error: SvgError) -> HeadlessError {
    HeadlessError::Drawing {
        path: path.to_path_buf(),
        error,
    }
}

/// `--figure basin`: the maps over the grid, as SVG (`--export`) and/or JSON (`--json`);
/// every target and the theme are checked before the computation.
pub fn basin(options: &BasinOptions) -> Result<(), HeadlessError> {
    let (export, json) = basin_targets(
        options.export.as_deref(),
        options.json.as_deref(),
        &options.drawing,
    )?;
    let all: Vec<usize>;
    let rows = match &options.rows {
        Some(rows) => rows,
        None => {
            all = (0..options.grid.y.cells).collect();
            &all
        }
    };
    let controllers = &options.controllers;
    before_work(
        &controllers[0],
        announced(Mode::Basin(Box::new(options.clone()))),
    )?;
    let progress = Progress::new("cells");
    let mut map = Basin::compute_rows(
        controllers,
        options.grid,
        options.steps,
        rows,
        &|done, total| progress.update(done, total),
        &basin::Cancel::NEVER,
    )?;
    progress.finish();
    if options.rows.is_none() {
        map.rows = None;
    }
    let export = export
        .map(|(target, theme, path)| {
            Ok::<_, HeadlessError>((target, basin_svg(&map, &theme, &options.drawing, path)?))
        })
        .transpose()?;
    write_basin(json, &map.json(), export)
}

/// `--merge FILE...` of basin shards: joined into the whole map's document (`--json`) and
/// figure (`--export`), byte for byte those of the unsharded command; every target and the
/// theme are checked before the shards are read.
pub fn basin_merge(options: &BasinMergeOptions) -> Result<(), HeadlessError> {
    let (export, json) = basin_targets(
        options.export.as_deref(),
        options.json.as_deref(),
        &options.drawing,
    )?;
    let shards = options
        .files
        .iter()
        .map(|file| {
            let shown = format!("--merge {}", file.display());
            let text =
                std::fs::read_to_string(file).map_err(|error| HeadlessError::Unreadable {
                    path: file.clone(),
                    error,
                })?;
            let document: serde_json::Value =
                serde_json::from_str(&text).map_err(|_| HeadlessError::NotBasin(file.clone()))?;
            Ok((shown, document))
        })
        .collect::<Result<Vec<_>, HeadlessError>>()?;
    let whole = basin::join(&shards, options.expected.as_ref()).map_err(HeadlessError::Join)?;
    let export = export
        .map(|(target, theme, path)| {
            let map = Basin::from_json(&whole).map_err(|error| HeadlessError::Whole {
                path: options.files[0].clone(),
                error,
            })?;
            Ok::<_, HeadlessError>((target, basin_svg(&map, &theme, &options.drawing, path)?))
        })
        .transpose()?;
    write_basin(json, &whole, export)
}

/// A figure's target, its theme and the path it was given.
type FigureTarget<'a> = (Target, Theme, &'a std::path::Path);

/// A basin command's targets, checked before any work: the figure's (with its theme) and
/// the document's; a signal from here on removes their temporary files.
fn basin_targets<'a>(
    export: Option<&'a std::path::Path>,
    json: Option<&str>,
    drawing: &Drawing,
) -> Result<(Option<FigureTarget<'a>>, Option<Target>), HeadlessError> {
    let export = export
        .map(|path| {
            let (target, theme) = export_target(path, drawing.theme.as_deref())?;
            Ok::<_, HeadlessError>((target, theme, path))
        })
        .transpose()?;
    let json = json.map(|t| Target::parse("json", t, None)).transpose()?;
    output::remove_temporaries_on_signal()?;
    Ok((export, json))
}

/// The basin map's figure at the drawing's size (`path` names it in an error).
fn basin_svg(
    map: &Basin,
    theme: &Theme,
    drawing: &Drawing,
    path: &std::path::Path,
) -> Result<String, HeadlessError> {
    svg::render_sheet(&map.sheet(), theme, drawing.width, drawing.height)
        .map_err(|error| drawing_error(path, error))
}

/// The basin document (one line) and the figure, once both are made: nothing is written
/// while either could still fail.
fn write_basin(
    json: Option<Target>,
    document: &serde_json::Value,
    export: Option<(Target, String)>,
) -> Result<(), HeadlessError> {
    if let Some(target) = json {
        let mut text = serde_json::to_string(document).map_err(HeadlessError::Encode)?;
        text.push('\n');
        target.write("json", text.as_bytes())?;
    }
    if let Some((target, svg)) = export {
        target.write("export", svg.as_bytes())?;
    }
    Ok(())
}

/// `--export` (and `--json` beside it): the path, the folder and the theme are checked
/// before the computation starts; the figure is written atomically.
pub fn export(options: &ExportOptions) -> Result<(), HeadlessError> {
    let ExportOptions { params, path, .. } = options;
    let (target, theme) = export_target(path, options.drawing.theme.as_deref())?;
    let json = options
        .json
        .as_deref()
        .map(|t| Target::parse("json", t, None))
        .transpose()?;
    before_work(params, announced(Mode::Export(options.clone())))?;
    let (episode, curve) = run_episode(params, options.steps)?;
    if json.is_some() {
        check_finite(params, &episode, &curve)?;
    }
    let figure = svg::render(
        params,
        &episode,
        &curve,
        Window::default(),
        &theme,
        options.drawing.width,
        options.drawing.height,
    )
    .map_err(|error| drawing_error(path, error))?;
    if let Some(json) = json {
        write_json(&json, params, options.steps, &episode, &curve)?;
    }
    Ok(target.write("export", figure.as_bytes())?)
}
