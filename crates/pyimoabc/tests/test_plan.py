import json
import os
import shutil
import subprocess

import numpy as np
import pytest

import pyimoabc
from pyimoabc import Map

from conftest import MAPS, ROOT, read_bmp_mask, route_collides_with_mask, ticks_during

# patience=0: every iteration runs, so `cycles` and the stop reason are known.
FAST = dict(colony=30, iterations=25, patience=0)


@pytest.fixture(scope="module")
def map1():
    return Map.load(MAPS / "map1.bmp")


@pytest.fixture(scope="module")
def result1(map1):
    return pyimoabc.plan(map1, seed=3, **FAST)


def test_result_types_and_shapes(result1, map1):
    r = result1
    assert isinstance(r, pyimoabc.PlanResult)
    assert len(r) == len(r.routes) > 0
    front = r.front
    assert front.dtype == np.float64 and front.shape == (len(r.routes), 2)
    for i, route in enumerate(r.routes):
        assert isinstance(route, pyimoabc.Route)
        w = route.waypoints
        assert w.dtype == np.float64 and w.shape[1] == 2
        assert w.shape[0] >= pyimoabc.DEFAULT_WAYPOINTS + 2  # guided: one per bend, at least 6
        np.testing.assert_array_equal(w[0], [0.0, 0.0])
        np.testing.assert_array_equal(w[-1], [map1.width, map1.height])
        assert route.rank == i + 1
        assert (front[i] == [route.length, route.safety]).all()
        assert route.length == pytest.approx(np.linalg.norm(np.diff(w, axis=0), axis=1).sum())
    assert sum(x.membership for x in r.routes) == pytest.approx(1.0)
    assert r.best.length == r.routes[0].length
    assert r.best.membership == max(x.membership for x in r.routes)
    assert r.evaluations > 0 and r.cycles == FAST["iterations"] and r.stop_reason == "cycles"
    h = r.history
    assert set(h) == {"cycle", "evaluations", "best_length", "best_safety"}
    assert h["cycle"].tolist() == list(range(FAST["iterations"] + 1))
    assert h["evaluations"].dtype == np.int64 and h["best_length"].dtype == np.float64
    # The last cycle's best values are the archive's: the reported routes' extremes.
    assert min(x.length for x in r.routes) <= h["best_length"][-1] + 1e-9
    assert h["best_safety"][-1] <= max(x.safety for x in r.routes) + 1e-9
    assert "PlanResult" in repr(r) and "Route" in repr(r.best)


def test_history_has_a_column_per_objective(map1):
    r = pyimoabc.plan(map1, objectives=["smoothness", "length"], seed=1, **FAST)
    h = r.history
    assert set(h) == {"cycle", "evaluations", "best_smoothness", "best_length"}
    assert np.all(np.diff(h["best_smoothness"]) <= 1e-12)  # an archive's best only improves
    assert min(x.objectives["smoothness"] for x in r.routes) <= h["best_smoothness"][-1] + 1e-9


def test_routes_are_collision_free_against_the_raw_mask(result1, map1):
    mask = read_bmp_mask(MAPS / "map1.bmp")
    for route in result1.routes:
        assert not route_collides_with_mask(route.waypoints, mask), route
        assert not map1.route_collides(route.waypoints)
        # the reported safety is the route's clearance
        assert route.safety == pytest.approx(map1.route_clearance(route.waypoints))


def test_the_mask_checker_is_not_vacuous():
    mask = read_bmp_mask(MAPS / "map1.bmp")
    assert route_collides_with_mask([[0, 0], [100, 100]], mask)  # the diagonal crosses obstacles


def test_plan_on_a_numpy_mask_is_collision_free():
    mask = np.zeros((40, 40), np.uint8)
    mask[5:40, 18:22] = 1  # a wall from the top with a gap at the bottom
    m = Map.from_array(mask)
    r = pyimoabc.plan(m, start=(2, 30), goal=(38, 30), encoding="free", waypoints=4, seed=1, **FAST)
    assert r.routes, "no route found"
    for route in r.routes:
        assert not route_collides_with_mask(route.waypoints, mask.astype(bool))


