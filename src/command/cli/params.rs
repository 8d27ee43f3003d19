//! The parameters a command line gives: its flags over a `--params` file's over the
//! preset's (a figure's defaults where a figure is asked for), and one flag given anew over
//! parameters already chosen (the explorer's typed values).

use super::Cli;
use super::error::CliError;
use super::one_line::one_line;
use super::params_file;
use crate::engine::coords::Coords;
use crate::engine::overrides::Overrides;
use crate::engine::params::{ParamError, Params, Preset};
use crate::engine::systems::SystemId;
use clap::Parser;
use serde_json::Value;
use std::path::PathBuf;

impl Cli {
    /// The system the lists of numbers are read against: the one given, else the file's.
    pub(super) fn system(&self) -> SystemId {
        let file = self.from_file.as_ref().and_then(|(_, o)| o.system);
        self.system.or(file).unwrap_or_default()
    }

    /// The flags given, each read as its flag reads it (the lists against the system's
    /// coordinates and actions), without the file's.
    pub(super) fn flags(&self) -> Result<Overrides, ParamError> {
        let system = self.system();
        let list = |text: &Option<String>, parse: fn(SystemId, &str) -> Result<Coords, _>| {
            text.as_deref()
                .map(|text| parse(system, text).map(|c| c.to_vec()))
                .transpose()
        };
        Ok(Overrides {
            system: self.system,
            preset: self.preset,
            actions: self
                .actions
                .as_deref()
                .map(|text| system.parse_actions(text).map(|a| a.as_slice().to_vec()))
                .transpose()?,
            cost: self.cost,
            q: list(&self.q, SystemId::parse_q)?,
            gamma: self.gamma,
            horizon: self.horizon,
            order: self.order,
            degree: self.degree,
            samples: self.samples,
            controller: self.controller,
            optimizer: self.optimizer,
            replan: self.replan,
            tolerance: self.tolerance,
            budget: self.budget,
            state: list(&self.state, SystemId::parse_state)?,
            seed: self.seed,
            steps: self.steps,
        })
    }

    /// Every parameter given: the flags, over the file's.
    pub fn overrides(&self) -> Result<Overrides, ParamError> {
        let file = self.from_file.clone().map(|(_, o)| o).unwrap_or_default();
        Ok(self.flags()?.or(file))
    }

    /// The preset's parameters (a figure's, where one is asked for and no preset) with
    /// every parameter given on top, validated.
    pub fn params(&self) -> Result<Params, ParamError> {
        let base = match self.figure {
            Some(figure) => figure.defaults(),
            None => Preset::ApproxPaper.params(),
        };
        self.overrides()?.params(base)
    }

    /// A parameter error as the flag's, or the file's where it gave the value.
    pub(super) fn params_error(&self, error: ParamError) -> CliError {
        let from_flags = self.flags().map(|f| f.given()).unwrap_or_default();
        match &self.from_file {
            Some((path, file))
                if file.given().contains(&error.parameter())
                    && !from_flags.contains(&error.parameter()) =>
            {
                CliError::ParamFromFile {
                    path: path.clone(),
                    error,
                }
            }
            _ => CliError::Param(error),
        }
    }

    /// The flags with those of `--params FILE` under them: every parameter (and `--steps`)
    /// not given on the command line is the file's.
    pub fn with_params_file(mut self) -> Result<Self, CliError> {
        let Some(path) = self.params_file.take() else {
            return Ok(self);
        };
        match params_file::read(&path) {
            Ok(overrides) => {
                self.from_file = Some((path, overrides));
                Ok(self)
            }
            Err(error) => Err(CliError::ParamsFile { path, error }),
        }
    }

    /// The command line's parameters with one flag given anew (the explorer's typed
    /// value): `flag` parsed and validated exactly as on the command line, over `params`.
    /// `keep` names the parameters of `params` that stay beside it (the rest follow it as
    /// on the command line: a preset's own values, an action set's order).
    pub fn params_with(
        params: &Params,
        keep: &[&str],
        flag: &str,
        text: &str,
    ) -> Result<Params, CliError> {
        let kept = Overrides::of(params).only(|key| keep.contains(&key) && key != flag);
        let mut given = Self::try_parse_from(["scorelife-tui", &format!("--{flag}"), text])
            .map_err(|e| {
                CliError::Value(
                    one_line(&e).unwrap_or_else(|| format!("--{flag} {text}: {}", e.kind())),
                )
            })?;
        given.from_file = Some((PathBuf::new(), kept));
        given.params().map_err(CliError::Param)
    }

    /// Gives the parameter flag `name` the value it has in `from`; whether it was given
    /// here already. None for a name that is no parameter flag.
    pub fn set_flag_from(&mut self, name: &str, from: &Cli) -> Option<bool> {
        macro_rules! flags {
            ($($flag:ident),*) => {
                match name {
                    $(stringify!($flag) => {
                        let given = self.$flag.is_some();
                        self.$flag = from.$flag.clone();
                        Some(given)
                    })*
                    _ => None,
                }
            };
        }
        flags!(
            system, preset, actions, cost, q, gamma, horizon, order, degree, samples, controller,
            optimizer, replan, tolerance, budget, state
        )
    }

    /// The parameters with one more error message: a parameter error of `params` in one line.
    pub fn params_line(&self) -> Result<Params, CliError> {
        self.params().map_err(|e| self.params_error(e))
    }
}

/// A parameter's value of `--json`'s `params` as its flag takes it (`-10,10` for a list);
/// None for `null` (no state given) and for what no flag takes (an object, a list of
/// anything but numbers).
fn flag_value(value: &Value) -> Option<String> {
    Some(match value {
        Value::String(text) => text.clone(),
        Value::Number(n) => number_text(n),
        Value::Array(items) => items
            .iter()
            .map(|item| match item {
                Value::Number(n) => Some(number_text(n)),
                _ => None,
            })
            .collect::<Option<Vec<_>>>()?
            .join(","),
        _ => return None,
    })
}

/// A number as a flag takes it: an integer as it is, a float as Rust writes it (the
/// shortest text that reads back to the same bits: `-10` for -10.0, `0.8`).
fn number_text(n: &serde_json::Number) -> String {
    match n.as_f64() {
        Some(v) if n.is_f64() => v.to_string(),
        _ => n.to_string(),
    }
}

/// The value of the parameter `flag` in `params`, as its flag takes it (empty for none).
pub fn flag_text(params: &Params, flag: &str) -> String {
    let value = serde_json::json!(params);
    value.get(flag).and_then(flag_value).unwrap_or_default()
}

/// The parameters a `--params` file may hold: those of `--json`'s `params`, by flag name
/// (the explorer's typed values keep all of them but `steps`).
pub const PARAMS_FLAGS: [&str; 18] = [
    "system",
    "preset",
    "actions",
    "cost",
    "q",
    "gamma",
    "horizon",
    "order",
    "degree",
    "samples",
    "controller",
    "optimizer",
    "replan",
    "tolerance",
    "budget",
    "state",
    "seed",
    "steps",
];
