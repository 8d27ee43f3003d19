//! What fills the chart area besides the live chart: Theorem 2's view, the paper's figures
//! and the basin map, each with its work and what it shows of it.

use super::{App, BasinSetup, BasinView, FigureParams, Live, Params, Screen, SelfSimView};
use crate::analysis::basin::{Cells, Grid, Map};
use crate::analysis::{self, FigureName, figures_on};
use crate::command::guard::{Estimate, memory_flags};
use crate::present::figure::Sheet;
use crate::present::systems;
use crate::tui::jobs::{BasinRowJob, FigureJob, SelfSimJob};
use crate::tui::slot::Slot;

/// Theorem 2's view: its work and the latest result, kept current while the view is open.
#[derive(Default)]
pub(super) struct SelfSimState {
    pub(super) slot: Slot<SelfSimJob>,
    pub(super) shown: Option<SelfSimView>,
}

/// The figures: their work and the latest figure built, its name and its sheet (or why it
/// could not be built).
#[derive(Default)]
pub(super) struct FigureState {
    pub(super) slot: Slot<FigureJob>,
    pub(super) shown: Option<(FigureName, Result<Sheet, analysis::Error>)>,
}

/// The basin map: the work of its next row and the map as far as it is computed (kept when
/// finished until a parameter changes).
#[derive(Default)]
pub(super) struct BasinState {
    pub(super) slot: Slot<BasinRowJob>,
    pub(super) view: Option<BasinView>,
}

impl App {
    pub(super) fn toggle_selfsim(&mut self) {
        let live = match self.screen.live() {
            Live::Chart => Live::SelfSim,
            Live::SelfSim => Live::Chart,
        };
        self.screen = match self.screen {
            Screen::Figure { name, .. } => Screen::Figure { name, over: live },
            _ => Screen::of(live),
        };
        self.selfsim.shown = None;
        if self.screen.selfsim_open() {
            self.request_selfsim();
            self.say("self-similarity (Theorem 2): S(·, x_N) against x_0's window · s closes");
        } else {
            self.selfsim.slot.supersede();
            self.say("self-similarity view closed");
        }
    }

