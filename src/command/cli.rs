//! The command line: flags, their parsing, and one-line errors (the flags are listed in the README).

use crate::analysis::FigureName;
use crate::analysis::basin::{self, CELLS_RANGE, Grid, GridAxis};
use crate::command::mode::{
    BasinMergeOptions, BasinOptions, DEFAULT_SIZE, Drawing, ExploreOptions, ExportOptions,
    FigureOptions, JsonOptions, Mode, ScriptOptions, Size, Start,
};
use crate::command::sweep::{self, Shard, parse_shard};
use crate::command::{help, output, params_file};
use crate::engine::bound::MAX_BUDGET;
use crate::engine::control::Optimizer;
use crate::engine::coords::Coords;
use crate::engine::overrides::Overrides;
use crate::engine::params::{
    ControllerKind, CostKind, GAMMA_RANGE, MAX_HORIZON, MAX_ORDER, PRESET_REPLAN, ParamError,
    Params, Preset,
};
use crate::engine::poly::MAX_DEGREE;
use crate::engine::systems::SystemId;
use crate::present::theme::Theme;
use clap::builder::{PossibleValue, TypedValueParser};
use clap::error::{ContextKind, ContextValue, ErrorKind};
use clap::{Arg, Command, CommandFactory, Parser, ValueHint};
use serde_json::Value;
use std::ffi::OsStr;
use std::path::{Path, PathBuf};

