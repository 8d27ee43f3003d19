//! Heavy work off the UI thread: curves, finer nodes of a zoomed window, controller
//! decisions, Theorem 2's self-similarity, the paper's figures, rows of the basin map. One
//! std::thread takes jobs from a channel and sends outcomes back; every job carries the
//! [`Ticket`] of its kind's slot (`tui::slot`): the generation it was asked for in beside
//! the slot's current one. Waiting jobs that are no longer current are skipped, and a
//! running one stops between chunks of its rollouts (`score::cancellable`), so a superseded
//! order-24 curve gives way in a fraction of a second. The app also drops any outcome whose
//! generation is no longer current, so a stale result is never drawn.

use crate::analysis::basin::{self, Grid};
use crate::analysis::{self, FigureName, SelfSimilarity, Spectrum};
use crate::engine::bound::ScoreMin;
use crate::engine::control::{Controller, Decision};
use crate::engine::coords::Coords;
use crate::engine::curve::Curve;
use crate::engine::episode::Episode;
use crate::engine::faber::Faber;
use crate::engine::model::Model;
use crate::engine::params::Params;
use crate::engine::score;
use crate::present::figure::{Sheet, envelope};
use crate::tui::slot::Ticket;
use std::collections::VecDeque;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{self, Receiver, RecvTimeoutError, Sender, TryRecvError};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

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

/// The kinds of work, a name for each slot of the app's (what is in flight, what a skipped
/// job was).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    Curve,
    Fine,
    Decide,
    SelfSim,
    Figure,
    Basin,
    /// The certified minimum of S at the curve's state.
    Search,
}

pub enum Job {
    /// Nodes, samples and fit at a state.
    Curve {
        ticket: Ticket,
        params: Box<Params>,
        state: Coords,
    },
    /// S at the nodes k / M^order (M actions), k in first..=last (the zoomed window).
    Fine {
        ticket: Ticket,
        params: Box<Params>,
        state: Coords,
        order: u32,
        first: u64,
        last: u64,
    },
    /// The controller's next decision; the controller travels with the job and comes back.
    Decide {
        ticket: Ticket,
        controller: Box<dyn Controller>,
        state: Coords,
    },
    /// Theorem 2 at the episode's current step: S(., x_N) directly and x_0's window rescaled.
    SelfSim {
        ticket: Ticket,
        model: Arc<dyn Model>,
        episode: Box<Episode>,
        order: u32,
    },
    /// One of the paper's figures, with its parameters and steps.
    Figure {
        ticket: Ticket,
        name: FigureName,
        params: Box<Params>,
        steps: usize,
    },
    /// min_l S(l, x) at a state by the certified search, with the parameters' budget.
    Search {
        ticket: Ticket,
        params: Box<Params>,
        state: Coords,
    },
    /// One row of the basin map (both controllers), episodes of `steps` steps at most. The
    /// app asks for the next row when one arrives, so other work runs between rows.
    BasinRow {
        ticket: Ticket,
        params: Box<Params>,
        grid: Box<Grid>,
        row: usize,
        steps: usize,
    },
}

impl Job {
    pub fn kind(&self) -> Kind {
        match self {
            Job::Curve { .. } => Kind::Curve,
            Job::Fine { .. } => Kind::Fine,
            Job::Decide { .. } => Kind::Decide,
            Job::SelfSim { .. } => Kind::SelfSim,
            Job::Figure { .. } => Kind::Figure,
            Job::BasinRow { .. } => Kind::Basin,
            Job::Search { .. } => Kind::Search,
        }
    }

    /// The ticket of the slot the job was asked for by.
    pub fn ticket(&self) -> &Ticket {
        match self {
            Job::Curve { ticket, .. }
            | Job::Fine { ticket, .. }
            | Job::Decide { ticket, .. }
            | Job::SelfSim { ticket, .. }
            | Job::Figure { ticket, .. }
            | Job::BasinRow { ticket, .. }
            | Job::Search { ticket, .. } => ticket,
        }
    }
}

