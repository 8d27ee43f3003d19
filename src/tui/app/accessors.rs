//! Reading the app's state, the few settings fixed before it runs, and the status line.

use super::{
    App, BasinSetup, ChartMarker, FigureParams, FigureSetup, Latest, Lens, Options, PARAMS, Param,
    Prompt, Screen, Status,
};
use crate::engine::control::Decision;
use crate::engine::episode::Episode;
use crate::engine::faber::Faber;
use crate::engine::params::Params;
use crate::present::theme::Theme;
use crate::tui::worker::Kind;
use std::path::{Path, PathBuf};

impl App {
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

    /// The latest result of each kind of work.
    pub fn latest(&self) -> Latest<'_> {
        self.latest_results()
    }

    /// The certified search of the latest curve's state and function (its system, actions,
    /// cost, gamma and horizon), once it has answered.
    pub fn search_of_curve(&self) -> Option<&super::SearchView> {
        let latest = self.latest_results();
        let (curve, params) = latest.curve.as_ref()?;
        let view = latest.search.as_ref()?;
        (view.state == curve.state && view.params.same_function(params)).then_some(view)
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

    /// Whether the board shows DP's V* and pi* (on a finite system).
    pub fn optimum_shown(&self) -> bool {
        self.show_optimum && self.params().system.is_finite()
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

    /// Closes the worker as dropping the app does: whether its thread ended, the work in
    /// hand stopped (not left running for the process to end it).
    pub fn close(mut self) -> bool {
        self.worker.close()
    }

    /// [`App::close`], waiting up to `wait` for the worker's thread.
    pub fn close_within(mut self, wait: std::time::Duration) -> bool {
        self.worker.close_within(wait)
    }

    /// The clock's ticks so far (the spinner's phase).
    pub fn ticks(&self) -> u64 {
        self.ticks
    }

    pub fn options(&self) -> Options {
        self.setup.options
    }

    /// Where `e` writes its SVG files (the current directory unless set).
    /// `e` never takes `path` for its default name (the run writes it later).
    pub fn keep_free(&mut self, path: impl Into<PathBuf>) {
        self.setup.kept_free.push(path.into());
    }

    /// Whether `path` is one [`App::keep_free`] was given (as a file: links do not hide it).
    pub fn kept_free(&self, path: &Path) -> bool {
        self.setup
            .kept_free
            .iter()
            .any(|kept| crate::command::output::same_file(kept, path))
    }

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

    /// How the jobs of `kind` were answered so far: stopped (or skipped) with nothing
    /// back, or finished and dropped as stale.
    pub fn answers(&self, kind: Kind) -> crate::tui::slot::Answers {
        self.worker.answers(kind)
    }

    /// The last decision taken in the episode.
    pub fn last_decision(&self) -> Option<&Decision> {
        self.episode.decisions.last()
    }

    /// Whether current work of this kind is in flight.
    pub fn busy_with(&self, kind: Kind) -> bool {
        match kind {
            Kind::Decide => self.controller.is_none(),
            _ => self.worker.busy_with(kind),
        }
    }

    /// Whether any work is in flight (stale work included).
    pub fn busy(&self) -> bool {
        self.worker.busy()
    }

    /// The presses of space waiting for the step being computed.
    pub fn queued_steps(&self) -> usize {
        self.queued_steps
    }

    /// Whether `--steps K` is still being taken.
    pub fn pre_stepping(&self) -> bool {
        self.pre_steps.is_some()
    }

    /// The curve's expansion, if one has arrived.
    pub fn faber(&self) -> Option<&Faber> {
        self.chart.shown.curve.as_ref().map(|(c, _)| &c.faber)
    }

    pub(super) fn say(&mut self, text: impl Into<String>) {
        self.status = Status {
            text: text.into(),
            is_error: false,
        };
    }

    pub(super) fn complain(&mut self, text: impl Into<String>) {
        self.status = Status {
            text: text.into(),
            is_error: true,
        };
    }
}