#[derive(Debug, Clone, Parser)]
#[command(
    name = "scorelife-tui",
    version,
    about = "Explore Score-life functions of gymnasium's systems in the terminal",
    long_about = "Explore Score-life functions S(l, x) of gymnasium's systems (CartPole-v1 by \
                  default; --system picks another) in the terminal. Without --json, --export \
                  or --script it opens the interactive explorer.",
    after_help = help::short_help(),
    after_long_help = help::long_help()
)]
pub struct Cli {
    /// The system controlled, by its gymnasium id [default: CartPole-v1].
    #[arg(long, value_name = "ID", value_parser = Named::new(parse_system, system_names), hide_possible_values = true)]
    pub system: Option<SystemId>,
    /// Base settings: approx-paper or exact-paper; other flags override it.
    #[arg(long, value_name = "NAME", value_parser = Named::new(parse_preset, || names(&PRESETS)), hide_possible_values = true)]
    pub preset: Option<Preset>,
    /// Action set: the system's action values, comma-separated, action i taking the i-th
    /// (what each system takes, and where its actions are fixed: Systems, below)
    /// [default: gymnasium's].
    #[arg(long, value_name = "VALUES", allow_hyphen_values = true)]
    pub actions: Option<String>,
    /// Discount factor, in (0, 1).
    #[arg(long, value_name = "F", value_parser = parse_gamma, allow_hyphen_values = true)]
    pub gamma: Option<f64>,
    /// Rollout length H (steps), 1..=100000.
    #[arg(long, value_name = "N", value_parser = parse_horizon, allow_hyphen_values = true)]
    pub horizon: Option<usize>,
    /// Stage cost: quadratic (weighed by --q), alive (-1 a step the episode lasts) or
    /// reward (the negated reward of the system) [default: the preset's on CartPole-v1,
    /// alive or quadratic; reward elsewhere].
    #[arg(long, value_name = "COST", value_parser = Named::new(parse_cost, || names(&COSTS)), hide_possible_values = true)]
    pub cost: Option<CostKind>,
    /// Quadratic weights, comma-separated, one per coordinate of the system's state in the
    /// order Systems (below) lists them; none on a finite system [default: each system's,
    /// listed there].
    #[arg(long, value_name = "WEIGHTS", allow_hyphen_values = true)]
    pub q: Option<String>,
    /// Faber–Schauder order n (M^n + 1 nodes for M actions), M^n <= 2^24 [default: the
    /// largest n with M^n <= 2^10: 10 for two actions].
    #[arg(long, value_name = "N", value_parser = parse_order, allow_hyphen_values = true)]
    pub order: Option<u32>,
    /// Polynomial degree, 0..=12, below --samples.
    #[arg(long, value_name = "D", value_parser = parse_degree, allow_hyphen_values = true)]
    pub degree: Option<usize>,
    /// Random life values per polynomial fit.
    #[arg(long, value_name = "N", value_parser = parse_samples, allow_hyphen_values = true)]
    pub samples: Option<usize>,
    /// Controller: approx or exact (Score-life's), bound (the certified minimum of S, its
    /// first --replan digits executed), or dp (dynamic programming's pi*, on the finite
    /// systems).
    #[arg(long, value_name = "KIND", value_parser = Named::new(parse_controller, || names(&CONTROLLERS)), hide_possible_values = true)]
    pub controller: Option<ControllerKind>,
    /// Exact controller's optimizer: global or paper.
    #[arg(long, value_name = "KIND", value_parser = Named::new(parse_optimizer, || names(&OPTIMIZERS)), hide_possible_values = true)]
    pub optimizer: Option<Optimizer>,
    /// Digits of l* executed before replanning: 1..=order for the exact controller,
    /// 1..=horizon for bound [default: min(10, order); bound's min(10, horizon)].
    #[arg(long, value_name = "K", value_parser = parse_replan, allow_hyphen_values = true)]
    pub replan: Option<usize>,
    /// The certified minimum's absolute tolerance: min S is certified once the best value
    /// found is within it of the lower bound [default: 1e-9].
    #[arg(long, value_name = "EPS", value_parser = parse_tolerance, allow_hyphen_values = true)]
    pub tolerance: Option<f64>,
    /// The certified search's budget: the most prefixes it expands, 1..=2^32 [default:
    /// 65536]; a search that spends it reports its bracket, not certified.
    #[arg(long, value_name = "N", value_parser = parse_budget, allow_hyphen_values = true)]
    pub budget: Option<u64>,
    /// Initial state: the system's coordinates, comma-separated in the order Systems
    /// (below) lists them, or one state index on a finite system; wins over --seed.
    #[arg(long, value_name = "STATE", allow_hyphen_values = true)]
    pub state: Option<String>,
    /// Seed: the initial state of gymnasium's env.reset(seed=S), and all random draws.
    #[arg(long, value_name = "S", value_parser = parse_seed, allow_hyphen_values = true)]
    pub seed: Option<u64>,
    /// Theme: default, light, ansi, or a path to a theme file.
    #[arg(long, value_name = "NAME|PATH", value_hint = ValueHint::FilePath)]
    pub theme: Option<String>,
    /// Run the controller K steps first (fewer if the episode ends); the explorer and
    /// --script open at step K [default: 0].
    #[arg(long, value_name = "K", value_parser = parse_steps, allow_hyphen_values = true)]
    pub steps: Option<usize>,
    /// Start from the parameters of an earlier --json document (its `params`, `steps`
    /// included) or of a --figure basin JSON (its first controller's); the flags given
    /// beside it win.
    #[arg(long = "params", value_name = "FILE.json", value_hint = ValueHint::FilePath)]
    pub params_file: Option<PathBuf>,
    /// The folder the explorer's e key (and --script's) writes its SVG files in: an
    /// existing folder you can write to, not created (a leading ~ is your home) [default:
    /// the current folder].
    #[arg(long = "export-dir", value_name = "DIR", value_hint = ValueHint::DirPath)]
    pub export_dir: Option<PathBuf>,
    /// Headless: write the figure as SVG and exit.
    #[arg(long, value_name = "FILE.svg", value_hint = ValueHint::FilePath)]
    pub export: Option<PathBuf>,
    /// A figure of the paper (origin, faber, poly, gammas, episodes, quadratic) or beyond it
    /// (selfsim, spectrum, bound, basin; dp on the finite systems), with its parameters as
    /// defaults; with --export, written as SVG.
    #[arg(long, value_name = "NAME", value_parser = Named::new(parse_figure, figure_names), hide_possible_values = true)]
    pub figure: Option<FigureName>,
    /// --figure basin: the grid's x axis, VAR:LO:HI (VAR one of the system's coordinates,
    /// within the range --state keeps it to) [default: each system's, listed in Systems
    /// below].
    #[arg(long = "basin-x", value_name = "VAR:LO:HI", allow_hyphen_values = true)]
    pub basin_x: Option<String>,
    /// --figure basin: the grid's y axis, VAR:LO:HI [default: each system's, listed in
    /// Systems below].
    #[arg(long = "basin-y", value_name = "VAR:LO:HI", allow_hyphen_values = true)]
    pub basin_y: Option<String>,
    /// --figure basin: cells along x and y, each 2..=200 [default: 21x21].
    #[arg(long, value_name = "WxH", value_parser = parse_cells, allow_hyphen_values = true)]
    pub cells: Option<(usize, usize)>,
    /// Headless: write the data as JSON ("-" for stdout) and exit.
    #[arg(long, value_name = "FILE|-", value_hint = ValueHint::FilePath)]
    pub json: Option<String>,
    /// --export: figure width in pixels, 100..=10000.
    #[arg(long, value_name = "PX", default_value_t = 1200, value_parser = parse_size, allow_hyphen_values = true)]
    pub width: u32,
    /// --export: figure height in pixels, 100..=10000.
    #[arg(long, value_name = "PX", default_value_t = 900, value_parser = parse_size, allow_hyphen_values = true)]
    pub height: u32,
    /// Headless: replay this key script on a virtual terminal (needs --snapshot).
    #[arg(long, value_name = "FILE", value_hint = ValueHint::FilePath)]
    pub script: Option<PathBuf>,
    /// --script: write the final screen to FILE, as text ("-" for stdout) or, for a FILE
    /// ending in .svg, as a picture of its cells and colours.
    #[arg(long, value_name = "FILE|-", value_hint = ValueHint::FilePath)]
    pub snapshot: Option<String>,
    /// --script: the virtual terminal's size in cells, 20x10..=1000x500 [default: 120x40].
    #[arg(long, value_name = "WxH", value_parser = parse_terminal_size)]
    pub size: Option<Size>,
    /// Sweep: one run per value of this parameter, NAME=v1,v2,... (repeatable: the grid of
    /// every combination, the first --sweep slowest; a list-valued parameter's values, as
    /// actions, q and state, separated by ;). Needs --jsonl.
    #[arg(long, value_name = "NAME=v1,v2,...", action = clap::ArgAction::Append, allow_hyphen_values = true)]
    pub sweep: Vec<String>,
    /// Sweep: the seeds each grid point runs, A-B (inclusive) or a comma list [default:
    /// 0-19].
    #[arg(long, value_name = "A-B|s1,s2,...")]
    pub seeds: Option<String>,
    /// Sweep: write one JSON row per run to FILE ("-" for stdout), in index order.
    #[arg(long, value_name = "FILE|-", value_hint = ValueHint::FilePath)]
    pub jsonl: Option<String>,
    /// Only the K-th of N shares of the work, 1 <= K <= N: a sweep's runs with index % N
    /// == K - 1, or a basin map's rows (--figure basin --json) r with r % N == K - 1.
    #[arg(long, value_name = "K/N", value_parser = parse_shard)]
    pub shard: Option<Shard>,
    /// Join the shards written with --shard: JSONL files into --jsonl, basin documents
    /// into --json or --export.
    #[arg(long, value_name = "FILE", num_args = 1.., value_hint = ValueHint::FilePath)]
    pub merge: Vec<PathBuf>,
    /// Print a completion script for SHELL on stdout and exit.
    #[arg(long, value_name = "SHELL", exclusive = true)]
    pub completions: Option<clap_complete::Shell>,
    /// Print the man page (roff) on stdout and exit.
    #[arg(long, exclusive = true)]
    pub man: bool,
    /// What `--params FILE` gave, and the file: under every flag given.
    #[arg(skip)]
    pub from_file: Option<(PathBuf, Overrides)>,
}

