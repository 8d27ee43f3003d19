//! Python values as the command line's flags: every keyword of `Params` (and of `basin`
//! and `sweep`) becomes the text its flag would be given, and the command line's own parser
//! reads it, so a value is accepted, refused and worded exactly as the flag is. A value of
//! the wrong Python type is TypeError with the flag's line.

use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyFloat, PyInt, PyString};
use scorelife::command::cli::{Cli, one_line, one_line_empty};
use scorelife::command::mode::Mode;
use scorelife::engine::params::Params;

/// What a flag's value is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// A name out of a list (`--cost alive`): a str.
    Name,
    /// A real number (`--gamma 0.8`): an int or a float.
    Real,
    /// An integer (`--horizon 200`): an int.
    Int,
    /// A list of numbers (`--q 2,1,8,1`): a sequence of ints or floats.
    List,
    /// The initial state: a list of numbers, or one int (a finite system's index).
    State,
}

/// The parameters, by keyword (the flags' names), in the order `--json` lists them.
pub const PARAMS: [(&str, Kind); 17] = [
    ("system", Kind::Name),
    ("preset", Kind::Name),
    ("actions", Kind::List),
    ("cost", Kind::Name),
    ("q", Kind::List),
    ("gamma", Kind::Real),
    ("horizon", Kind::Int),
    ("order", Kind::Int),
    ("degree", Kind::Int),
    ("samples", Kind::Int),
    ("controller", Kind::Name),
    ("optimizer", Kind::Name),
    ("replan", Kind::Int),
    ("tolerance", Kind::Real),
    ("budget", Kind::Int),
    ("state", Kind::State),
    ("seed", Kind::Int),
];

/// A parameter's kind, if `name` is one.
pub fn kind(name: &str) -> Option<Kind> {
    PARAMS.iter().find(|(n, _)| *n == name).map(|(_, k)| *k)
}

/// Flags as given: (name, text) pairs, in order.
pub type Flags = Vec<(String, String)>;

/// Whether `value` is a bool (Python's or numpy's), which no number flag takes.
fn is_bool(value: &Bound<'_, PyAny>) -> bool {
    if value.is_instance_of::<PyBool>() {
        return true;
    }
    value
        .get_type()
        .fully_qualified_name()
        .map(|name| matches!(name.to_string().as_str(), "numpy.bool" | "numpy.bool_"))
        .unwrap_or(false)
}

/// A real number's text: a float (numpy's float64 is one) as Python writes it (the
/// shortest text that reads back to the same bits), an int (numpy's too) in full.
fn real_text(value: &Bound<'_, PyAny>) -> Option<String> {
    if is_bool(value) {
        return None;
    }
    if let Ok(float) = value.cast::<PyFloat>() {
        // a plain float's repr (numpy 2 writes its float64 as `np.float64(0.5)`)
        let plain = PyFloat::new(value.py(), float.value());
        return plain.repr().ok().map(|r| r.to_string());
    }
    int_text(value)
}

/// An integer's text: a Python int, or anything with `__index__` that is not a float
/// (numpy's integers).
fn int_text(value: &Bound<'_, PyAny>) -> Option<String> {
    if is_bool(value) || value.is_instance_of::<PyFloat>() {
        return None;
    }
    if let Ok(int) = value.cast::<PyInt>() {
        return int.str().ok().map(|s| s.to_string());
    }
    if value.hasattr("__index__").unwrap_or(false) {
        return value
            .call_method0("__index__")
            .and_then(|i| i.str())
            .ok()
            .map(|s| s.to_string());
    }
    None
}

/// A numpy array's dtype if `value` is one: (kind, itemsize), as `b'f', 8` for float64.
fn numpy_dtype(value: &Bound<'_, PyAny>) -> Option<(String, usize)> {
    let dtype = value.getattr("dtype").ok()?;
    value.getattr("ndim").ok()?;
    let kind: String = dtype.getattr("kind").ok()?.extract().ok()?;
    let size: usize = dtype.getattr("itemsize").ok()?.extract().ok()?;
    Some((kind, size))
}

/// Whether a numpy dtype holds numbers read as they are: float64 or an integer type (a
/// float32 array, as gymnasium's observations are, is a rounding of the state).
fn exact_dtype((kind, size): &(String, usize)) -> bool {
    (kind == "f" && *size == 8) || kind == "i" || kind == "u"
}

/// A list's text: its numbers joined by commas.
fn list_text(value: &Bound<'_, PyAny>) -> Option<String> {
    if value.is_instance_of::<PyString>() {
        return None;
    }
    if let Some(dtype) = numpy_dtype(value)
        && !exact_dtype(&dtype)
    {
        return None;
    }
    let mut parts = Vec::new();
    for item in value.try_iter().ok()? {
        parts.push(real_text(&item.ok()?)?);
    }
    Some(parts.join(","))
}

