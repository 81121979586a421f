"""The Python rows of docs/bad-input.md: each bad input raises its own exception with a
message that names the problem. Inputs that could abort the process (huge sizes) run in a
subprocess, so an abort is a failed test, not a dead test run."""

from __future__ import annotations

import math
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import pyimoabc
from pyimoabc import Map

from conftest import MAPS

BOW_TIE = '{"width": 10, "height": 10, "obstacles": [{"exterior": [[1,1],[5,5],[5,1],[1,5]]}]}'


@pytest.fixture(scope="module")
def map1():
    return Map.load(MAPS / "map1.bmp")


def in_subprocess(code: str, timeout: float = 120) -> str:
    """Runs `code` (after `import pyimoabc, numpy as np`) in a fresh interpreter and returns
    its stdout; fails if the interpreter dies (an abort, a signal) or hangs."""
    prelude = "import numpy as np, pyimoabc\nfrom pyimoabc import Map\n"
    proc = subprocess.run(
        [sys.executable, "-c", prelude + textwrap.dedent(code)],
        capture_output=True,
        text=True,
        timeout=timeout,
    )
    assert proc.returncode == 0, f"the interpreter died (status {proc.returncode}): {proc.stderr[-2000:]}"
    return proc.stdout


RAISES = """
try:
    {call}
    print("returned")
except BaseException as e:
    print("raised", type(e).__name__, e)
"""


# ---- maps -------------------------------------------------------------------------------


def test_missing_map_file_is_file_not_found():
    with pytest.raises(FileNotFoundError, match="map file not found: nope.bmp"):
        Map.load("nope.bmp")


def test_bow_tie_polygon_is_a_value_error(tmp_path):
    with pytest.raises(ValueError, match=r"obstacle polygon 0 is invalid: its exterior crosses or touches itself at \(3, 3\)"):
        Map.from_json(BOW_TIE)
    path = tmp_path / "bowtie.json"
    path.write_text(BOW_TIE)
    with pytest.raises(ValueError, match="obstacle polygon 0 is invalid"):
        Map.load(path)


def test_degenerate_and_non_finite_polygons_are_value_errors():
    with pytest.raises(ValueError, match="has 2 distinct vertices"):
        Map.from_polygons([np.array([[1.0, 1.0], [5.0, 5.0], [1.0, 1.0]])], 10, 10)
    with pytest.raises(ValueError, match="is not a finite point"):
        Map.from_polygons([np.array([[1.0, 1.0], [math.nan, 1.0], [1.0, 3.0]])], 10, 10)
    with pytest.raises(ValueError, match="beyond ±1e15"):
        Map.from_polygons([np.array([[1e308, 1.0], [-1e308, 1.0], [1.0, 1e308]])], 10, 10)


def test_overlapping_polygons_are_a_value_error():
    a = np.array([[1.0, 1.0], [3.0, 1.0], [3.0, 3.0], [1.0, 3.0]])
    with pytest.raises(ValueError, match="obstacle polygons 0 and 1 overlap"):
        Map.from_polygons([a, a + 1.0], 10, 10)


def test_ros_yaml_bad_threshold_and_missing_image(tmp_path, refused_map_file):
    (tmp_path / "m.pgm").write_bytes(b"P5\n2 1\n255\n\x00\xff")
    refused_map_file(
        "bad.yaml",
        "image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\noccupied_thresh: 1.5\n",
        ValueError,
        r"invalid threshold occupied_thresh = 1.5: it must lie in \[0, 1\]",
    )
    refused_map_file(
        "self.yaml",
        "image: self.yaml\nresolution: 0.05\norigin: [0, 0, 0]\n",
        ValueError,
        "names this YAML file itself",
    )
    refused_map_file(
        "gone.yaml",
        "image: gone.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n",
        FileNotFoundError,
        "gone.pgm, which does not exist",
    )


def test_image_too_large_is_a_value_error(refused_map_file):
    refused_map_file(
        "huge.pgm",
        b"P5\n20000 20000\n255\n",
        ValueError,
        r"\(20000 x 20000\) has 400000000 pixels, more than the limit of 268435456",
    )


