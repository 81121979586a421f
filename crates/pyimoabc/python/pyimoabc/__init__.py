"""Multi-objective bee-colony (IMOABC) path planning and optimisation, from Rust.

Numpy in, numpy out:

- :class:`Map` -- obstacle maps from images (BMP/PNG/PGM), ROS map YAML, polygon JSON,
  polygons or a numpy mask, with vectorised clearance and collision queries;
- :func:`plan` -- ranked, collision-free Pareto routes on a map, for (length, safety) by
  default, any 1 to 3 of the built-ins ("length", "safety", "smoothness", "cost" over a
  :class:`CostMap`) and objectives of your own (:class:`RouteObjective`);
- :func:`minimize` -- a bee colony on your own Python objective, a Rust test problem or a
  pymoo ``Problem``, returning pymoo-style ``X``, ``F``, ``CV`` arrays (``to_pymoo()`` for
  pymoo's own ``Result``), a per-cycle ``history`` and an optional per-cycle ``callback``;
- :mod:`pyimoabc.problems` -- the CEC 2009 UF and ZDT test problems; :func:`igd`,
  :func:`gd`, :func:`hypervolume`, :func:`spacing` -- quality indicators;
- :mod:`pyimoabc.plot` -- matplotlib pictures of routes and fronts (imported on use);
- :mod:`pyimoabc.sweep` -- experiment grids (UF runs, plans) run locally or on a Ray
  cluster, ``python -m pyimoabc.sweep GRID.json --backend ray --out FILE.jsonl``
  (imported on use; Ray only for ``backend="ray"``: ``pip install "pyimoabc[ray]"``).

Defaults equal the Rust API's: ``seed=None`` means seed :data:`DEFAULT_SEED` (0), never a
random seed; ``threads=None`` means all cores.
"""

from ._pyimoabc import (
    ALGORITHMS,
    CostMap,
    DEFAULT_CYCLES,
    DEFAULT_SEED,
    DEFAULT_WAYPOINTS,
    Map,
    MinimizeProgress,
    MinimizeResult,
    PlanResult,
    Progress,
    Route,
    RouteObjective,
    TestProblem,
    __version__,
    gd,
    grid_front,
    hypervolume,
    igd,
    limits,
    minimize,
    plan,
    reference,
    set_limits,
    spacing,
)
from . import plot, problems

__all__ = [
    "ALGORITHMS",
    "CostMap",
    "DEFAULT_CYCLES",
    "DEFAULT_SEED",
    "DEFAULT_WAYPOINTS",
    "Map",
    "MinimizeProgress",
    "MinimizeResult",
    "PlanResult",
    "Progress",
    "Route",
    "RouteObjective",
    "TestProblem",
    "__version__",
    "gd",
    "grid_front",
    "hypervolume",
    "igd",
    "limits",
    "minimize",
    "plan",
    "plot",
    "problems",
    "reference",
    "set_limits",
    "spacing",
    "sweep",
]


def __getattr__(name: str):
    """Imports :mod:`pyimoabc.sweep` on first use (``pyimoabc.sweep.run(...)``), so that
    ``python -m pyimoabc.sweep`` does not find it imported already."""
    if name == "sweep":
        import importlib

        return importlib.import_module(".sweep", __name__)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