SCHEMA = ROOT / "docs" / "route-set.schema.json"


def schema_errors(doc):
    jsonschema = pytest.importorskip("jsonschema")
    schema = json.loads(SCHEMA.read_text())
    jsonschema.Draft202012Validator.check_schema(schema)
    validator = jsonschema.Draft202012Validator(schema)
    return [f"{list(e.path)}: {e.message}" for e in validator.iter_errors(doc)]


def test_to_json_is_a_route_set(result1, map1):
    """One route-set schema for Python and the CLI."""
    data = json.loads(result1.to_json())
    assert schema_errors(data) == []
    assert data["map"].endswith("map1.bmp")
    assert (data["width"], data["height"]) == (map1.width, map1.height)
    assert data["start"] == [0.0, 0.0] and data["goal"] == [100.0, 100.0]
    assert (data["algorithm"], data["seed"]) == ("imoabc", 3)
    # What the schema forbids is caught (the check is not vacuous).
    for spoil in [lambda d: d.pop("routes"), lambda d: d.update(algorithm="ga"),
                  lambda d: d.update(colour="red"), lambda d: d["routes"][0].update(rank=0)]:
        bad = json.loads(result1.to_json())
        spoil(bad)
        assert schema_errors(bad), spoil
    other = pyimoabc.plan(Map.from_array(np.zeros((10, 20), bool)), start=(1, 1), goal=(19, 9),
                          algorithm="abc", seed=None, colony=10, iterations=3)
    data = json.loads(other.to_json())
    assert schema_errors(data) == []
    assert (data["map"], data["start"], data["seed"], data["algorithm"]) == ("array", [1.0, 1.0], 0, "abc")


def test_cli_json_is_the_same_route_set(tmp_path, result1):
    cli = cli_json(tmp_path)
    assert schema_errors(cli) == []
    py = json.loads(result1.to_json())
    assert set(py) - set(cli) == {"history"}  # the one optional key
    assert set(cli) <= set(py)


def test_algorithms_are_documented():
    """Every algorithm the module accepts is named in the docstrings and the schema."""
    schema = json.loads(SCHEMA.read_text())
    assert list(pyimoabc.ALGORITHMS) == schema["properties"]["algorithm"]["enum"]
    for fn in (pyimoabc.plan, pyimoabc.minimize):
        for name in pyimoabc.ALGORITHMS:
            assert f'"{name}"' in fn.__doc__, (fn.__name__, name)
    m = Map.from_array(np.zeros((10, 10), bool))
    for name in pyimoabc.ALGORITHMS:
        assert pyimoabc.plan(m, algorithm=name, colony=10, iterations=2, seed=1).routes


def test_to_json_round_trips(result1):
    data = json.loads(result1.to_json())
    assert data["evaluations"] == result1.evaluations
    assert data["stop_reason"] == "cycles"
    assert len(data["history"]) == FAST["iterations"] + 1
    for got, route in zip(data["routes"], result1.routes):
        assert got == route.to_dict()
        np.testing.assert_array_equal(np.array(got["waypoints"]), route.waypoints)


def test_same_seed_same_result_any_thread_count(map1):
    a = pyimoabc.plan(map1, seed=11, threads=1, **FAST)
    b = pyimoabc.plan(map1, seed=11, threads=2, **FAST)
    c = pyimoabc.plan(map1, seed=11, **FAST)
    assert a.to_json() == b.to_json() == c.to_json()
    d = pyimoabc.plan(map1, seed=12, **FAST)
    assert d.to_json() != a.to_json()


def test_seed_none_is_seed_zero(map1):
    assert pyimoabc.plan(map1, **FAST).to_json() == pyimoabc.plan(map1, seed=0, **FAST).to_json()


