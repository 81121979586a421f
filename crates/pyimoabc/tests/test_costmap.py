"""Cost maps from Python: Nav2's inflation checked cell by cell with numpy, the exact line
integral by hand, the grid front against a small exhaustive search, and bad input."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

import pyimoabc
from pyimoabc import CostMap, Map


def test_inflation_matches_nav2s_formula_cell_by_cell():
    mask = np.zeros((12, 15), dtype=bool)
    mask[3, 4] = mask[8, 11] = True
    m = Map.from_array(mask, resolution=0.5)
    cm = CostMap.inflate(m, robot_radius=0.6, inflation_radius=3.0, cost_scaling_factor=1.5)
    a = cm.array
    assert a.dtype == np.uint8 and a.shape == (12, 15) and cm.shape == (15, 12)
    rows, cols = np.nonzero(mask)
    for r, c in itertools.product(range(12), range(15)):
        d = min(math.hypot(r - rr, c - cc) for rr, cc in zip(rows, cols)) * 0.5
        if d == 0:
            want = 254
        elif d <= 0.6:
            want = 253
        elif d <= 3.0:
            want = math.floor(252 * math.exp(-1.5 * (d - 0.6)))
        else:
            want = 0
        assert a[r, c] == want, (r, c, d)


def test_route_cost_is_the_exact_integral():
    # 3 x 3, rows top first: 70 80 90 / 40 50 60 / 10 20 30, as a PGM.
    import tempfile, os

    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "c.pgm")
        with open(path, "wb") as f:
            f.write(b"P5\n3 3\n255\n" + bytes([70, 80, 90, 40, 50, 60, 10, 20, 30]))
        cm = CostMap.load(path)
    assert cm.route_cost(np.array([[0.0, 1.5], [3.0, 1.5]])) == 150.0
    assert cm.route_cost(np.array([[0.0, 1.0], [3.0, 1.0]])) == 105.0  # means of two rows
    assert math.isclose(cm.route_cost(np.array([[0.0, 0.0], [3.0, 3.0]])), 150 * math.sqrt(2))


def test_grid_front_equals_an_exhaustive_search():
    costs = np.array([[9, 9, 9, 9], [0, 254, 254, 0], [5, 5, 5, 5]], dtype=np.uint8)
    import tempfile, os

    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "c.pgm")
        with open(path, "wb") as f:
            f.write(b"P5\n4 3\n255\n" + costs.tobytes())
        cm = CostMap.load(path)
    front = pyimoabc.grid_front(cm, (0.5, 1.5), (3.5, 1.5))
    # Over the top (cost 9) or under (cost 5), both 5 long (no diagonal passes the lethal
    # cells' corners): the front is the bottom route alone, cost 2 x (0 + 5) / 2 + 3 x 5.
    assert len(front) == 1
    assert front[0]["length"] == 5.0 and front[0]["cost"] == 20.0
    w = front[0]["waypoints"]
    assert w.shape[1] == 2 and tuple(w[0]) == (0.5, 1.5) and tuple(w[-1]) == (3.5, 1.5)
    assert front[0]["cost"] == pytest.approx(cm.route_cost(w))


def test_finer_grids_shorten_the_front(tmp_path):
    # Uniform cost 7 on 6 x 4 cells: from cell (0, 0) to (4, 2) the 8-connected grid's
    # shortest route is 2 diagonals and 2 straight moves, the 16-connected one's two
    # knight moves; the 32-connected grid has no shorter one.
    path = tmp_path / "u.pgm"
    path.write_bytes(b"P5\n6 4\n255\n" + bytes([7] * 24))
    cm = CostMap.load(path)
    fronts = {n: pyimoabc.grid_front(cm, (0.5, 0.5), (4.5, 2.5), neighbourhood=n) for n in (8, 16, 32)}
    assert [len(f) for f in fronts.values()] == [1, 1, 1]
    assert fronts[8][0]["length"] == pytest.approx(2 * math.sqrt(2) + 2)
    assert fronts[16][0]["length"] == pytest.approx(2 * math.sqrt(5))
    assert fronts[32][0]["length"] == pytest.approx(2 * math.sqrt(5))
    assert fronts[16][0]["cost"] == pytest.approx(14 * math.sqrt(5))
    assert fronts[16][0]["waypoints"].tolist() == [[0.5, 0.5], [2.5, 1.5], [4.5, 2.5]]
    with pytest.raises(ValueError, match="expected 8, 16 or 32"):
        pyimoabc.grid_front(cm, (0.5, 0.5), (4.5, 2.5), neighbourhood=12)


def test_bad_cost_maps_and_parameters_raise_value_error(tmp_path):
    p = tmp_path / "c.ppm"
    p.write_bytes(b"P6\n1 1\n255\n\x01\x02\x03")
    with pytest.raises(ValueError, match="8-bit grey"):
        CostMap.load(p)
    with pytest.raises(FileNotFoundError):
        CostMap.load(tmp_path / "none.pgm")
    m = Map.from_array(np.zeros((4, 4), dtype=bool))
    with pytest.raises(ValueError, match="at least robot_radius"):
        CostMap.inflate(m, robot_radius=2.0, inflation_radius=1.0)
    with pytest.raises(ValueError, match="robot_radius"):
        CostMap.inflate(m, robot_radius=float("nan"))
    poly = Map.from_json('{"width": 4, "height": 4, "obstacles": []}')
    with pytest.raises(ValueError, match="raster map"):
        CostMap.inflate(poly)
    cm = CostMap.inflate(m)
    with pytest.raises(ValueError, match="grid_front"):
        pyimoabc.grid_front(cm, (-5.0, 0.5), (3.5, 3.5))