impl Cli {
    /// The command line's flags as `scorelife-tui` parses them: [`Cli`]'s, with the value
    /// names of `--state`, `--q` and `--actions` those of the system `--system` names
    /// among `args`, if any (`--system Pendulum-v1 --help` reads `--state <th,thd>`).
    pub fn command_for(args: &[std::ffi::OsString]) -> Command {
        let command = Self::command();
        let named = args.iter().enumerate().find_map(|(i, arg)| {
            let arg = arg.to_str()?;
            match arg.strip_prefix("--system=") {
                Some(id) => Some(id),
                None if arg == "--system" => args.get(i + 1)?.to_str(),
                None => None,
            }
        });
        let Some(system) = named.and_then(SystemId::parse) else {
            return command;
        };
        let state = match system.table() {
            Some(_) => "s".to_string(),
            None => system.spec().shorts(),
        };
        let mut command = command.mut_arg("state", |a| a.value_name(state.clone()));
        if !system.is_finite() {
            command = command.mut_arg("q", |a| a.value_name(state));
        }
        if system.fixed_actions().is_none() {
            let plural = system.action_rules().plural.to_uppercase();
            command = command.mut_arg("actions", |a| a.value_name(plural));
        }
        command
    }

    /// [`Cli`] from `args` (the program's name first), read with [`Self::command_for`].
    pub fn try_parse_args(args: Vec<std::ffi::OsString>) -> Result<Self, clap::Error> {
        let matches = Self::command_for(&args).try_get_matches_from(args)?;
        <Self as clap::FromArgMatches>::from_arg_matches(&matches)
    }
}

impl Cli {
    /// The system the lists of numbers are read against: the one given, else the file's.
    fn system(&self) -> SystemId {
        let file = self.from_file.as_ref().and_then(|(_, o)| o.system);
        self.system.or(file).unwrap_or_default()
    }

    /// The flags given, each read as its flag reads it (the lists against the system's
    /// coordinates and actions), without the file's.
    fn flags(&self) -> Result<Overrides, ParamError> {
        let system = self.system();
        let list = |text: &Option<String>, parse: fn(SystemId, &str) -> Result<Coords, _>| {
            text.as_deref()
                .map(|text| parse(system, text).map(|c| c.to_vec()))
                .transpose()
        };
        Ok(Overrides {
            system: self.system,
            preset: self.preset,
            actions: self
                .actions
                .as_deref()
                .map(|text| system.parse_actions(text).map(|a| a.as_slice().to_vec()))
                .transpose()?,
            cost: self.cost,
            q: list(&self.q, SystemId::parse_q)?,
            gamma: self.gamma,
            horizon: self.horizon,
            order: self.order,
            degree: self.degree,
            samples: self.samples,
            controller: self.controller,
            optimizer: self.optimizer,
            replan: self.replan,
            tolerance: self.tolerance,
            budget: self.budget,
            state: list(&self.state, SystemId::parse_state)?,
            seed: self.seed,
            steps: self.steps,
        })
    }

    /// Every parameter given: the flags, over the file's.
    pub fn overrides(&self) -> Result<Overrides, ParamError> {
        let file = self.from_file.clone().map(|(_, o)| o).unwrap_or_default();
        Ok(self.flags()?.or(file))
    }

    /// The preset's parameters (a figure's, where one is asked for and no preset) with
    /// every parameter given on top, validated.
    pub fn params(&self) -> Result<Params, ParamError> {
        let base = match self.figure {
            Some(figure) => figure.defaults(),
            None => Preset::ApproxPaper.params(),
        };
        self.overrides()?.params(base)
    }

    /// A parameter error in one line: the flag's, or the file's where it gave the value.
    fn params_error(&self, error: &ParamError) -> String {
        let from_flags = self.flags().map(|f| f.given()).unwrap_or_default();
        match &self.from_file {
            Some((path, file))
                if file.given().contains(&error.parameter())
                    && !from_flags.contains(&error.parameter()) =>
            {
                format!("--params {}: {}", path.display(), flag_error(error))
            }
            _ => flag_error(error),
        }
    }
}

impl Cli {
    /// What this command line asks for, with the parameters validated and every flag that
    /// needs another beside it checked (in this order, so the first problem is the one named).
    pub fn mode(self) -> Result<Mode, String> {
        let mut cli = self.with_params_file()?;
        cli.export_dir = cli.export_dir.map(|dir| output::expand_home(&dir));
        cli.mode_of_flags()
    }

