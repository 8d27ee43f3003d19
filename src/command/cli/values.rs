//! The flags' values: each read (and refused, in one line saying what is allowed) by its
//! own parser, and the names of those taking one of a few names, for shell completion.

use crate::analysis::FigureName;
use crate::analysis::basin::CELLS_RANGE;
use crate::command::expected::Expected;
use crate::command::mode::Size;
use crate::engine::bound::MAX_BUDGET;
use crate::engine::control::Optimizer;
use crate::engine::params::{
    ControllerKind, CostKind, GAMMA_RANGE, MAX_HORIZON, MAX_ORDER, Preset,
};
use crate::engine::poly::MAX_DEGREE;
use crate::engine::systems::SystemId;
use clap::builder::{PossibleValue, TypedValueParser};
use clap::{Arg, Command};
use std::ffi::OsStr;

fn number<T: std::str::FromStr>(text: &str, allowed: &str) -> Result<T, Expected> {
    text.trim().parse().map_err(|_| Expected::new(allowed))
}

fn in_range<T: std::str::FromStr + PartialOrd>(
    text: &str,
    lo: T,
    hi: T,
    allowed: &str,
) -> Result<T, Expected> {
    let value: T = number(text, allowed)?;
    if value < lo || value > hi {
        return Err(Expected::new(allowed));
    }
    Ok(value)
}

pub(super) const PRESETS: [(&str, Preset); 2] = [
    ("approx-paper", Preset::ApproxPaper),
    ("exact-paper", Preset::ExactPaper),
];
pub(super) const COSTS: [(&str, CostKind); 3] = [
    ("quadratic", CostKind::Quadratic),
    ("alive", CostKind::Alive),
    ("reward", CostKind::Reward),
];
pub(super) const CONTROLLERS: [(&str, ControllerKind); 4] = [
    ("approx", ControllerKind::Approx),
    ("exact", ControllerKind::Exact),
    ("bound", ControllerKind::Bound),
    ("dp", ControllerKind::Dp),
];
pub(super) const OPTIMIZERS: [(&str, Optimizer); 2] =
    [("global", Optimizer::Global), ("paper", Optimizer::Paper)];

pub(super) fn names<T>(choices: &[(&'static str, T)]) -> Vec<&'static str> {
    choices.iter().map(|(name, _)| *name).collect()
}

pub(super) fn system_names() -> Vec<&'static str> {
    SystemId::ALL.iter().map(|s| s.id()).collect()
}

pub(super) fn figure_names() -> Vec<&'static str> {
    crate::analysis::FIGURES
        .iter()
        .chain([&crate::analysis::BASIN, &crate::analysis::DP])
        .map(|(name, _)| *name)
        .collect()
}

/// A flag taking one of a few names: parsed (and refused, in one line) by its function,
/// the names offered to shell completion (and hidden from `--help`, whose text lists them).
#[derive(Clone)]
pub(super) struct Named<T> {
    parse: fn(&str) -> Result<T, Expected>,
    names: fn() -> Vec<&'static str>,
}

impl<T> Named<T> {
    pub(super) fn new(
        parse: fn(&str) -> Result<T, Expected>,
        names: fn() -> Vec<&'static str>,
    ) -> Self {
        Self { parse, names }
    }
}

impl<T: Clone + Send + Sync + 'static> TypedValueParser for Named<T> {
    type Value = T;

    fn parse_ref(&self, cmd: &Command, arg: Option<&Arg>, value: &OsStr) -> Result<T, clap::Error> {
        self.parse.parse_ref(cmd, arg, value)
    }

    fn possible_values(&self) -> Option<Box<dyn Iterator<Item = PossibleValue> + '_>> {
        Some(Box::new((self.names)().into_iter().map(PossibleValue::new)))
    }
}

fn one_of<T: Copy>(text: &str, choices: &[(&str, T)]) -> Result<T, Expected> {
    choices
        .iter()
        .find(|(name, _)| *name == text)
        .map(|(_, v)| *v)
        .ok_or_else(|| {
            let names: Vec<&str> = choices.iter().map(|(n, _)| *n).collect();
            Expected::new(format!("one of {}", names.join(", ")))
        })
}

