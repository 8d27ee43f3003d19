//! Background work: the requests sent to the worker, the episode's steps taken through it,
//! and the outcomes that come back (`poll`, `wait_idle`, `wait_for`).

use super::{App, FigureParams, Fine, PreSteps, SLOTS, SelfSimView, Status, slot};
use crate::analysis::{FigureName, Sheet, Spectrum};
use crate::engine::control::{Controller, Decision};
use crate::engine::curve::Curve;
use crate::engine::episode::Episode;
use crate::engine::params::Params;
use crate::tui::view::names::basin_summary;
use crate::tui::worker::{Job, Kind, Outcome};
use std::time::Duration;

impl App {
    fn send(&mut self, kind: Kind, job: impl FnOnce(u64) -> Job) {
        let s = slot(kind);
        self.work.generations[s] += 1;
        self.work.pending[s] += 1;
        self.work.worker.set_current(kind, self.work.generations[s]);
        self.work.worker.send(job(self.work.generations[s]));
    }

    /// Invalidates work of a kind in flight, without asking for new work.
    pub(super) fn supersede(&mut self, kind: Kind) {
        self.work.generations[slot(kind)] += 1;
        self.work
            .worker
            .set_current(kind, self.work.generations[slot(kind)]);
    }

    pub(super) fn request_curve(&mut self) {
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
    pub(super) fn request_selfsim(&mut self) {
        if !self.screen.selfsim_open() {
            return;
        }
        let model = self.params.model();
        let episode = Box::new(self.episode.clone());
        let order = self.params.order;
        self.send(Kind::SelfSim, |generation| Job::SelfSim {
            generation,
            model,
            episode,
            order,
        });
    }

    pub(super) fn request_figure(&mut self, name: FigureName) {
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

    pub(super) fn request_fine(&mut self) {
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

    pub(super) fn request_basin_row(&mut self) {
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

    pub(super) fn step(&mut self) {
        if self.episode.done() {
            self.complain("the episode is over · R resets");
        } else if self.busy_with(Kind::Decide) {
            self.say("a step is already being computed");
        } else {
            self.running = false;
            self.request_decision();
        }
    }

    pub(super) fn rebuild_controller(&mut self) {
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

    pub(super) fn reset(&mut self) {
        self.episode = Episode::new(self.params.model(), self.params.initial_state());
        self.running = false;
        self.rebuild_controller();
        self.request_curve();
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
            } if generation == current => self.take_curve(*params, result, elapsed),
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
            } if generation == current => self.take_decision(controller, result),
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
            } if generation == current => self.take_sheet(name, result),
            Outcome::BasinRow {
                generation, result, ..
            } if generation == current => self.take_basin_row(result),
            // an older generation: superseded, dropped (a stale controller with it)
            _ => {}
        }
    }

    /// A curve computed with `params`: it, its screen copy and its spectrum are the latest
    /// (an error is said, and the last curve stays).
    fn take_curve(
        &mut self,
        params: Params,
        result: Result<Box<(Curve, Curve, Spectrum)>, String>,
        elapsed: Duration,
    ) {
        match result {
            Ok(pair) => {
                let (curve, display, spectrum) = *pair;
                self.latest.spectrum = Some(spectrum);
                self.latest.curve = Some((curve, params));
                self.latest.display = Some(display);
                self.latest.curve_time = Some(elapsed);
            }
            Err(e) => self.complain(format!("curve: {e}")),
        }
    }

    /// The controller back from a decision, and the decision taken (or why there is none).
    fn take_decision(&mut self, controller: Box<dyn Controller>, result: Result<Decision, String>) {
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

    /// A figure built, or why it could not be (said as well).
    fn take_sheet(&mut self, name: FigureName, result: Result<Box<Sheet>, String>) {
        if let Err(e) = &result {
            self.complain(format!("figure {}: {e}", name.name()));
        }
        self.latest.sheet = Some((name, result.map(|s| *s)));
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
}