    fn mode_of_flags(self) -> Result<Mode, String> {
        if let Some(mode) = sweep::mode(&self)? {
            return Ok(mode);
        }
        let given = self.overrides().map_err(|e| self.params_error(&e))?;
        let steps = given.steps.unwrap_or(0);
        let replan_choice = given.replan.unwrap_or(PRESET_REPLAN);
        let params = self.params().map_err(|e| self.params_error(&e))?;
        // every flag given is checked, whether or not the mode uses it
        if let Some(theme) = &self.theme {
            Theme::load(theme)?;
        }
        self.check_paths()?;
        if let Some(dir) = &self.export_dir {
            output::check_folder("export-dir", dir)?;
        }
        let export_dir = self
            .export_dir
            .clone()
            .unwrap_or_else(|| PathBuf::from("."));
        // the basin flags need --figure basin, in every mode
        let grid = self.basin_grid(&params)?;
        let headless = self.headless_flag();
        if let Some(script) = self.script {
            if let Some(other) = headless {
                return Err(format!(
                    "--script {}: cannot be combined with {other}",
                    script.display()
                ));
            }
            let Some(snapshot) = self.snapshot else {
                return Err(format!(
                    "--script {}: expected --snapshot FILE (or - for stdout) beside it",
                    script.display()
                ));
            };
            return Ok(Mode::Script(ScriptOptions {
                start: Start {
                    params,
                    replan_choice,
                    steps,
                    export_dir,
                },
                script,
                snapshot,
                size: self.size.unwrap_or(DEFAULT_SIZE),
                theme: self.theme,
            }));
        }
        if let Some(flag) = [
            self.snapshot.is_some().then_some("--snapshot"),
            self.size.is_some().then_some("--size"),
        ]
        .into_iter()
        .flatten()
        .next()
        {
            return Err(format!("{flag}: expected --script FILE beside it"));
        }
        // the folder of the e key: refused rather than dropped where no e is pressed
        if let Some(dir) = &self.export_dir
            && let Some(other) = headless
        {
            return Err(format!(
                "--export-dir {}: cannot be combined with {other} (it is the folder of the \
                 explorer's e key; --export takes the file's path)",
                dir.display()
            ));
        }
        // how every SVG of this run is drawn
        let drawing = Drawing {
            width: self.width,
            height: self.height,
            theme: self.theme.clone(),
        };
        if !self.merge.is_empty() {
            return self.basin_merge(&params, grid, steps, drawing);
        }
        if self.figure == Some(FigureName::Basin) {
            if self.export.is_none() && self.json.is_none() {
                return Err(
                    "--figure basin: expected --export FILE.svg or --json FILE beside it".into(),
                );
            }
            let rows = match self.shard {
                None => None,
                Some(shard) => {
                    if let Some(path) = &self.export {
                        return Err(format!(
                            "--shard {}/{}: cannot be combined with --export {} (a shard holds \
                             some rows of the map; --merge the shards' --json into --export)",
                            shard.k,
                            shard.n,
                            path.display()
                        ));
                    }
                    Some((0..grid.y.cells).filter(|&r| shard.takes(r)).collect())
                }
            };
            return Ok(Mode::Basin(Box::new(BasinOptions {
                controllers: self.basin_pair(&params)?,
                grid,
                rows,
                export: self.export,
                json: self.json,
                steps,
                drawing: drawing.clone(),
            })));
        }
        if let Some(name) = self.figure {
            if name == FigureName::Dp
                && let Some(refusal) = crate::analysis::dp::refusal(&params)
            {
                return Err(refusal);
            }
            if let Some(json) = self.json {
                return Err(format!(
                    "--json {json}: cannot be combined with --figure (a figure has no single \
                     curve; write the curve with --export FILE.svg --json FILE)"
                ));
            }
            let Some(path) = self.export else {
                return Err(format!(
                    "--figure {}: expected --export FILE.svg beside it",
                    name.name()
                ));
            };
            return Ok(Mode::Figure(FigureOptions {
                params,
                name,
                path,
                steps,
                drawing: drawing.clone(),
            }));
        }
        if let Some(path) = self.export {
            return Ok(Mode::Export(ExportOptions {
                params,
                path,
                json: self.json,
                steps,
                drawing,
            }));
        }
        if let Some(target) = self.json {
            return Ok(Mode::Json(JsonOptions {
                params,
                target,
                steps,
            }));
        }
        Ok(Mode::Explore(ExploreOptions {
            start: Start {
                params,
                replan_choice,
                steps,
                export_dir,
            },
            theme: self.theme,
        }))
    }
}

impl Cli {
    /// The basin map's two controllers: the one `--controller` names with the parameters
    /// given, the other at its preset, sharing the cost, weights, γ and horizon given as
    /// flags, and those of a `--params` file that differ from the named one's preset (so a
    /// map's own document read back gives the same pair).
    fn basin_pair(&self, params: &Params) -> Result<[Params; 2], String> {
        let flags = self.flags().map_err(|e| self.params_error(&e))?;
        let mut shared = basin::Shared::given(&flags);
        if self.from_file.is_some() {
            shared = shared.or(basin::Shared::differing(params));
        }
        basin::pair(params, &shared).map_err(|e| {
            let partner = match params.controller {
                ControllerKind::Approx => "exact controller at exact-paper",
                _ => "approximate controller at approx-paper",
            };
            format!(
                "{} (for the {partner} beside --controller {}); expected a value both \
                 controllers take",
                flag_error(&e),
                params.controller.name()
            )
        })
    }
}