    /// `F`: the next paper figure, or the live chart again after the last one.
    pub(super) fn next_figure(&mut self) {
        let figures = figures_on(self.params.system);
        let next = match self.screen.figure() {
            None => Some(0),
            Some(name) => figures
                .iter()
                .position(|(_, f)| *f == name)
                .map(|i| i + 1)
                .filter(|&i| i < figures.len()),
        };
        match next {
            Some(i) => {
                let (text, name) = figures[i];
                self.screen = Screen::Figure {
                    name,
                    over: self.screen.live(),
                };
                if !self.request_figure(name) {
                    return;
                }
                self.say(format!(
                    "figure {text} ({}/{}) with {} · {} · F next · Esc back · e exports it",
                    i + 1,
                    figures.len(),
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
    pub(super) fn switch_figure_params(&mut self) {
        let Some(name) = self.screen.figure() else {
            self.complain("P switches a figure's parameters: F shows one");
            return;
        };
        self.figure_params = self.figure_params.other();
        self.figure.shown = None;
        if !self.request_figure(name) {
            return;
        }
        self.say(format!(
            "figure {} with {} · {}",
            name.name(),
            self.figure_params.describe(),
            self.figure_params.other_hint()
        ));
    }

    /// After a parameter changed: a figure built with them is built again.
    pub(super) fn figure_follows_params(&mut self) {
        if let (Some(name), FigureParams::Yours) = (self.screen.figure(), self.figure_params) {
            // refused, the status line says why
            let _ = self.request_figure(name);
        }
    }

    pub(super) fn close_figure(&mut self) {
        self.screen = Screen::of(self.screen.live());
        self.figure.shown = None;
        self.figure.slot.supersede();
        self.say("back to the live chart");
    }

    /// The sheet of the figure shown, once it has been built.
    pub fn shown_sheet(&self) -> Option<&Sheet> {
        match (self.screen.figure(), &self.figure.shown) {
            (Some(name), Some((built, Ok(sheet)))) if name == *built => Some(sheet),
            _ => None,
        }
    }

    /// `b`: opens the basin map of the current parameters (computing what is missing), or
    /// closes it.
    pub(super) fn toggle_basin(&mut self) {
        if let Screen::Basin { .. } = self.screen {
            self.close_basin();
            return;
        }
        self.figure.shown = None;
        self.figure.slot.supersede();
        self.screen = Screen::Basin {
            over: self.screen.live(),
        };
        match &self.basin.view {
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
        // a grid of another system's coordinates gives way to this system's own
        let grid = if grid.x.var.system == self.params.system {
            grid
        } else {
            Grid::of(self.params.system)
        };
        let grid = Grid {
            base: Grid::base_of(&self.params),
            ..grid
        };
        let estimate = Estimate::basin(
            &crate::analysis::basin::pair_of(&self.params),
            grid.cells(),
            steps,
        );
        if let Err(refused) = estimate.check_memory(&memory_flags(&self.params)) {
            self.screen = Screen::of(self.screen.live());
            self.complain(refused.to_string());
            return;
        }
        self.basin.view = Some(BasinView {
            grid,
            steps,
            maps: Map::empty_pair(&self.params),
            error: None,
        });
        self.request_basin_row();
        // a heavy map's estimate first: a status line cut short still gives the time
        let heavy = if estimate.is_heavy() {
            format!("needs {} · ", estimate.describe())
        } else {
            String::new()
        };
        self.say(format!(
            "{heavy}{} × {} initial states, both controllers, {steps} steps at most · Esc cancels",
            grid.x.cells, grid.y.cells
        ));
    }

    pub(super) fn close_basin(&mut self) {
        self.screen = Screen::of(self.screen.live());
        self.say("back to the live chart");
    }

    /// After the basin view closed (Esc, `b`, or another view opened): an unfinished map is
    /// cancelled and dropped, a finished one kept.
    pub(super) fn left_basin(&mut self) {
        if self.basin.view.as_ref().is_some_and(|v| !v.finished()) {
            self.basin.slot.supersede();
            self.basin.view = None;
            self.say("basin map cancelled");
        }
    }

    /// After a parameter changed: a map of other parameters is dropped (and started again
    /// if its view is open).
    pub(super) fn basin_follows_params(&mut self) {
        if self
            .basin
            .view
            .as_ref()
            .is_none_or(|view| view.is_for(&self.params))
        {
            return;
        }
        self.basin.slot.supersede();
        self.basin.view = None;
        if matches!(self.screen, Screen::Basin { .. }) {
            self.start_basin();
        }
    }

    /// Theorem 2 at the current step, while its view is on (every new curve asks for it:
    /// a step, a reset, a changed parameter).
    pub(super) fn request_selfsim(&mut self) {
        if !self.screen.selfsim_open() {
            return;
        }
        let job = SelfSimJob {
            model: self.params.model(),
            episode: Box::new(self.episode.clone()),
            order: self.params.order,
        };
        self.worker
            .submit(&mut self.selfsim.slot, job, |app: &mut App, view| {
                app.selfsim.shown = Some(view);
            });
    }

    /// Asks for figure `name`; false (the status line saying why) if its memory is not there.
    pub(super) fn request_figure(&mut self, name: FigureName) -> bool {
        let (paper, steps) = (self.setup.figure_setup)(name);
        let params = match self.figure_params {
            FigureParams::Yours => name.yours(&self.params, self.episode.state),
            // beyond the paper: its preset on this system, at this state
            FigureParams::Paper if matches!(name, FigureName::Dp | FigureName::Feedback) => {
                Params {
                    state: Some(self.episode.state),
                    ..paper.on(self.params.system)
                }
            }
            // the figure follows the action set chosen here (its own order for it)
            FigureParams::Paper if self.params.actions == paper.actions => paper,
            FigureParams::Paper => paper.with_actions(self.params.actions),
        };
        let estimate = Estimate::figure(name, &params, steps);
        if let Err(refused) = estimate.check_memory(&memory_flags(&params)) {
            self.complain(refused.to_string());
            return false;
        }
        let job = FigureJob {
            name,
            params: Box::new(params),
            steps,
        };
        self.worker
            .submit(&mut self.figure.slot, job, App::take_sheet);
        true
    }

    /// A figure built, or why it could not be (said as well).
    fn take_sheet(&mut self, (name, result): (FigureName, Result<Sheet, analysis::Error>)) {
        if let Err(e) = &result {
            self.complain(format!("figure {}: {e}", name.name()));
        }
        self.figure.shown = Some((name, result));
    }

    pub(super) fn request_basin_row(&mut self) {
        let Some(view) = &self.basin.view else {
            return;
        };
        if view.finished() || view.error.is_some() {
            return;
        }
        let job = BasinRowJob {
            params: Box::new(self.params.clone()),
            grid: Box::new(view.grid),
            row: view.rows_done(),
            steps: view.steps,
        };
        self.worker
            .submit(&mut self.basin.slot, job, App::take_basin_row);
    }

    /// A row of the basin map: the next one asked for, or the map done (or why the row
    /// could not be computed).
    fn take_basin_row(&mut self, result: Result<[Cells; 2], analysis::Error>) {
        let Some(view) = &mut self.basin.view else {
            return;
        };
        match result {
            Ok(rows) => {
                for (map, row) in view.maps.iter_mut().zip(rows) {
                    map.push_row(row);
                }
                if view.finished() {
                    let text = basin_summary(view);
                    self.say(format!("basin map done: {text}"));
                } else {
                    self.request_basin_row();
                }
            }
            Err(e) => {
                view.error = Some(e.to_string());
                self.complain(format!("basin map: {e}"));
            }
        }
    }
}

/// Each map's count of cells that succeed by the task's rule, e.g. "approx 72/441, exact
/// 0/441 reach 500" on the cart-pole, "… reach the flag" on the mountain car.
fn basin_summary(view: &BasinView) -> String {
    let cells = view.grid.cells();
    view.maps
        .iter()
        .map(|m| format!("{} {}/{cells}", m.name(), m.successes()))
        .collect::<Vec<_>>()
        .join(", ")
        + " "
        + &systems::success_words(view.grid.x.var.system, view.steps)
}
