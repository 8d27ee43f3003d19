//! Background work: the requests sent to the worker, the episode's steps taken through it,
//! and the outcomes that come back (`poll`, `wait_idle`, `wait_for`).

use super::{
    App, CurveResult, FigureParams, Fine, Latest, PreSteps, SearchView, SelfSimView, Status, Work,
};
use crate::analysis::basin::Cells;
use crate::analysis::{FigureName, Spectrum};
use crate::command::guard::{Estimate, memory_flags};
use crate::engine::control::{Controller, Decision};
use crate::engine::coords::Coords;
use crate::engine::curve::Curve;
use crate::engine::params::Params;
use crate::present::figure::Sheet;
use crate::tui::view::names::basin_summary;
use crate::tui::worker::{Job, Kind, Outcome};
use std::time::Duration;

impl App {
    pub(super) fn request_curve(&mut self) {
        // a search of the old curve's state or parameters is no longer wanted
        self.work.search.supersede();
        let estimate = Estimate::curve_at(&self.params, &self.episode.state);
        // memory that is not there refuses the work: an allocation failure would abort
        // with the terminal raw
        if let Err(refused) = estimate.check_memory(&memory_flags(&self.params)) {
            self.complain(refused);
            return;
        }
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
        let ticket = self.work.curve.request();
        self.work.worker.send(Job::Curve {
            ticket,
            params,
            state,
        });
        self.request_fine();
        self.request_selfsim();
    }

    /// The certified minimum of S at the curve's state, after the curve (none if the latest
    /// search is of these parameters and this state already: a step back, a redraw).
    pub(super) fn request_search(&mut self, params: Params, state: Coords) {
        if let Some(view) = self.work.search.latest()
            && view.params.same_function(&params)
            && view.params.search() == params.search()
            && view.state == state
        {
            return;
        }
        let estimate = Estimate::search_at(&params, &state);
        if let Err(refused) = estimate.check_memory(&memory_flags(&params)) {
            self.complain(refused);
            return;
        }
        let ticket = self.work.search.request();
        self.work.worker.send(Job::Search {
            ticket,
            params: Box::new(params),
            state,
        });
    }

