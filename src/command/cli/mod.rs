//! The command line: the flags `scorelife-tui` takes (listed in the README) and, in the
//! modules below, what is read from them: the flags' values, the parameters they give over
//! a `--params` file and a preset, the mode they ask for, the basin map's flags, their
//! errors as one line, and the completion scripts and man page made from them.

mod basin;
mod error;
mod manual;
mod one_line;
mod params;
pub mod params_file;
mod run_mode;
mod sweep_flags;
mod values;

pub use error::CliError;
pub use manual::{completions, man_page};
pub use one_line::{flag_error, one_line, one_line_empty};
pub use params::{PARAMS_FLAGS, flag_text};
pub use sweep_flags::{SWEPT, SweepFlagError};

use crate::analysis::FigureName;
use crate::command::help;
use crate::command::mode::{Shard, Size, parse_shard};
use crate::engine::control::Optimizer;
use crate::engine::overrides::Overrides;
use crate::engine::params::{ControllerKind, CostKind, Preset};
use crate::engine::systems::SystemId;
use clap::{Command, CommandFactory, Parser, ValueHint};
use std::path::PathBuf;
use values::{
    CONTROLLERS, COSTS, Named, OPTIMIZERS, PRESETS, figure_names, names, parse_budget, parse_cells,
    parse_controller, parse_cost, parse_degree, parse_figure, parse_gamma, parse_horizon,
    parse_optimizer, parse_order, parse_preset, parse_replan, parse_samples, parse_seed,
    parse_size, parse_steps, parse_system, parse_terminal_size, parse_tolerance, system_names,
};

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
