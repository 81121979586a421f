"""Pictures with matplotlib (an optional dependency: ``pip install "pyimoabc[plot]"``).

matplotlib is imported only when a function here is called, so ``import pyimoabc`` works
without it.
"""

from __future__ import annotations

from typing import Any, Optional

import numpy as np

__all__ = ["routes", "front", "obstacles"]


def _axes(ax: Any) -> Any:
    if ax is not None:
        return ax
    try:
        import matplotlib.pyplot as plt
    except ImportError as e:  # pragma: no cover - depends on the environment
        raise ImportError(
            "pyimoabc.plot needs matplotlib: pip install matplotlib (or pyimoabc[plot])"
        ) from e
    _, ax = plt.subplots()
    return ax


def obstacles(map: Any, ax: Any = None) -> Any:
    """Draws the obstacles of ``map`` (a :class:`pyimoabc.Map`) and returns the axes.

    Raster maps are drawn from their mask, polygon maps from their outlines.
    """
    ax = _axes(ax)
    x0, y0, x1, y1 = map.bounds
    mask = map.mask
    if mask is not None:
        ax.imshow(
            np.where(mask, 0.0, 1.0),
            cmap="gray",
            vmin=0.0,
            vmax=1.0,
            extent=(x0, x1, y0, y1),
            origin="upper",
            interpolation="nearest",
        )
    else:
        for ring in map.obstacles:
            ax.fill(ring[:, 0], ring[:, 1], color="0.2")
        for holes in map.holes:
            for ring in holes:
                ax.fill(ring[:, 0], ring[:, 1], color="white")
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal")
    return ax


def _endpoint(ax: Any, xy: Any, marker: str, color: str, label: str, size: float) -> None:
    """A start or goal marker above every route (zorder), never clipped by the axes."""
    ax.plot([xy[0]], [xy[1]], marker, color=color, markeredgecolor="black", markersize=size,
            label=label, zorder=10, clip_on=False, linestyle="none")


def routes(result: Any, map: Any, ax: Any = None, best_only: bool = False) -> Any:
    """Draws ``map`` and the routes of ``result`` (a :class:`pyimoabc.PlanResult`): the
    other Pareto routes thin, the best-membership route thick, then the start and goal
    markers over everything (never hidden under the routes nor clipped at the map's
    border). The axes are labelled in world units and the legend names each style;
    returns the axes."""
    ax = _axes(ax)
    obstacles(map, ax=ax)
    rs = list(result.routes)
    if best_only:
        rs = rs[:1]
    for i, r in enumerate(reversed(rs[1:])):
        w = r.waypoints
        ax.plot(w[:, 0], w[:, 1], "-", color="tab:blue", alpha=0.4, linewidth=1, zorder=2,
                label=f"other Pareto routes ({len(rs) - 1})" if i == 0 else None)
    if rs:
        w = rs[0].waypoints
        ax.plot(w[:, 0], w[:, 1], "-o", color="tab:red", linewidth=2, markersize=3, zorder=3,
                label=f"best compromise: length {rs[0].length:.2f}, safety {rs[0].safety:.2f}")
        _endpoint(ax, w[0], "o", "tab:green", "start", 9)
        _endpoint(ax, w[-1], "s", "tab:orange", "goal", 9)
        ax.legend(loc="best", fontsize="small", framealpha=0.9)
    ax.set_xlabel("x (world units)")
    ax.set_ylabel("y (world units)")
    return ax


def front(result: Any, ax: Any = None, label: Optional[str] = None) -> Any:
    """Draws the Pareto front of ``result`` and returns the axes.

    A :class:`pyimoabc.PlanResult` gives length against safety (best route marked); a
    :class:`pyimoabc.MinimizeResult` (or an (n, 2) array) gives f1 against f2.
    """
    ax = _axes(ax)
    if hasattr(result, "routes"):
        f = np.asarray(result.front)
        ax.plot(f[:, 0], f[:, 1], "o", label=label or "routes")
        if len(f):
            ax.plot([f[0, 0]], [f[0, 1]], "*", color="tab:red", markersize=12, zorder=5,
                    label="best compromise (highest fuzzy membership, eq. 12)")
        ax.set_xlabel("path length (world units)")
        ax.set_ylabel("safety: clearance (world units)")
    else:
        f = np.asarray(result.F if hasattr(result, "F") else result)
        if f.ndim != 2 or f.shape[1] < 2:
            raise ValueError(f"front needs at least two objectives, got shape {f.shape}")
        order = np.argsort(f[:, 0])
        ax.plot(f[order, 0], f[order, 1], "o", label=label or "front")
        ax.set_xlabel("f1")
        ax.set_ylabel("f2")
    ax.legend(loc="best", fontsize="small")
    return ax
