//! The explorer's state and its one entry point for change, `App::update(Action)`.
//! Heavy work goes to the worker; `poll` / `wait_idle` apply what comes back. Nothing here
//! touches a terminal or a file: what needs one comes back from `update` as a [`Command`]
//! for the runner (the terminal loop, the script replay). So tests drive it key by key and
//! render it on a TestBackend.

use super::colors::Colors;
use super::keymap::{Action, Scope};
use super::worker::{Job, Kind, Outcome, Worker};
use crate::analysis::basin::{self, Grid, Map};
use crate::analysis::{FIGURES, FigureName, SelfSimilarity, Sheet, Spectrum};
use crate::command::mode::Start;
use crate::engine::control::{Controller, Decision, Optimizer};
use crate::engine::curve::Curve;
use crate::engine::episode::Episode;
use crate::engine::faber::Faber;
use crate::engine::life::Life;
use crate::engine::params::{
    ControllerKind, CostKind, MAX_HORIZON, PRESET_REPLAN, PRESETS, Params, largest_order,
};
use crate::engine::poly::MAX_DEGREE;
use crate::engine::system::System;
use crate::engine::systems::cartpole::Forces;
use crate::present::figure::Window;
use crate::present::theme::{BUILTIN, Theme};
use crossterm::event::{KeyCode, KeyEvent, KeyEventKind, KeyModifiers};
use std::path::{Path, PathBuf};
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

/// The prompt line of `e` (in place of the status line's message): the SVG's path,
/// editable; while it is open, keys go to it and not to the keymap.
#[derive(Debug, Clone, Default)]
pub struct Prompt {
    pub input: tui_input::Input,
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
    Actions,
    Seed,
}

pub const PARAMS: [Param; 12] = [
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
    Param::Actions,
    Param::Seed,
];

/// The action sets the `actions` row cycles through: gymnasium's two forces, three with a
/// zero push, the paper's four (its §3).
pub const ACTION_SETS: [&[f64]; 3] = [
    &[-10.0, 10.0],
    &[-10.0, 0.0, 10.0],
    &[-10.0, -5.0, 5.0, 10.0],
];

impl Param {
    pub fn name(self) -> &'static str {
        match self {
            Param::Preset => "preset",
            Param::Cost => "cost",
            Param::Gamma => "gamma",
            Param::Horizon => "horizon",
            Param::Order => "order",
            Param::Degree => "degree",
            Param::Samples => "samples",
            Param::Controller => "controller",
            Param::Optimizer => "optimizer",
            Param::Replan => "replan",
            Param::Seed => "seed",
            Param::Actions => "actions",
        }
    }

    /// The parameter's value as the panel shows it.
    pub fn value(self, params: &Params) -> String {
        match self {
            // a preset some parameter of which was changed: approx-paper*
            Param::Preset if params.modifies_preset() => format!("{}*", params.preset.name()),
            Param::Preset => params.preset.name().into(),
            Param::Cost => match params.cost {
                CostKind::Alive => "alive".into(),
                CostKind::Quadratic => {
                    format!("quadratic q={}", params.q.map(|v| v.to_string()).join(","))
                }
            },
            Param::Gamma => format!("{}", params.gamma),
            Param::Horizon => params.horizon.to_string(),
            Param::Order => format!(
                "{}  ({} nodes)",
                params.order,
                u64::from(params.base()).pow(params.order) + 1
            ),
            Param::Degree => params.degree.to_string(),
            Param::Samples => params.samples.to_string(),
            Param::Controller => controller_name(params.controller).into(),
            Param::Optimizer => optimizer_name(params.optimizer).into(),
            Param::Replan => params.replan.to_string(),
            Param::Seed => match params.state {
                Some(_) => format!("{} (state given)", params.seed),
                None => params.seed.to_string(),
            },
            Param::Actions => format!("{} N", params.actions),
        }
    }
}

pub fn controller_name(kind: ControllerKind) -> &'static str {
    match kind {
        ControllerKind::Approx => "approx",
        ControllerKind::Exact => "exact",
    }
}

pub fn optimizer_name(kind: Optimizer) -> &'static str {
    match kind {
        Optimizer::Global => "global",
        Optimizer::Paper => "paper",
    }
}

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

    pub fn name(self) -> &'static str {
        match self {
            ChartMarker::Braille => "braille",
            ChartMarker::Dot => "dot",
            ChartMarker::HalfBlock => "half-block",
        }
    }
}

/// The nodes of a finer level inside the zoomed window.
#[derive(Debug, Clone, PartialEq)]
pub struct Fine {
    pub order: u32,
    pub nodes: Vec<[f64; 2]>,
    /// The nodes reduced for the screen (figure::envelope).
    pub display: Vec<[f64; 2]>,
}

/// Theorem 2 at a step of the episode, as the worker computed it.
#[derive(Debug, Clone, PartialEq)]
pub struct SelfSimView {
    /// N: the steps the episode had taken.
    pub steps: usize,
    /// The horizon H of the model (Theorem 2 needs 0 < N < H).
    pub horizon: usize,
    /// None when N = 0 or N >= H. Its series are reduced to their envelope for the screen;
    /// `max_difference` is over every node.
    pub result: Option<SelfSimilarity>,
    pub elapsed: Duration,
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
    /// How a title says it: "your parameters", "the paper's parameters".
    pub fn describe(self) -> &'static str {
        match self {
            FigureParams::Yours => "your parameters",
            FigureParams::Paper => "the paper's parameters",
        }
    }

    /// The other one, as a key hint says it: "P the paper's", "P yours".
    pub fn other_hint(self) -> &'static str {
        match self {
            FigureParams::Yours => "P the paper's",
            FigureParams::Paper => "P yours",
        }
    }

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

