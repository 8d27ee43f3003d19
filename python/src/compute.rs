//! The functions: a curve, an episode, a basin map, a sweep. Each is the command line's
//! own computation (its flags built from the arguments, its code run), on a rayon pool with
//! the GIL released.

use crate::args::{self, Flags, Kind};
use crate::convert::{self, to_py};
use crate::params::PyParams;
use crate::run::{self, Failure, guarded};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyRange, PyString, PyTuple};
use scorelife::analysis::Error as AnalysisError;
use scorelife::analysis::basin::{self as maps, Basin, Grid};
use scorelife::command::guard::{Estimate, memory_flags};
use scorelife::command::headless::{check_finite, fit_error};
use scorelife::command::mode::Mode;
use scorelife::command::report;
use scorelife::command::sweep::{self as sweeps, SweepOptions};
use scorelife::engine::params::Params;
use serde_json::Value;

/// A `threads` argument: None (one a core) or at least one.
fn threads_of(threads: Option<usize>) -> PyResult<Option<usize>> {
    match threads {
        Some(0) => Err(PyValueError::new_err(
            "threads 0: expected None (one a core) or an integer >= 1",
        )),
        other => Ok(other),
    }
}

/// A basin map's failure as the command line words it.
fn analysis_failure(error: AnalysisError) -> Failure {
    Failure::Value(error.to_string())
}

/// S(l, x) at `state` (None: the parameters' state, else their seed's reset state) as
/// `--json` writes it: params, state, nodes (an (M**order + 1, 2) array of [l, S]), faber
/// (a0, a1, levels: an array a level), exact_min, poly, samples (an (N, 2) array),
/// score_min (digits an int array), trajectory (empty) and, on a finite system, dp.
/// `threads`: the engine's threads (None: one a core).
#[pyfunction]
#[pyo3(signature = (params, state=None, *, threads=None))]
pub fn curve<'py>(
    py: Python<'py>,
    params: &Bound<'py, PyParams>,
    state: Option<Bound<'py, PyAny>>,
    threads: Option<usize>,
) -> PyResult<Bound<'py, PyAny>> {
    guarded(|| {
        let threads = threads_of(threads)?;
        let base = params.get();
        let made = match state {
            Some(state) => {
                let given = [("state", Some(state))];
                PyParams::of(args::with(
                    &base.flags,
                    args::flags_of(&base.flags, &given)?,
                ))?
            }
            None => PyParams::of(base.flags.clone())?,
        };
        let params = made.params;
        let (document, nodes, samples, levels) = run::run(py, threads, move |_| {
            Estimate::run(&params, 0)
                .check_memory(&memory_flags(&params))
                .map_err(|e| Failure::Value(e.to_string()))?;
            let episode = params.new_episode();
            let mut curve = params
                .curve(&episode.state)
                .map_err(|e| Failure::Value(fit_error(&params, e)))?;
            check_finite(&params, &episode, &curve).map_err(|e| Failure::Value(e.to_string()))?;
            let score_min = params.score_min(&curve.state);
            // the large parts become arrays; the rest is written by the command line's code
            let nodes = std::mem::take(&mut curve.nodes);
            let samples = std::mem::take(&mut curve.samples);
            let levels = std::mem::take(&mut curve.faber.levels);
            let mut text = Vec::new();
            report::write_json(&mut text, &params, 0, &episode, &curve, &score_min)
                .map_err(|e| Failure::Runtime(format!("--json: cannot encode: {e}")))?;
            let document: Value = serde_json::from_slice(&text)
                .map_err(|e| Failure::Runtime(format!("--json: cannot read back: {e}")))?;
            Ok((document, nodes, samples, levels))
        })?;
        let dict = to_py(py, &document)?;
        let dict = dict.cast::<PyDict>()?;
        dict.set_item("nodes", convert::pairs(py, &nodes)?)?;
        dict.set_item("samples", convert::pairs(py, &samples)?)?;
        let arrays = PyList::empty(py);
        for level in levels {
            arrays.append(convert::vector(py, level))?;
        }
        if let Some(faber) = dict.get_item("faber")? {
            faber.set_item("levels", arrays)?;
        }
        if let Some(min) = dict.get_item("score_min")? {
            min.set_item(
                "digits",
                convert::ints(py, &document["score_min"]["digits"]),
            )?;
        }
        Ok(dict.clone().into_any())
    })
}

