//! Errors as the one line the command prints: a parameter's, and clap's where it words a
//! bad value less plainly.

use crate::engine::params::ParamError;
use clap::error::{ContextKind, ContextValue, ErrorKind};

/// A parameter error as the command line reports it: the flag (every parameter's flag bears
/// its name), the value and what is allowed.
pub fn flag_error(error: &ParamError) -> String {
    format!(
        "--{} {}: expected {}",
        error.parameter(),
        error.value(),
        error.allowed()
    )
}

/// A bad value as one line: the flag, the value and what is allowed. None for the errors
/// clap words best itself (an unknown flag with its "similar argument" tip, a missing value,
/// help and version), which it prints with the usage line.
pub fn one_line(error: &clap::Error) -> Option<String> {
    let context = |kind| error.get(kind).map(ToString::to_string);
    let flag = context(ContextKind::InvalidArg).map(|arg| {
        arg.split_whitespace()
            .next()
            .unwrap_or_default()
            .to_string()
    });
    let given = context(ContextKind::InvalidValue);
    let value = given.clone().filter(|v| !v.is_empty());
    match (error.kind(), flag, value) {
        (ErrorKind::ValueValidation, Some(flag), value) => {
            let reason = std::error::Error::source(error)
                .map(ToString::to_string)
                .unwrap_or_default();
            // an empty value (`--gamma ''`) is shown as the shell would take it
            let value = value.unwrap_or_else(|| "''".to_string());
            Some(format!("{flag} {value}: {reason}"))
        }
        (ErrorKind::InvalidValue, Some(flag), Some(value)) => {
            let allowed = match error.get(ContextKind::ValidValue) {
                Some(ContextValue::Strings(values)) => {
                    format!("expected one of {}", values.join(", "))
                }
                _ => "expected a value".to_string(),
            };
            Some(format!("{flag} {value:?}: {allowed}"))
        }
        // help and version, an unknown flag (clap's tip and usage help there) and a missing
        // value keep clap's own message
        (
            ErrorKind::DisplayHelp
            | ErrorKind::DisplayVersion
            | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand
            | ErrorKind::UnknownArgument
            | ErrorKind::InvalidSubcommand
            | ErrorKind::InvalidValue,
            _,
            _,
        ) => None,
        // anything else (a repeated flag, flags that conflict, too many values...): the
        // first line of clap's message, which names the flags
        _ => {
            let text = error.render().to_string();
            let line = text.lines().next().unwrap_or_default();
            let line = line.strip_prefix("error: ").unwrap_or(line).trim();
            (!line.is_empty()).then(|| line.to_string())
        }
    }
}

/// An empty value given to a flag with a fixed set of values (`--preset ''`), which clap
/// reports as a missing one: one line too, when an empty argument was given.
pub fn one_line_empty(error: &clap::Error, empty_given: bool) -> Option<String> {
    if !empty_given || error.kind() != ErrorKind::InvalidValue {
        return None;
    }
    let flag = error
        .get(ContextKind::InvalidArg)?
        .to_string()
        .split_whitespace()
        .next()?
        .to_string();
    let allowed = match error.get(ContextKind::ValidValue) {
        Some(ContextValue::Strings(values)) => format!("expected one of {}", values.join(", ")),
        _ => "expected a value".to_string(),
    };
    Some(format!("{flag} '': {allowed}"))
}