pub enum Outcome {
    /// The curve, and a copy for the screen whose nodes are reduced to their envelope (and
    /// without Faber coefficients), so the UI thread never walks millions of nodes.
    Curve {
        generation: u64,
        params: Box<Params>,
        /// The curve, its screen copy and its coefficient spectrum (all made here, off
        /// the UI thread: at high orders each is a pass over millions of values).
        result: Result<Box<(Curve, Curve, Spectrum)>, String>,
        elapsed: Duration,
    },
    Fine {
        generation: u64,
        order: u32,
        nodes: Vec<[f64; 2]>,
        /// The nodes reduced to their envelope for the screen.
        display: Vec<[f64; 2]>,
        elapsed: Duration,
    },
    Decision {
        generation: u64,
        controller: Box<dyn Controller>,
        result: Result<Decision, String>,
        elapsed: Duration,
    },
    SelfSim {
        generation: u64,
        /// N, the steps the episode had taken.
        steps: usize,
        /// The horizon of the model (N must stay below it).
        horizon: usize,
        /// None when N = 0 or N >= H; the series reduced to their envelope for the screen
        /// (the largest difference is over every node).
        result: Option<Box<SelfSimilarity>>,
        elapsed: Duration,
    },
    Figure {
        generation: u64,
        name: FigureName,
        result: Result<Box<Sheet>, String>,
        elapsed: Duration,
    },
    BasinRow {
        generation: u64,
        row: usize,
        /// The row's episode lengths, `[approx, exact]`.
        result: Result<[basin::Cells; 2], String>,
        elapsed: Duration,
    },
    Search {
        generation: u64,
        params: Box<Params>,
        state: Coords,
        min: ScoreMin,
        elapsed: Duration,
    },
    /// A job superseded before it started or stopped part-way: nothing of it comes back.
    Skipped { kind: Kind, generation: u64 },
}

impl Outcome {
    pub fn kind(&self) -> Kind {
        match self {
            Outcome::Curve { .. } => Kind::Curve,
            Outcome::Fine { .. } => Kind::Fine,
            Outcome::Decision { .. } => Kind::Decide,
            Outcome::SelfSim { .. } => Kind::SelfSim,
            Outcome::Figure { .. } => Kind::Figure,
            Outcome::BasinRow { .. } => Kind::Basin,
            Outcome::Search { .. } => Kind::Search,
            Outcome::Skipped { kind, .. } => *kind,
        }
    }
}

/// The worker thread and its two channels. Dropping it stops the current job and ends
/// the thread, without waiting past a moment for it (the program is ending).
pub struct Worker {
    jobs: Option<Sender<Job>>,
    outcomes: Receiver<Outcome>,
    thread: Option<JoinHandle<()>>,
    shared: Arc<Shared>,
}

/// What the app and the worker thread both see besides the jobs' tickets.
#[derive(Default)]
struct Shared {
    /// Set when the worker is dropped: everything stops.
    closing: AtomicBool,
}

impl Shared {
    /// Whether the job of `ticket` is no longer wanted: its slot has moved on, or the
    /// worker is closing.
    fn stale(&self, ticket: &Ticket) -> bool {
        self.closing.load(Ordering::Relaxed) || ticket.is_stale()
    }
}

/// How long dropping the worker waits for its thread to end.
const CLOSING_WAIT: Duration = Duration::from_millis(500);

impl Default for Worker {
    fn default() -> Self {
        Self::spawn()
    }
}

impl Worker {
    pub fn spawn() -> Self {
        let (job_tx, job_rx) = mpsc::channel::<Job>();
        let (out_tx, out_rx) = mpsc::channel::<Outcome>();
        let shared = Arc::new(Shared::default());
        let thread = {
            let shared = Arc::clone(&shared);
            std::thread::Builder::new()
                .name("scorelife-worker".into())
                .spawn(move || serve(&job_rx, &out_tx, &shared))
                .expect("cannot start the worker thread")
        };
        Self {
            jobs: Some(job_tx),
            outcomes: out_rx,
            thread: Some(thread),
            shared,
        }
    }