/// One episode of the parameters' controller from their initial state, `steps` steps at
/// most (None: the system's time limit), as `--steps` runs it: arrays step, state (T, d),
/// action, cost, terminated, truncated; and final_state, length, return (gymnasium's
/// rewards summed), discounted, success, params.
#[pyfunction]
#[pyo3(signature = (params, steps=None, *, threads=None))]
pub fn episode<'py>(
    py: Python<'py>,
    params: &Bound<'py, PyParams>,
    steps: Option<usize>,
    threads: Option<usize>,
) -> PyResult<Bound<'py, PyAny>> {
    guarded(|| {
        let threads = threads_of(threads)?;
        let made = params.get();
        let params = made.params.clone();
        let cap = maps::episode_steps(&params, 0);
        let steps = steps.unwrap_or(cap);
        let run_params = params.clone();
        let episode = run::run(py, threads, move |_| {
            run_params
                .run_episode(steps)
                .map_err(|e| Failure::Value(fit_error(&run_params, e)))
        })?;
        let dim = params.system.spec().dim();
        let t = &episode.trajectory;
        let dict = PyDict::new(py);
        dict.set_item("params", to_py(py, &made.json(steps))?)?;
        dict.set_item(
            "step",
            convert::vector(py, t.iter().map(|s| s.step as i64).collect()),
        )?;
        let states: Vec<f64> = t.iter().flat_map(|s| s.state.to_vec()).collect();
        dict.set_item("state", convert::matrix(py, t.len(), dim, states)?)?;
        dict.set_item(
            "action",
            convert::vector(py, t.iter().map(|s| i64::from(s.action)).collect()),
        )?;
        dict.set_item(
            "cost",
            convert::vector(py, t.iter().map(|s| s.cost).collect()),
        )?;
        dict.set_item(
            "terminated",
            convert::vector(py, t.iter().map(|s| s.terminated).collect()),
        )?;
        dict.set_item(
            "truncated",
            convert::vector(py, t.iter().map(|s| s.truncated).collect()),
        )?;
        dict.set_item("final_state", convert::vector(py, episode.state.to_vec()))?;
        dict.set_item("length", episode.steps())?;
        dict.set_item("return", episode.reward())?;
        dict.set_item("discounted", discounted(&episode, params.gamma))?;
        dict.set_item("success", episode.succeeded_within(steps.min(cap)))?;
        Ok(dict.into_any())
    })
}

/// sum_k gamma^k g_k over the steps taken, in step order (as a sweep's rows have it).
fn discounted(episode: &scorelife::engine::episode::Episode, gamma: f64) -> f64 {
    let mut discount = 1.0;
    let mut sum = 0.0;
    for step in &episode.trajectory {
        sum += discount * step.cost;
        discount *= gamma;
    }
    sum
}

/// A grid axis as `--basin-x` takes it: `"VAR:LO:HI"` or `(var, lo, hi)`.
fn axis_text(flag: &str, value: &Bound<'_, PyAny>) -> PyResult<String> {
    if let Ok(text) = value.cast::<PyString>() {
        return Ok(text.to_str()?.to_string());
    }
    let wrong = || {
        let shown = value.repr().map(|r| r.to_string()).unwrap_or_default();
        PyTypeError::new_err(format!(
            "--{flag} {shown}: expected \"VAR:LO:HI\" or a tuple (var, lo, hi)"
        ))
    };
    let parts: Vec<Bound<'_, PyAny>> = value
        .try_iter()
        .map_err(|_| wrong())?
        .collect::<PyResult<_>>()?;
    let [var, lo, hi] = &parts[..] else {
        return Err(wrong());
    };
    let var = var.cast::<PyString>().map_err(|_| wrong())?.to_str()?;
    let lo = args::text(Kind::Real, lo).ok_or_else(wrong)?;
    let hi = args::text(Kind::Real, hi).ok_or_else(wrong)?;
    Ok(format!("{var}:{lo}:{hi}"))
}

