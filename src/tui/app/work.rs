//! Background work: the episode's steps taken through the worker, and the answers that
//! come back (`poll`, `wait_idle`, `wait_for`); each screen asks for its own work
//! (`chart`, `screens`).

use super::{App, Latest, PreSteps};
use crate::command::guard::{Estimate, memory_flags};
use crate::engine::control::{Controller, Decision};
use crate::engine::poly::FitError;
use crate::tui::jobs::DecideJob;
use crate::tui::worker::Kind;
use std::time::Duration;

impl App {
    fn request_decision(&mut self) {
        if self.controller.is_none() {
            return;
        }
        let estimate = Estimate::decision_at(&self.params, &self.episode.state);
        if let Err(refused) = estimate.check_memory(&memory_flags(&self.params)) {
            self.running = false;
            self.complain(refused.to_string());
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
        let job = DecideJob {
            controller,
            state: self.episode.state,
        };
        self.worker
            .submit(&mut self.decide, job, App::take_decision);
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
        self.decide.supersede();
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

    /// Applies every answer that is ready; true if anything changed on screen.
    pub fn poll(&mut self) -> bool {
        let mut changed = false;
        loop {
            match self.worker.try_recv() {
                Ok(Some(reply)) => {
                    reply.apply(self);
                    changed = true;
                }
                Ok(None) => return changed,
                Err(e) => {
                    // nothing more will come back: say so once instead of spinning forever
                    if self.busy() {
                        self.worker.abandon();
                        self.running = false;
                        self.complain(e);
                        return true;
                    }
                    return changed;
                }
            }
        }
    }

    /// Blocks until no work is in flight, applying each answer (tests, `--script`).
    /// Continuous stepping only asks for a step on `tick`, so this always returns.
    pub fn wait_idle(&mut self) {
        while self.busy() && self.take_one() {}
    }

    /// Waits for the worker's next answer and applies it; false when the worker failed or
    /// fell silent (said on the status line), so a waiting loop ends.
    fn take_one(&mut self) -> bool {
        match self.worker.recv_timeout(Duration::from_secs(600)) {
            Ok(Some(reply)) => {
                reply.apply(self);
                true
            }
            Ok(None) => {
                self.complain("the worker did not answer within 10 minutes");
                false
            }
            Err(e) => {
                self.worker.abandon();
                self.complain(e);
                false
            }
        }
    }

    /// Blocks until `count` answers are applied or no work is in flight (`--script`'s
    /// `wait N`: a screen part-way through a long computation, the same on any machine).
    pub fn wait_for(&mut self, count: usize) {
        for _ in 0..count {
            if !self.busy() || !self.take_one() {
                return;
            }
        }
    }

    /// The controller back from a decision, and the decision taken (or why there is none).
    fn take_decision(
        &mut self,
        (controller, result): (Box<dyn Controller>, Result<Decision, FitError>),
    ) {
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
}

impl App {
    /// The latest result of each kind of work, as the screens keep them.
    pub(super) fn latest_results(&self) -> Latest<'_> {
        let (curve, fine) = (&self.chart.shown, &self.chart.fine_shown);
        Latest {
            curve: &curve.curve,
            display: &curve.display,
            curve_time: curve.time,
            spectrum: &curve.spectrum,
            fine: &fine.fine,
            fine_time: fine.time,
            selfsim: &self.selfsim.shown,
            sheet: &self.figure.shown,
            basin: &self.basin.view,
            search: &self.chart.searched,
        }
    }
}
