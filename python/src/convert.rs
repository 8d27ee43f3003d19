//! Results as Python values: JSON values as dicts, lists and numbers (a document's keys as
//! the command line writes them), and the large or rectangular parts as numpy arrays.

use numpy::ndarray::Array2;
use numpy::{PyArray1, PyArray2};
use pyo3::IntoPyObjectExt;
use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use serde_json::Value;

/// A JSON value as Python's `json.loads` would give it (objects in the document's key order).
pub fn to_py<'py>(py: Python<'py>, value: &Value) -> PyResult<Bound<'py, PyAny>> {
    Ok(match value {
        Value::Null => py.None().into_bound(py),
        Value::Bool(b) => b.into_bound_py_any(py)?,
        Value::Number(n) => {
            if let Some(u) = n.as_u64() {
                u.into_bound_py_any(py)?
            } else if let Some(i) = n.as_i64() {
                i.into_bound_py_any(py)?
            } else {
                n.as_f64().unwrap_or(f64::NAN).into_bound_py_any(py)?
            }
        }
        Value::String(s) => s.into_bound_py_any(py)?,
        Value::Array(items) => {
            let list = PyList::empty(py);
            for item in items {
                list.append(to_py(py, item)?)?;
            }
            list.into_any()
        }
        Value::Object(map) => {
            let dict = PyDict::new(py);
            for (key, item) in map {
                dict.set_item(key, to_py(py, item)?)?;
            }
            dict.into_any()
        }
    })
}

/// Pairs as an (n, 2) float array.
pub fn pairs<'py>(py: Python<'py>, pairs: &[[f64; 2]]) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let flat: Vec<f64> = pairs.iter().flatten().copied().collect();
    matrix(py, pairs.len(), 2, flat)
}

/// Row-major numbers as an (rows, cols) array.
pub fn matrix<'py, T: numpy::Element>(
    py: Python<'py>,
    rows: usize,
    cols: usize,
    flat: Vec<T>,
) -> PyResult<Bound<'py, PyArray2<T>>> {
    let array = Array2::from_shape_vec((rows, cols), flat)
        .map_err(|e| PyRuntimeError::new_err(format!("scorelife: internal error: {e}")))?;
    Ok(PyArray2::from_owned_array(py, array))
}

/// Numbers as a 1-d array.
pub fn vector<'py, T: numpy::Element>(py: Python<'py>, values: Vec<T>) -> Bound<'py, PyArray1<T>> {
    PyArray1::from_vec(py, values)
}

/// A JSON list of numbers as a float array.
pub fn floats<'py>(py: Python<'py>, value: &Value) -> Bound<'py, PyArray1<f64>> {
    let values = value
        .as_array()
        .map(|items| items.iter().filter_map(Value::as_f64).collect())
        .unwrap_or_default();
    vector(py, values)
}

/// A JSON list of integers as an int64 array.
pub fn ints<'py>(py: Python<'py>, value: &Value) -> Bound<'py, PyArray1<i64>> {
    let values = value
        .as_array()
        .map(|items| items.iter().filter_map(Value::as_i64).collect())
        .unwrap_or_default();
    vector(py, values)
}

/// A JSON list of rows as a 2-d array of `width` columns, each entry read by `read`.
pub fn grid<'py, T: numpy::Element>(
    py: Python<'py>,
    value: &Value,
    width: usize,
    read: impl Fn(&Value) -> Option<T>,
) -> PyResult<Bound<'py, PyArray2<T>>> {
    let rows = value.as_array().cloned().unwrap_or_default();
    let mut flat = Vec::with_capacity(rows.len() * width);
    for row in &rows {
        let entries = row.as_array().cloned().unwrap_or_default();
        if entries.len() != width {
            return Err(PyRuntimeError::new_err(
                "scorelife: internal error: a ragged grid",
            ));
        }
        for entry in &entries {
            flat.push(read(entry).ok_or_else(|| {
                PyRuntimeError::new_err("scorelife: internal error: a grid entry of another type")
            })?);
        }
    }
    matrix(py, rows.len(), width, flat)
}