    /// The latest search again with twice its budget (where it was not certified).
    pub(super) fn search_deeper(&mut self) {
        let Some(view) = self.work.search.latest() else {
            self.complain("no search of min S yet");
            return;
        };
        if view.min.certified {
            self.say("min S is certified already: a larger budget changes nothing");
            return;
        }
        let budget = (view.params.budget * 2).min(crate::engine::bound::MAX_BUDGET);
        let mut params = self.params.clone();
        params.budget = budget;
        if params.validate().is_err() {
            return;
        }
        let state = view.state;
        self.params = params.clone();
        self.say(format!("searching min S with budget {budget}"));
        self.request_search(params, state);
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
        let ticket = self.work.selfsim.request();
        self.work.worker.send(Job::SelfSim {
            ticket,
            model,
            episode,
            order,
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
            self.complain(refused);
            return false;
        }
        let params = Box::new(params);
        let ticket = self.work.figure.request();
        self.work.worker.send(Job::Figure {
            ticket,
            name,
            params,
            steps,
        });
        true
    }

    pub(super) fn request_fine(&mut self) {
        if self.lens.zoom == 0 {
            self.work.fine.latest_mut().fine = None;
            self.work.fine.supersede();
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
        let ticket = self.work.fine.request();
        self.work.worker.send(Job::Fine {
            ticket,
            params,
            state,
            order,
            first,
            last,
        });
    }

    fn request_decision(&mut self) {
        if self.controller.is_none() {
            return;
        }
        let estimate = Estimate::decision_at(&self.params, &self.episode.state);
        if let Err(refused) = estimate.check_memory(&memory_flags(&self.params)) {
            self.running = false;
            self.complain(refused);
            return;
        }
        if estimate.is_heavy() && self.pre_steps.is_none() {
            self.say(format!(
                "each step needs {}; any change stops it",
                estimate.describe()
            ));
        }
        let Some(controller) = self.controller.take() else {
            return;
        };
        let state = self.episode.state;
        let ticket = self.work.decide.request();
        self.work.worker.send(Job::Decide {
            ticket,
            controller,
            state,
        });
    }

    pub(super) fn request_basin_row(&mut self) {
        let Some(view) = self.work.basin.latest() else {
            return;
        };
        if view.finished() || view.error.is_some() {
            return;
        }
        let (grid, row, steps) = (Box::new(view.grid), view.rows_done(), view.steps);
        let params = Box::new(self.params.clone());
        let ticket = self.work.basin.request();
        self.work.worker.send(Job::BasinRow {
            ticket,
            params,
            grid,
            row,
            steps,
        });
    }

    /// Space: one step, or, while one is computed, one more queued behind it. Either way
    /// continuous stepping stops: a press asks for steps one by one.
    pub(super) fn step(&mut self) {
        if self.episode.done() {
            self.complain("the episode is over · R resets");
            return;
        }
        self.running = false;
        if self.busy_with(Kind::Decide) {
            self.queued_steps += 1;
        } else {
            self.request_decision();
        }
    }

    /// Esc while steps are queued: they are dropped (the step being computed still lands).
    pub(super) fn clear_queue(&mut self) {
        let count = std::mem::take(&mut self.queued_steps);
        self.say(match count {
            1 => "1 queued step cleared".to_string(),
            _ => format!("{count} queued steps cleared"),
        });
    }

    pub(super) fn rebuild_controller(&mut self) {
        self.work.decide.supersede();
        self.controller = Some(self.params.controller());
        // the steps asked for were of the old controller (as `--steps` are, below)
        self.queued_steps = 0;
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
        // the steps together are what a user waits for, not one decision
        let estimate = Estimate::episode(&self.params, count);
        let heavy = if estimate.is_heavy() {
            format!(", which need {}", estimate.describe())
        } else {
            String::new()
        };
        self.pre_steps = Some(PreSteps {
            from: self.episode.steps(),
            count,
            heavy: heavy.clone(),
        });
        self.say(format!(
            "--steps {count}: taking the first steps{heavy} · q quits"
        ));
        self.request_decision();
    }

    /// After a step: the next of `--steps K`, else the next queued press, else the curve
    /// of the state reached (only the last state's curve is computed).
    fn after_step(&mut self) {
        if let Some(PreSteps {
            from,
            count,
            ref heavy,
        }) = self.pre_steps
        {
            if self.episode.steps() < from + count && !self.episode.done() {
                let taken = self.episode.steps() - from;
                let heavy = heavy.clone();
                self.say(format!("--steps {count}: {taken} taken{heavy} · q quits"));
                self.request_decision();
                return;
            }
            self.pre_steps = None;
            self.say("");
        }
        if self.queued_steps > 0 && !self.episode.done() {
            self.queued_steps -= 1;
            self.request_decision();
        } else {
            self.queued_steps = 0;
            self.request_curve();
        }
    }

    pub(super) fn reset(&mut self) {
        self.episode = self.params.new_episode();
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
                        self.work.abandon();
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
                self.work.abandon();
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

    /// An outcome back from the worker: one job of its kind fewer pending, and its result
    /// taken if it is of the current generation (an older one is dropped, a stale
    /// controller with it).
    fn apply(&mut self, outcome: Outcome) {
        match outcome {
            Outcome::Skipped { kind, .. } => self.work.skipped(kind),
            Outcome::Curve {
                generation,
                params,
                result,
                elapsed,
            } => self.take_curve(generation, *params, result, elapsed),
            Outcome::Fine {
                generation,
                order,
                nodes,
                display,
                elapsed,
            } => {
                if let Some(latest) = self.work.fine.land(generation) {
                    latest.fine = Some(Fine {
                        order,
                        nodes,
                        display,
                    });
                    latest.time = Some(elapsed);
                }
            }
            Outcome::Decision {
                generation,
                controller,
                result,
                ..
            } => self.take_decision(generation, controller, result),
            Outcome::SelfSim {
                generation,
                steps,
                horizon,
                result,
                elapsed,
            } => {
                if let Some(latest) = self.work.selfsim.land(generation) {
                    *latest = Some(SelfSimView {
                        steps,
                        horizon,
                        result: result.map(|r| *r),
                        elapsed,
                    });
                }
            }
            Outcome::Figure {
                generation,
                name,
                result,
                ..
            } => self.take_sheet(generation, name, result),
            Outcome::BasinRow {
                generation, result, ..
            } => self.take_basin_row(generation, result),
            Outcome::Search {
                generation,
                params,
                state,
                min,
                elapsed,
            } => {
                if let Some(latest) = self.work.search.land(generation) {
                    *latest = Some(SearchView {
                        params: *params,
                        state,
                        min,
                        elapsed,
                    });
                }
            }
        }
    }

    /// A curve computed with `params`: it, its screen copy and its spectrum are the latest
    /// (an error is said, and the last curve stays).
    fn take_curve(
        &mut self,
        generation: u64,
        params: Params,
        result: Result<Box<(Curve, Curve, Spectrum)>, String>,
        elapsed: Duration,
    ) {
        let Some(latest) = self.work.curve.land(generation) else {
            return;
        };
        match result {
            Ok(pair) => {
                let (curve, display, spectrum) = *pair;
                let state = curve.state;
                let searched = params.clone();
                *latest = CurveResult {
                    curve: Some((curve, params)),
                    display: Some(display),
                    spectrum: Some(spectrum),
                    time: Some(elapsed),
                };
                self.request_search(searched, state);
            }
            Err(e) => self.complain(format!("curve: {e}")),
        }
    }

    /// The controller back from a decision, and the decision taken (or why there is none).
    fn take_decision(
        &mut self,
        generation: u64,
        controller: Box<dyn Controller>,
        result: Result<Decision, String>,
    ) {
        if self.work.decide.land(generation).is_none() {
            return;
        }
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
                self.queued_steps = 0;
                if self.pre_steps.take().is_some() {
                    self.request_curve();
                }
                self.complain(format!("decision: {e}"));
            }
        }
    }

    /// A figure built, or why it could not be (said as well).
    fn take_sheet(
        &mut self,
        generation: u64,
        name: FigureName,
        result: Result<Box<Sheet>, String>,
    ) {
        if self.work.figure.land(generation).is_none() {
            return;
        }
        if let Err(e) = &result {
            self.complain(format!("figure {}: {e}", name.name()));
        }
        *self.work.figure.latest_mut() = Some((name, result.map(|s| *s)));
    }

    /// A row of the basin map: the next one asked for, or the map done (or why the row
    /// could not be computed).
    fn take_basin_row(&mut self, generation: u64, result: Result<[Cells; 2], String>) {
        let Some(Some(view)) = self.work.basin.land(generation) else {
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
                view.error = Some(e.clone());
                self.complain(format!("basin map: {e}"));
            }
        }
    }
}