    pub fn send(&self, job: Job) {
        if let Some(jobs) = &self.jobs {
            // a closed channel means the worker is gone (it panicked); the app then
            // sees no outcome and reports the work as lost through `recv`
            let _ = jobs.send(job);
        }
    }

    /// An outcome if one is ready; Err when the worker has died.
    pub fn try_recv(&self) -> Result<Option<Outcome>, String> {
        match self.outcomes.try_recv() {
            Ok(outcome) => Ok(Some(outcome)),
            Err(TryRecvError::Empty) => Ok(None),
            Err(TryRecvError::Disconnected) => Err("the worker thread stopped".into()),
        }
    }

    /// Waits up to `timeout` for an outcome; Err when the worker has died.
    pub fn recv_timeout(&self, timeout: Duration) -> Result<Option<Outcome>, String> {
        match self.outcomes.recv_timeout(timeout) {
            Ok(outcome) => Ok(Some(outcome)),
            Err(RecvTimeoutError::Timeout) => Ok(None),
            Err(RecvTimeoutError::Disconnected) => Err("the worker thread stopped".into()),
        }
    }
}

impl Worker {
    /// Asks the job in hand to stop and waits up to [`CLOSING_WAIT`] for the thread to end:
    /// whether it ended (the job stopped at its next chunk). A part that does not check (a
    /// sequential step of a figure) is not waited for: the thread ends with the process.
    pub fn close(&mut self) -> bool {
        self.close_within(CLOSING_WAIT)
    }

    /// [`Worker::close`], waiting up to `wait` (a test on a loaded machine waits longer
    /// than a user quitting would).
    pub fn close_within(&mut self, wait: Duration) -> bool {
        self.shared.closing.store(true, Ordering::Relaxed);
        self.jobs.take();
        let Some(thread) = self.thread.take() else {
            return true;
        };
        let start = Instant::now();
        while !thread.is_finished() && start.elapsed() < wait {
            std::thread::sleep(Duration::from_millis(2));
        }
        let ended = thread.is_finished();
        if ended {
            let _ = thread.join();
        }
        ended
    }
}

impl Drop for Worker {
    fn drop(&mut self) {
        self.close();
    }
}

fn serve(jobs: &Receiver<Job>, outcomes: &Sender<Outcome>, shared: &Arc<Shared>) {
    let mut queue: VecDeque<Job> = VecDeque::new();
    loop {
        if queue.is_empty() {
            match jobs.recv() {
                Ok(job) => queue.push_back(job),
                Err(_) => return,
            }
        }
        // take in everything waiting, then skip each job a later one of its kind supersedes
        queue.extend(jobs.try_iter());
        let Some(job) = queue.pop_front() else {
            continue;
        };
        let (kind, ticket) = (job.kind(), job.ticket().clone());
        let skipped = Outcome::Skipped {
            kind,
            generation: ticket.generation(),
        };
        let superseded = queue.iter().any(|later| later.kind() == kind);
        let outcome = if superseded || shared.stale(&ticket) {
            skipped
        } else {
            let (watched, watched_ticket) = (Arc::clone(shared), ticket.clone());
            let stale = || shared.stale(&ticket);
            score::cancellable(move || watched.stale(&watched_ticket), || run(job, &stale))
                .unwrap_or(skipped)
        };
        if outcomes.send(outcome).is_err() {
            return;
        }
    }
}

