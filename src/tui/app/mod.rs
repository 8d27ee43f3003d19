//! The explorer's state and its one entry point for change, `App::update(Action)`.
//! Heavy work goes to the worker; `poll` / `wait_idle` apply what comes back. Nothing here
//! touches a terminal or a file: what needs one comes back from `update` as a [`Command`]
//! for the runner (the terminal loop, the script replay). So tests drive it key by key and
//! render it on a TestBackend.
//!
//! The state and its small types are here; `impl App` is split along its seams, one file
//! each: `accessors` (reading the state, the status line), `work` (the worker, the
//! episode's steps, the answers that come back), `chart` (the live chart's work: curve,
//! zoom nodes, min S), `keys` (`update`, the prompt line of `e`, going back), `screens`
//! (Theorem 2's view, the figures, the basin map, each with its work), `edit` (changing a
//! parameter) and `lens` (zoom, window, cursor). Each screen owns the state it shows: its
//! typed slot of work and the latest result of it.

mod accessors;
mod chart;
mod edit;
mod keys;
mod lens;
mod screens;
mod work;

use super::colors::Colors;
use super::jobs::DecideJob;
pub use super::jobs::{Fine, SearchView, SelfSimView};
use super::slot::Slot;
use super::worker::Worker;
use crate::analysis::basin::{self, Grid, Map};
use crate::analysis::{self, FigureName, Spectrum};
use crate::command::mode::{Start, default_replan_choice};
use crate::engine::control::Controller;
use crate::engine::curve::Curve;
use crate::engine::episode::Episode;
use crate::engine::params::Params;
use crate::present::figure::{Sheet, Window};
use crate::present::theme::{BUILTIN, Theme};
use chart::ChartState;
use screens::{BasinState, FigureState, SelfSimState};
use std::path::PathBuf;
use std::time::Duration;

/// How the app presents itself, fixed at start.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Options {
    /// No wall-clock text (compute times, spinner phase): the screen depends only on the
    /// state, so snapshots and `--script` replays are identical on any machine.
    pub deterministic: bool,
    /// The colours the terminal shows (none under `NO_COLOR`).
    pub colors: Colors,
}

/// What an update asks of whoever runs the app (it changes only its own state itself).
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Command {
    /// `e` where nobody types (a script): write the view shown as SVG into the export
    /// directory under a free default name (`tui::export`), then [`App::report`] the outcome.
    Export,
    /// `e` in the explorer: open the prompt line ([`App::open_prompt`]) with the default path.
    AskExportPath,
    /// Enter on the prompt line: write the view to this new file, then
    /// [`App::prompt_answered`] with the outcome.
    ExportTo(PathBuf),
}

/// The prompt line (in place of the status line's message): the SVG's path of `e`, or a
/// value typed for a parameter (Enter on its row), editable; while it is open, keys go to
/// it and not to the keymap.
#[derive(Debug, Clone, Default)]
pub struct Prompt {
    pub input: tui_input::Input,
    /// What Enter does with the line.
    pub purpose: PromptFor,
}

/// What the prompt line is for.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub enum PromptFor {
    /// The path of the SVG `e` writes.
    #[default]
    Export,
    /// A value for this parameter, read as its flag is.
    Param(Param),
}

/// The rows of the parameters panel, in order; `up`/`down` select, `+`/`-` change.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Param {
    Preset,
    Cost,
    Gamma,
    Horizon,
    Order,
    Degree,
    Samples,
    Controller,
    Optimizer,
    Replan,
    /// The certified search's tolerance and budget.
    Tolerance,
    Budget,
    Actions,
    Seed,
}

pub const PARAMS: [Param; 14] = [
    Param::Preset,
    Param::Cost,
    Param::Gamma,
    Param::Horizon,
    Param::Order,
    Param::Degree,
    Param::Samples,
    Param::Controller,
    Param::Optimizer,
    Param::Replan,
    Param::Tolerance,
    Param::Budget,
    Param::Actions,
    Param::Seed,
];

/// The chart marker (`m`): braille by default, dot and half-block for fonts without braille.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub enum ChartMarker {
    #[default]
    Braille,
    Dot,
    HalfBlock,
}

impl ChartMarker {
    pub fn next(self) -> Self {
        match self {
            ChartMarker::Braille => ChartMarker::Dot,
            ChartMarker::Dot => ChartMarker::HalfBlock,
            ChartMarker::HalfBlock => ChartMarker::Braille,
        }
    }
}

/// Whose parameters a figure (`F`) is built with; `P` switches while one is shown.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub enum FigureParams {
    /// The explorer's own, where the figure depends on them ([`FigureName::yours`]).
    #[default]
    Yours,
    /// The paper's, for the action set chosen (what `--figure NAME` uses by default).
    Paper,
}

impl FigureParams {
    fn other(self) -> Self {
        match self {
            FigureParams::Yours => FigureParams::Paper,
            FigureParams::Paper => FigureParams::Yours,
        }
    }
}

/// What a paper figure is built with: its parameters and episode steps.
pub type FigureSetup = fn(FigureName) -> (Params, usize);