/// The latest result of each kind of work (a superseded request's outcome never lands here).
#[derive(Default)]
pub struct Latest {
    /// The curve and the parameters it was computed with.
    pub curve: Option<(Curve, Params)>,
    /// The same curve for the screen: nodes reduced to their envelope, no coefficients.
    pub display: Option<Curve>,
    pub curve_time: Option<Duration>,
    /// The coefficient spectrum of the curve (computed with it on the worker).
    pub spectrum: Option<Spectrum>,
    /// The finer nodes of the zoomed window (None at zoom 0).
    pub fine: Option<Fine>,
    pub fine_time: Option<Duration>,
    /// Theorem 2 at the current step, while its view is open.
    pub selfsim: Option<SelfSimView>,
    /// The latest figure built: its name and its sheet, or why it could not be built.
    pub sheet: Option<(FigureName, Result<Sheet, String>)>,
    /// The basin map of the current parameters, as far as it is computed (kept when
    /// finished until a parameter changes).
    pub basin: Option<BasinView>,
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
        let wanted = basin::controllers(params);
        self.maps.len() == wanted.len()
            && self
                .maps
                .iter()
                .zip(&wanted)
                .all(|(m, (_, p))| m.params == *p)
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
            steps: basin::episode_steps(0),
        }
    }
}

/// The part of [0, 1] the chart shows, and the cursor in it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Lens {
    /// Zoom depth: the window is 2^-zoom wide.
    pub zoom: u32,
    pub window: Window,
    pub cursor: f64,
}

/// `--steps K`: the first K steps of the episode, taken one after the other before the curve
/// is computed again (only the last state's curve is drawn).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct PreSteps {
    /// The episode's steps when they started.
    from: usize,
    count: usize,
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
    figure_setup: FigureSetup,
    basin_setup: BasinSetup,
}

/// The work in flight: one generation counter and one count of pending jobs per kind.
struct Work {
    generations: [u64; SLOTS],
    pending: [usize; SLOTS],
    worker: Worker,
}

/// The explorer's whole state: read through its accessors, changed only by `update`, the
/// clock (`tick`) and the worker's outcomes (`poll`, `wait_idle`).
pub struct App {
    params: Params,
    episode: Episode,
    /// None while the worker holds it for a decision.
    controller: Option<Box<dyn Controller>>,
    latest: Latest,
    lens: Lens,
    screen: Screen,
    help: bool,
    /// Whether the spectrum panel is shown (`f`; on by default, drawn on terminals wide
    /// enough for it).
    show_spectrum: bool,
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
    /// The path prompt of `e`, while it is open.
    prompt: Option<Prompt>,
    quit: bool,
    /// Ticks so far (the spinner's phase).
    ticks: u64,
    setup: Setup,
    work: Work,
}

/// One generation counter per kind of work.
const SLOTS: usize = 6;

fn slot(kind: Kind) -> usize {
    match kind {
        Kind::Curve => 0,
        Kind::Fine => 1,
        Kind::Decide => 2,
        Kind::SelfSim => 3,
        Kind::Figure => 4,
        Kind::Basin => 5,
    }
}

/// A change of one parameter and what it invalidates.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Effect {
    /// Only the controller is rebuilt (the curve does not depend on it).
    Controller,
    /// The model or the curve's settings: curve recomputed, controller rebuilt.
    Curve,
    /// A new initial state or a new preset: the episode starts again.
    Reset,
}

/// The replan the parameters were chosen with, as far as they tell: the presets' default
/// (replanning every min(10, order) steps) reads as the presets' 10, anything else as itself.
/// [`App::set_replan_choice`] says it exactly (an explicit `--replan`).
pub fn default_replan_choice(params: &Params) -> usize {
    if params.replan == PRESET_REPLAN.min(params.order as usize) {
        PRESET_REPLAN
    } else {
        params.replan
    }
}