/// The text of `value` for a flag of `kind`, or None if its Python type is not one the
/// flag takes.
pub fn text(kind: Kind, value: &Bound<'_, PyAny>) -> Option<String> {
    match kind {
        Kind::Name => value
            .cast::<PyString>()
            .ok()
            .and_then(|s| s.to_str().ok().map(str::to_string)),
        Kind::Real => real_text(value),
        Kind::Int => int_text(value),
        Kind::List => list_text(value),
        Kind::State => {
            if value.is_instance_of::<PyString>() {
                return None;
            }
            let scalar = value
                .getattr("ndim")
                .and_then(|n| n.extract::<usize>())
                .map_or_else(|_| value.try_iter().is_err(), |ndim| ndim == 0);
            if scalar {
                real_text(value)
            } else {
                list_text(value)
            }
        }
    }
}

/// The command line of these flags (`--name=text` each).
fn command_line(flags: &[(String, String)]) -> Vec<String> {
    std::iter::once("scorelife-tui".to_string())
        .chain(flags.iter().map(|(name, text)| format!("--{name}={text}")))
        .collect()
}

/// The flags parsed as the command line parses them; a refusal is its one line.
pub fn parse(flags: &[(String, String)]) -> Result<Cli, String> {
    Cli::try_parse_from(command_line(flags)).map_err(|e| {
        let empty = flags.iter().any(|(_, text)| text.is_empty());
        one_line(&e)
            .or_else(|| one_line_empty(&e, empty))
            .unwrap_or_else(|| {
                let text = e.render().to_string();
                let line = text.lines().next().unwrap_or_default();
                line.strip_prefix("error: ")
                    .unwrap_or(line)
                    .trim()
                    .to_string()
            })
    })
}

use clap::Parser;

/// The parameters these flags give, validated as the command line validates them.
pub fn params(flags: &[(String, String)]) -> Result<Params, String> {
    Ok(parse(flags)?.params_line()?)
}

/// What the command line of these flags asks for (a basin map, a sweep), every flag
/// checked as the command line checks it.
pub fn mode(flags: &[(String, String)]) -> Result<Mode, String> {
    Ok(parse(flags)?.mode()?)
}

/// What a flag allows, as its refusals say it (the text after `VALUE: `), read against the
/// system of `flags`.
fn allowed(flags: &[(String, String)], name: &str) -> String {
    let mut probe: Flags = flags
        .iter()
        .filter(|(n, _)| n == "system")
        .cloned()
        .collect();
    probe.push((name.to_string(), "?".into()));
    let line = params(&probe).err().unwrap_or_default();
    match line.split_once(": ") {
        Some((_, allowed)) => allowed.to_string(),
        None => "expected a value of another type".into(),
    }
}

/// The TypeError of a value whose Python type the flag does not take: the flag's line,
/// with the value as Python writes it.
pub fn type_error(flags: &[(String, String)], name: &str, value: &Bound<'_, PyAny>) -> PyErr {
    let shown = value
        .repr()
        .map(|r| r.to_string())
        .unwrap_or_else(|_| "?".into());
    let kind = value
        .get_type()
        .name()
        .map(|n| n.to_string())
        .unwrap_or_default();
    let why = match kind.as_str() {
        "ndarray" => " (a float64 or integer array: pass env.unwrapped.state, not an observation)"
            .to_string(),
        _ => format!(" (not {kind})"),
    };
    PyTypeError::new_err(format!("--{name} {shown}: {}{why}", allowed(flags, name)))
}

/// Each keyword given (not None) as a flag, in the order of [`PARAMS`]; a Python type a
/// flag does not take is TypeError, worded against the system of `base` and `given`.
pub fn flags_of(
    base: &[(String, String)],
    given: &[(&str, Option<Bound<'_, PyAny>>)],
) -> PyResult<Flags> {
    let mut flags: Flags = Vec::new();
    // the system first: the lists are read against it
    let mut ordered: Vec<&(&str, Option<Bound<'_, PyAny>>)> = given.iter().collect();
    ordered.sort_by_key(|(name, _)| PARAMS.iter().position(|(n, _)| n == name));
    for (name, value) in ordered {
        let Some(value) = value else { continue };
        let Some(kind) = kind(name) else {
            return Err(PyTypeError::new_err(format!(
                "unexpected keyword argument '{name}'"
            )));
        };
        match text(kind, value) {
            Some(text) => flags.push((name.to_string(), text)),
            None => return Err(type_error(&with(base, flags), name, value)),
        }
    }
    Ok(flags)
}

/// The flags with `more` replacing those of the same names.
pub fn with(flags: &[(String, String)], more: Flags) -> Flags {
    let mut all: Flags = flags
        .iter()
        .filter(|(name, _)| !more.iter().any(|(m, _)| m == name))
        .cloned()
        .collect();
    all.extend(more);
    all.sort_by_key(|(name, _)| PARAMS.iter().position(|(n, _)| n == name));
    all
}

/// A one-line refusal as ValueError.
pub fn value_error(line: String) -> PyErr {
    PyValueError::new_err(line)
}