/// The paper's parameters and steps for a figure (what `--figure NAME` uses by default).
pub fn paper_setup(name: FigureName) -> (Params, usize) {
    (name.defaults(), name.default_steps())
}

/// The deepest binary level the zoom computes (l = k / 2^level stays exact in an f64);
/// for M actions, the deepest level n with M^n <= 2^50.
pub const MAX_FINE_ORDER: u32 = 50;
/// The cursor moves by this fraction of the window.
pub const CURSOR_STEPS: f64 = 64.0;
/// How many digits of the cursor's l the screen spells as actions, at most.
pub const MAX_SHOWN_DIGITS: usize = 24;

/// What fills the chart area. A figure is shown over one of the live views, and Esc (or
/// `F` past the last figure) returns to that view.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub enum Screen {
    /// The Score-life chart of the current state.
    #[default]
    Chart,
    /// Theorem 2 at the current step (`s`).
    SelfSim,
    /// One of the paper's figures (`F`), over the live view `over`.
    Figure { name: FigureName, over: Live },
    /// The basin map of both controllers (`b`), over the live view `over`.
    Basin { over: Live },
}

/// The views that follow the episode; a figure is opened over one of them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Live {
    Chart,
    SelfSim,
}

impl Screen {
    /// Whether the self-similarity view is open, shown or under a figure (its result is
    /// kept current either way).
    pub fn selfsim_open(self) -> bool {
        self.live() == Live::SelfSim
    }

    /// The figure shown, if any.
    pub fn figure(self) -> Option<FigureName> {
        match self {
            Screen::Figure { name, .. } => Some(name),
            _ => None,
        }
    }

    /// The live view shown, or under the figure.
    pub fn live(self) -> Live {
        match self {
            Screen::Chart => Live::Chart,
            Screen::SelfSim => Live::SelfSim,
            Screen::Figure { over, .. } | Screen::Basin { over } => over,
        }
    }

    fn of(live: Live) -> Self {
        match live {
            Live::Chart => Screen::Chart,
            Live::SelfSim => Screen::SelfSim,
        }
    }
}

/// The latest result of each kind of work, as the screens keep them (a superseded
/// request's answer never lands here).
#[derive(Clone, Copy)]
pub struct Latest<'a> {
    /// The curve and the parameters it was computed with.
    pub curve: &'a Option<(Curve, Params)>,
    /// The same curve for the screen: nodes reduced to their envelope, no coefficients.
    pub display: &'a Option<Curve>,
    pub curve_time: Option<Duration>,
    /// The coefficient spectrum of the curve (computed with it on the worker).
    pub spectrum: &'a Option<Spectrum>,
    /// The finer nodes of the zoomed window (None at zoom 0).
    pub fine: &'a Option<Fine>,
    pub fine_time: Option<Duration>,
    /// Theorem 2 at the current step, while its view is open.
    pub selfsim: &'a Option<SelfSimView>,
    /// The latest figure built: its name and its sheet, or why it could not be built.
    pub sheet: &'a Option<(FigureName, Result<Sheet, analysis::Error>)>,
    /// The basin map of the current parameters, as far as it is computed (kept when
    /// finished until a parameter changes).
    pub basin: &'a Option<BasinView>,
    /// The certified minimum of S at the latest curve's state, once searched.
    pub search: &'a Option<SearchView>,
}

/// The basin map (`b`): both controllers' episode lengths over a grid of initial states,
/// filled in row by row as the worker finishes them.
#[derive(Debug, Clone, PartialEq)]
pub struct BasinView {
    pub grid: Grid,
    /// The longest episode.
    pub steps: usize,
    /// `[approx, exact]`, with the rows done so far (from the grid's first y value up).
    pub maps: Vec<Map>,
    /// Why a row could not be computed, if one could not.
    pub error: Option<String>,
}

impl BasinView {
    pub fn rows_done(&self) -> usize {
        self.maps.first().map_or(0, |m| m.lengths.len())
    }

    pub fn finished(&self) -> bool {
        self.rows_done() >= self.grid.y.cells
    }

    /// Whether the map is the one of these parameters.
    fn is_for(&self, params: &Params) -> bool {
        let wanted = basin::pair_of(params);
        self.maps.len() == wanted.len()
            && self.maps.iter().zip(&wanted).all(|(m, p)| m.params == *p)
    }
}

/// The grid and episode length of the basin map (the `--figure basin` defaults unless set).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BasinSetup {
    /// The two axes and their cells; the base state comes from the parameters.
    pub grid: Grid,
    pub steps: usize,
}

impl Default for BasinSetup {
    fn default() -> Self {
        Self {
            grid: Grid::default(),
            steps: basin::episode_steps(&Params::default(), 0),
        }
    }
}

/// The part of [0, 1] the chart shows, and the cursor in it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Lens {
    /// Zoom depth: the window is M^-zoom wide for M actions (2^-zoom for two).
    pub zoom: u32,
    pub window: Window,
    pub cursor: f64,
}

