"""Type stubs of the extension module (the functions are re-exported by ``scorelife``)."""

from collections.abc import Iterable, Mapping, Sequence
from typing import Any, SupportsFloat, SupportsIndex

import numpy as np
import numpy.typing as npt

Number = SupportsFloat | SupportsIndex
State = Sequence[float] | npt.NDArray[np.float64] | int | SupportsIndex
Axis = str | tuple[str, float, float]

SYSTEMS: tuple[str, ...]
"""The systems' gymnasium ids: CartPole-v1 first, then Pendulum-v1, MountainCar-v0,
Acrobot-v1, CliffWalking-v1, Taxi-v4."""

__version__: str

class Params:
    """The parameters of S(l, x), the expansion, the fit and the controller.

    Keywords are the command line's flags (``gamma``, ``horizon``, ``cost``, ``q``,
    ``actions``, ``order``, ``degree``, ``samples``, ``controller``, ``optimizer``,
    ``replan``, ``tolerance``, ``budget``, ``seed``, ``state``), read by its parser: a
    preset applies first, the flags given override it, a changed action set brings its own
    order, and a bad value raises ValueError with the flag's one-line message (TypeError for
    a value of another Python type, such as a str for ``gamma`` or a float32 array for
    ``state``). Lists (``q``, ``actions``, ``state``) are sequences or numpy arrays of
    float64 or integers; a finite system's ``state`` is an int.

    Each parameter is also an attribute (``params.gamma``); they pickle, so Ray tasks can
    take them.
    """

    system: str
    preset: str
    actions: list[float]
    cost: str
    q: list[float]
    gamma: float
    horizon: int
    order: int
    degree: int
    samples: int
    controller: str
    optimizer: str
    replan: int
    tolerance: float
    budget: int
    state: list[float] | None
    seed: int

    def __init__(
        self,
        system: str | None = None,
        preset: str | None = None,
        *,
        actions: Sequence[Number] | npt.ArrayLike | None = None,
        cost: str | None = None,
        q: Sequence[Number] | npt.ArrayLike | None = None,
        gamma: Number | None = None,
        horizon: SupportsIndex | None = None,
        order: SupportsIndex | None = None,
        degree: SupportsIndex | None = None,
        samples: SupportsIndex | None = None,
        controller: str | None = None,
        optimizer: str | None = None,
        replan: SupportsIndex | None = None,
        tolerance: Number | None = None,
        budget: SupportsIndex | None = None,
        seed: SupportsIndex | None = None,
        state: State | None = None,
    ) -> None: ...
    def replace(self, **flags: Any) -> Params:
        """The same command line with these flags changed (None drops one:
        ``state=None`` goes back to the seed's reset state)."""
    def to_dict(self) -> dict[str, Any]:
        """``--json``'s ``params``: every parameter by its flag's name, ``steps`` 0."""
    @classmethod
    def from_dict(cls, params: Mapping[str, Any]) -> Params:
        """The parameters of a ``--json`` (or basin) document's ``params``."""
    def flags(self) -> list[str]:
        """The command line's flags these parameters were made from."""
    def __eq__(self, other: object) -> bool: ...

class Controller:
    """The controller ``params`` name (approx, exact, bound or dp), with the random
    stream of ``seed`` (None: the parameters' seed): its decisions are the command line's
    episode's from the same states."""

    params: Params

    def __init__(self, params: Params, seed: SupportsIndex | None = None) -> None: ...
    def act(self, state: State) -> int:
        """The action (a digit: an index into the system's actions) in ``state``.

        Pass ``env.unwrapped.state`` (float64) on a continuous system, not the observation
        (float32, a rounding of it: refused with TypeError), and ``env.unwrapped.s`` on a
        finite one. A state the command line's ``--state`` would refuse raises ValueError
        with its line. Ctrl-C stops a decision (KeyboardInterrupt); call ``reset()``
        before the next."""
    def reset(self, seed: SupportsIndex | None = None) -> None:
        """A fresh controller: no plan, its random stream from the start (of ``seed``, if
        given)."""

def curve(
    params: Params, state: State | None = None, *, threads: int | None = None
) -> dict[str, Any]:
    """S(l, x) at ``state`` (None: the parameters' state, else their seed's reset state)
    as ``--json`` writes it: ``params``, ``state``, ``nodes`` (an (M**order + 1, 2) array of
    [l, S]), ``faber`` (``a0``, ``a1``, ``levels``: one array a level), ``exact_min``,
    ``poly``, ``samples`` (an (N, 2) array), ``score_min`` (``digits`` an int array),
    ``trajectory`` (empty) and, on a finite system, ``dp``."""

def episode(
    params: Params, steps: int | None = None, *, threads: int | None = None
) -> dict[str, Any]:
    """One episode of the parameters' controller from their initial state, ``steps``
    steps at most (None: the system's time limit), as ``--steps`` runs it: arrays
    ``step``, ``state`` (T, d), ``action``, ``cost``, ``terminated``, ``truncated``; and
    ``final_state``, ``length``, ``return`` (gymnasium's rewards summed), ``discounted``,
    ``success``, ``params``."""

def basin(
    params: Params,
    x: Axis | None = None,
    y: Axis | None = None,
    cells: tuple[int, int] | str | None = None,
    rows: Iterable[int] | None = None,
    *,
    steps: int | None = None,
    threads: int | None = None,
) -> dict[str, Any]:
    """Both controllers' basin maps as ``--figure basin --json`` writes them: ``axes``
    (``values`` arrays), ``base_state``, ``controllers`` (``lengths``, ``returns``,
    ``success`` as (rows, columns) arrays). ``x`` and ``y`` are ``--basin-x``/``--basin-y``
    (``"theta:-0.2:0.2"`` or ``("theta", -0.2, 0.2)``; None: the system's own), ``cells``
    ``(w, h)``, ``steps`` the longest episode; ``rows`` computes only those y indexes (the
    document then names them in ``rows``)."""

def sweep(
    params: Params,
    sweep: Mapping[str, Sequence[Any]] | None = None,
    seeds: Iterable[int] | str | None = None,
    shard: tuple[int, int] | str | None = None,
    *,
    steps: int | None = None,
    threads: int | None = None,
) -> list[dict[str, Any]]:
    """One episode per grid point and seed, each row as ``--jsonl`` writes it, in index
    order: ``sweep={name: [values]}`` is ``--sweep NAME=v1,v2,...`` (the first name
    slowest), ``seeds`` ``--seeds`` (a range or a list; None: 0-19), ``shard=(k, n)`` only
    the runs with index % n == k - 1. The parameters' seed is not used."""

def _sweep_plan(
    params: Params,
    sweep: Mapping[str, Sequence[Any]] | None = None,
    seeds: Iterable[int] | str | None = None,
    shard: tuple[int, int] | str | None = None,
    *,
    steps: int | None = None,
) -> tuple[int, list[int]]: ...
def _basin_rows(
    params: Params,
    x: Axis | None = None,
    y: Axis | None = None,
    cells: tuple[int, int] | str | None = None,
    rows: Iterable[int] | None = None,
    *,
    steps: int | None = None,
) -> list[int]: ...
def _panic() -> None: ...