/// `--cells` as `(w, h)` or `"WxH"`.
fn cells_text(value: &Bound<'_, PyAny>) -> PyResult<String> {
    if let Ok(text) = value.cast::<PyString>() {
        return Ok(text.to_str()?.to_string());
    }
    let wrong = || {
        let shown = value.repr().map(|r| r.to_string()).unwrap_or_default();
        PyTypeError::new_err(format!(
            "--cells {shown}: expected a tuple (w, h) of integers, each in {}..={}",
            maps::CELLS_RANGE.start(),
            maps::CELLS_RANGE.end()
        ))
    };
    let parts: Vec<Bound<'_, PyAny>> = value
        .try_iter()
        .map_err(|_| wrong())?
        .collect::<PyResult<_>>()?;
    let [w, h] = &parts[..] else {
        return Err(wrong());
    };
    let w = args::text(Kind::Int, w).ok_or_else(wrong)?;
    let h = args::text(Kind::Int, h).ok_or_else(wrong)?;
    Ok(format!("{w}x{h}"))
}

/// An int argument as its flag's text (TypeError for another type).
fn int_flag(flag: &str, value: &Bound<'_, PyAny>) -> PyResult<String> {
    args::text(Kind::Int, value).ok_or_else(|| {
        let shown = value.repr().map(|r| r.to_string()).unwrap_or_default();
        PyTypeError::new_err(format!("--{flag} {shown}: expected an integer"))
    })
}

fn push(flags: &mut Flags, name: &str, text: String) {
    flags.push((name.to_string(), text));
}

/// The basin map's grid and parameters, as `--figure basin` with these flags reads them.
fn basin_options(
    params: &PyParams,
    x: Option<&Bound<'_, PyAny>>,
    y: Option<&Bound<'_, PyAny>>,
    cells: Option<&Bound<'_, PyAny>>,
    steps: Option<&Bound<'_, PyAny>>,
) -> PyResult<([Params; 2], Grid, usize)> {
    let mut flags = params.flags.clone();
    push(&mut flags, "figure", "basin".into());
    push(&mut flags, "json", "-".into());
    if let Some(x) = x {
        push(&mut flags, "basin-x", axis_text("basin-x", x)?);
    }
    if let Some(y) = y {
        push(&mut flags, "basin-y", axis_text("basin-y", y)?);
    }
    if let Some(cells) = cells {
        push(&mut flags, "cells", cells_text(cells)?);
    }
    if let Some(steps) = steps {
        push(&mut flags, "steps", int_flag("steps", steps)?);
    }
    match args::mode(&flags).map_err(args::value_error)? {
        Mode::Basin(options) => Ok((options.controllers, options.grid, options.steps)),
        _ => Err(PyValueError::new_err(
            "scorelife: internal error: --figure basin read as another mode",
        )),
    }
}

/// The rows asked for: sorted, each once, each a y index of the grid.
fn rows_of(value: &Bound<'_, PyAny>, height: usize) -> PyResult<Vec<usize>> {
    let wrong = |shown: String| {
        PyValueError::new_err(format!(
            "rows {shown}: expected row indexes in 0..={} (one a y value)",
            height - 1
        ))
    };
    let mut rows = Vec::new();
    for item in value.try_iter()? {
        let item = item?;
        let text = args::text(Kind::Int, &item).ok_or_else(|| {
            PyTypeError::new_err(format!(
                "rows: expected integers, not {}",
                item.repr().map(|r| r.to_string()).unwrap_or_default()
            ))
        })?;
        let row: usize = text.parse().map_err(|_| wrong(text.clone()))?;
        if row >= height {
            return Err(wrong(text));
        }
        rows.push(row);
    }
    rows.sort_unstable();
    rows.dedup();
    Ok(rows)
}

