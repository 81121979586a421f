"""Smoothness as a third objective and filleted routes."""

import json
import math

import numpy as np
import pytest

import pyimoabc
from pyimoabc import Map

from conftest import MAPS, ROOT, read_bmp_mask, route_collides_with_mask

FAST = dict(colony=30, iterations=25, seed=3)


@pytest.fixture(scope="module")
def map1():
    return Map.load(MAPS / "map1.bmp")


def turning(points):
    """Total absolute heading change, by hand."""
    d = np.diff(np.asarray(points), axis=0)
    d = d[np.hypot(d[:, 0], d[:, 1]) > 1e-12]
    total = 0.0
    for a, b in zip(d[:-1], d[1:]):
        total += abs(math.atan2(a[0] * b[1] - a[1] * b[0], a @ b))
    return total


def distance_to_polyline(p, line):
    """Least distance from point p to the segments of line."""
    a, b = line[:-1], line[1:]
    d = b - a
    t = np.clip(np.einsum("ij,ij->i", p - a, d) / np.maximum(np.einsum("ij,ij->i", d, d), 1e-300), 0, 1)
    return float(np.min(np.hypot(*(a + t[:, None] * d - p).T)))


def test_three_objectives_give_a_three_column_front(map1):
    r = pyimoabc.plan(map1, objectives=("length", "safety", "smoothness"), **FAST)
    assert r.objectives == ("length", "safety", "smoothness")
    f = r.front
    assert f.shape == (len(r), 3) and len(r) > 0
    for route, row in zip(r.routes, f):
        assert row[2] == route.smoothness
        assert route.smoothness == pytest.approx(turning(route.waypoints), abs=1e-9)
    # No route dominates another in (length, -safety, smoothness).
    v = np.column_stack([f[:, 0], -f[:, 1], f[:, 2]])
    for i in range(len(v)):
        dominated = np.all(v <= v[i], axis=1) & np.any(v < v[i], axis=1)
        assert not dominated.any(), i
    # The string form names the same objectives and gives the same plan.
    same = pyimoabc.plan(map1, objectives="length,safety,smoothness", **FAST)
    assert same.to_json() == r.to_json()


def test_two_objectives_stay_the_default(map1):
    r = pyimoabc.plan(map1, **FAST)
    assert r.objectives == ("length", "safety")
    assert r.front.shape[1] == 2
    assert r.min_turn_radius == 0.0
    assert all(route.fillet is None for route in r.routes)
    assert pyimoabc.plan(map1, min_turn_radius=0.0, **FAST).to_json() == r.to_json()


def test_filleted_routes_are_drivable_and_in_the_json(map1, tmp_path):
    mask = read_bmp_mask(MAPS / "map1.bmp")
    r = pyimoabc.plan(map1, min_turn_radius=3.0, **FAST)
    assert r.min_turn_radius == 3.0 and len(r) > 0
    data = json.loads(r.to_json())
    assert data["min_turn_radius"] == 3.0
    for route, jroute in zip(r.routes, data["routes"]):
        f = route.fillet
        assert f is not None and f["length"] == route.length
        assert all(a["radius"] >= 3.0 for a in f["arcs"])
        line = f["polyline"]
        assert line.shape[1] == 2
        assert not route_collides_with_mask(line, mask)
        assert np.array_equal(np.asarray(jroute["fillet"]["polyline"]), line)
        assert route.to_dict()["fillet"]["arcs"] == jroute["fillet"]["arcs"]
        # The middle of every arc is within the tolerance of the sampled polyline.
        for a in f["arcs"]:
            mid = 0.5 * (a["start_angle"] + a["end_angle"])
            p = np.asarray(a["centre"]) + a["radius"] * np.array([math.cos(mid), math.sin(mid)])
            assert distance_to_polyline(p, line) <= f["tolerance"] * (1 + 1e-6)


@pytest.mark.parametrize(
    "kwargs, match",
    [
        (dict(objectives=("length", "speed")), "unknown objective 'speed'"),
        (dict(min_turn_radius=-1.0), "minimum turn radius"),
        (dict(algorithm="abc", objectives="length,safety,smoothness"), "optimises one objective"),
    ],
)
def test_bad_smoothness_settings_are_value_errors(map1, kwargs, match):
    with pytest.raises(ValueError, match=match):
        pyimoabc.plan(map1, **{**FAST, **kwargs})


def test_objectives_of_another_type_are_type_errors(map1):
    with pytest.raises(TypeError, match="objectives must be a string or a sequence"):
        pyimoabc.plan(map1, objectives=3, **FAST)
    with pytest.raises(TypeError, match="an objective is a name or a RouteObjective"):
        pyimoabc.plan(map1, objectives=("length", 3), **FAST)
