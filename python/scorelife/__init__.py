"""Score-life programming from Python.

Every infinite action sequence is a life value l in [0, 1] whose base-M digits are the
actions; the Score-life function S(l, x) is the discounted cost of that sequence from the
state x, and its minimum over l is the optimal cost-to-go. This package computes S, its
Faber-Schauder expansion and polynomial fit, the paper's controllers, basin maps and
sweeps with the engine of ``scorelife-tui``: the numbers are the command line's, bit for
bit, and the systems are gymnasium's to the last bit of their internal state.

Quick start::

    import scorelife
    params = scorelife.Params(gamma=0.8, horizon=200)
    curve = scorelife.curve(params)        # curve["nodes"]: (2**order + 1, 2) array [l, S]

Parameters are keywords named as the command line's flags (``gamma``, ``horizon``,
``cost``, ``q``, ``actions``, ``order``, ``degree``, ``samples``, ``controller``,
``optimizer``, ``replan``, ``tolerance``, ``budget``, ``seed``, ``state``) and are
checked as the flags are: a bad value raises ValueError with the flag's one-line message.

The work runs on the engine's threads with the GIL released; Ctrl-C stops it
(KeyboardInterrupt), and an internal error arrives as RuntimeError.
``scorelife.ray`` spreads basin maps and sweeps over a Ray cluster you joined.
"""

# numpy first: the extension's arrays are numpy's (importing it inside a call would be
# slower, and a Ctrl-C then could land in numpy's own import)
import numpy as _numpy  # noqa: F401

from ._core import (
    SYSTEMS,
    Controller,
    Params,
    __version__,
    basin,
    curve,
    episode,
    sweep,
)
from . import ray


__all__ = [
    "SYSTEMS",
    "Controller",
    "Params",
    "__version__",
    "basin",
    "curve",
    "episode",
    "ray",
    "sweep",
]