impl Work {
    /// Whether jobs of `kind` are pending, stale ones included.
    pub(super) fn busy_with(&self, kind: Kind) -> bool {
        match kind {
            Kind::Curve => self.curve.busy(),
            Kind::Fine => self.fine.busy(),
            Kind::Decide => self.decide.busy(),
            Kind::SelfSim => self.selfsim.busy(),
            Kind::Figure => self.figure.busy(),
            Kind::Basin => self.basin.busy(),
            Kind::Search => self.search.busy(),
        }
    }

    /// Whether any job is pending.
    pub(super) fn busy(&self) -> bool {
        self.curve.busy()
            || self.fine.busy()
            || self.decide.busy()
            || self.selfsim.busy()
            || self.figure.busy()
            || self.basin.busy()
            || self.search.busy()
    }

    /// How the jobs of `kind` were answered so far.
    pub(super) fn answers(&self, kind: Kind) -> crate::tui::slot::Answers {
        match kind {
            Kind::Curve => self.curve.answers(),
            Kind::Fine => self.fine.answers(),
            Kind::Decide => self.decide.answers(),
            Kind::SelfSim => self.selfsim.answers(),
            Kind::Figure => self.figure.answers(),
            Kind::Basin => self.basin.answers(),
            Kind::Search => self.search.answers(),
        }
    }

    /// A job of `kind` skipped before it started or stopped part-way: nothing of it came
    /// back.
    fn skipped(&mut self, kind: Kind) {
        match kind {
            Kind::Curve => self.curve.skipped(),
            Kind::Fine => self.fine.skipped(),
            Kind::Decide => self.decide.skipped(),
            Kind::SelfSim => self.selfsim.skipped(),
            Kind::Figure => self.figure.skipped(),
            Kind::Basin => self.basin.skipped(),
            Kind::Search => self.search.skipped(),
        }
    }

    /// The worker is gone: nothing pending will be answered.
    fn abandon(&mut self) {
        self.curve.abandon();
        self.fine.abandon();
        self.decide.abandon();
        self.selfsim.abandon();
        self.figure.abandon();
        self.basin.abandon();
        self.search.abandon();
    }

    /// The latest result of each kind, as the slots keep them.
    pub(super) fn latest(&self) -> Latest<'_> {
        let (curve, fine) = (self.curve.latest(), self.fine.latest());
        Latest {
            curve: &curve.curve,
            display: &curve.display,
            curve_time: curve.time,
            spectrum: &curve.spectrum,
            fine: &fine.fine,
            fine_time: fine.time,
            selfsim: self.selfsim.latest(),
            sheet: self.figure.latest(),
            basin: self.basin.latest(),
            search: self.search.latest(),
        }
    }
}