def test_from_array_wrong_dtype_shape_and_resolution():
    with pytest.raises(ValueError, match="mask must be a bool or integer array"):
        Map.from_array(np.zeros((3, 3)))
    with pytest.raises(ValueError, match="mask must be 2-D"):
        Map.from_array(np.zeros((3, 3, 3), bool))
    with pytest.raises(ValueError, match="a map needs at least one cell"):
        Map.from_array(np.zeros((0, 3), bool))
    with pytest.raises(ValueError, match="absurd map resolution NaN"):
        Map.from_array(np.zeros((3, 3), bool), resolution=math.nan)


def test_from_array_too_many_cells_is_a_value_error():
    # 2**15 x (2**13 + 1) cells: one row over the limit; refused by the size check.
    with pytest.raises(ValueError, match="more than the limit of 268435456"):
        Map.from_array(np.broadcast_to(np.False_, (2**13 + 1, 2**15)))


def test_from_array_huge_declared_size_is_a_value_error():
    # A 10**6 x 10**6 broadcast view: refused from its shape, before any copy.
    out = in_subprocess(RAISES.format(call="Map.from_array(np.broadcast_to(np.False_, (10**6, 10**6)))"))
    assert out.strip() == (
        "raised ValueError map (1000000 x 1000000) has 1000000000000 cells, "
        "more than the limit of 268435456"
    ), out


def test_limits_are_readable_and_overridable():
    # In a fresh interpreter: the limits are process-wide.
    out = in_subprocess(
        """
        print(pyimoabc.limits())
        pyimoabc.set_limits(max_cells=99, max_population_values=10)
        print(pyimoabc.limits())
        for call in (lambda: Map.from_array(np.zeros((10, 10), bool)),
                     lambda: pyimoabc.plan(Map.from_array(np.zeros((9, 11), bool)), start=(1, 1), goal=(8, 8), colony=10),
                     lambda: pyimoabc.set_limits(max_cells=0)):
            try:
                call()
                print("returned")
            except BaseException as e:
                print("raised", type(e).__name__, e)
        pyimoabc.set_limits(max_cells=10**9)
        m = Map.from_array(np.zeros((10, 10), bool))
        print((m.width, m.height))
        """
    )
    lines = out.splitlines()
    assert lines[0] == (
        "{'max_cells': 268435456, 'max_polygons': 1048576, 'max_polygon_vertices': 16777216, "
        "'max_population_values': 134217728}"
    )
    assert lines[1] == (
        "{'max_cells': 99, 'max_polygons': 1048576, 'max_polygon_vertices': 16777216, "
        "'max_population_values': 10}"
    )
    assert lines[2] == "raised ValueError map (10 x 10) has 100 cells, more than the limit of 99"
    assert lines[3].startswith("raised ValueError invalid planner setting: colony 10 is too large"), lines[3]
    assert lines[3].endswith("more than 10 values"), lines[3]
    assert lines[4] == "raised ValueError max_cells must be a positive integer, got 0"
    assert lines[5] == "(10.0, 10.0)", lines[5]


# ---- plan -------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "kwargs, error, match",
    [
        (dict(start=(50, 50)), ValueError, r"the start \(50, 50\) is inside an obstacle"),
        (dict(goal=(500, 50)), ValueError, r"the goal \(500, 50\) is outside the map \[0, 100\] x \[0, 100\]"),
        (dict(start=(math.nan, 50)), ValueError, r"the start \(NaN, 50\) is outside the map"),
        (dict(start=(1, 2, 3)), ValueError, r"start must be a point \(x, y\), got shape \[3\]"),
        (dict(colony=0), ValueError, "colony must hold at least 4 food sources, got 0"),
        (dict(colony=-1), ValueError, "colony must be a non-negative integer, got -1"),
        (dict(colony=1.5), TypeError, "'float' object cannot be interpreted as an integer"),
        (dict(colony=None), TypeError, "'NoneType' object cannot be interpreted as an integer"),
        (dict(colony=2**70), OverflowError, "too large to convert"),
        (dict(iterations=-1), ValueError, "iterations must be a non-negative integer, got -1"),
    ],
)
def test_plan_bad_settings(map1, kwargs, error, match):
    settings = dict(colony=10, iterations=2) | kwargs
    with pytest.raises(error, match=match):
        pyimoabc.plan(map1, **settings)