/// The basin map's document with its grids as arrays.
fn basin_dict<'py>(py: Python<'py>, document: &Value, width: usize) -> PyResult<Bound<'py, PyAny>> {
    let dict = to_py(py, document)?;
    if let Ok(axes) = dict.get_item("axes") {
        for (i, axis) in document["axes"]
            .as_array()
            .into_iter()
            .flatten()
            .enumerate()
        {
            axes.get_item(i)?
                .set_item("values", convert::floats(py, &axis["values"]))?;
        }
    }
    dict.set_item("base_state", convert::floats(py, &document["base_state"]))?;
    if let Some(rows) = document.get("rows") {
        dict.set_item("rows", convert::ints(py, rows))?;
    }
    let controllers = dict.get_item("controllers")?;
    for (i, c) in document["controllers"]
        .as_array()
        .into_iter()
        .flatten()
        .enumerate()
    {
        let target = controllers.get_item(i)?;
        target.set_item(
            "lengths",
            convert::grid(py, &c["lengths"], width, Value::as_i64)?,
        )?;
        target.set_item(
            "returns",
            convert::grid(py, &c["returns"], width, Value::as_f64)?,
        )?;
        target.set_item(
            "success",
            convert::grid(py, &c["success"], width, Value::as_bool)?,
        )?;
    }
    Ok(dict)
}

/// Both controllers' basin maps as `--figure basin --json` writes them: axes (values
/// arrays), base_state, controllers (lengths, returns, success as (rows, columns) arrays).
/// `x`, `y`: `--basin-x`/`--basin-y` ("theta:-0.2:0.2" or ("theta", -0.2, 0.2); None: the
/// system's own); `cells`: (w, h); `steps`: the longest episode; `rows`: only these y
/// indexes (named in the document's rows).
#[pyfunction]
#[pyo3(signature = (params, x=None, y=None, cells=None, rows=None, *, steps=None, threads=None))]
#[allow(clippy::too_many_arguments)]
pub fn basin<'py>(
    py: Python<'py>,
    params: &Bound<'py, PyParams>,
    x: Option<Bound<'py, PyAny>>,
    y: Option<Bound<'py, PyAny>>,
    cells: Option<Bound<'py, PyAny>>,
    rows: Option<Bound<'py, PyAny>>,
    steps: Option<Bound<'py, PyAny>>,
    threads: Option<usize>,
) -> PyResult<Bound<'py, PyAny>> {
    guarded(|| {
        let threads = threads_of(threads)?;
        let (controllers, grid, steps) = basin_options(
            params.get(),
            x.as_ref(),
            y.as_ref(),
            cells.as_ref(),
            steps.as_ref(),
        )?;
        let rows = rows
            .as_ref()
            .map(|r| rows_of(r, grid.y.cells))
            .transpose()?;
        let width = grid.x.cells;
        let document = run::run(py, threads, move |cancel| {
            let map = match &rows {
                None => Basin::compute(&controllers, grid, steps, &|_, _| {}, cancel),
                Some(rows) => {
                    Basin::compute_rows(&controllers, grid, steps, rows, &|_, _| {}, cancel)
                }
            }
            .map_err(analysis_failure)?;
            Ok(map.json())
        })?;
        basin_dict(py, &document, width)
    })
}

/// A sweep's values of one parameter as `--sweep NAME=...` takes them.
fn sweep_text(name: &str, values: &Bound<'_, PyAny>) -> PyResult<String> {
    let kind = args::kind(name);
    let is_list = matches!(kind, Some(Kind::List | Kind::State));
    let separator = if is_list { ";" } else { "," };
    let items: Vec<Bound<'_, PyAny>> = if values.is_instance_of::<PyString>() {
        vec![values.clone()]
    } else {
        values
            .try_iter()
            .map_err(|_| {
                PyTypeError::new_err(format!(
                    "--sweep {name}: expected a list of values, not {}",
                    values.repr().map(|r| r.to_string()).unwrap_or_default()
                ))
            })?
            .collect::<PyResult<_>>()?
    };
    let mut texts = Vec::new();
    for item in &items {
        let text = match kind {
            Some(kind) => args::text(kind, item),
            None => item.str().ok().map(|s| s.to_string()),
        };
        texts.push(text.ok_or_else(|| {
            PyTypeError::new_err(format!(
                "--sweep {name}={}: expected values of the type --{name} takes",
                item.repr().map(|r| r.to_string()).unwrap_or_default()
            ))
        })?);
    }
    Ok(format!("{name}={}", texts.join(separator)))
}

