//! The live chart's work and what it shows: the curve of the current state (with its
//! screen copy and spectrum), the finer nodes of the zoomed window, and the certified min S
//! at the curve's state.

use super::{App, Fine, SearchView, Status};
use crate::analysis::Spectrum;
use crate::command::guard::{Estimate, memory_flags};
use crate::engine::coords::Coords;
use crate::engine::curve::Curve;
use crate::engine::params::Params;
use crate::tui::jobs::{CurveDone, CurveJob, FineJob, SearchJob};
use crate::tui::slot::Slot;
use std::time::Duration;

/// The chart's slots of work and the latest result of each.
#[derive(Default)]
pub(super) struct ChartState {
    pub(super) curve: Slot<CurveJob>,
    pub(super) shown: CurveResult,
    pub(super) fine: Slot<FineJob>,
    pub(super) fine_shown: FineResult,
    pub(super) search: Slot<SearchJob>,
    pub(super) searched: Option<SearchView>,
}

/// The latest curve and what comes with it (all of it from one answer).
#[derive(Default)]
pub(super) struct CurveResult {
    pub(super) curve: Option<(Curve, Params)>,
    pub(super) display: Option<Curve>,
    pub(super) spectrum: Option<Spectrum>,
    pub(super) time: Option<Duration>,
}

/// The latest finer nodes of the zoomed window, and the time they took.
#[derive(Default)]
pub(super) struct FineResult {
    pub(super) fine: Option<Fine>,
    pub(super) time: Option<Duration>,
}

impl App {
    pub(super) fn request_curve(&mut self) {
        // a search of the old curve's state or parameters is no longer wanted
        self.chart.search.supersede();
        let estimate = Estimate::curve_at(&self.params, &self.episode.state);
        // memory that is not there refuses the work: an allocation failure would abort
        // with the terminal raw
        if let Err(refused) = estimate.check_memory(&memory_flags(&self.params)) {
            self.complain(refused.to_string());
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
        let job = CurveJob {
            params: Box::new(self.params.clone()),
            state: self.episode.state,
        };
        self.worker
            .submit(&mut self.chart.curve, job, App::take_curve);
        self.request_fine();
        self.request_selfsim();
    }

    /// The certified minimum of S at the curve's state, after the curve (none if the latest
    /// search is of these parameters and this state already: a step back, a redraw).
    pub(super) fn request_search(&mut self, params: Params, state: Coords) {
        if let Some(view) = &self.chart.searched
            && view.params.same_function(&params)
            && view.params.search() == params.search()
            && view.state == state
        {
            return;
        }
        let estimate = Estimate::search_at(&params, &state);
        if let Err(refused) = estimate.check_memory(&memory_flags(&params)) {
            self.complain(refused.to_string());
            return;
        }
        let job = SearchJob {
            params: Box::new(params),
            state,
        };
        self.worker
            .submit(&mut self.chart.search, job, |app: &mut App, view| {
                app.chart.searched = Some(view);
            });
    }

    /// The latest search again with twice its budget (where it was not certified).
    pub(super) fn search_deeper(&mut self) {
        let Some(view) = &self.chart.searched else {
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

    pub(super) fn request_fine(&mut self) {
        if self.lens.zoom == 0 {
            self.chart.fine_shown.fine = None;
            self.chart.fine.supersede();
            return;
        }
        let order = self.fine_order();
        let count = u64::from(self.params.base()).pow(order);
        let scale = count as f64;
        // the window's ends are M-adic numbers rounded to f64: a node within a hair of an
        // end belongs to the window
        let first = ((self.lens.window.lo * scale - 1e-6).ceil().max(0.0) as u64).min(count);
        let last = ((self.lens.window.hi * scale + 1e-6).floor() as u64).min(count);
        let job = FineJob {
            params: Box::new(self.params.clone()),
            state: self.episode.state,
            order,
            first,
            last,
        };
        self.worker
            .submit(&mut self.chart.fine, job, |app: &mut App, (fine, time)| {
                app.chart.fine_shown = FineResult {
                    fine: Some(fine),
                    time: Some(time),
                };
            });
    }

    /// A curve computed with its parameters: it, its screen copy and its spectrum are the
    /// latest, and its min S is searched (an error is said, and the last curve stays).
    fn take_curve(&mut self, done: CurveDone) {
        let CurveDone {
            params,
            result,
            elapsed,
        } = done;
        match result {
            Ok(pair) => {
                let (curve, display, spectrum) = *pair;
                let state = curve.state;
                let searched = (*params).clone();
                self.chart.shown = CurveResult {
                    curve: Some((curve, *params)),
                    display: Some(display),
                    spectrum: Some(spectrum),
                    time: Some(elapsed),
                };
                self.request_search(searched, state);
            }
            Err(e) => self.complain(format!("curve: {e}")),
        }
    }
}