def test_other_algorithms_and_options(map1):
    abc = pyimoabc.plan(map1, algorithm="abc", seed=1, **FAST)
    assert len(abc.routes) == 1
    moabc = pyimoabc.plan(map1, algorithm="MOABC", seed=1, safe_distance=2.0, **FAST)
    assert len(moabc.routes) >= 2  # the cap is checked on a real front, not an empty one
    assert all(r.safety <= 2.0 for r in moabc.routes)
    assert max(r.safety for r in moabc.routes) == pytest.approx(2.0)  # map 1 allows more


def test_progress_callback_sees_every_cycle_and_can_stop(map1):
    seen = []

    def watch(p):
        seen.append((p.cycle, p.cycles, p.evaluations, p.best))
        return None if p.cycle < 5 else False

    r = pyimoabc.plan(map1, seed=1, progress=watch, **FAST)
    assert [s[0] for s in seen] == list(range(6))
    assert all(s[1] == FAST["iterations"] for s in seen)
    assert all(set(s[3]) == {"length", "safety"} for s in seen)
    assert r.stop_reason == "observer" and r.cycles == 5


def test_progress_bar_writes_to_stderr(map1, capsys):
    pyimoabc.plan(map1, seed=1, progress=True, colony=10, iterations=3)
    assert "cycle 3/3" in capsys.readouterr().err


def test_progress_callback_exception_propagates(map1):
    class Boom(Exception):
        pass

    def watch(p):
        raise Boom("stop here")

    with pytest.raises(Boom, match="stop here"):
        pyimoabc.plan(map1, seed=1, progress=watch, **FAST)


@pytest.mark.parametrize(
    "kwargs, match",
    [
        (dict(start=(50.0, 50.0)), "inside an obstacle"),
        (dict(goal=(150.0, 50.0)), "outside the map"),
        (dict(start=(1.0, 1.0), goal=(1.0, 1.0)), "same point"),
        (dict(start=(1.0, 2.0, 3.0)), "point"),
        (dict(algorithm="nope"), "unknown algorithm"),
        (dict(encoding="zigzag"), "unknown encoding"),
        (dict(colony=0), "colony"),
        (dict(colony=-3), "colony"),
        (dict(iterations=0), "iterations"),
        (dict(waypoints=0), "waypoints"),
        (dict(safe_distance=-1.0), "safe distance"),
        (dict(threads=0), "threads"),
        (dict(seed=-1), "seed"),
        (dict(progress="yes"), "progress"),
    ],
)
def test_bad_input_is_a_value_error(map1, kwargs, match):
    if "start" in kwargs and kwargs["start"] == (50.0, 50.0) and not map1.contains([50.0, 50.0]):
        pytest.skip("map1 has no obstacle at its centre")
    with pytest.raises(ValueError, match=match):
        pyimoabc.plan(map1, **{**FAST, **kwargs})


def test_the_gil_is_released_while_planning(map1):
    assert ticks_during(lambda: pyimoabc.plan(map1, seed=1, colony=30, iterations=20)) > 0


def cli_json(tmp_path):
    out = tmp_path / "out.json"
    args = ["plan", "maps/map1.bmp", "--seed", "5", "--iterations", "30", "--json", str(out)]
    exe = os.environ.get("IMOABC_CLI")
    if exe:
        cmd = [exe, *args]
    elif shutil.which("cargo") and (ROOT / "Cargo.toml").is_file():
        cmd = ["cargo", "run", "--quiet", "--release", "--bin", "imoabc", "--", *args]
    else:
        pytest.skip("neither IMOABC_CLI nor cargo is available")
    proc = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=1800)
    assert proc.returncode == 0, proc.stderr[-3000:]
    return json.loads(out.read_text())


def test_same_routes_as_the_cli(tmp_path):
    cli = cli_json(tmp_path)
    py = pyimoabc.plan(Map.load(MAPS / "map1.bmp"), seed=5, iterations=30)
    assert cli["evaluations"] == py.evaluations
    assert cli["routes"] == [r.to_dict() for r in py.routes]  # exact: JSON floats round-trip
