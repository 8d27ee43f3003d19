//! The parameters as a factory: the model S(l, x) they give, its curve at a state, a fresh
//! controller of their kind, the certified minimum, DP's optimum on a finite system, and
//! episodes.

use super::{ControllerKind, CostKind, Params};
use crate::bound::{ScoreMin, Search};
use crate::control::Controller;
use crate::coords::Coords;
use crate::cost::Cost;
use crate::curve::{Curve, CurveSpec};
use crate::dp::{Dp, Report};
use crate::episode::Episode;
use crate::finite::index;
use crate::model::Model;
use crate::optimum::DpController;
use crate::poly::FitError;
use crate::rng::{Stream, stream};
use std::sync::Arc;

impl Params {
    pub fn cost_fn(&self) -> Cost {
        match self.cost {
            CostKind::Quadratic => Cost::Quadratic { q: self.q },
            CostKind::Alive => Cost::Alive,
            CostKind::Reward => Cost::Reward,
        }
    }

    /// S(l, x) of the system with these parameters.
    pub fn model(&self) -> Arc<dyn Model> {
        self.system
            .model(self.actions, self.cost_fn(), self.gamma, self.horizon)
    }

    /// The curve of `state` under these parameters ([`Curve::compute`]).
    pub fn curve(&self, state: &Coords) -> Result<Curve, FitError> {
        let spec = CurveSpec {
            order: self.order,
            degree: self.degree,
            samples: self.samples,
            seed: self.seed,
        };
        let model = self.model();
        let mut curve = Curve::compute(model.as_ref(), spec, state)?;
        if let (Some(table), Some(dp)) = (self.system.table(), self.dp()) {
            let s = index(&state.to_array(), table.states());
            curve.optimum = Some(dp.here(table, model.as_ref(), s));
        }
        Ok(curve)
    }

    pub fn initial_state(&self) -> Coords {
        self.state.unwrap_or_else(|| self.model().reset(self.seed))
    }

    /// A fresh controller of the chosen kind, drawing from the seed's controller stream.
    pub fn controller(&self) -> Box<dyn Controller> {
        let rng = stream(self.seed, Stream::Controller);
        let model = self.model();
        match self.controller {
            ControllerKind::Approx => model.approx(self.degree, self.samples, rng),
            ControllerKind::Exact => model.exact(self.order, self.replan, self.optimizer, rng),
            ControllerKind::Bound => model.bound(self.search(), self.replan),
            ControllerKind::Dp => match self.system.table() {
                Some(table) => Box::new(DpController {
                    table,
                    dp: Dp::shared(table, self.cost_fn(), self.gamma),
                }),
                // validate refuses dp elsewhere; the exact controller stands in
                None => model.exact(self.order, self.replan, self.optimizer, rng),
            },
        }
    }

    /// Whether `other` gives the same S(l, x): the same system, action set, cost, weights,
    /// gamma and horizon (the expansion, the fit and the controller aside).
    pub fn same_function(&self, other: &Params) -> bool {
        (
            self.system,
            self.actions,
            self.cost,
            self.q,
            self.gamma,
            self.horizon,
        ) == (
            other.system,
            other.actions,
            other.cost,
            other.q,
            other.gamma,
            other.horizon,
        )
    }

    /// How the certified search runs: these parameters' tolerance and budget.
    pub fn search(&self) -> Search {
        Search::new(self.tolerance, self.budget)
    }

    /// min_l S(l, x) at `state`, certified unless the budget runs out ([`crate::bound`]).
    pub fn score_min(&self, state: &Coords) -> ScoreMin {
        self.model().min_score(state, self.search())
    }

    /// Dynamic programming's optimum on a finite system (None on a continuous one), solved
    /// once for these costs and gamma ([`Dp::shared`]).
    pub fn dp(&self) -> Option<Arc<Dp>> {
        let table = self.system.table()?;
        Some(Dp::shared(table, self.cost_fn(), self.gamma))
    }

    /// The JSON `dp` object at `state` on a finite system (None on a continuous one).
    pub fn dp_report(&self, state: &Coords) -> Option<Report> {
        let table = self.system.table()?;
        let s = index(&state.to_array(), table.states());
        Some(self.dp()?.report(table, self.model().as_ref(), s))
    }

    /// A new episode from the initial state.
    pub fn new_episode(&self) -> Episode {
        Episode::seeded(self.model(), self.initial_state(), self.seed)
    }

    /// An episode run for `steps` steps (fewer if it ends) under a fresh controller.
    pub fn run_episode(&self, steps: usize) -> Result<Episode, FitError> {
        self.run_episode_observed(steps, |_| {})
    }

    /// [`Self::run_episode`], calling `on_step` with the steps taken after each one (for a
    /// progress bar).
    pub fn run_episode_observed(
        &self,
        steps: usize,
        mut on_step: impl FnMut(usize),
    ) -> Result<Episode, FitError> {
        let mut episode = self.new_episode();
        let mut controller = self.controller();
        while episode.steps() < steps && episode.step(controller.as_mut())?.is_some() {
            on_step(episode.steps());
        }
        Ok(episode)
    }
}