impl Cli {
    /// `--merge FILE... --json FILE|- and/or --export FILE.svg`: basin shards joined; with
    /// `--figure basin`, checked against the map its flags describe.
    fn basin_merge(
        self,
        params: &Params,
        grid: Grid,
        steps: usize,
        drawing: Drawing,
    ) -> Result<Mode, String> {
        let first = self.merge[0].display().to_string();
        let expected = match self.figure {
            None => None,
            Some(FigureName::Basin) => {
                let controllers = self.basin_pair(params)?;
                let steps = basin::episode_steps(&controllers[0], steps);
                let empty = basin::Basin {
                    grid,
                    steps,
                    maps: controllers.into_iter().map(basin::Map::empty).collect(),
                    rows: None,
                };
                Some(basin::header(&empty.json()))
            }
            Some(other) => {
                return Err(format!(
                    "--merge {first}: cannot be combined with --figure {} (--merge joins \
                     --figure basin shards)",
                    other.name()
                ));
            }
        };
        let outputs = [
            self.json
                .as_deref()
                .filter(|t| *t != "-")
                .map(PathBuf::from),
            self.export.clone(),
        ];
        for out in outputs.iter().flatten() {
            if let Some(file) = self.merge.iter().find(|f| output::same_file(f, out)) {
                return Err(format!(
                    "{}: expected another file than --merge {}",
                    out.display(),
                    file.display()
                ));
            }
        }
        Ok(Mode::BasinMerge(BasinMergeOptions {
            files: self.merge,
            expected,
            json: self.json,
            export: self.export,
            drawing,
        }))
    }
}

impl Cli {
    /// The flags with those of `--params FILE` under them: every parameter (and `--steps`)
    /// not given on the command line is the file's.
    pub fn with_params_file(mut self) -> Result<Self, String> {
        let Some(path) = self.params_file.take() else {
            return Ok(self);
        };
        let overrides =
            params_file::read(&path).map_err(|e| format!("--params {}: {e}", path.display()))?;
        self.from_file = Some((path, overrides));
        Ok(self)
    }

    /// The command line's parameters with one flag given anew (the explorer's typed
    /// value): `flag` parsed and validated exactly as on the command line, over `params`.
    /// `keep` names the parameters of `params` that stay beside it (the rest follow it as
    /// on the command line: a preset's own values, an action set's order).
    pub fn params_with(
        params: &Params,
        keep: &[&str],
        flag: &str,
        text: &str,
    ) -> Result<Params, String> {
        let kept = Overrides::of(params).only(|key| keep.contains(&key) && key != flag);
        let mut given = Self::try_parse_from(["scorelife-tui", &format!("--{flag}"), text])
            .map_err(|e| {
                one_line(&e).unwrap_or_else(|| format!("--{flag} {text}: {}", e.kind()))
            })?;
        given.from_file = Some((PathBuf::new(), kept));
        given.params().map_err(|e| flag_error(&e))
    }

    /// Gives the parameter flag `name` the value it has in `from`; whether it was given
    /// here already. None for a name that is no parameter flag.
    pub fn set_flag_from(&mut self, name: &str, from: &Cli) -> Option<bool> {
        macro_rules! flags {
            ($($flag:ident),*) => {
                match name {
                    $(stringify!($flag) => {
                        let given = self.$flag.is_some();
                        self.$flag = from.$flag.clone();
                        Some(given)
                    })*
                    _ => None,
                }
            };
        }
        flags!(
            system, preset, actions, cost, q, gamma, horizon, order, degree, samples, controller,
            optimizer, replan, tolerance, budget, state
        )
    }

    /// The parameters with one more error message: a parameter error of `params` in one line.
    pub fn params_line(&self) -> Result<Params, String> {
        self.params().map_err(|e| self.params_error(&e))
    }

    /// The checks every mode makes of the flags it does not use: the theme, the paths, the
    /// explorer's folder and the basin flags (which need `--figure basin`).
    pub fn check_common(&self, params: &Params) -> Result<(), String> {
        if let Some(theme) = &self.theme {
            Theme::load(theme)?;
        }
        self.check_paths()?;
        if let Some(dir) = &self.export_dir {
            output::check_folder("export-dir", dir)?;
        }
        self.basin_grid(params).map(drop)
    }

    /// No output overwrites an input (`--script`, a `--theme` file) or another output.
    fn check_paths(&self) -> Result<(), String> {
        let theme = self
            .theme
            .as_deref()
            .filter(|name| Theme::builtin(name).is_none())
            .map(Path::new);
        let mut inputs = vec![
            ("script", self.script.as_deref()),
            ("theme", theme),
            // read already (with_params_file), and never to be written over
            (
                "params",
                self.params_file
                    .as_deref()
                    .or(self.from_file.as_ref().map(|(path, _)| path.as_path())),
            ),
        ];
        inputs.extend(self.merge.iter().map(|f| ("merge", Some(f.as_path()))));
        let outputs = [
            ("snapshot", self.snapshot.as_deref().map(Path::new)),
            ("jsonl", self.jsonl.as_deref().map(Path::new)),
            ("json", self.json.as_deref().map(Path::new)),
            ("export", self.export.as_deref()),
        ];
        let present = |list: &[(&'static str, Option<&Path>)]| -> Vec<(&'static str, PathBuf)> {
            list.iter()
                .filter_map(|(flag, path)| Some((*flag, (*path)?.to_path_buf())))
                .filter(|(_, path)| path != Path::new("-"))
                .collect()
        };
        // stdout holds one document: --json - and --export - would run into each other
        // (--snapshot joins neither: --script refuses them, and says so)
        let on_stdout: Vec<&str> = outputs
            .iter()
            .filter(|(flag, path)| *flag != "snapshot" && *path == Some(Path::new("-")))
            .map(|(flag, _)| *flag)
            .collect();
        if let [first, second, ..] = on_stdout[..] {
            return Err(format!(
                "--{second} -: expected a file, stdout (-) is --{first}'s already"
            ));
        }
        output::check_distinct(&present(&inputs), &present(&outputs))
    }

    /// The `--basin-x`/`--basin-y`/`--cells` flags given, by name and value, in that order.
    fn basin_flags(&self) -> Vec<String> {
        let axis = |flag: &str, a: &Option<String>| a.as_ref().map(|t| format!("--{flag} {t}"));
        [
            axis("basin-x", &self.basin_x),
            axis("basin-y", &self.basin_y),
            self.cells.map(|(w, h)| format!("--cells {w}x{h}")),
        ]
        .into_iter()
        .flatten()
        .collect()
    }

    /// The first headless mode given (`--figure`, `--export`, `--json`), which the
    /// explorer-only flags cannot join.
    fn headless_flag(&self) -> Option<&'static str> {
        [
            self.figure.is_some().then_some("--figure"),
            self.export.is_some().then_some("--export"),
            self.json.is_some().then_some("--json"),
        ]
        .into_iter()
        .flatten()
        .next()
    }

