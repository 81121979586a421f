"""The map box's edge is a wall for collision, from Python as from Rust: outside the box
counts as obstacle, the edge beside an obstacle is a wall, clearance ignores the edge, and a
start and goal that no route joins are a ValueError that says so."""

from __future__ import annotations

import numpy as np
import pytest

import pyimoabc
from pyimoabc import Map


def wall_map(gap: bool) -> Map:
    """10 x 10, a wall in column 5 from the top edge to the bottom one (with `gap`, the top
    cell of the column is free)."""
    mask = np.zeros((10, 10), dtype=bool)
    mask[:, 5] = True
    if gap:
        mask[0, 5] = False
    return Map.from_array(mask)


def test_the_edge_beside_an_obstacle_is_a_wall():
    m = wall_map(gap=False)
    # Along the top edge past the wall, along the bottom edge, and along it beside free cells.
    segs = np.array([[0.0, 10.0, 10.0, 10.0], [4.0, 0.0, 7.0, 0.0], [0.0, 10.0, 5.0, 10.0]])
    assert m.collides(segs).tolist() == [True, True, False]
    # A point on the wall, a point outside the box: inside; a free corner: not.
    assert m.contains(np.array([[5.5, 10.0], [-0.5, 3.0], [0.0, 0.0]])).tolist() == [True, True, False]
    # Clearance ignores the edge: from the corner (0, 0) the wall is 5 away.
    assert m.clearance(np.array([[0.0, 0.0]])).tolist() == [5.0]


def test_a_start_and_goal_no_route_joins_are_a_value_error():
    with pytest.raises(ValueError, match="are not connected"):
        pyimoabc.plan(wall_map(gap=False), start=(1.5, 5.5), goal=(8.5, 5.5), iterations=2, colony=10)
    with pytest.raises(ValueError, match="lies on the map's edge beside an obstacle"):
        pyimoabc.plan(wall_map(gap=False), start=(5.5, 0.0), goal=(8.5, 5.5), iterations=2, colony=10)


def test_through_a_one_cell_gap_at_the_edge():
    m = wall_map(gap=True)
    result = pyimoabc.plan(m, start=(1.5, 5.5), goal=(8.5, 5.5), iterations=5, colony=10, seed=1)
    assert len(result) > 0
    # By hand: round the wall's top corners (5, 9) and (6, 9).
    shortest = np.hypot(3.5, 3.5) + 1.0 + np.hypot(2.5, 3.5)
    for route in result.routes:
        assert route.length >= shortest - 1e-9
        assert not m.route_collides(route.waypoints)
        # Each route passes the wall's column above its top, y >= 9.
        w = route.waypoints
        xs = np.linspace(0.0, 1.0, 200)
        pts = np.concatenate([a + xs[:, None] * (b - a) for a, b in zip(w[:-1], w[1:])])
        at_wall = pts[(pts[:, 0] > 5.0) & (pts[:, 0] < 6.0)]
        assert (at_wall[:, 1] >= 9.0 - 1e-9).all()


def test_polygon_json_with_a_misspelt_key_is_refused():
    text = '{"width": 100, "height": 100, "polygons": [{"exterior": [[40, 0], [60, 0], [60, 100], [40, 100]]}]}'
    with pytest.raises(ValueError, match="unknown field `polygons`"):
        Map.from_json(text)
