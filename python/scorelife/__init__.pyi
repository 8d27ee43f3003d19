from . import ray as ray
from ._core import (
    SYSTEMS as SYSTEMS,
    Controller as Controller,
    Params as Params,
    __version__ as __version__,
    basin as basin,
    curve as curve,
    episode as episode,
    sweep as sweep,
)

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
