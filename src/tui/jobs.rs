//! The explorer's kinds of background work, one [`Job`] each with its own output: curves,
//! finer nodes of a zoomed window, controller decisions, Theorem 2's self-similarity, the
//! paper's figures, the certified min S, rows of the basin map. Each is computed as far as
//! the screen needs it here, off the UI thread (at high orders a screen copy or a spectrum
//! is a pass over millions of values).

use crate::analysis::basin::{self, Grid};
use crate::analysis::{self, FigureName, SelfSimilarity, Spectrum};
use crate::engine::bound::ScoreMin;
use crate::engine::cancel::Cancel;
use crate::engine::control::{Controller, Decision};
use crate::engine::coords::Coords;
use crate::engine::curve::Curve;
use crate::engine::episode::Episode;
use crate::engine::faber::Faber;
use crate::engine::model::Model;
use crate::engine::params::Params;
use crate::engine::poly::FitError;
use crate::present::figure::{Sheet, envelope};
use crate::tui::slot::{Job, Kind};
use std::sync::Arc;
use std::time::{Duration, Instant};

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

/// A certified search's result, and what it was run with.
#[derive(Debug, Clone, PartialEq)]
pub struct SearchView {
    pub params: Params,
    pub state: Coords,
    pub min: ScoreMin,
    pub elapsed: Duration,
}

/// Columns the screen copy of a curve keeps (per column 4 points at most): several times
/// the dots of the widest chart.
pub const DISPLAY_COLUMNS: usize = 2048;

/// The curve as the screen needs it: its nodes reduced to their envelope, the small parts
/// (state, minimum, fit, samples) copied, the Faber coefficients left out.
fn screen_copy(curve: &Curve) -> Curve {
    Curve {
        state: curve.state,
        nodes: envelope(&curve.nodes, [0.0, 1.0], DISPLAY_COLUMNS),
        faber: Faber {
            base: curve.faber.base,
            a0: curve.faber.a0,
            a1: curve.faber.a1,
            levels: Vec::new(),
        },
        exact_min: curve.exact_min,
        exact_ties: curve.exact_ties,
        poly: curve.poly.clone(),
        poly_score: curve.poly_score,
        samples: curve.samples.clone(),
        optimum: curve.optimum,
    }
}

/// Nodes, samples and fit at a state.
pub struct CurveJob {
    pub params: Box<Params>,
    pub state: Coords,
}

/// A curve computed, with the parameters it was computed with.
pub struct CurveDone {
    pub params: Box<Params>,
    /// The curve, a copy for the screen whose nodes are reduced to their envelope (and
    /// without Faber coefficients, so the UI thread never walks millions of nodes), and its
    /// coefficient spectrum.
    pub result: Result<Box<(Curve, Curve, Spectrum)>, String>,
    pub elapsed: Duration,
}

impl Job for CurveJob {
    type Output = CurveDone;
    const KIND: Kind = Kind::Curve;

    fn run(self, _: &Cancel) -> Option<CurveDone> {
        let start = Instant::now();
        let CurveJob { params, state } = self;
        let result = params
            .curve(&state)
            .map(|curve| {
                let display = screen_copy(&curve);
                let spectrum = Spectrum::of(&curve.faber, params.gamma);
                Box::new((curve, display, spectrum))
            })
            .map_err(|e| e.to_string());
        Some(CurveDone {
            params,
            result,
            elapsed: start.elapsed(),
        })
    }
}

/// S at the nodes k / M^order (M actions), k in first..=last (the zoomed window).
pub struct FineJob {
    pub params: Box<Params>,
    pub state: Coords,
    pub order: u32,
    pub first: u64,
    pub last: u64,
}

impl Job for FineJob {
    /// The nodes, and the time they took.
    type Output = (Fine, Duration);
    const KIND: Kind = Kind::Fine;

    fn run(self, _: &Cancel) -> Option<(Fine, Duration)> {
        let start = Instant::now();
        let FineJob {
            params,
            state,
            order,
            first,
            last,
        } = self;
        let nodes = params
            .model()
            .node_values_between(&state, order, first, last);
        let count = u64::from(params.base()).pow(order) as f64;
        let window = [first as f64 / count, last as f64 / count];
        let display = envelope(&nodes, window, DISPLAY_COLUMNS);
        let fine = Fine {
            order,
            nodes,
            display,
        };
        Some((fine, start.elapsed()))
    }
}

/// The controller's next decision; the controller travels with the job and comes back.
pub struct DecideJob {
    pub controller: Box<dyn Controller>,
    pub state: Coords,
}

impl Job for DecideJob {
    /// The controller back, and the decision taken (or why there is none).
    type Output = (Box<dyn Controller>, Result<Decision, FitError>);
    const KIND: Kind = Kind::Decide;

    fn run(self, _: &Cancel) -> Option<Self::Output> {
        let DecideJob {
            mut controller,
            state,
        } = self;
        let result = controller.decide(&state);
        Some((controller, result))
    }
}

