//! `scorelife.Controller`: the command line's controller, deciding on states a Python loop
//! hands it (gymnasium's own environment stepping), the same decisions as the command
//! line's episode from the same states.

use crate::args::{self, Flags, Kind};
use crate::params::PyParams;
use crate::run::{self, Failure, guarded};
use numpy::PyArrayMethods;
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyFloat, PyList, PyString, PyTuple};
use scorelife::command::cli::flag_error;
use scorelife::command::headless::fit_error;
use scorelife::engine::control::Controller;
use scorelife::engine::coords::Coords;
use scorelife::engine::params::{ParamError, Params};
use scorelife::engine::systems::SystemId;
use std::sync::Mutex;

/// Where the controller is between calls.
enum Slot {
    Ready(Box<dyn Controller>),
    /// Deciding on another thread's call.
    Busy,
    /// A decision was interrupted (Ctrl-C): its state is unknown until `reset()`.
    Interrupted,
}

/// The controller of `params` (its kind, expansion or fit, and random stream): `act(state)`
/// gives the action the command line's episode takes in that state.
#[pyclass(module = "scorelife", name = "Controller")]
pub struct PyController {
    params: Params,
    flags: Flags,
    slot: Mutex<Slot>,
}

impl PyController {
    fn lock(&self) -> std::sync::MutexGuard<'_, Slot> {
        self.slot.lock().unwrap_or_else(|p| p.into_inner())
    }
}

/// A state's text as `--state` shows it.
fn shown(values: &[f64]) -> String {
    let parts: Vec<String> = values.iter().map(ToString::to_string).collect();
    parts.join(",")
}

/// The numbers of a state given to `act`: f64 as they are (a float, numpy's float64, an
/// int); None for another type (a str, numpy's float32).
fn numbers(value: &Bound<'_, PyAny>) -> Option<Vec<f64>> {
    if value.is_instance_of::<PyString>() {
        return None;
    }
    // the common cases first, without a detour through text: a list or tuple of floats
    // (numpy's float64 is one), a float64 array
    let items = value
        .cast::<PyList>()
        .map(|l| l.iter().collect::<Vec<_>>())
        .or_else(|_| {
            value
                .cast::<PyTuple>()
                .map(|t| t.iter().collect::<Vec<_>>())
        });
    if let Ok(items) = items {
        let floats: Option<Vec<f64>> = items
            .iter()
            .map(|item| item.cast::<PyFloat>().ok().map(|f| f.value()))
            .collect();
        if floats.is_some() {
            return floats;
        }
    } else if let Ok(array) = value.cast::<numpy::PyArray1<f64>>()
        && let Ok(values) = array.readonly().as_slice()
    {
        return Some(values.to_vec());
    }
    // anything else item by item: ints, numpy's integers (refused: float32, str, bool)
    args::text(Kind::List, value)?;
    let mut out = Vec::new();
    for item in value.try_iter().ok()? {
        let item = item.ok()?;
        match item.cast::<PyFloat>() {
            Ok(f) => out.push(f.value()),
            Err(_) => out.push(args::text(Kind::Real, &item)?.parse().ok()?),
        }
    }
    Some(out)
}

/// The state `value` on `system`, as `--state` would take it (a finite system's index; the
/// coordinates of a continuous one, finite and within the environment's ranges); refusals
/// are `--state`'s lines.
fn state_of(system: SystemId, flags: &Flags, value: &Bound<'_, PyAny>) -> PyResult<Coords> {
    if system.is_finite() {
        let Some(text) = args::text(Kind::State, value) else {
            return Err(args::type_error(flags, "state", value));
        };
        return system
            .parse_state(&text)
            .map_err(|e| PyValueError::new_err(flag_error(&e.into())));
    }
    let Some(values) = numbers(value) else {
        return Err(args::type_error(flags, "state", value));
    };
    let wrong = |e: ParamError| PyValueError::new_err(flag_error(&e));
    if values.len() != system.spec().dim() {
        return Err(wrong(ParamError::List {
            parameter: "state",
            value: shown(&values),
            system,
        }));
    }
    if let Some(&bad) = values.iter().find(|v| !v.is_finite()) {
        return Err(wrong(ParamError::State(bad, system)));
    }
    if let Some(bad) = system.out_of_bounds(&values) {
        return Err(wrong(ParamError::State(bad, system)));
    }
    Coords::new(&values).ok_or_else(|| {
        wrong(ParamError::List {
            parameter: "state",
            value: shown(&values),
            system,
        })
    })
}

#[pymethods]
impl PyController {
    #[new]
    #[pyo3(signature = (params, seed=None))]
    fn new(params: &Bound<'_, PyParams>, seed: Option<Bound<'_, PyAny>>) -> PyResult<Self> {
        guarded(|| {
            let params = params.get();
            let flags = match seed {
                Some(seed) => {
                    let given = [("seed", Some(seed))];
                    args::with(&params.flags, args::flags_of(&params.flags, &given)?)
                }
                None => params.flags.clone(),
            };
            let made = PyParams::of(flags)?;
            Ok(Self {
                slot: Mutex::new(Slot::Ready(made.params.controller())),
                params: made.params,
                flags: made.flags,
            })
        })
    }

    /// The action (a digit, an index into the system's actions) to take in `state`:
    /// `env.unwrapped.state` on a continuous system (f64 values; an observation is float32,
    /// a rounding of it), `env.unwrapped.s` (an int) on a finite one.
    fn act(&self, py: Python<'_>, state: &Bound<'_, PyAny>) -> PyResult<u8> {
        guarded(|| {
            let state = state_of(self.params.system, &self.flags, state)?;
            // taken in a statement of its own: the lock is released before the match
            let taken = std::mem::replace(&mut *self.lock(), Slot::Busy);
            let controller = match taken {
                Slot::Ready(controller) => controller,
                other => {
                    let why = match other {
                        Slot::Busy => "is deciding on another thread's call",
                        _ => "was interrupted in a decision; call reset() first",
                    };
                    *self.lock() = other;
                    return Err(PyRuntimeError::new_err(format!("the controller {why}")));
                }
            };
            let params = self.params.clone();
            let outcome = run::run(py, None, move |_| {
                let mut controller = controller;
                let decision = controller.decide(&state);
                Ok::<_, Failure>((controller, decision))
            });
            match outcome {
                Ok((controller, decision)) => {
                    *self.lock() = Slot::Ready(controller);
                    decision
                        .map(|d| d.action)
                        .map_err(|e| PyValueError::new_err(fit_error(&params, e)))
                }
                Err(e) => {
                    *self.lock() = Slot::Interrupted;
                    Err(e)
                }
            }
        })
    }

    /// A fresh controller: the random stream of `seed` (None: the seed it has), no plan.
    #[pyo3(signature = (seed=None))]
    fn reset(&mut self, seed: Option<Bound<'_, PyAny>>) -> PyResult<()> {
        guarded(|| {
            if let Some(seed) = seed {
                let given = [("seed", Some(seed))];
                let flags = args::with(&self.flags, args::flags_of(&self.flags, &given)?);
                let made = PyParams::of(flags)?;
                self.params = made.params;
                self.flags = made.flags;
            }
            *self.lock() = Slot::Ready(self.params.controller());
            Ok(())
        })
    }

    /// The parameters it decides with (its seed among them).
    #[getter]
    fn params(&self) -> PyResult<PyParams> {
        PyParams::of(self.flags.clone())
    }

    fn __repr__(&self) -> String {
        format!(
            "scorelife.Controller({} on {}, seed {})",
            self.params.controller.name(),
            self.params.system.id(),
            self.params.seed
        )
    }
}