/// `--steps K`: the first K steps of the episode, taken one after the other before the curve
/// is computed again (only the last state's curve is drawn).
#[derive(Debug, Clone, PartialEq, Eq)]
struct PreSteps {
    /// The episode's steps when they started.
    from: usize,
    count: usize,
    /// What the steps together need, when that is heavy (", which need about ...").
    heavy: String,
}

/// The last message for the user (a change made, an error).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Status {
    pub text: String,
    pub is_error: bool,
}

/// How the app looks: the themes `t` cycles through and the chart marker `m` picks.
struct Looks {
    themes: Vec<Theme>,
    theme_index: usize,
    marker: ChartMarker,
}

/// Fixed at start: how the app presents itself, where `e` writes, how figures are built.
struct Setup {
    options: Options,
    export_dir: PathBuf,
    /// Whether `e` asks for the path (the explorer) or writes at once (scripts, tests).
    ask_export_path: bool,
    /// Paths `e` leaves free because the run writes them afterwards (a script's snapshot).
    kept_free: Vec<PathBuf>,
    figure_setup: FigureSetup,
    basin_setup: BasinSetup,
}

/// The explorer's whole state: read through its accessors, changed only by `update`, the
/// clock (`tick`) and the worker's outcomes (`poll`, `wait_idle`).
pub struct App {
    params: Params,
    episode: Episode,
    /// None while the worker holds it for a decision.
    controller: Option<Box<dyn Controller>>,
    lens: Lens,
    screen: Screen,
    help: bool,
    /// Whether the spectrum panel is shown (`f`; on by default, drawn on terminals wide
    /// enough for it).
    show_spectrum: bool,
    /// Whether a finite system's board shows DP's V* and pi* (`v`).
    show_optimum: bool,
    /// Index into PARAMS.
    selected: usize,
    /// Whose parameters the figures are built with (`P`).
    figure_params: FigureParams,
    /// The replanning interval chosen (by `--replan`, the replan row, or a preset's 10): the
    /// replan shown is min(chosen, order), so it follows the order down and back up.
    replan_choice: usize,
    looks: Looks,
    status: Status,
    /// Continuous stepping (`r`).
    running: bool,
    /// `--steps K` being taken (on the worker, a step at a time, keys still answered).
    pre_steps: Option<PreSteps>,
    /// Presses of space that came while a step was computed: each is taken in turn when
    /// the step before lands, so a user who counts presses gets as many steps.
    queued_steps: usize,
    /// The path prompt of `e`, while it is open.
    prompt: Option<Prompt>,
    quit: bool,
    /// Ticks so far (the spinner's phase).
    ticks: u64,
    setup: Setup,
    /// The live chart's work and what it shows.
    chart: ChartState,
    /// Theorem 2's view (`s`).
    selfsim: SelfSimState,
    /// The paper's figures (`F`).
    figure: FigureState,
    /// The basin map (`b`).
    basin: BasinState,
    /// The episode's next step (its result is the step, and the controller back).
    decide: Slot<DecideJob>,
    /// The thread doing the work of every screen.
    worker: Worker<App>,
}

impl App {
    /// The explorer at the parameters' initial state; the first curve is requested at once.
    pub fn new(params: Params, theme: Theme, options: Options) -> Self {
        let mut themes: Vec<Theme> = BUILTIN
            .iter()
            .filter_map(|(name, _)| Theme::builtin(name))
            .collect();
        let theme_index = match themes.iter().position(|t| *t == theme) {
            Some(i) => i,
            None => {
                themes.push(theme);
                themes.len() - 1
            }
        };
        let episode = params.new_episode();
        let controller = Some(params.controller());
        let replan_choice = default_replan_choice(&params);
        let mut app = Self {
            params,
            episode,
            controller,
            lens: Lens {
                zoom: 0,
                window: Window::default(),
                cursor: 0.5,
            },
            screen: Screen::Chart,
            help: false,
            show_spectrum: true,
            show_optimum: false,
            selected: 0,
            figure_params: FigureParams::default(),
            replan_choice,
            looks: Looks {
                themes,
                theme_index,
                marker: ChartMarker::default(),
            },
            status: Status {
                text: String::new(),
                is_error: false,
            },
            running: false,
            pre_steps: None,
            queued_steps: 0,
            prompt: None,
            quit: false,
            ticks: 0,
            setup: Setup {
                options,
                export_dir: PathBuf::from("."),
                ask_export_path: false,
                kept_free: Vec::new(),
                figure_setup: paper_setup,
                basin_setup: BasinSetup::default(),
            },
            chart: ChartState::default(),
            selfsim: SelfSimState::default(),
            figure: FigureState::default(),
            basin: BasinState::default(),
            decide: Slot::default(),
            worker: Worker::default(),
        };
        app.request_curve();
        app
    }

    /// The explorer as the command line starts it: the start's parameters and replan
    /// chosen, and its `--steps` being taken.
    pub fn start(start: &Start, theme: Theme, options: Options) -> Self {
        let mut app = Self::new(start.params.clone(), theme, options);
        app.set_replan_choice(start.replan_choice);
        app.set_export_dir(&start.export_dir);
        app.pre_step(start.steps);
        app
    }
}
