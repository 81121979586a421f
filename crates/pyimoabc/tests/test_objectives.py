"""Objectives from Python: the built-in cost over a CostMap, RouteObjective callables
(vectorised and per segment) checked against the built-in integral, determinism on 1 and
2 threads, and every kind of bad objective giving its own error."""

from __future__ import annotations

import numpy as np
import pytest

import pyimoabc
from pyimoabc import CostMap, Map, RouteObjective

from conftest import MAPS

FAST = dict(colony=24, iterations=20, seed=4)


@pytest.fixture(scope="module")
def map1() -> Map:
    return Map.load(MAPS / "map1.bmp")


@pytest.fixture(scope="module")
def cm(map1) -> CostMap:
    return CostMap.inflate(map1, robot_radius=1.0, inflation_radius=8.0, cost_scaling_factor=0.5)


def test_a_cost_plan_reports_the_integral_of_each_route(map1, cm):
    r = pyimoabc.plan(map1, costmap=cm, objectives=("length", "cost"), **FAST)
    assert r.objectives == ("length", "cost") and len(r) >= 5
    f = r.front
    assert f.shape == (len(r), 2)
    for route, row in zip(r.routes, f):
        assert set(route.objectives) == {"length", "cost"}
        assert route.objectives["cost"] == pytest.approx(cm.route_cost(route.waypoints), rel=1e-12)
        assert list(row) == [route.objectives["length"], route.objectives["cost"]]
        assert route.to_dict()["objectives"] == route.objectives
    # No route dominates another.
    for a in f:
        assert not any((b <= a).all() and (b < a).any() for b in f)


def test_python_objectives_that_compute_the_integral_give_one_front_the_built_in_dominates(map1, cm):
    builtin = pyimoabc.plan(map1, costmap=cm, objectives="length,cost", **FAST)
    whole = RouteObjective("mine", lambda route: cm.route_cost(route), costmap=cm)
    per_segment = RouteObjective(
        "mine", lambda a, b: cm.route_cost(np.stack([a, b])), vectorized=False, costmap=cm
    )
    plans = []
    for objective in (whole, per_segment):
        user = pyimoabc.plan(map1, costmap=cm, objectives=["length", objective], **FAST)
        assert user.objectives == ("length", "mine")
        for route in user.routes:
            assert route.objectives["mine"] == pytest.approx(cm.route_cost(route.waypoints), rel=1e-12)
        plans.append(user)
    np.testing.assert_array_equal(plans[0].front, plans[1].front)
    assert [x.waypoints.tolist() for x in plans[0].routes] == [x.waypoints.tolist() for x in plans[1].routes]
    # The built-in cost's front is the same colony's, polished by weighted sums (Python
    # objectives are not polished): each of their routes is matched or beaten by one of it.
    for a in plans[0].front:
        assert any((b <= a).all() for b in builtin.front), a


def exposure(route: np.ndarray) -> float:
    """A smooth exposure field (two Gaussian lamps) integrated along the route by the
    midpoint rule on 8 pieces per segment."""
    lamps = np.array([[30.0, 60.0], [70.0, 35.0]])
    a, b = route[:-1], route[1:]
    t = (np.arange(8) + 0.5) / 8
    p = a[:, None, :] + (b - a)[:, None, :] * t[None, :, None]
    d2 = ((p[:, :, None, :] - lamps[None, None]) ** 2).sum(-1)
    field = np.exp(-d2 / 200.0).sum(-1)
    seg = np.linalg.norm(b - a, axis=1)
    return float((field.mean(1) * seg).sum())


def test_a_python_objective_plans_the_same_on_one_and_two_threads(map1):
    objective = RouteObjective("exposure", exposure)
    one = pyimoabc.plan(map1, objectives=["length", objective], threads=1, **FAST)
    two = pyimoabc.plan(map1, objectives=["length", objective], threads=2, **FAST)
    assert one.to_json() == two.to_json() and len(one) >= 3
    for route in one.routes:
        assert route.objectives["exposure"] == exposure(route.waypoints)


def test_a_maximised_python_objective_is_reported_in_its_own_direction(map1):
    clearance = RouteObjective("clear", lambda r: map1.route_clearance(r), direction="max")
    r = pyimoabc.plan(map1, objectives=["length", clearance], **FAST)
    assert len(r) >= 3
    for route in r.routes:
        assert route.objectives["clear"] == map1.route_clearance(route.waypoints) >= 0
    # Maximised: by rising length the clearance rises too (a front, not a heap).
    f = r.front[np.argsort(r.front[:, 0])]
    assert (np.diff(f[:, 1]) > 0).all(), f


class Boom(Exception):
    pass


def boom(route):
    raise Boom("the objective failed")


@pytest.mark.parametrize(
    "objective, error, match",
    [
        (RouteObjective("boom", boom), Boom, "the objective failed"),
        (RouteObjective("nan", lambda r: float("nan")), ValueError, "'nan': fn\\(route\\) returned NaN"),
        (RouteObjective("inf", lambda r: np.inf), ValueError, "returned inf"),
        (RouteObjective("text", lambda r: "far"), TypeError, "must return a float, got str"),
        (RouteObjective("array", lambda r: r[:, 0]), TypeError, "must return a float, got ndarray"),
        (RouteObjective("flag", lambda r: True), TypeError, "got bool"),
        (RouteObjective("shape", lambda a: 1.0, vectorized=False), TypeError, "positional argument"),
    ],
)
def test_a_failing_objective_stops_the_plan_with_its_error(map1, objective, error, match):
    with pytest.raises(error, match=match):
        pyimoabc.plan(map1, objectives=["length", objective], **FAST)


def test_bad_objective_lists_and_cost_maps_are_refused(map1, cm):
    with pytest.raises(ValueError, match="the cost objective needs a cost map"):
        pyimoabc.plan(map1, objectives="length,cost", **FAST)
    with pytest.raises(ValueError, match="takes 1 to 3 objectives, got 0"):
        pyimoabc.plan(map1, objectives=[], **FAST)
    with pytest.raises(ValueError, match="objective 'length' is given twice"):
        pyimoabc.plan(map1, objectives=["length", "length"], **FAST)
    with pytest.raises(ValueError, match="takes 1 to 3 objectives, got 4"):
        pyimoabc.plan(map1, objectives="length,safety,smoothness,cost", costmap=cm, **FAST)
    with pytest.raises(ValueError, match="objective 'x' is given twice"):
        pyimoabc.plan(map1, objectives=[RouteObjective("x", exposure), RouteObjective("x", exposure)], **FAST)
    small = Map.from_array(np.zeros((10, 10), dtype=bool))
    with pytest.raises(ValueError, match="the cost map is 100 x 100 cells, the map 10 x 10"):
        pyimoabc.plan(small, costmap=cm, objectives="length,cost", **FAST)
    with pytest.raises(ValueError, match="direction must be"):
        RouteObjective("x", exposure, direction="up")
    with pytest.raises(TypeError, match="fn must be callable"):
        RouteObjective("x", 3)
    with pytest.raises(ValueError, match="non-empty word without commas"):
        RouteObjective("a,b", exposure)