    /// The basin grid of `--figure basin`: the flags on top of the default grid, around
    /// the given `--state` (zeros if none). The flags without `--figure basin` are an error.
    pub fn basin_grid(&self, params: &Params) -> Result<Grid, String> {
        // a finite system's map is its board, every cell: no axis to name or parse
        if params.system.is_finite()
            && let Some(flag) = self.basin_flags().first()
        {
            let beside = if self.figure == Some(FigureName::Basin) {
                ""
            } else {
                ", and only beside --figure basin"
            };
            return Err(format!(
                "{flag}: expected no grid on {} (its basin map is every cell of the board{beside})",
                params.system.id()
            ));
        }
        // the axes name the system's coordinates
        let range = |flag: &str, text: &Option<String>| {
            text.as_deref()
                .map(|text| {
                    GridAxis::parse_range(params.system, text)
                        .map_err(|e| format!("--{flag} {text}: {e}"))
                })
                .transpose()
        };
        let (x, y) = (
            range("basin-x", &self.basin_x)?,
            range("basin-y", &self.basin_y)?,
        );
        if self.figure != Some(FigureName::Basin) {
            return match self.basin_flags().first() {
                Some(flag) => Err(format!("{flag}: expected --figure basin beside it")),
                None => Ok(Grid::of(params.system)),
            };
        }
        if params.system.is_finite() {
            return Ok(Grid {
                base: Grid::base_of(params),
                ..Grid::of(params.system)
            });
        }
        let mut grid = Grid {
            base: Grid::base_of(params),
            ..Grid::of(params.system)
        };
        if let Some((var, lo, hi)) = x {
            grid.x = GridAxis {
                var,
                lo,
                hi,
                ..grid.x
            };
        }
        if let Some((var, lo, hi)) = y {
            grid.y = GridAxis {
                var,
                lo,
                hi,
                ..grid.y
            };
        }
        if let Some((w, h)) = self.cells {
            grid.x.cells = w;
            grid.y.cells = h;
        }
        if grid.x.var == grid.y.var {
            return Err(format!(
                "--basin-y {}: expected another variable than --basin-x's",
                grid.y.var.name()
            ));
        }
        Ok(grid)
    }
}

/// A parameter error as the command line reports it: the flag (every parameter's flag bears
/// its name), the value and what is allowed.
pub fn flag_error(error: &ParamError) -> String {
    format!(
        "--{} {}: expected {}",
        error.parameter(),
        error.value(),
        error.allowed()
    )
}

/// A bad value as one line: the flag, the value and what is allowed. None for the errors
/// clap words best itself (an unknown flag with its "similar argument" tip, a missing value,
/// help and version), which it prints with the usage line.
pub fn one_line(error: &clap::Error) -> Option<String> {
    let context = |kind| error.get(kind).map(ToString::to_string);
    let flag = context(ContextKind::InvalidArg).map(|arg| {
        arg.split_whitespace()
            .next()
            .unwrap_or_default()
            .to_string()
    });
    let given = context(ContextKind::InvalidValue);
    let value = given.clone().filter(|v| !v.is_empty());
    match (error.kind(), flag, value) {
        (ErrorKind::ValueValidation, Some(flag), value) => {
            let reason = std::error::Error::source(error)
                .map(ToString::to_string)
                .unwrap_or_default();
            // an empty value (`--gamma ''`) is shown as the shell would take it
            let value = value.unwrap_or_else(|| "''".to_string());
            Some(format!("{flag} {value}: {reason}"))
        }
        (ErrorKind::InvalidValue, Some(flag), Some(value)) => {
            let allowed = match error.get(ContextKind::ValidValue) {
                Some(ContextValue::Strings(values)) => {
                    format!("expected one of {}", values.join(", "))
                }
                _ => "expected a value".to_string(),
            };
            Some(format!("{flag} {value:?}: {allowed}"))
        }
        // help and version, an unknown flag (clap's tip and usage help there) and a missing
        // value keep clap's own message
        (
            ErrorKind::DisplayHelp
            | ErrorKind::DisplayVersion
            | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand
            | ErrorKind::UnknownArgument
            | ErrorKind::InvalidSubcommand
            | ErrorKind::InvalidValue,
            _,
            _,
        ) => None,
        // anything else (a repeated flag, flags that conflict, too many values...): the
        // first line of clap's message, which names the flags
        _ => {
            let text = error.render().to_string();
            let line = text.lines().next().unwrap_or_default();
            let line = line.strip_prefix("error: ").unwrap_or(line).trim();
            (!line.is_empty()).then(|| line.to_string())
        }
    }
}

