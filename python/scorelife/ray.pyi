from collections.abc import Iterable, Mapping, Sequence
from typing import Any

from ._core import Axis, Params

def basin(
    params: Params,
    x: Axis | None = None,
    y: Axis | None = None,
    cells: tuple[int, int] | str | None = None,
    rows: Iterable[int] | None = None,
    *,
    steps: int | None = None,
) -> dict[str, Any]:
    """``scorelife.basin`` with one Ray task a row, on the cluster ``ray.init()`` joined
    (RuntimeError("call ray.init() first") before it)."""

def sweep(
    params: Params,
    sweep: Mapping[str, Sequence[Any]] | None = None,
    seeds: Iterable[int] | str | None = None,
    shard: tuple[int, int] | str | None = None,
    *,
    steps: int | None = None,
) -> list[dict[str, Any]]:
    """``scorelife.sweep`` with one Ray task a run, on the cluster ``ray.init()`` joined
    (RuntimeError("call ray.init() first") before it)."""
