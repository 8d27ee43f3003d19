//! What fills the chart area besides the live chart: Theorem 2's view, the paper's figures
//! and the basin map.

use super::{App, BasinSetup, BasinView, FigureParams, Live, Screen};
use crate::analysis::basin::{Grid, Map};
use crate::analysis::figures_on;
use crate::present::figure::Sheet;
use crate::tui::view::names::basin_summary;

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
        self.work.selfsim.clear();
        if self.screen.selfsim_open() {
            self.request_selfsim();
            self.say("self-similarity (Theorem 2): S(·, x_N) against x_0's window · s closes");
        } else {
            self.work.selfsim.supersede();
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
        self.work.figure.clear();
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
        self.work.figure.clear();
        self.work.figure.supersede();
        self.say("back to the live chart");
    }

    /// The sheet of the figure shown, once it has been built.
    pub fn shown_sheet(&self) -> Option<&Sheet> {
        match (self.screen.figure(), self.work.figure.latest()) {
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
        self.work.figure.clear();
        self.work.figure.supersede();
        self.screen = Screen::Basin {
            over: self.screen.live(),
        };
        match self.work.basin.latest() {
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
        let estimate = crate::command::guard::Estimate::basin(
            &crate::analysis::basin::pair_of(&self.params),
            grid.cells(),
            steps,
        );
        if let Err(refused) =
            estimate.check_memory(&crate::command::guard::memory_flags(&self.params))
        {
            self.screen = Screen::of(self.screen.live());
            self.complain(refused);
            return;
        }
        *self.work.basin.latest_mut() = Some(BasinView {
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
        if self
            .work
            .basin
            .latest()
            .as_ref()
            .is_some_and(|v| !v.finished())
        {
            self.work.basin.supersede();
            self.work.basin.clear();
            self.say("basin map cancelled");
        }
    }

    /// After a parameter changed: a map of other parameters is dropped (and started again
    /// if its view is open).
    pub(super) fn basin_follows_params(&mut self) {
        if self
            .work
            .basin
            .latest()
            .as_ref()
            .is_none_or(|view| view.is_for(&self.params))
        {
            return;
        }
        self.work.basin.supersede();
        self.work.basin.clear();
        if matches!(self.screen, Screen::Basin { .. }) {
            self.start_basin();
        }
    }
}
