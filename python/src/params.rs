//! `scorelife.Params`: a session's parameters, made from keywords exactly as the command
//! line makes them from its flags.

use crate::args::{self, Flags, Kind, PARAMS};
use crate::convert::to_py;
use crate::run::guarded;
use pyo3::exceptions::{PyAttributeError, PyTypeError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use scorelife::engine::params::Params;

/// The parameters of S(l, x), the expansion, the fit and the controller, validated as
/// the command line's flags are (ValueError with the flag's one-line message).
#[pyclass(module = "scorelife", name = "Params", frozen)]
pub struct PyParams {
    pub params: Params,
    /// The flags they were made from, as the command line would be given them.
    pub flags: Flags,
}

impl PyParams {
    /// The parameters of these flags.
    pub fn of(flags: Flags) -> PyResult<Self> {
        let params = args::params(&flags).map_err(args::value_error)?;
        Ok(Self { params, flags })
    }

    /// `--json`'s `params` object (with `steps`).
    pub fn json(&self, steps: usize) -> serde_json::Value {
        let mut json = serde_json::json!(self.params);
        json["steps"] = serde_json::json!(steps);
        json
    }

    /// These parameters with some keywords given anew (None removes one).
    fn replaced(&self, flags: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let mut removed = Vec::new();
        let mut given = Vec::new();
        for (key, value) in flags.into_iter().flatten() {
            let name: String = key.extract()?;
            if args::kind(&name).is_none() {
                return Err(unexpected(&name));
            }
            if value.is_none() {
                removed.push(name);
            } else {
                given.push((name, value));
            }
        }
        let kept: Flags = self
            .flags
            .iter()
            .filter(|(name, _)| !removed.contains(name))
            .cloned()
            .collect();
        let refs: Vec<(&str, Option<Bound<'_, PyAny>>)> = given
            .iter()
            .map(|(name, value)| (name.as_str(), Some(value.clone())))
            .collect();
        let more = args::flags_of(&kept, &refs)?;
        Self::of(args::with(&kept, more))
    }
}

fn unexpected(name: &str) -> PyErr {
    let names: Vec<&str> = PARAMS.iter().map(|(n, _)| *n).collect();
    PyTypeError::new_err(format!(
        "unexpected keyword argument '{name}': expected one of {}",
        names.join(", ")
    ))
}

/// The keywords of a call: `system` and `preset` (positional or keyword) and the rest.
fn keywords<'py>(
    system: Option<Bound<'py, PyAny>>,
    preset: Option<Bound<'py, PyAny>>,
    flags: Option<&Bound<'py, PyDict>>,
) -> PyResult<Vec<(String, Bound<'py, PyAny>)>> {
    let mut all = Vec::new();
    if let Some(system) = system.filter(|v| !v.is_none()) {
        all.push(("system".to_string(), system));
    }
    if let Some(preset) = preset.filter(|v| !v.is_none()) {
        all.push(("preset".to_string(), preset));
    }
    for (key, value) in flags.into_iter().flatten() {
        let name: String = key.extract()?;
        if args::kind(&name).is_none() || name == "system" || name == "preset" {
            return Err(unexpected(&name));
        }
        if !value.is_none() {
            all.push((name, value));
        }
    }
    Ok(all)
}

#[pymethods]
impl PyParams {
    #[new]
    #[pyo3(signature = (system=None, preset=None, **flags))]
    fn new<'py>(
        system: Option<Bound<'py, PyAny>>,
        preset: Option<Bound<'py, PyAny>>,
        flags: Option<&Bound<'py, PyDict>>,
    ) -> PyResult<Self> {
        guarded(|| {
            let given = keywords(system, preset, flags)?;
            let refs: Vec<(&str, Option<Bound<'py, PyAny>>)> = given
                .iter()
                .map(|(name, value)| (name.as_str(), Some(value.clone())))
                .collect();
            Self::of(args::flags_of(&[], &refs)?)
        })
    }

    /// These parameters with the keywords given replacing theirs (None drops one, as
    /// `state=None` goes back to the seed's reset state): the same command line with those
    /// flags changed.
    #[pyo3(signature = (**flags))]
    fn replace(&self, flags: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        guarded(|| self.replaced(flags))
    }

    /// `--json`'s `params` object: every parameter by its flag's name, `steps` 0.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        guarded(|| to_py(py, &self.json(0)))
    }

    /// The parameters of a `--json` document's `params` (its `steps` ignored), read as
    /// keywords.
    #[classmethod]
    fn from_dict(
        _cls: &Bound<'_, pyo3::types::PyType>,
        params: &Bound<'_, PyDict>,
    ) -> PyResult<Self> {
        guarded(|| {
            let rest = PyDict::new(params.py());
            let (mut system, mut preset) = (None, None);
            for (key, value) in params.iter() {
                match key.extract::<String>()?.as_str() {
                    "steps" => {}
                    "system" => system = Some(value),
                    "preset" => preset = Some(value),
                    _ => rest.set_item(key, value)?,
                }
            }
            Self::new(system, preset, Some(&rest))
        })
    }

    /// The parameters of flags as the command line is given them (for pickling).
    #[classmethod]
    fn _from_flags(
        _cls: &Bound<'_, pyo3::types::PyType>,
        flags: Vec<(String, String)>,
    ) -> PyResult<Self> {
        guarded(|| Self::of(flags))
    }

    /// The flags these parameters were made from, as a command line would give them.
    fn flags(&self) -> Vec<String> {
        self.flags
            .iter()
            .map(|(name, text)| format!("--{name}={text}"))
            .collect()
    }

    fn __getattr__<'py>(&self, py: Python<'py>, name: &str) -> PyResult<Bound<'py, PyAny>> {
        if args::kind(name).is_none() {
            return Err(PyAttributeError::new_err(format!(
                "'Params' object has no attribute '{name}'"
            )));
        }
        guarded(|| to_py(py, &self.json(0)[name]))
    }

    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyTuple>> {
        let py = slf.py();
        let from_flags = slf.get_type().getattr("_from_flags")?;
        let flags = slf.get().flags.clone();
        PyTuple::new(py, [from_flags, PyTuple::new(py, [flags])?.into_any()])
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other
            .cast::<PyParams>()
            .is_ok_and(|other| other.get().params == self.params)
    }

    fn __repr__(&self) -> String {
        let shown: Vec<String> = self
            .flags
            .iter()
            .map(|(name, text)| {
                let value = match args::kind(name) {
                    Some(Kind::Name) => format!("'{text}'"),
                    Some(Kind::List) => format!("[{}]", text.replace(',', ", ")),
                    Some(Kind::State) if text.contains(',') || !self.params.system.is_finite() => {
                        format!("[{}]", text.replace(',', ", "))
                    }
                    _ => text.clone(),
                };
                format!("{name}={value}")
            })
            .collect();
        format!("scorelife.Params({})", shown.join(", "))
    }
}