/// Does one job; `stale` says when it has been superseded (work that runs on rayon's
/// threads, where `score::cancellable` does not reach, asks it between its parts).
fn run(job: Job, stale: &(dyn Fn() -> bool + Sync)) -> Outcome {
    let start = Instant::now();
    let generation = job.ticket().generation();
    match job {
        Job::Curve { params, state, .. } => {
            let result = params
                .curve(&state)
                .map(|curve| {
                    let display = screen_copy(&curve);
                    let spectrum = Spectrum::of(&curve.faber, params.gamma);
                    Box::new((curve, display, spectrum))
                })
                .map_err(|e| e.to_string());
            Outcome::Curve {
                generation,
                params,
                result,
                elapsed: start.elapsed(),
            }
        }
        Job::Fine {
            params,
            state,
            order,
            first,
            last,
            ..
        } => {
            let nodes = params
                .model()
                .node_values_between(&state, order, first, last);
            let count = u64::from(params.base()).pow(order) as f64;
            let window = [first as f64 / count, last as f64 / count];
            let display = envelope(&nodes, window, DISPLAY_COLUMNS);
            Outcome::Fine {
                generation,
                order,
                nodes,
                display,
                elapsed: start.elapsed(),
            }
        }
        Job::Decide {
            mut controller,
            state,
            ..
        } => {
            let result = controller.decide(&state).map_err(|e| e.to_string());
            Outcome::Decision {
                generation,
                controller,
                result,
                elapsed: start.elapsed(),
            }
        }
        Job::SelfSim {
            model,
            episode,
            order,
            ..
        } => {
            let result = SelfSimilarity::compute(model.as_ref(), &episode, order).map(|mut sim| {
                sim.direct = envelope(&sim.direct, [0.0, 1.0], DISPLAY_COLUMNS);
                sim.rescaled = envelope(&sim.rescaled, [0.0, 1.0], DISPLAY_COLUMNS);
                Box::new(sim)
            });
            Outcome::SelfSim {
                generation,
                steps: episode.steps(),
                horizon: model.horizon(),
                result,
                elapsed: start.elapsed(),
            }
        }
        Job::Figure {
            name,
            params,
            steps,
            ..
        } => {
            let result = analysis::build(name, &params, steps)
                .map(Box::new)
                .map_err(|e| e.to_string());
            Outcome::Figure {
                generation,
                name,
                result,
                elapsed: start.elapsed(),
            }
        }
        Job::Search { params, state, .. } => {
            let min = params.score_min(&state);
            Outcome::Search {
                generation,
                params,
                state,
                min,
                elapsed: start.elapsed(),
            }
        }
        Job::BasinRow {
            params,
            grid,
            row,
            steps,
            ..
        } => match basin::row(&basin::pair_of(&params), &grid, row, steps, stale) {
            Err(analysis::Error::Cancelled) => Outcome::Skipped {
                kind: Kind::Basin,
                generation,
            },
            result => Outcome::BasinRow {
                generation,
                row,
                result: result.map_err(|e| e.to_string()),
                elapsed: start.elapsed(),
            },
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::params::Preset;
    use crate::tui::slot::Slot;

    fn curve_job(ticket: Ticket) -> Job {
        let mut params = Preset::ApproxPaper.params();
        params.order = 4;
        params.samples = 20;
        params.horizon = 20;
        let state = params.initial_state();
        Job::Curve {
            ticket,
            params: Box::new(params),
            state,
        }
    }

    fn answer(worker: &Worker) -> Outcome {
        worker
            .recv_timeout(Duration::from_secs(60))
            .expect("the worker runs")
            .expect("an answer")
    }

    #[test]
    fn stale_jobs_are_skipped_and_the_current_one_answered() {
        let worker = Worker::spawn();
        let mut slot = Slot::<()>::default();
        // a job whose slot has moved on before it starts (a later request, a supersede)
        let first = slot.request();
        let second = slot.request();
        worker.send(curve_job(first));
        worker.send(curve_job(second));
        assert!(matches!(
            answer(&worker),
            Outcome::Skipped {
                kind: Kind::Curve,
                generation: 1
            }
        ));
        assert!(matches!(
            answer(&worker),
            Outcome::Curve {
                generation: 2,
                result: Ok(_),
                ..
            }
        ));
        let third = slot.request();
        slot.supersede();
        worker.send(curve_job(third));
        assert!(matches!(
            answer(&worker),
            Outcome::Skipped {
                kind: Kind::Curve,
                generation: 3
            }
        ));
    }
}
