//! The words the screen uses for the app's things: the parameters' names and values, the
//! controllers, optimizers and chart markers, whose parameters a figure uses, the basin
//! map's summary, and actions and digit sequences (L and R for gymnasium's two forces).
//! The app's status messages use the same words.

use crate::engine::control::Optimizer;
use crate::engine::params::{ControllerKind, CostKind, Params};
use crate::engine::systems::SystemId;
use crate::present::systems;
use crate::tui::app::{App, ChartMarker, FigureParams, Param};

impl Param {
    pub fn name(self) -> &'static str {
        match self {
            Param::Preset => "preset",
            Param::Cost => "cost",
            Param::Gamma => "gamma",
            Param::Horizon => "horizon",
            Param::Order => "order",
            Param::Degree => "degree",
            Param::Samples => "samples",
            Param::Controller => "controller",
            Param::Optimizer => "optimizer",
            Param::Replan => "replan",
            Param::Tolerance => "tolerance",
            Param::Budget => "budget",
            Param::Seed => "seed",
            Param::Actions => "actions",
        }
    }

    /// The parameter's value as the panel shows it.
    pub fn value(self, params: &Params) -> String {
        match self {
            // a preset some parameter of which was changed: approx-paper*
            Param::Preset if params.modifies_preset() => format!("{}*", params.preset.name()),
            Param::Preset => params.preset.name().into(),
            Param::Cost => match params.cost {
                CostKind::Alive | CostKind::Reward => params.cost.name().into(),
                CostKind::Quadratic => {
                    format!(
                        "quadratic q={}",
                        params
                            .q
                            .iter()
                            .map(|v| v.to_string())
                            .collect::<Vec<_>>()
                            .join(",")
                    )
                }
            },
            Param::Gamma => format!("{}", params.gamma),
            Param::Horizon => params.horizon.to_string(),
            Param::Order => format!(
                "{}  ({} nodes)",
                params.order,
                u64::from(params.base()).pow(params.order) + 1
            ),
            Param::Degree => params.degree.to_string(),
            Param::Samples => params.samples.to_string(),
            Param::Controller => controller_name(params.controller).into(),
            Param::Optimizer => optimizer_name(params.optimizer).into(),
            Param::Replan => params.replan.to_string(),
            Param::Tolerance => format!("{:e}", params.tolerance),
            Param::Budget => params.budget.to_string(),
            Param::Seed => match params.state {
                Some(_) => format!("{} (state given)", params.seed),
                None => params.seed.to_string(),
            },
            Param::Actions => match params.system.action_rules().unit {
                "" => params.actions.to_string(),
                unit => format!("{} {unit}", params.actions),
            },
        }
    }
}

pub fn controller_name(kind: ControllerKind) -> &'static str {
    kind.name()
}

pub fn optimizer_name(kind: Optimizer) -> &'static str {
    match kind {
        Optimizer::Global => "global",
        Optimizer::Paper => "paper",
    }
}

impl ChartMarker {
    pub fn name(self) -> &'static str {
        match self {
            ChartMarker::Braille => "braille",
            ChartMarker::Dot => "dot",
            ChartMarker::HalfBlock => "half-block",
        }
    }
}

impl FigureParams {
    /// How a title says it: "your parameters", "the paper's parameters".
    pub fn describe(self) -> &'static str {
        match self {
            FigureParams::Yours => "your parameters",
            FigureParams::Paper => "the paper's parameters",
        }
    }

    /// The other one, as a key hint says it: "P the paper's", "P yours".
    pub fn other_hint(self) -> &'static str {
        match self {
            FigureParams::Yours => "P the paper's",
            FigureParams::Paper => "P yours",
        }
    }
}

impl App {
    /// The letters of the actions, where the system names its own set by letters and that set
    /// is in use (L and R for gymnasium's two pushes).
    fn letters(&self) -> Option<&'static [char]> {
        let params = self.params();
        (params.actions == params.system.default_actions())
            .then(|| systems::action_letters(params.system))
            .flatten()
    }

    /// An action for people: its letter (L or R for gymnasium's two forces), else its value.
    pub fn action_name(&self, action: u8) -> String {
        match self.letters() {
            Some(letters) => letters[usize::from(action)].to_string(),
            None => self.episode().model.action_label(action),
        }
    }

    /// A digit sequence for people: L and R for gymnasium's two forces, else the digits
    /// 0..M-1 (a to f above 9).
    pub fn digits_text(&self, digits: &[u8]) -> String {
        if let Some(letters) = self.letters() {
            digits.iter().map(|&d| letters[usize::from(d)]).collect()
        } else {
            digits
                .iter()
                .map(|&d| char::from_digit(u32::from(d), 16).unwrap_or('?'))
                .collect()
        }
    }
}

/// The cart-pole's two actions as letters: 0 pushes left, 1 pushes right.
pub fn actions(digits: &[u8]) -> String {
    let letters = systems::action_letters(SystemId::CartPole).unwrap_or_default();
    digits
        .iter()
        .map(|&d| letters.get(usize::from(d)).copied().unwrap_or('?'))
        .collect()
}