/// An empty value given to a flag with a fixed set of values (`--preset ''`), which clap
/// reports as a missing one: one line too, when an empty argument was given.
pub fn one_line_empty(error: &clap::Error, empty_given: bool) -> Option<String> {
    if !empty_given || error.kind() != ErrorKind::InvalidValue {
        return None;
    }
    let flag = error
        .get(ContextKind::InvalidArg)?
        .to_string()
        .split_whitespace()
        .next()?
        .to_string();
    let allowed = match error.get(ContextKind::ValidValue) {
        Some(ContextValue::Strings(values)) => format!("expected one of {}", values.join(", ")),
        _ => "expected a value".to_string(),
    };
    Some(format!("{flag} '': {allowed}"))
}

/// `--completions SHELL`: the completion script.
pub fn completions(shell: clap_complete::Shell) -> Vec<u8> {
    let mut command = Cli::command();
    let mut out = Vec::new();
    clap_complete::generate(shell, &mut command, "scorelife-tui", &mut out);
    if shell == clap_complete::Shell::Zsh {
        zsh_value_names_escaped(&command, out)
    } else {
        out
    }
}

/// zsh's `_arguments` spec `--flag=[help]:message:action` splits at colons, and
/// clap_complete leaves those of a value name bare (`--basin-x`'s `VAR:LO:HI` then reads as
/// the message `VAR` and the action `LO`): they are escaped here, as it escapes the help's.
fn zsh_value_names_escaped(command: &Command, script: Vec<u8>) -> Vec<u8> {
    let Ok(mut text) = String::from_utf8(script) else {
        unreachable!("clap_complete writes UTF-8");
    };
    for arg in command.get_arguments() {
        for name in arg.get_value_names().into_iter().flatten() {
            if name.contains(':') {
                let escaped = name.replace(':', "\\:");
                text = text.replace(&format!("]:{name}:"), &format!("]:{escaped}:"));
            }
        }
    }
    text.into_bytes()
}

/// `--man`: the man page.
pub fn man_page() -> Vec<u8> {
    let mut out = Vec::new();
    // writing into memory cannot fail
    let _ = help::man(&mut out);
    out
}

fn number<T: std::str::FromStr>(text: &str, allowed: &str) -> Result<T, String> {
    text.trim()
        .parse()
        .map_err(|_| format!("expected {allowed}"))
}

fn in_range<T: std::str::FromStr + PartialOrd>(
    text: &str,
    lo: T,
    hi: T,
    allowed: &str,
) -> Result<T, String> {
    let value: T = number(text, allowed)?;
    if value < lo || value > hi {
        return Err(format!("expected {allowed}"));
    }
    Ok(value)
}

/// A parameter's value of `--json`'s `params` as its flag takes it (`-10,10` for a list);
/// None for `null` (no state given).
fn flag_value(key: &str, value: &Value) -> Result<Option<String>, String> {
    Ok(Some(match value {
        Value::Null => return Ok(None),
        Value::String(text) => text.clone(),
        Value::Number(n) => number_text(n),
        Value::Array(items) => items
            .iter()
            .map(|item| match item {
                Value::Number(n) => Ok(number_text(n)),
                _ => Err(format!("params.{key}: expected a list of numbers")),
            })
            .collect::<Result<Vec<_>, _>>()?
            .join(","),
        _ => {
            return Err(format!(
                "params.{key} {value}: expected a string, a number or a list of numbers"
            ));
        }
    }))
}

/// A number as a flag takes it: an integer as it is, a float as Rust writes it (the
/// shortest text that reads back to the same bits: `-10` for -10.0, `0.8`).
fn number_text(n: &serde_json::Number) -> String {
    match n.as_f64() {
        Some(v) if n.is_f64() => v.to_string(),
        _ => n.to_string(),
    }
}

/// The value of the parameter `flag` in `params`, as its flag takes it (empty for none).
pub fn flag_text(params: &Params, flag: &str) -> String {
    let value = serde_json::json!(params);
    value
        .get(flag)
        .and_then(|v| flag_value(flag, v).ok().flatten())
        .unwrap_or_default()
}

/// The parameters a `--params` file may hold: those of `--json`'s `params`, by flag name
/// (the explorer's typed values keep all of them but `steps`).
pub const PARAMS_FLAGS: [&str; 18] = [
    "system",
    "preset",
    "actions",
    "cost",
    "q",
    "gamma",
    "horizon",
    "order",
    "degree",
    "samples",
    "controller",
    "optimizer",
    "replan",
    "tolerance",
    "budget",
    "state",
    "seed",
    "steps",
];

const PRESETS: [(&str, Preset); 2] = [
    ("approx-paper", Preset::ApproxPaper),
    ("exact-paper", Preset::ExactPaper),
];
const COSTS: [(&str, CostKind); 3] = [
    ("quadratic", CostKind::Quadratic),
    ("alive", CostKind::Alive),
    ("reward", CostKind::Reward),
];
const CONTROLLERS: [(&str, ControllerKind); 4] = [
    ("approx", ControllerKind::Approx),
    ("exact", ControllerKind::Exact),
    ("bound", ControllerKind::Bound),
    ("dp", ControllerKind::Dp),
];
const OPTIMIZERS: [(&str, Optimizer); 2] =
    [("global", Optimizer::Global), ("paper", Optimizer::Paper)];

