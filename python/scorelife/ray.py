"""Basin maps and sweeps as Ray tasks, on the Ray cluster this process has joined.

A basin map's rows and a sweep's runs are independent pure functions of their parameters,
so each becomes one Ray task (one CPU, one engine thread) and the results are put back
together in order: the same document as ``scorelife.basin`` and ``scorelife.sweep``, bit
for bit, whatever the cluster.

scorelife never starts a cluster, a dashboard or a port: call ``ray.init()`` (joining a
cluster with ``ray.init(address=...)``, or a local one for trying) before these functions.
Every node needs the same scorelife build. Anyone who can reach a Ray cluster can run code
on it: keep it on a private network and secure it as Ray's own documentation says for your
version (token authentication, ``RAY_AUTH_MODE=token`` on every node, in Ray 2.52 and
later).
"""

from __future__ import annotations

import numpy as np

from . import _core

__all__ = ["basin", "sweep"]


def _ray():
    """The ray module, once Ray is initialised in this process."""
    try:
        import ray
    except ImportError as e:  # pragma: no cover - depends on the environment
        raise RuntimeError(
            "scorelife.ray needs Ray (pip install ray), then call ray.init() first"
        ) from e
    if not ray.is_initialized():
        raise RuntimeError("call ray.init() first")
    return ray


def _basin_rows(params, x, y, cells, rows, steps):
    """One task's share of a basin map: its rows, on one engine thread."""
    return _core.basin(params, x, y, cells, rows, steps=steps, threads=1)


def _sweep_run(params, sweep, seeds, shard, steps):
    """One task's share of a sweep: one run, on one engine thread."""
    return _core.sweep(params, sweep, seeds, shard, steps=steps, threads=1)


_REMOTE = {}


def _remote(ray, function):
    """The Ray task of ``function`` (made once a process)."""
    task = _REMOTE.get(function)
    if task is None:
        task = ray.remote(num_cpus=1)(function)
        _REMOTE[function] = task
    return task


def basin(params, x=None, y=None, cells=None, rows=None, *, steps=None):
    """``scorelife.basin`` with one Ray task a row.

    Returns the same dict as ``scorelife.basin(params, x, y, cells, rows, steps=steps)``:
    ``--figure basin --json``'s document (with ``rows`` when rows are asked for). Raises
    RuntimeError("call ray.init() first") unless Ray is initialised; bad arguments raise
    here, before any task is sent.
    """
    ray = _ray()
    chosen = _core._basin_rows(params, x, y, cells, rows, steps=steps)
    # the document without rows: every argument checked, and the frame to fill in
    frame = _core.basin(params, x, y, cells, [], steps=steps, threads=1)
    task = _remote(ray, _basin_rows)
    parts = ray.get([task.remote(params, x, y, cells, [r], steps) for r in chosen])
    for c, controller in enumerate(frame["controllers"]):
        for key in ("lengths", "returns", "success"):
            pieces = [part["controllers"][c][key] for part in parts]
            width = controller[key].shape[1]
            controller[key] = (
                np.concatenate(pieces)
                if pieces
                else np.empty((0, width), dtype=controller[key].dtype)
            )
    if rows is None:
        frame.pop("rows", None)
    else:
        frame["rows"] = np.array(chosen, dtype=np.int64)
    return frame


def sweep(params, sweep=None, seeds=None, shard=None, *, steps=None):
    """``scorelife.sweep`` with one Ray task a run.

    Returns the same list of rows as ``scorelife.sweep(params, sweep, seeds, shard,
    steps=steps)``, in index order. Raises RuntimeError("call ray.init() first") unless Ray
    is initialised; bad arguments raise here, before any task is sent.
    """
    ray = _ray()
    runs, indexes = _core._sweep_plan(params, sweep, seeds, shard, steps=steps)
    task = _remote(ray, _sweep_run)
    refs = [task.remote(params, sweep, seeds, (i + 1, runs), steps) for i in indexes]
    return [row for part in ray.get(refs) for row in part]