/// `--seeds` as a range (A-B), a list of ints, or text.
fn seeds_text(value: &Bound<'_, PyAny>) -> PyResult<String> {
    if let Ok(text) = value.cast::<PyString>() {
        return Ok(text.to_str()?.to_string());
    }
    if let Ok(range) = value.cast::<PyRange>() {
        let (start, stop, step): (i64, i64, i64) = (
            range.getattr("start")?.extract()?,
            range.getattr("stop")?.extract()?,
            range.getattr("step")?.extract()?,
        );
        if step == 1 && stop > start {
            return Ok(format!("{start}-{}", stop - 1));
        }
    }
    let mut texts = Vec::new();
    for item in value.try_iter()? {
        let item = item?;
        texts.push(int_flag("seeds", &item)?);
    }
    Ok(texts.join(","))
}

/// `--shard` as `(k, n)` or `"K/N"`.
fn shard_text(value: &Bound<'_, PyAny>) -> PyResult<String> {
    if let Ok(text) = value.cast::<PyString>() {
        return Ok(text.to_str()?.to_string());
    }
    let parts: Vec<Bound<'_, PyAny>> = value.try_iter()?.collect::<PyResult<_>>()?;
    let [k, n] = &parts[..] else {
        return Err(PyTypeError::new_err(
            "--shard: expected a tuple (k, n) of integers with 1 <= k <= n",
        ));
    };
    Ok(format!(
        "{}/{}",
        int_flag("shard", k)?,
        int_flag("shard", n)?
    ))
}

/// The sweep's options, as `--sweep ... --seeds ... --shard ... --jsonl -` reads them. The
/// parameters' seed is not a flag here: the seeds are the sweep's.
fn sweep_options(
    params: &PyParams,
    sweep: Option<&Bound<'_, PyAny>>,
    seeds: Option<&Bound<'_, PyAny>>,
    shard: Option<&Bound<'_, PyAny>>,
    steps: Option<&Bound<'_, PyAny>>,
) -> PyResult<SweepOptions> {
    let mut flags: Flags = params
        .flags
        .iter()
        .filter(|(name, _)| name != "seed")
        .cloned()
        .collect();
    if let Some(sweep) = sweep {
        let sweep = sweep
            .cast::<PyDict>()
            .map_err(|_| PyTypeError::new_err("sweep: expected a dict {name: [values]}"))?;
        for (name, values) in sweep.iter() {
            let name: String = name
                .extract()
                .map_err(|_| PyTypeError::new_err("sweep: expected str names"))?;
            push(&mut flags, "sweep", sweep_text(&name, &values)?);
        }
    }
    if let Some(seeds) = seeds {
        push(&mut flags, "seeds", seeds_text(seeds)?);
    }
    if let Some(shard) = shard {
        push(&mut flags, "shard", shard_text(shard)?);
    }
    if let Some(steps) = steps {
        push(&mut flags, "steps", int_flag("steps", steps)?);
    }
    push(&mut flags, "jsonl", "-".into());
    match args::mode(&flags).map_err(args::value_error)? {
        Mode::Sweep(options) => Ok(options),
        _ => Err(PyValueError::new_err(
            "scorelife: internal error: a sweep read as another mode",
        )),
    }
}