fn names<T>(choices: &[(&'static str, T)]) -> Vec<&'static str> {
    choices.iter().map(|(name, _)| *name).collect()
}

fn system_names() -> Vec<&'static str> {
    SystemId::ALL.iter().map(|s| s.id()).collect()
}

fn figure_names() -> Vec<&'static str> {
    crate::analysis::FIGURES
        .iter()
        .chain([&crate::analysis::BASIN, &crate::analysis::DP])
        .map(|(name, _)| *name)
        .collect()
}

/// A flag taking one of a few names: parsed (and refused, in one line) by its function,
/// the names offered to shell completion (and hidden from `--help`, whose text lists them).
#[derive(Clone)]
struct Named<T> {
    parse: fn(&str) -> Result<T, String>,
    names: fn() -> Vec<&'static str>,
}

impl<T> Named<T> {
    fn new(parse: fn(&str) -> Result<T, String>, names: fn() -> Vec<&'static str>) -> Self {
        Self { parse, names }
    }
}

impl<T: Clone + Send + Sync + 'static> TypedValueParser for Named<T> {
    type Value = T;

    fn parse_ref(&self, cmd: &Command, arg: Option<&Arg>, value: &OsStr) -> Result<T, clap::Error> {
        self.parse.parse_ref(cmd, arg, value)
    }

    fn possible_values(&self) -> Option<Box<dyn Iterator<Item = PossibleValue> + '_>> {
        Some(Box::new((self.names)().into_iter().map(PossibleValue::new)))
    }
}

fn one_of<T: Copy>(text: &str, choices: &[(&str, T)]) -> Result<T, String> {
    choices
        .iter()
        .find(|(name, _)| *name == text)
        .map(|(_, v)| *v)
        .ok_or_else(|| {
            let names: Vec<&str> = choices.iter().map(|(n, _)| *n).collect();
            format!("expected one of {}", names.join(", "))
        })
}

fn parse_system(text: &str) -> Result<SystemId, String> {
    SystemId::parse(text).ok_or_else(|| format!("expected one of {}", system_names().join(", ")))
}

fn parse_preset(text: &str) -> Result<Preset, String> {
    one_of(text, &PRESETS)
}

fn parse_figure(text: &str) -> Result<FigureName, String> {
    FigureName::parse(text)
}

fn parse_cost(text: &str) -> Result<CostKind, String> {
    one_of(text, &COSTS)
}

fn parse_controller(text: &str) -> Result<ControllerKind, String> {
    one_of(text, &CONTROLLERS)
}

fn parse_optimizer(text: &str) -> Result<Optimizer, String> {
    one_of(text, &OPTIMIZERS)
}

fn parse_gamma(text: &str) -> Result<f64, String> {
    let gamma: f64 = number(text, GAMMA_RANGE)?;
    if gamma > 0.0 && gamma < 1.0 {
        Ok(gamma)
    } else {
        Err(format!("expected {GAMMA_RANGE}"))
    }
}

fn parse_horizon(text: &str) -> Result<usize, String> {
    in_range(
        text,
        1,
        MAX_HORIZON,
        &format!("an integer in 1..={MAX_HORIZON}"),
    )
}

fn parse_order(text: &str) -> Result<u32, String> {
    in_range(
        text,
        1,
        MAX_ORDER,
        &format!("an integer in 1..={MAX_ORDER}"),
    )
}

fn parse_degree(text: &str) -> Result<usize, String> {
    in_range(
        text,
        0,
        MAX_DEGREE,
        &format!("an integer in 0..={MAX_DEGREE}"),
    )
}

fn parse_samples(text: &str) -> Result<usize, String> {
    in_range(
        text,
        1,
        10_000_000,
        "an integer in 1..=10000000, above --degree",
    )
}

fn parse_replan(text: &str) -> Result<usize, String> {
    in_range(
        text,
        1,
        MAX_HORIZON,
        "an integer in 1..=order (bound: 1..=horizon)",
    )
}

fn parse_tolerance(text: &str) -> Result<f64, String> {
    let allowed = "a finite number above 0";
    let tolerance: f64 = number(text, allowed)?;
    if tolerance.is_finite() && tolerance > 0.0 {
        Ok(tolerance)
    } else {
        Err(format!("expected {allowed}"))
    }
}

fn parse_budget(text: &str) -> Result<u64, String> {
    in_range(
        text,
        1,
        MAX_BUDGET,
        &format!("an integer in 1..={MAX_BUDGET} (prefixes expanded)"),
    )
}

fn parse_seed(text: &str) -> Result<u64, String> {
    number(text, "a non-negative integer below 2^64")
}

fn parse_size(text: &str) -> Result<u32, String> {
    let range = crate::present::svg::SIZE_RANGE;
    in_range(
        text,
        *range.start(),
        *range.end(),
        &format!(
            "an integer number of pixels in {}..={}",
            range.start(),
            range.end()
        ),
    )
}

fn parse_steps(text: &str) -> Result<usize, String> {
    number(text, "a non-negative integer")
}

fn parse_terminal_size(text: &str) -> Result<Size, String> {
    Size::parse(text)
}

fn parse_cells(text: &str) -> Result<(usize, usize), String> {
    let allowed = || {
        format!(
            "expected WxH, each an integer in {}..={}",
            CELLS_RANGE.start(),
            CELLS_RANGE.end()
        )
    };
    let (w, h) = text.split_once(['x', 'X']).ok_or_else(allowed)?;
    let side = |t: &str| {
        t.trim()
            .parse::<usize>()
            .ok()
            .filter(|n| CELLS_RANGE.contains(n))
    };
    match (side(w), side(h)) {
        (Some(w), Some(h)) => Ok((w, h)),
        _ => Err(allowed()),
    }
}
