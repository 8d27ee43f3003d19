//! `scorelife._core`: the extension module under the Python package `scorelife`.
//!
//! Every value crosses as the command line reads and writes it: keywords become the flags'
//! texts, read by the command line's parser (so refusals are its one-line messages), and
//! results are its JSON documents as Python values, their large or rectangular parts numpy
//! arrays. The work runs on a rayon pool with the GIL released ([`run`]).

mod args;
mod compute;
mod controller;
mod convert;
mod params;
mod run;

use pyo3::prelude::*;
use pyo3::types::PyTuple;
use scorelife::engine::systems::SystemId;

#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let ids: Vec<&str> = SystemId::ALL.iter().map(|s| s.id()).collect();
    m.add("SYSTEMS", PyTuple::new(m.py(), ids)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add_class::<params::PyParams>()?;
    m.add_class::<controller::PyController>()?;
    m.add_function(wrap_pyfunction!(compute::curve, m)?)?;
    m.add_function(wrap_pyfunction!(compute::episode, m)?)?;
    m.add_function(wrap_pyfunction!(compute::basin, m)?)?;
    m.add_function(wrap_pyfunction!(compute::sweep, m)?)?;
    m.add_function(wrap_pyfunction!(compute::_sweep_plan, m)?)?;
    m.add_function(wrap_pyfunction!(compute::_basin_rows, m)?)?;
    m.add_function(wrap_pyfunction!(compute::_panic, m)?)?;
    Ok(())
}