pub(super) fn parse_system(text: &str) -> Result<SystemId, Expected> {
    SystemId::parse(text)
        .ok_or_else(|| Expected::new(format!("one of {}", system_names().join(", "))))
}

pub(super) fn parse_preset(text: &str) -> Result<Preset, Expected> {
    one_of(text, &PRESETS)
}

pub(super) fn parse_figure(text: &str) -> Result<FigureName, Expected> {
    FigureName::parse(text).map_err(|e| Expected::new(format!("one of {}", e.names.join(", "))))
}

pub(super) fn parse_cost(text: &str) -> Result<CostKind, Expected> {
    one_of(text, &COSTS)
}

pub(super) fn parse_controller(text: &str) -> Result<ControllerKind, Expected> {
    one_of(text, &CONTROLLERS)
}

pub(super) fn parse_optimizer(text: &str) -> Result<Optimizer, Expected> {
    one_of(text, &OPTIMIZERS)
}

pub(super) fn parse_gamma(text: &str) -> Result<f64, Expected> {
    let gamma: f64 = number(text, GAMMA_RANGE)?;
    if gamma > 0.0 && gamma < 1.0 {
        Ok(gamma)
    } else {
        Err(Expected::new(GAMMA_RANGE))
    }
}

pub(super) fn parse_horizon(text: &str) -> Result<usize, Expected> {
    in_range(
        text,
        1,
        MAX_HORIZON,
        &format!("an integer in 1..={MAX_HORIZON}"),
    )
}

pub(super) fn parse_order(text: &str) -> Result<u32, Expected> {
    in_range(
        text,
        1,
        MAX_ORDER,
        &format!("an integer in 1..={MAX_ORDER}"),
    )
}

pub(super) fn parse_degree(text: &str) -> Result<usize, Expected> {
    in_range(
        text,
        0,
        MAX_DEGREE,
        &format!("an integer in 0..={MAX_DEGREE}"),
    )
}

pub(super) fn parse_samples(text: &str) -> Result<usize, Expected> {
    in_range(
        text,
        1,
        10_000_000,
        "an integer in 1..=10000000, above --degree",
    )
}

pub(super) fn parse_replan(text: &str) -> Result<usize, Expected> {
    in_range(
        text,
        1,
        MAX_HORIZON,
        "an integer in 1..=order (bound: 1..=horizon)",
    )
}

pub(super) fn parse_tolerance(text: &str) -> Result<f64, Expected> {
    let allowed = "a finite number above 0";
    let tolerance: f64 = number(text, allowed)?;
    if tolerance.is_finite() && tolerance > 0.0 {
        Ok(tolerance)
    } else {
        Err(Expected::new(allowed))
    }
}

pub(super) fn parse_budget(text: &str) -> Result<u64, Expected> {
    in_range(
        text,
        1,
        MAX_BUDGET,
        &format!("an integer in 1..={MAX_BUDGET} (prefixes expanded)"),
    )
}

pub(super) fn parse_seed(text: &str) -> Result<u64, Expected> {
    number(text, "a non-negative integer below 2^64")
}

pub(super) fn parse_size(text: &str) -> Result<u32, Expected> {
    let range = crate::present::svg::SIZE_RANGE;
    in_range(
        text,
        *range.start(),
        *range.end(),
        &format!(
            "an integer number of pixels in {}..={}",
            range.start(),
            range.end()
        ),
    )
}

pub(super) fn parse_steps(text: &str) -> Result<usize, Expected> {
    number(text, "a non-negative integer")
}

pub(super) fn parse_terminal_size(text: &str) -> Result<Size, Expected> {
    Size::parse(text)
}

pub(super) fn parse_cells(text: &str) -> Result<(usize, usize), Expected> {
    let allowed = || {
        Expected::new(format!(
            "WxH, each an integer in {}..={}",
            CELLS_RANGE.start(),
            CELLS_RANGE.end()
        ))
    };
    let (w, h) = text.split_once(['x', 'X']).ok_or_else(allowed)?;
    let side = |t: &str| {
        t.trim()
            .parse::<usize>()
            .ok()
            .filter(|n| CELLS_RANGE.contains(n))
    };
    match (side(w), side(h)) {
        (Some(w), Some(h)) => Ok((w, h)),
        _ => Err(allowed()),
    }
}