/// One episode per grid point and seed, each row as `--jsonl` writes it, in index order:
/// `sweep={name: [values]}` is `--sweep NAME=v1,v2,...` (the first name slowest), `seeds`
/// `--seeds` (a range or a list; None: 0-19), `shard=(k, n)` the runs with index % n ==
/// k - 1. The parameters' seed is not used: the seeds are the sweep's.
#[pyfunction]
#[pyo3(signature = (params, sweep=None, seeds=None, shard=None, *, steps=None, threads=None))]
#[allow(clippy::too_many_arguments)]
pub fn sweep<'py>(
    py: Python<'py>,
    params: &Bound<'py, PyParams>,
    sweep: Option<Bound<'py, PyAny>>,
    seeds: Option<Bound<'py, PyAny>>,
    shard: Option<Bound<'py, PyAny>>,
    steps: Option<Bound<'py, PyAny>>,
    threads: Option<usize>,
) -> PyResult<Bound<'py, PyAny>> {
    guarded(|| {
        let threads = threads_of(threads)?;
        let options = sweep_options(
            params.get(),
            sweep.as_ref(),
            seeds.as_ref(),
            shard.as_ref(),
            steps.as_ref(),
        )?;
        let rows = run::run(py, threads, move |cancel| {
            let mut rows = Vec::new();
            // the command line's own runner: one thread a run, rows in index order
            sweeps::run_rows(&options, threads.unwrap_or(0), |_, line| {
                if cancel.is_cancelled() {
                    return Err("stopped".into());
                }
                let row = serde_json::from_str::<Value>(&line)
                    .map_err(|e| format!("--jsonl: cannot read back: {e}"))?;
                rows.push(row);
                Ok(())
            })
            .map_err(|e| Failure::Value(e.to_string()))?;
            Ok(rows)
        })?;
        let list = PyList::empty(py);
        for row in &rows {
            list.append(to_py(py, row)?)?;
        }
        Ok(list.into_any())
    })
}

/// How a sweep splits: its runs in all, and the indexes its shard takes.
#[pyfunction]
#[pyo3(signature = (params, sweep=None, seeds=None, shard=None, *, steps=None))]
pub fn _sweep_plan<'py>(
    py: Python<'py>,
    params: &Bound<'py, PyParams>,
    sweep: Option<Bound<'py, PyAny>>,
    seeds: Option<Bound<'py, PyAny>>,
    shard: Option<Bound<'py, PyAny>>,
    steps: Option<Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyTuple>> {
    guarded(|| {
        let options = sweep_options(
            params.get(),
            sweep.as_ref(),
            seeds.as_ref(),
            shard.as_ref(),
            steps.as_ref(),
        )?;
        let runs = options.runs();
        PyTuple::new(
            py,
            [
                runs.into_pyobject(py)?.into_any(),
                PyList::new(py, options.indexes())?.into_any(),
            ],
        )
    })
}

/// The rows of a basin map `rows` names (None: every row), checked and sorted, as
/// `scorelife.basin` reads them.
#[pyfunction]
#[pyo3(signature = (params, x=None, y=None, cells=None, rows=None, *, steps=None))]
pub fn _basin_rows(
    params: &Bound<'_, PyParams>,
    x: Option<Bound<'_, PyAny>>,
    y: Option<Bound<'_, PyAny>>,
    cells: Option<Bound<'_, PyAny>>,
    rows: Option<Bound<'_, PyAny>>,
    steps: Option<Bound<'_, PyAny>>,
) -> PyResult<Vec<usize>> {
    guarded(|| {
        let (_, grid, _) = basin_options(
            params.get(),
            x.as_ref(),
            y.as_ref(),
            cells.as_ref(),
            steps.as_ref(),
        )?;
        match rows {
            Some(rows) => rows_of(&rows, grid.y.cells),
            None => Ok((0..grid.y.cells).collect()),
        }
    })
}

/// Panics on a worker thread: the boundary's test that a Rust panic is RuntimeError.
#[pyfunction]
pub fn _panic(py: Python<'_>) -> PyResult<()> {
    run::run(py, None, |_| -> Result<(), Failure> {
        panic!("a panic raised on purpose by scorelife._core._panic")
    })
}
