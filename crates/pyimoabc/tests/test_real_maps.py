"""Moving AI maps, the guided default, the paper preset and the exact reference front."""

import numpy as np
import pytest

import pyimoabc
from pyimoabc import Map

from conftest import ROOT

BOSTON = ROOT / "maps" / "movingai" / "Boston_0_256.map"


def boston_scenario(line_no):
    lines = (ROOT / "maps" / "movingai" / "Boston_0_256.map.scen").read_text().splitlines()
    f = lines[line_no].split()
    h = int(f[3])
    sx, sy, gx, gy = map(int, f[4:8])
    return (sx + 0.5, h - 1 - sy + 0.5), (gx + 0.5, h - 1 - gy + 0.5), float(f[8])


def test_movingai_map_loads_with_row_zero_at_the_top():
    m = Map.load(BOSTON)
    assert (m.width, m.height) == (256, 256)
    rows = BOSTON.read_text().splitlines()[4:]
    # Cell (x, y) of the file covers [x, x+1] x [H-1-y, H-y].
    for x, y in [(0, 0), (125, 1), (26, 233), (200, 100), (255, 255)]:
        blocked = rows[y][x] not in ".GS"
        assert bool(m.contains([x + 0.5, 256 - 1 - y + 0.5])) == blocked, (x, y)


def test_guided_default_winds_and_beats_the_octile_optimum():
    m = Map.load(BOSTON)
    start, goal, octile = boston_scenario(-1)
    r = pyimoabc.plan(m, start=start, goal=goal, colony=40, iterations=60, seed=1)
    assert len(r.routes) >= 5
    assert min(route.length for route in r.routes) <= octile + 1e-6
    for route in r.routes:
        assert not m.route_collides(route.waypoints)
    ref = pyimoabc.reference(m, start=start, goal=goal, levels=8)
    assert ref["front"].shape[1] == 2 and ref["front"].shape[0] >= 1
    assert abs(min(route.length for route in r.routes) - ref["front"][0, 0]) < 0.01 * ref["front"][0, 0]
    assert len(ref["routes"]) == ref["front"].shape[0]
    np.testing.assert_allclose(ref["routes"][0][0], start)


def test_paper_preset_is_the_line_encoding_with_six_waypoints():
    m = Map.load(ROOT / "maps" / "map1.bmp")
    paper = pyimoabc.plan(m, preset="paper", colony=30, iterations=25, seed=2)
    line = pyimoabc.plan(m, encoding="line", waypoints=6, colony=30, iterations=25, seed=2)
    assert [r.length for r in paper.routes] == [r.length for r in line.routes]
    assert all(r.waypoints.shape == (8, 2) for r in paper.routes)
    with pytest.raises(ValueError, match="unknown preset"):
        pyimoabc.plan(m, preset="fast")


def test_reference_errors_are_value_errors():
    m = Map.load(ROOT / "maps" / "map1.bmp")
    with pytest.raises(ValueError):
        pyimoabc.reference(m, start=(-5, 0))
    with pytest.raises(ValueError):
        pyimoabc.reference(m, levels=0)


def test_patience_stops_a_guided_plan_early_and_zero_runs_every_iteration():
    m = Map.load(ROOT / "maps" / "map2.bmp")
    guided = pyimoabc.plan(m, colony=20, iterations=400, seed=3)
    assert 10 <= guided.cycles < 400  # patience: 10 cycles without progress
    full = pyimoabc.plan(m, colony=20, iterations=60, seed=3, patience=0)
    assert full.cycles == 60
    paper = pyimoabc.plan(m, colony=20, iterations=60, seed=3, preset="paper")
    assert paper.cycles == 60
    with pytest.raises(ValueError):
        pyimoabc.plan(m, patience=-1)