# colony=10**9 killed the interpreter (a failed allocation). The planner's size
# check (PlanError::InvalidSetting for colony x dimension over a documented limit) refuses
# it; the subprocess turns a regression into a failed test instead of a dead test run.
@pytest.mark.parametrize("colony", [10**9, 10**12])
def test_plan_huge_colony_raises_instead_of_aborting(colony):
    out = in_subprocess(
        RAISES.format(call=f"pyimoabc.plan(Map.load({str(MAPS / 'map1.bmp')!r}), colony={colony}, iterations=1)")
    )
    assert out.startswith("raised ValueError"), out


# Same for waypoints=10**12 (the planner's waypoint limit).
def test_plan_huge_waypoints_raises():
    out = in_subprocess(
        RAISES.format(call=f"pyimoabc.plan(Map.load({str(MAPS / 'map1.bmp')!r}), waypoints=10**12, colony=10, iterations=1)"),
        timeout=60,
    )
    assert out.startswith("raised ValueError"), out


# Iterations are time, not memory: 10**12 is accepted (the history is not reserved up
# front) and a progress callback stops it.
def test_plan_huge_iterations_can_be_stopped():
    out = in_subprocess(
        RAISES.format(
            call=f"r = pyimoabc.plan(Map.load({str(MAPS / 'map1.bmp')!r}), colony=10, iterations=10**12, progress=lambda p: p.cycle < 2); print(r.stop_reason, r.cycles)"
        )
    )
    assert out.startswith("observer"), out


# ---- minimize ---------------------------------------------------------------------------

B3 = np.array([[0.0, 1.0]] * 3)


def two(x):
    return np.array([x.sum(), (1 - x).sum()])


@pytest.mark.parametrize(
    "fun, bounds, kwargs, error, match",
    [
        (two, np.array([[1.0, 0.0]] * 3), {}, ValueError, "bounds row 0 is inverted: low 1 > high 0"),
        (two, np.array([[math.nan, 1.0]] * 3), {}, ValueError, r"bounds row 0 is not finite: \[NaN, 1\]"),
        (two, np.zeros((3, 3)), {}, ValueError, r"bounds must have shape \(n, 2\), got shape \[3, 3\]"),
        (two, np.zeros((0, 2)), {}, ValueError, "bounds must have at least one row"),
        (lambda x: np.zeros(5), B3, {}, ValueError, "the objective returned 5 values, expected n_objectives = 2"),
        (lambda x: np.full(2, np.nan), B3, {}, ValueError, "the objective returned NaN at x ="),
        (lambda x: None, B3, {}, ValueError, "must hold real numbers"),
        (two, B3, dict(colony=0), ValueError, "colony must hold at least 4 food sources, got 0"),
    ],
)
def test_minimize_bad_input(fun, bounds, kwargs, error, match):
    settings = dict(colony=10, cycles=2) | kwargs
    with pytest.raises(error, match=match):
        pyimoabc.minimize(fun, bounds, 2, **settings)


def test_minimize_objective_exception_comes_back_unchanged():
    def boom(x):
        raise ZeroDivisionError("boom")

    with pytest.raises(ZeroDivisionError, match="boom"):
        pyimoabc.minimize(boom, B3, 2, colony=10, cycles=2)


# Like plan: a colony of 10**9 must be refused, not abort.
def test_minimize_huge_colony_raises_instead_of_aborting():
    out = in_subprocess(RAISES.format(call="pyimoabc.minimize(lambda x: x[:2], np.array([[0.0, 1.0]] * 3), 2, colony=10**9, cycles=1)"))
    assert out.startswith("raised ValueError"), out