/// Theorem 2 at the episode's current step: S(., x_N) directly and x_0's window rescaled.
pub struct SelfSimJob {
    pub model: Arc<dyn Model>,
    pub episode: Box<Episode>,
    pub order: u32,
}

impl Job for SelfSimJob {
    type Output = SelfSimView;
    const KIND: Kind = Kind::SelfSim;

    fn run(self, _: &Cancel) -> Option<SelfSimView> {
        let start = Instant::now();
        let SelfSimJob {
            model,
            episode,
            order,
        } = self;
        // the series reduced to their envelope for the screen (the largest difference is
        // over every node)
        let result = SelfSimilarity::compute(model.as_ref(), &episode, order).map(|mut sim| {
            sim.direct = envelope(&sim.direct, [0.0, 1.0], DISPLAY_COLUMNS);
            sim.rescaled = envelope(&sim.rescaled, [0.0, 1.0], DISPLAY_COLUMNS);
            sim
        });
        Some(SelfSimView {
            steps: episode.steps(),
            horizon: model.horizon(),
            result,
            elapsed: start.elapsed(),
        })
    }
}

/// One of the paper's figures, with its parameters and steps.
pub struct FigureJob {
    pub name: FigureName,
    pub params: Box<Params>,
    pub steps: usize,
}

impl Job for FigureJob {
    /// The figure's name and its sheet, or why it could not be built.
    type Output = (FigureName, Result<Sheet, analysis::Error>);
    const KIND: Kind = Kind::Figure;

    fn run(self, _: &Cancel) -> Option<Self::Output> {
        let result = analysis::build(self.name, &self.params, self.steps);
        Some((self.name, result))
    }
}

/// min_l S(l, x) at a state by the certified search, with the parameters' budget.
pub struct SearchJob {
    pub params: Box<Params>,
    pub state: Coords,
}

impl Job for SearchJob {
    type Output = SearchView;
    const KIND: Kind = Kind::Search;

    fn run(self, _: &Cancel) -> Option<SearchView> {
        let start = Instant::now();
        let min = self.params.score_min(&self.state);
        Some(SearchView {
            params: *self.params,
            state: self.state,
            min,
            elapsed: start.elapsed(),
        })
    }
}

/// One row of the basin map (both controllers), episodes of `steps` steps at most. The
/// app asks for the next row when one arrives, so other work runs between rows.
pub struct BasinRowJob {
    pub params: Box<Params>,
    pub grid: Box<Grid>,
    pub row: usize,
    pub steps: usize,
}

impl Job for BasinRowJob {
    /// The row's episodes, `[approx, exact]`, or why they could not be run.
    type Output = Result<[basin::Cells; 2], analysis::Error>;
    const KIND: Kind = Kind::Basin;

    /// The cells run on rayon's threads, which the engine's polling does not reach: the
    /// row polls `cancel` between them.
    fn run(self, cancel: &Cancel) -> Option<Self::Output> {
        let pair = basin::pair_of(&self.params);
        match basin::row(&pair, &self.grid, self.row, self.steps, cancel) {
            Err(analysis::Error::Cancelled) => None,
            result => Some(result),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::params::Preset;
    use crate::tui::slot::{Answers, Slot};
    use crate::tui::worker::Worker;

    fn curve_job() -> CurveJob {
        let mut params = Preset::ApproxPaper.params();
        params.order = 4;
        params.samples = 20;
        params.horizon = 20;
        let state = params.initial_state();
        CurveJob {
            params: Box::new(params),
            state,
        }
    }

    /// The orders of the curves landed, as the app would take them in.
    type Landed = Vec<u32>;

    fn answer(worker: &mut Worker<Landed>, landed: &mut Landed) {
        worker
            .recv_timeout(Duration::from_secs(60))
            .expect("the worker runs")
            .expect("an answer")
            .apply(landed);
    }

    fn land(landed: &mut Landed, done: CurveDone) {
        assert!(done.result.is_ok());
        landed.push(done.params.order);
    }

    #[test]
    fn stale_jobs_are_skipped_and_the_current_one_answered() {
        let mut worker = Worker::<Landed>::spawn();
        let mut slot = Slot::<CurveJob>::default();
        let mut landed = Landed::new();
        // a job whose slot has moved on before it starts (a later request, a supersede)
        worker.submit(&mut slot, curve_job(), land);
        worker.submit(&mut slot, curve_job(), land);
        assert!(worker.busy_with(Kind::Curve));
        answer(&mut worker, &mut landed);
        let skipped = Answers {
            stopped: 1,
            stale: 0,
        };
        assert_eq!(worker.answers(Kind::Curve), skipped);
        assert!(landed.is_empty());
        answer(&mut worker, &mut landed);
        assert_eq!(landed, [4], "the current curve lands");
        assert!(!worker.busy());
        worker.submit(&mut slot, curve_job(), land);
        slot.supersede();
        answer(&mut worker, &mut landed);
        assert_eq!(landed, [4], "a superseded curve does not land");
        let answers = worker.answers(Kind::Curve);
        assert_eq!(answers.stopped + answers.stale, 2, "{answers:?}");
        assert!(!worker.busy_with(Kind::Curve));
    }
}