fn round(value: f64) -> f64 {
    (value * 1e9).round() / 1e9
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
        let episode = Episode::new(params.model(), params.initial_state());
        let controller = Some(params.controller());
        let replan_choice = default_replan_choice(&params);
        let mut app = Self {
            params,
            episode,
            controller,
            latest: Latest::default(),
            lens: Lens {
                zoom: 0,
                window: Window::default(),
                cursor: 0.5,
            },
            screen: Screen::Chart,
            help: false,
            show_spectrum: true,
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
            prompt: None,
            quit: false,
            ticks: 0,
            setup: Setup {
                options,
                export_dir: PathBuf::from("."),
                ask_export_path: false,
                figure_setup: paper_setup,
                basin_setup: BasinSetup::default(),
            },
            work: Work {
                generations: [0; SLOTS],
                pending: [0; SLOTS],
                worker: Worker::spawn(),
            },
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

    pub fn theme(&self) -> &Theme {
        &self.looks.themes[self.looks.theme_index]
    }

    pub fn marker(&self) -> ChartMarker {
        self.looks.marker
    }

    pub fn params(&self) -> &Params {
        &self.params
    }

    pub fn episode(&self) -> &Episode {
        &self.episode
    }

    pub fn latest(&self) -> &Latest {
        &self.latest
    }

    pub fn lens(&self) -> &Lens {
        &self.lens
    }

    pub fn screen(&self) -> Screen {
        self.screen
    }

    pub fn help_shown(&self) -> bool {
        self.help
    }

    /// Whose parameters the figures are built with.
    pub fn figure_params(&self) -> FigureParams {
        self.figure_params
    }

    pub fn spectrum_shown(&self) -> bool {
        self.show_spectrum
    }

    /// The selected row of the parameters panel (an index into PARAMS).
    pub fn selected(&self) -> usize {
        self.selected
    }

    pub fn status(&self) -> &Status {
        &self.status
    }

    pub fn is_running(&self) -> bool {
        self.running
    }

    pub fn has_quit(&self) -> bool {
        self.quit
    }

    /// The clock's ticks so far (the spinner's phase).
    pub fn ticks(&self) -> u64 {
        self.ticks
    }

    pub fn options(&self) -> Options {
        self.setup.options
    }

    /// Where `e` writes its SVG files (the current directory unless set).
    pub fn export_dir(&self) -> &Path {
        &self.setup.export_dir
    }

    pub fn set_export_dir(&mut self, dir: impl Into<PathBuf>) {
        self.setup.export_dir = dir.into();
    }

    /// Whether `e` asks for the path on a prompt line (the explorer: on) or writes to the
    /// default one at once (off: scripts, which nobody types into).
    pub fn set_export_prompt(&mut self, ask: bool) {
        self.setup.ask_export_path = ask;
    }

    /// The prompt line, while it is open.
    pub fn prompt(&self) -> Option<&Prompt> {
        self.prompt.as_ref()
    }

    /// Opens the prompt line of `e` with `path` to edit.
    pub fn open_prompt(&mut self, path: &Path) {
        self.prompt = Some(Prompt {
            input: tui_input::Input::new(path.display().to_string()),
        });
        self.say("Enter writes the SVG · Esc cancels");
    }

    /// A key while the prompt is open: Enter asks for the file, Esc closes the prompt,
    /// Ctrl-C quits, anything else edits the line.
    pub fn prompt_key(&mut self, key: &KeyEvent) -> Option<Command> {
        use tui_input::backend::crossterm::EventHandler;
        let prompt = self.prompt.as_mut()?;
        if key.kind == KeyEventKind::Release {
            return None;
        }
        match key.code {
            KeyCode::Enter => {
                let path = prompt.input.value().trim().to_string();
                if path.is_empty() {
                    self.complain("export: type the path of a new .svg file, or Esc");
                    return None;
                }
                Some(Command::ExportTo(PathBuf::from(path)))
            }
            KeyCode::Esc => {
                self.prompt = None;
                self.say("export cancelled");
                None
            }
            KeyCode::Char('c') if key.modifiers.contains(KeyModifiers::CONTROL) => {
                self.quit = true;
                None
            }
            _ => {
                prompt
                    .input
                    .handle_event(&crossterm::event::Event::Key(*key));
                None
            }
        }
    }

    /// The outcome of writing the prompt's file: done closes the prompt; a failure (the
    /// file exists, no such folder) is said and the prompt stays open for another path.
    pub fn prompt_answered(&mut self, outcome: Result<String, String>) {
        if outcome.is_ok() {
            self.prompt = None;
        }
        self.report(outcome);
    }

    /// The replan chosen (`--replan K`, or the presets' 10 when it was not given): the order
    /// keys keep the replan at min(chosen, order).
    pub fn set_replan_choice(&mut self, replan: usize) {
        self.replan_choice = replan.max(1);
    }

    /// The replan chosen, which the shown one follows as far as the order allows.
    pub fn replan_choice(&self) -> usize {
        self.replan_choice
    }

    /// How figures are built from now on (the paper's parameters unless set; tests use
    /// small orders).
    pub fn set_figure_setup(&mut self, setup: FigureSetup) {
        self.setup.figure_setup = setup;
    }

    /// The basin map's grid and episode length from now on (tests use small ones).
    pub fn set_basin_setup(&mut self, setup: BasinSetup) {
        self.setup.basin_setup = setup;
    }

    pub fn selected_param(&self) -> Param {
        PARAMS[self.selected]
    }

    /// The last decision taken in the episode.
    pub fn last_decision(&self) -> Option<&Decision> {
        self.episode.decisions.last()
    }

    /// Whether current work of this kind is in flight.
    pub fn busy_with(&self, kind: Kind) -> bool {
        match kind {
            Kind::Decide => self.controller.is_none(),
            _ => self.work.pending[slot(kind)] > 0,
        }
    }

    /// Whether any work is in flight (stale work included).
    pub fn busy(&self) -> bool {
        self.work.pending.iter().any(|&n| n > 0)
    }

    fn say(&mut self, text: impl Into<String>) {
        self.status = Status {
            text: text.into(),
            is_error: false,
        };
    }

    fn complain(&mut self, text: impl Into<String>) {
        self.status = Status {
            text: text.into(),
            is_error: true,
        };
    }

    fn send(&mut self, kind: Kind, job: impl FnOnce(u64) -> Job) {
        let s = slot(kind);
        self.work.generations[s] += 1;
        self.work.pending[s] += 1;
        self.work.worker.set_current(kind, self.work.generations[s]);
        self.work.worker.send(job(self.work.generations[s]));
    }

    /// Invalidates work of a kind in flight, without asking for new work.
    fn supersede(&mut self, kind: Kind) {
        self.work.generations[slot(kind)] += 1;
        self.work
            .worker
            .set_current(kind, self.work.generations[slot(kind)]);
    }

    fn request_curve(&mut self) {
        let estimate = crate::command::guard::Estimate::curve(&self.params);
        if estimate.is_heavy() {
            // said before it starts, after what was just changed ("order 24")
            let before = match &self.status {
                Status {
                    text,
                    is_error: false,
                } if !text.is_empty() => format!("{text}: "),
                _ => String::new(),
            };
            self.say(format!(
                "{before}this curve needs {}; any change stops it",
                estimate.describe()
            ));
        }
        let params = Box::new(self.params.clone());
        let state = self.episode.state;
        self.send(Kind::Curve, |generation| Job::Curve {
            generation,
            params,
            state,
        });
        self.request_fine();
        self.request_selfsim();
    }

    /// Theorem 2 at the current step, while its view is on (every new curve asks for it:
    /// a step, a reset, a changed parameter).
    fn request_selfsim(&mut self) {
        if !self.screen.selfsim_open() {
            return;
        }
        let model = Box::new(self.params.model());
        let episode = Box::new(self.episode.clone());
        let order = self.params.order;
        self.send(Kind::SelfSim, |generation| Job::SelfSim {
            generation,
            model,
            episode,
            order,
        });
    }

    fn request_figure(&mut self, name: FigureName) {
        let (paper, steps) = (self.setup.figure_setup)(name);
        let params = match self.figure_params {
            FigureParams::Yours => name.yours(&self.params, self.episode.state),
            // the figure follows the action set chosen here (its own order for it)
            FigureParams::Paper if self.params.actions == paper.actions => paper,
            FigureParams::Paper => paper.with_actions(self.params.actions),
        };
        let params = Box::new(params);
        self.send(Kind::Figure, |generation| Job::Figure {
            generation,
            name,
            params,
            steps,
        });
    }

    /// The level whose nodes fill the window: as many nodes in it as the order gives [0, 1].
    pub fn fine_order(&self) -> u32 {
        (self.params.order + self.lens.zoom).min(self.max_fine_order())
    }

    /// The deepest level the zoom reaches for this action set.
    fn max_fine_order(&self) -> u32 {
        largest_order(self.params.base(), MAX_FINE_ORDER)
    }

    /// M^zoom: how much the window is magnified.
    pub fn magnification(&self) -> u64 {
        u64::from(self.params.base()).pow(self.lens.zoom)
    }

    fn request_fine(&mut self) {
        if self.lens.zoom == 0 {
            self.latest.fine = None;
            self.supersede(Kind::Fine);
            return;
        }
        let order = self.fine_order();
        let count = u64::from(self.params.base()).pow(order);
        let scale = count as f64;
        // the window's ends are M-adic numbers rounded to f64: a node within a hair of an
        // end belongs to the window
        let first = ((self.lens.window.lo * scale - 1e-6).ceil().max(0.0) as u64).min(count);
        let last = ((self.lens.window.hi * scale + 1e-6).floor() as u64).min(count);
        let params = Box::new(self.params.clone());
        let state = self.episode.state;
        self.send(Kind::Fine, |generation| Job::Fine {
            generation,
            params,
            state,
            order,
            first,
            last,
        });
    }

    fn request_decision(&mut self) {
        let Some(controller) = self.controller.take() else {
            return;
        };
        let state = self.episode.state;
        self.send(Kind::Decide, |generation| Job::Decide {
            generation,
            controller,
            state,
        });
    }

    fn rebuild_controller(&mut self) {
        self.supersede(Kind::Decide);
        self.controller = Some(self.params.controller());
        if self.pre_steps.take().is_some() {
            // stopped part-way (a change, a reset): the chart catches up with the state
            self.request_curve();
        }
    }

    /// `--steps K`: takes K controller steps (fewer if the episode ends) on the worker, one
    /// after the other, the status line counting them; keys are answered meanwhile (a change
    /// or a reset stops them). The curve is computed again after the last one.
    pub fn pre_step(&mut self, count: usize) {
        if count == 0 || self.episode.done() {
            return;
        }
        self.pre_steps = Some(PreSteps {
            from: self.episode.steps(),
            count,
        });
        self.say(format!("--steps {count}: taking the first steps · q quits"));
        self.request_decision();
    }

    /// Whether `--steps K` is still being taken.
    pub fn pre_stepping(&self) -> bool {
        self.pre_steps.is_some()
    }

    /// After a step: the next of `--steps K`, or the curve of the state reached.
    fn after_step(&mut self) {
        match self.pre_steps {
            Some(PreSteps { from, count })
                if self.episode.steps() < from + count && !self.episode.done() =>
            {
                let taken = self.episode.steps() - from;
                self.say(format!("--steps {count}: {taken} taken · q quits"));
                self.request_decision();
            }
            Some(_) => {
                self.pre_steps = None;
                self.say("");
                self.request_curve();
            }
            None => self.request_curve(),
        }
    }

    fn reset(&mut self) {
        self.episode = Episode::new(self.params.model(), self.params.initial_state());
        self.running = false;
        self.rebuild_controller();
        self.request_curve();
    }

    /// Applies every outcome that is ready; true if anything changed on screen.
    pub fn poll(&mut self) -> bool {
        let mut changed = false;
        loop {
            match self.work.worker.try_recv() {
                Ok(Some(outcome)) => {
                    self.apply(outcome);
                    changed = true;
                }
                Ok(None) => return changed,
                Err(e) => {
                    // nothing more will come back: say so once instead of spinning forever
                    if self.busy() {
                        self.work.pending = [0; SLOTS];
                        self.running = false;
                        self.complain(e);
                        return true;
                    }
                    return changed;
                }
            }
        }
    }

    /// Blocks until no work is in flight, applying each outcome (tests, `--script`).
    /// Continuous stepping only asks for a step on `tick`, so this always returns.
    pub fn wait_idle(&mut self) {
        while self.busy() && self.take_one() {}
    }

    /// Waits for the worker's next outcome and applies it; false when the worker failed or
    /// fell silent (said on the status line), so a waiting loop ends.
    fn take_one(&mut self) -> bool {
        match self.work.worker.recv_timeout(Duration::from_secs(600)) {
            Ok(Some(outcome)) => {
                self.apply(outcome);
                true
            }
            Ok(None) => {
                self.complain("the worker did not answer within 10 minutes");
                false
            }
            Err(e) => {
                self.work.pending = [0; SLOTS];
                self.complain(e);
                false
            }
        }
    }

    /// Blocks until `count` outcomes are applied or no work is in flight (`--script`'s
    /// `wait N`: a screen part-way through a long computation, the same on any machine).
    pub fn wait_for(&mut self, count: usize) {
        for _ in 0..count {
            if !self.busy() || !self.take_one() {
                return;
            }
        }
    }

    fn apply(&mut self, outcome: Outcome) {
        let s = slot(outcome.kind());
        self.work.pending[s] = self.work.pending[s].saturating_sub(1);
        let current = self.work.generations[s];
        match outcome {
            Outcome::Skipped { .. } => {}
            Outcome::Curve {
                generation,
                params,
                result,
                elapsed,
            } if generation == current => match result {
                Ok(pair) => {
                    let (curve, display, spectrum) = *pair;
                    self.latest.spectrum = Some(spectrum);
                    self.latest.curve = Some((curve, *params));
                    self.latest.display = Some(display);
                    self.latest.curve_time = Some(elapsed);
                }
                Err(e) => self.complain(format!("curve: {e}")),
            },
            Outcome::Fine {
                generation,
                order,
                nodes,
                display,
                elapsed,
            } if generation == current => {
                self.latest.fine = Some(Fine {
                    order,
                    nodes,
                    display,
                });
                self.latest.fine_time = Some(elapsed);
            }
            Outcome::Decision {
                generation,
                controller,
                result,
                ..
            } if generation == current => {
                self.controller = Some(controller);
                match result {
                    Ok(decision) => {
                        self.episode.apply(decision);
                        self.after_step();
                        if self.episode.done() {
                            self.running = false;
                            let how = if self.episode.terminated {
                                "terminated"
                            } else {
                                "truncated"
                            };
                            self.say(format!(
                                "episode {how} after {} steps · R resets",
                                self.episode.steps()
                            ));
                        }
                    }
                    Err(e) => {
                        self.running = false;
                        if self.pre_steps.take().is_some() {
                            self.request_curve();
                        }
                        self.complain(format!("decision: {e}"));
                    }
                }
            }
            Outcome::SelfSim {
                generation,
                steps,
                horizon,
                result,
                elapsed,
            } if generation == current => {
                self.latest.selfsim = Some(SelfSimView {
                    steps,
                    horizon,
                    result: result.map(|r| *r),
                    elapsed,
                });
            }
            Outcome::Figure {
                generation,
                name,
                result,
                ..
            } if generation == current => {
                if let Err(e) = &result {
                    self.complain(format!("figure {}: {e}", name.name()));
                }
                self.latest.sheet = Some((name, result.map(|s| *s)));
            }
            Outcome::BasinRow {
                generation, result, ..
            } if generation == current => self.take_basin_row(result),
            // an older generation: superseded, dropped (a stale controller with it)
            _ => {}
        }
    }

    fn take_basin_row(&mut self, result: Result<[Vec<usize>; 2], String>) {
        let Some(view) = &mut self.latest.basin else {
            return;
        };
        match result {
            Ok(rows) => {
                for (map, row) in view.maps.iter_mut().zip(rows) {
                    map.lengths.push(row);
                }
                if view.finished() {
                    let text = basin_summary(view);
                    self.say(format!("basin map done: {text}"));
                } else {
                    self.request_basin_row();
                }
            }
            Err(e) => {
                view.error = Some(e.clone());
                self.complain(format!("basin map: {e}"));
            }
        }
    }

    /// The clock: continuous stepping asks for the next step when the last one is in.
    pub fn tick(&mut self) {
        self.ticks = self.ticks.wrapping_add(1);
        if self.running && !self.busy_with(Kind::Decide) {
            if self.episode.done() {
                self.running = false;
            } else {
                self.request_decision();
            }
        }
    }

    /// Keys in, state out; what the runner must do besides, if anything.
    pub fn update(&mut self, action: Action) -> Option<Command> {
        let in_basin = matches!(self.screen, Screen::Basin { .. });
        let command = self.act(action);
        if in_basin && !matches!(self.screen, Screen::Basin { .. }) {
            self.left_basin();
        }
        command
    }

    fn act(&mut self, action: Action) -> Option<Command> {
        match action {
            Action::Quit => self.quit = true,
            Action::Back => self.back(),
            Action::Help => self.help = !self.help,
            Action::Step => self.step(),
            Action::RunPause => {
                if self.episode.done() {
                    self.complain("the episode is over · R resets");
                } else {
                    self.running = !self.running;
                    self.say(if self.running { "running" } else { "paused" });
                    self.tick();
                }
            }
            Action::Reset => {
                self.reset();
                self.say("episode reset");
            }
            Action::SwitchController => self.adjust(Param::Controller, 1),
            Action::SwitchOptimizer => self.adjust(Param::Optimizer, 1),
            Action::GammaDown => self.adjust(Param::Gamma, -1),
            Action::GammaUp => self.adjust(Param::Gamma, 1),
            Action::DegreeDown => self.adjust(Param::Degree, -1),
            Action::DegreeUp => self.adjust(Param::Degree, 1),
            Action::OrderDown => self.adjust(Param::Order, -1),
            Action::OrderUp => self.adjust(Param::Order, 1),
            Action::HorizonDown => self.adjust(Param::Horizon, -1),
            Action::HorizonUp => self.adjust(Param::Horizon, 1),
            Action::SelectPrev => {
                self.selected = (self.selected + PARAMS.len() - 1) % PARAMS.len();
            }
            Action::SelectNext => self.selected = (self.selected + 1) % PARAMS.len(),
            Action::Increase => self.adjust(self.selected_param(), 1),
            Action::Decrease => self.adjust(self.selected_param(), -1),
            Action::CursorLeft => self.move_cursor(-1.0),
            Action::CursorRight => self.move_cursor(1.0),
            Action::ZoomIn => self.zoom_in(),
            Action::ZoomOut => self.zoom_out(),
            Action::NextPreset => self.adjust(Param::Preset, 1),
            Action::NextActions => self.adjust(Param::Actions, 1),
            Action::NextTheme => {
                self.looks.theme_index = (self.looks.theme_index + 1) % self.looks.themes.len();
                let name = self.theme().name.clone();
                self.say(format!("theme {name}"));
            }
            Action::NextMarker => {
                self.looks.marker = self.looks.marker.next();
                self.say(format!("marker {}", self.looks.marker.name()));
            }
            Action::ToggleSpectrum => {
                self.show_spectrum = !self.show_spectrum;
                self.say(if self.show_spectrum {
                    "spectrum panel shown (needs a terminal 100 columns wide)"
                } else {
                    "spectrum panel hidden"
                });
            }
            Action::SelfSimilarity => self.toggle_selfsim(),
            Action::NextFigure => self.next_figure(),
            Action::FigureParams => self.switch_figure_params(),
            Action::Basin => self.toggle_basin(),
            Action::Export if self.setup.ask_export_path => {
                return Some(Command::AskExportPath);
            }
            Action::Export => return Some(Command::Export),
        }
        None
    }

    /// The outcome of a command, on the status line (an error as one).
    pub fn report(&mut self, outcome: Result<String, String>) {
        match outcome {
            Ok(message) => self.say(message),
            Err(message) => self.complain(message),
        }
    }

    /// Puts the l cursor on `l`, kept in the window (a click on the chart).
    pub fn set_cursor_at(&mut self, l: f64) {
        if l.is_finite() {
            self.lens.cursor = l.clamp(self.lens.window.lo, self.lens.window.hi);
        }
    }

    /// Selects the parameter `index` of [`PARAMS`] (a click on its row); any other index
    /// is ignored.
    pub fn select_param(&mut self, index: usize) {
        if index < PARAMS.len() {
            self.selected = index;
        }
    }

    /// Whether something is open to go back from (the help, a figure, the self-similarity
    /// view): there the keymap gives Esc its `Back` meaning instead of `Quit`.
    pub fn can_go_back(&self) -> bool {
        self.help || self.screen != Screen::Chart
    }

    /// The keymap's scopes that hold now besides [`Scope::Always`], first looked up first: a
    /// figure's keys while one is shown, Esc's `Back` while something is open.
    pub fn scopes(&self) -> &'static [Scope] {
        if self.screen.figure().is_some() {
            &[Scope::Figure, Scope::Open]
        } else if self.can_go_back() {
            &[Scope::Open]
        } else {
            &[]
        }
    }

    /// Closes the help, else the figure, else the self-similarity view.
    fn back(&mut self) {
        if self.help {
            self.help = false;
            return;
        }
        match self.screen {
            Screen::Figure { .. } => self.close_figure(),
            Screen::Basin { .. } => self.close_basin(),
            Screen::SelfSim => self.toggle_selfsim(),
            Screen::Chart => {}
        }
    }

    /// `b`: opens the basin map of the current parameters (computing what is missing), or
    /// closes it.
    fn toggle_basin(&mut self) {
        if let Screen::Basin { .. } = self.screen {
            self.close_basin();
            return;
        }
        self.latest.sheet = None;
        self.supersede(Kind::Figure);
        self.screen = Screen::Basin {
            over: self.screen.live(),
        };
        match &self.latest.basin {
            Some(view) if view.finished() => {
                let text = basin_summary(view);
                self.say(format!("basin map (kept): {text} · b or Esc back"));
            }
            _ => self.start_basin(),
        }
    }

    /// A new map of the current parameters, its first row asked for.
    fn start_basin(&mut self) {
        let BasinSetup { grid, steps } = self.setup.basin_setup;
        let grid = Grid {
            base: Grid::base_of(&self.params),
            ..grid
        };
        self.latest.basin = Some(BasinView {
            grid,
            steps,
            maps: Map::empty_pair(&self.params),
            error: None,
        });
        self.request_basin_row();
        // read after the spinner's "computing basin map"
        self.say(format!(
            "of {} × {} initial states, both controllers, {steps} steps at most · Esc cancels",
            grid.x.cells, grid.y.cells
        ));
    }

    fn request_basin_row(&mut self) {
        let Some(view) = &self.latest.basin else {
            return;
        };
        if view.finished() || view.error.is_some() {
            return;
        }
        let (grid, row, steps) = (Box::new(view.grid), view.rows_done(), view.steps);
        let params = Box::new(self.params.clone());
        self.send(Kind::Basin, |generation| Job::BasinRow {
            generation,
            params,
            grid,
            row,
            steps,
        });
    }

    fn close_basin(&mut self) {
        self.screen = Screen::of(self.screen.live());
        self.say("back to the live chart");
    }

    /// After the basin view closed (Esc, `b`, or another view opened): an unfinished map is
    /// cancelled and dropped, a finished one kept.
    fn left_basin(&mut self) {
        if self.latest.basin.as_ref().is_some_and(|v| !v.finished()) {
            self.supersede(Kind::Basin);
            self.latest.basin = None;
            self.say("basin map cancelled");
        }
    }

    /// After a parameter changed: a map of other parameters is dropped (and started again
    /// if its view is open).
    fn basin_follows_params(&mut self) {
        if self
            .latest
            .basin
            .as_ref()
            .is_none_or(|view| view.is_for(&self.params))
        {
            return;
        }
        self.supersede(Kind::Basin);
        self.latest.basin = None;
        if matches!(self.screen, Screen::Basin { .. }) {
            self.start_basin();
        }
    }

    fn toggle_selfsim(&mut self) {
        let live = match self.screen.live() {
            Live::Chart => Live::SelfSim,
            Live::SelfSim => Live::Chart,
        };
        self.screen = match self.screen {
            Screen::Figure { name, .. } => Screen::Figure { name, over: live },
            _ => Screen::of(live),
        };
        self.latest.selfsim = None;
        if self.screen.selfsim_open() {
            self.request_selfsim();
            self.say("self-similarity (Theorem 2): S(·, x_N) against x_0's window · s closes");
        } else {
            self.supersede(Kind::SelfSim);
            self.say("self-similarity view closed");
        }
    }

    /// `F`: the next paper figure, or the live chart again after the last one.
    fn next_figure(&mut self) {
        let next = match self.screen.figure() {
            None => Some(0),
            Some(name) => FIGURES
                .iter()
                .position(|(_, f)| *f == name)
                .map(|i| i + 1)
                .filter(|&i| i < FIGURES.len()),
        };
        match next {
            Some(i) => {
                let (text, name) = FIGURES[i];
                self.screen = Screen::Figure {
                    name,
                    over: self.screen.live(),
                };
                self.request_figure(name);
                self.say(format!(
                    "figure {text} ({}/{}) with {} · {} · F next · Esc back · e exports it",
                    i + 1,
                    FIGURES.len(),
                    self.figure_params.describe(),
                    self.figure_params.other_hint()
                ));
            }
            None => {
                self.close_figure();
            }
        }
    }

    /// `P`: the figure shown again with the other parameters (the paper's or yours).
    fn switch_figure_params(&mut self) {
        let Some(name) = self.screen.figure() else {
            self.complain("P switches a figure's parameters: F shows one");
            return;
        };
        self.figure_params = self.figure_params.other();
        self.latest.sheet = None;
        self.request_figure(name);
        self.say(format!(
            "figure {} with {} · {}",
            name.name(),
            self.figure_params.describe(),
            self.figure_params.other_hint()
        ));
    }

    /// After a parameter changed: a figure built with them is built again.
    fn figure_follows_params(&mut self) {
        if let (Some(name), FigureParams::Yours) = (self.screen.figure(), self.figure_params) {
            self.request_figure(name);
        }
    }

    fn close_figure(&mut self) {
        self.screen = Screen::of(self.screen.live());
        self.latest.sheet = None;
        self.supersede(Kind::Figure);
        self.say("back to the live chart");
    }

    /// The sheet of the figure shown, once it has been built.
    pub fn shown_sheet(&self) -> Option<&Sheet> {
        match (self.screen.figure(), &self.latest.sheet) {
            (Some(name), Some((built, Ok(sheet)))) if name == *built => Some(sheet),
            _ => None,
        }
    }

    fn step(&mut self) {
        if self.episode.done() {
            self.complain("the episode is over · R resets");
        } else if self.busy_with(Kind::Decide) {
            self.say("a step is already being computed");
        } else {
            self.running = false;
            self.request_decision();
        }
    }

    /// Changes one parameter by one notch up (`dir` > 0) or down; an out-of-range value is
    /// refused with the reason.
    fn adjust(&mut self, param: Param, dir: i64) {
        let mut next = self.params.clone();
        let up = dir > 0;
        let effect = match param {
            Param::Preset => {
                let i = PRESETS.iter().position(|p| *p == next.preset).unwrap_or(0);
                let n = PRESETS.len();
                let preset = PRESETS[if up { (i + 1) % n } else { (i + n - 1) % n }];
                // the action set, like the initial state, stays
                next = Params {
                    state: next.state,
                    seed: next.seed,
                    ..preset.params().with_actions(next.actions)
                };
                Effect::Reset
            }
            Param::Cost => {
                next.cost = match next.cost {
                    CostKind::Alive => CostKind::Quadratic,
                    CostKind::Quadratic => CostKind::Alive,
                };
                Effect::Curve
            }
            Param::Gamma => {
                next.gamma = round(next.gamma + if up { 0.05 } else { -0.05 });
                Effect::Curve
            }
            Param::Horizon => {
                next.horizon = if up {
                    (next.horizon + 10).min(MAX_HORIZON)
                } else {
                    next.horizon.saturating_sub(10).max(1)
                };
                Effect::Curve
            }
            Param::Order => {
                next.order = if up {
                    (next.order + 1).min(next.max_order())
                } else {
                    next.order.saturating_sub(1).max(1)
                };
                // replan may not exceed the order: it follows the order down, and back up as
                // far as the replan chosen
                next.replan = self.replan_choice.min(next.order as usize);
                Effect::Curve
            }
            Param::Degree => {
                next.degree = if up {
                    (next.degree + 1).min(MAX_DEGREE)
                } else {
                    next.degree.saturating_sub(1)
                };
                Effect::Curve
            }
            Param::Samples => {
                next.samples = if up {
                    next.samples + 50
                } else {
                    next.samples.saturating_sub(50).max(next.degree + 1)
                };
                Effect::Curve
            }
            Param::Controller => {
                next.controller = match next.controller {
                    ControllerKind::Approx => ControllerKind::Exact,
                    ControllerKind::Exact => ControllerKind::Approx,
                };
                Effect::Controller
            }
            Param::Optimizer => {
                next.optimizer = match next.optimizer {
                    Optimizer::Global => Optimizer::Paper,
                    Optimizer::Paper => Optimizer::Global,
                };
                Effect::Controller
            }
            Param::Replan => {
                next.replan = if up {
                    (next.replan + 1).min(next.order as usize)
                } else {
                    next.replan.saturating_sub(1).max(1)
                };
                Effect::Controller
            }
            Param::Seed => {
                next.seed = if up {
                    next.seed.wrapping_add(1)
                } else {
                    next.seed.wrapping_sub(1)
                };
                Effect::Reset
            }
            Param::Actions => {
                // a set not in the cycle (given by --actions) steps to its first or last
                let n = ACTION_SETS.len();
                let at = ACTION_SETS
                    .iter()
                    .position(|u| *u == next.actions.as_slice());
                let i = match (at, up) {
                    (Some(i), true) => (i + 1) % n,
                    (Some(i), false) => (i + n - 1) % n,
                    (None, true) => 0,
                    (None, false) => n - 1,
                };
                let forces = Forces::new(ACTION_SETS[i]).expect("the cycle's sets are valid");
                // the presets' order and replanning for M; the episode's digits were of the
                // old M, so it starts again
                next = next.with_actions(forces);
                Effect::Reset
            }
        };
        if let Err(e) = next.validate() {
            // in the explorer's words: the parameter as its row names it, not as a flag
            self.complain(format!(
                "{} not changed: {} {}: expected {}",
                param.name(),
                e.parameter(),
                e.value(),
                e.allowed()
            ));
            return;
        }
        if next == self.params {
            self.complain(format!(
                "{} stays {}: at its limit",
                param.name(),
                param.value(&self.params)
            ));
            return;
        }
        let replan_followed = param == Param::Order && next.replan != self.params.replan;
        self.params = next;
        match param {
            Param::Replan => self.replan_choice = self.params.replan,
            // a preset (and an action set, which brings the presets' order) replans every
            // min(10, order) steps
            Param::Preset | Param::Actions => self.replan_choice = PRESET_REPLAN,
            _ => {}
        }
        self.basin_follows_params();
        let mut said = format!("{} {}", param.name(), param.value(&self.params));
        if replan_followed {
            said.push_str(&format!(" · replan {}", self.params.replan));
        }
        self.say(said);
        match effect {
            Effect::Controller => self.rebuild_controller(),
            Effect::Curve => {
                // the episode goes on from where it is, under the new model
                self.episode.model = self.params.model();
                self.rebuild_controller();
                self.request_curve();
            }
            Effect::Reset => self.reset(),
        }
        self.figure_follows_params();
    }

    fn move_cursor(&mut self, dir: f64) {
        let width = self.lens.window.hi - self.lens.window.lo;
        let step = width / CURSOR_STEPS;
        // snap to the window's grid so the shown l stays a short dyadic number
        let k = ((self.lens.cursor - self.lens.window.lo) / step).round() + dir;
        self.lens.cursor =
            (self.lens.window.lo + k * step).clamp(self.lens.window.lo, self.lens.window.hi);
    }

    fn zoom_in(&mut self) {
        let deepest = self.max_fine_order();
        if self.params.order + self.lens.zoom >= deepest {
            self.complain(format!("zoom: at the deepest level ({deepest})"));
            return;
        }
        self.lens.zoom += 1;
        self.set_window();
        self.request_fine();
        self.say(format!(
            "zoom ×{} · level {} nodes",
            self.magnification(),
            self.fine_order()
        ));
    }

    fn zoom_out(&mut self) {
        if self.lens.zoom == 0 {
            self.complain("zoom: already the whole of [0, 1]");
            return;
        }
        self.lens.zoom -= 1;
        self.set_window();
        self.request_fine();
        self.say(if self.lens.zoom == 0 {
            "zoom: all of [0, 1]".to_string()
        } else {
            format!("zoom ×{}", self.magnification())
        });
    }

    /// The window M^-zoom wide around the cursor, kept inside [0, 1] and on the grid of its
    /// own width / M (so its ends are short M-adic numbers).
    fn set_window(&mut self) {
        let width = 1.0 / self.magnification() as f64;
        let grid = width / f64::from(self.params.base());
        let lo = ((self.lens.cursor - width / 2.0) / grid).round() * grid;
        let lo = lo.clamp(0.0, 1.0 - width);
        self.lens.window = Window { lo, hi: lo + width };
        self.lens.cursor = self
            .lens
            .cursor
            .clamp(self.lens.window.lo, self.lens.window.hi);
    }

    /// S at the cursor from the finest expansion at hand: the zoomed window's nodes
    /// (linear between them: the finer expansion) or else the curve's own. With its order.
    pub fn cursor_value(&self) -> Option<(f64, u32)> {
        let l = self.lens.cursor;
        if let Some(fine) = &self.latest.fine
            && let (Some(first), Some(last)) = (fine.nodes.first(), fine.nodes.last())
            && (first[0]..=last[0]).contains(&l)
        {
            let i = fine.nodes.partition_point(|p| p[0] <= l).max(1);
            let value = match fine.nodes.get(i) {
                Some(b) => {
                    let a = fine.nodes[i - 1];
                    a[1] + (b[1] - a[1]) * (l - a[0]) / (b[0] - a[0])
                }
                None => last[1],
            };
            return Some((value, fine.order));
        }
        let (curve, params) = self.latest.curve.as_ref()?;
        Some((curve.faber.eval(l), params.order))
    }

    /// The first digits of the cursor's l (as many as the finest level shown has).
    pub fn cursor_digits(&self) -> Vec<u8> {
        let m = self.params.base();
        let n = ((self.params.order + self.lens.zoom) as usize).min(MAX_SHOWN_DIGITS);
        if !m.is_power_of_two() {
            // l = k / M^n is not exact in an f64: a cursor on a node (within rounding) reads
            // that node's digits, not those of the f64 just below it
            let n = n.min(largest_order(m, 50) as usize);
            let count = u64::from(m).pow(n as u32);
            let scaled = self.lens.cursor * count as f64;
            if (scaled - scaled.round()).abs() < 1e-6 {
                let k = (scaled.round().max(0.0) as u64).min(count);
                return Life::node(m, k, n as u32).prefix(n);
            }
        }
        Life::from_f64(m, self.lens.cursor, n).prefix(n)
    }

    /// An action for people: L or R for gymnasium's two forces, else its force.
    pub fn action_name(&self, action: u8) -> String {
        if self.params.actions == Forces::GYMNASIUM {
            actions(&[action])
        } else {
            self.params.system().action_label(action)
        }
    }

    /// A digit sequence for people: L and R for gymnasium's two forces, else the digits
    /// 0..M-1 (a to f above 9).
    pub fn digits_text(&self, digits: &[u8]) -> String {
        if self.params.actions == Forces::GYMNASIUM {
            actions(digits)
        } else {
            digits
                .iter()
                .map(|&d| char::from_digit(u32::from(d), 16).unwrap_or('?'))
                .collect()
        }
    }

    /// The curve's expansion, if one has arrived.
    pub fn faber(&self) -> Option<&Faber> {
        self.latest.curve.as_ref().map(|(c, _)| &c.faber)
    }
}

/// Each map's count of cells lasting the whole episode, e.g. "approx 72/441 reach 500,
/// exact 0/441".
pub fn basin_summary(view: &BasinView) -> String {
    let cells = view.grid.cells();
    view.maps
        .iter()
        .map(|m| format!("{} {}/{cells}", m.name, m.reaching(view.steps)))
        .collect::<Vec<_>>()
        .join(", ")
        + &format!(" reach {}", view.steps)
}

/// Actions as letters: 0 pushes left, 1 pushes right.
pub fn actions(digits: &[u8]) -> String {
    digits
        .iter()
        .map(|&d| if d == 0 { 'L' } else { 'R' })
        .collect()
}
