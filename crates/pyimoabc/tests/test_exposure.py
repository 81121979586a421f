"""A user objective from Python against an exact answer: a smooth exposure field (two
Gaussian lamps) integrated exactly along the route by the callable, planned beside length,
compared with the exact (length, exposure) front of the 8-connected grid, which this test
computes itself (Martins' label-setting search, each move's exposure its exact integral)."""

from __future__ import annotations

import heapq
import math

import numpy as np
import pytest

import pyimoabc
from pyimoabc import Map, RouteObjective

W = H = 40
LAMPS = ((12.0, 26.0, 6.0), (28.0, 14.0, 5.0))  # (x, y, sigma)
START, GOAL = (0.5, 0.5), (39.5, 39.5)


def mask() -> np.ndarray:
    """Two walls with gaps, rows top first."""
    m = np.zeros((H, W), dtype=bool)
    m[H - 1 - 20, 5:30] = True  # y = 20, x 5..30
    m[H - 1 - 30 : H - 1 - 24, 32] = True  # x = 32, y 25..30
    return m


def segment_exposure(a, b) -> float:
    """The exact integral of sum_i exp(-|p - c_i|^2 / (2 s_i^2)) along segment ab (erf)."""
    (ax, ay), (bx, by) = a, b
    dx, dy = bx - ax, by - ay
    length = math.hypot(dx, dy)
    if length == 0.0:
        return 0.0
    total = 0.0
    for cx, cy, s in LAMPS:
        # |a + t d - c|^2 = L^2 t^2 + 2 t d.(a - c) + |a - c|^2, t in [0, 1].
        ux, uy = ax - cx, ay - cy
        alpha = length * length
        beta = 2.0 * (dx * ux + dy * uy)
        gamma = ux * ux + uy * uy
        k = 1.0 / (2.0 * s * s)
        # exp(-k (alpha (t + beta / 2 alpha)^2 + gamma - beta^2 / 4 alpha))
        t0 = beta / (2.0 * alpha)
        rest = gamma - beta * beta / (4.0 * alpha)
        r = math.sqrt(k * alpha)
        integral = math.sqrt(math.pi) / (2.0 * r) * (math.erf(r * (1.0 + t0)) - math.erf(r * t0))
        total += math.exp(-k * rest) * integral * length
    return total


def route_exposure(route: np.ndarray) -> float:
    return sum(segment_exposure(route[i], route[i + 1]) for i in range(len(route) - 1))


def grid_front() -> list[tuple[float, float]]:
    """The exact (length, exposure) front between the start and goal cells: moves between
    the centres of free 8-neighbours, a diagonal only when both orthogonal cells are free."""
    m = mask()
    free = lambda x, y: 0 <= x < W and 0 <= y < H and not m[H - 1 - y, x]
    start, goal = (0, 0), (W - 1, H - 1)
    labels: dict[tuple[int, int], list[tuple[float, float]]] = {}
    heap = [(0.0, 0.0, start)]
    done: list[tuple[float, float]] = []
    while heap:
        g1, g2, cell = heapq.heappop(heap)
        if any(d1 <= g1 and d2 <= g2 for d1, d2 in done):
            continue
        kept = labels.setdefault(cell, [])
        if any(l1 <= g1 and l2 <= g2 for l1, l2 in kept):
            continue
        kept[:] = [(l1, l2) for l1, l2 in kept if not (g1 <= l1 and g2 <= l2)]
        kept.append((g1, g2))
        if cell == goal:
            done.append((g1, g2))
            continue
        x, y = cell
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                if (dx, dy) == (0, 0) or not free(x + dx, y + dy):
                    continue
                if dx and dy and not (free(x + dx, y) and free(x, y + dy)):
                    continue
                a, b = (x + 0.5, y + 0.5), (x + dx + 0.5, y + dy + 0.5)
                n1 = g1 + math.hypot(dx, dy)
                n2 = g2 + segment_exposure(a, b)
                heapq.heappush(heap, (n1, n2, (x + dx, y + dy)))
    return sorted(done)


def hypervolume(points, reference) -> float:
    pts = sorted(p for p in points if p[0] < reference[0] and p[1] < reference[1])
    hv, best = 0.0, reference[1]
    for x, y in pts:
        if y < best:
            hv += (reference[0] - x) * (best - y)
            best = y
    return hv


def test_the_exact_integral_by_erf_matches_fine_quadrature():
    a, b = (3.0, 30.0), (25.0, 12.0)
    t = (np.arange(200_000) + 0.5) / 200_000
    p = np.array(a) + (np.array(b) - np.array(a)) * t[:, None]
    field = sum(np.exp(-((p - (cx, cy)) ** 2).sum(1) / (2 * s * s)) for cx, cy, s in LAMPS)
    quadrature = field.mean() * math.dist(a, b)
    assert segment_exposure(a, b) == pytest.approx(quadrature, rel=1e-9)


def test_planned_exposure_routes_match_the_exact_grid_front():
    front = grid_front()
    assert len(front) >= 5
    reference = (1.1 * max(p[0] for p in front), 1.1 * max(p[1] for p in front))
    # Per segment: additive, so the planner's guides probe the field cell by cell.
    exposure = RouteObjective("exposure", segment_exposure, vectorized=False)
    r = pyimoabc.plan(
        Map.from_array(mask()), start=START, goal=GOAL, objectives=["length", exposure], seed=1
    )
    planned = [tuple(v) for v in r.front]
    for route, (length, value) in zip(r.routes, planned):
        assert value == pytest.approx(route_exposure(route.waypoints), rel=1e-12)
    ratio = hypervolume(planned, reference) / hypervolume(front, reference)
    print(f"exposure: {len(planned)} routes, grid front {len(front)} points, hypervolume ratio {ratio:.4f}")
    assert ratio >= 0.98
