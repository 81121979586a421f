"""minimize(..., callback=fn) and result.history."""

import numpy as np
import pytest

import pyimoabc
from pyimoabc import problems

from test_minimize import BOUNDS, zdt1


def collect(stop_at=None):
    """A callback recording what it is shown; returns False at cycle ``stop_at``."""
    seen = []

    def callback(p):
        assert isinstance(p, pyimoabc.MinimizeProgress)
        seen.append(dict(cycle=p.cycle, evaluations=p.evaluations, X=p.X, F=p.F, hypervolume=p.hypervolume, n=len(p)))
        if stop_at is not None and p.cycle >= stop_at:
            return False
        return None  # None (not False) goes on

    return seen, callback


@pytest.mark.parametrize("threads", [None, 1, 2])
def test_callback_stops_a_rust_run_at_cycle_k(threads):
    seen, cb = collect(stop_at=7)
    res = pyimoabc.minimize(problems.zdt(1), cycles=100, seed=3, threads=threads, callback=cb)
    assert res.cycles == 7 and res.stop_reason == "observer"
    assert [s["cycle"] for s in seen] == list(range(8))  # cycle 0 (initialisation) .. 7
    h = res.history
    assert set(h) == {"cycle", "evaluations", "front_size", "hypervolume"}
    assert all(len(v) == 8 for v in h.values())
    np.testing.assert_array_equal(h["cycle"], np.arange(8))
    assert h["evaluations"][-1] == res.evaluations == seen[-1]["evaluations"]
    # the last front shown is the result
    np.testing.assert_array_equal(seen[-1]["F"], res.F)
    np.testing.assert_array_equal(seen[-1]["X"], res.X)


def test_callback_stops_a_python_run_at_cycle_k():
    seen, cb = collect(stop_at=4)
    res = pyimoabc.minimize(zdt1, BOUNDS, 2, cycles=50, seed=1, vectorized=True, callback=cb)
    assert res.cycles == 4 and res.stop_reason == "observer" and len(seen) == 5
    assert len(res.history["cycle"]) == 5
    assert "hypervolume" not in res.history and res.reference_point is None  # no reference point
    assert all(s["hypervolume"] is None for s in seen)


def test_stop_at_cycle_zero():
    res = pyimoabc.minimize(problems.uf(1), cycles=50, callback=lambda p: False)
    assert res.cycles == 0 and res.stop_reason == "observer" and len(res.history["cycle"]) == 1
    assert res.evaluations == res.history["evaluations"][0] > 0


def test_history_is_consistent_with_the_fronts_shown():
    seen, cb = collect()
    res = pyimoabc.minimize(
        problems.zdt(1), cycles=60, seed=2, callback=cb, reading="one-coordinate"
    )
    h = res.history
    assert res.stop_reason == "cycles" and len(seen) == res.cycles + 1 == len(h["cycle"]) == 61
    ev = h["evaluations"]
    assert ev[0] == 100 and (np.diff(ev) > 0).all()  # strictly increasing, one colony first
    assert h["evaluations"].dtype == np.int64 and h["hypervolume"].dtype == np.float64
    np.testing.assert_array_equal(res.reference_point, [1.1, 1.1])
    for s, size, hv, e in zip(seen, h["front_size"], h["hypervolume"], ev):
        assert s["n"] == size == len(s["F"]) == len(s["X"])
        assert s["evaluations"] == e
        assert s["hypervolume"] == hv == pyimoabc.hypervolume(s["F"], [1.1, 1.1])
        # the front shown is feasible and non-dominated, and F belongs to X
        np.testing.assert_array_equal(problems.zdt(1).evaluate(s["X"]), s["F"])
        F = s["F"]
        dominated = [(np.all(F <= f, axis=1) & np.any(F < f, axis=1)).any() for f in F]
        assert not any(dominated)
    assert h["front_size"][-1] == len(res)
    assert h["hypervolume"][-1] == pyimoabc.hypervolume(res.F, [1.1, 1.1])
    # the front enters the reference box after some cycles and its hypervolume grows
    assert h["hypervolume"][0] == 0.0 and h["hypervolume"][-1] > 0.1


def test_history_without_a_callback_and_three_objectives():
    res = pyimoabc.minimize(problems.uf(8), cycles=20, seed=1)
    h = res.history
    assert len(h["cycle"]) == 21 and h["front_size"][-1] == len(res)
    np.testing.assert_array_equal(res.reference_point, [1.1, 1.1, 1.1])
    assert h["hypervolume"][-1] == pyimoabc.hypervolume(res.F, [1.1] * 3)


def test_callback_does_not_change_the_run():
    a = pyimoabc.minimize(problems.zdt(1), cycles=40, seed=5, threads=2)
    b = pyimoabc.minimize(problems.zdt(1), cycles=40, seed=5, threads=1, callback=lambda p: True)
    np.testing.assert_array_equal(a.X, b.X)
    for k in a.history:
        np.testing.assert_array_equal(a.history[k], b.history[k])
    c = pyimoabc.minimize(zdt1, BOUNDS, 2, cycles=40, seed=5, vectorized=True, reference_point=[1.1, 1.1])
    d = pyimoabc.minimize(zdt1, BOUNDS, 2, cycles=40, seed=5, vectorized=True, callback=lambda p: None)
    np.testing.assert_array_equal(c.X, d.X)
    np.testing.assert_array_equal(c.history["front_size"], d.history["front_size"])
    # a Python ZDT1 with the reference point given: the same hypervolumes as the Rust one
    rust = pyimoabc.minimize(problems.zdt(1), cycles=40, seed=5)
    np.testing.assert_allclose(c.history["hypervolume"], rust.history["hypervolume"], rtol=1e-9)


def test_single_objective_history():
    res = pyimoabc.minimize(problems.sphere(5), algorithm="abc", cycles=30, seed=1)
    h = res.history
    assert "hypervolume" not in h and (h["front_size"] == 1).all()
    res = pyimoabc.minimize(problems.sphere(5), algorithm="abc", cycles=30, seed=1, reference_point=[100.0])
    assert res.history["hypervolume"][-1] == pytest.approx(100.0 - res.F[0, 0])
    assert (np.diff(res.history["hypervolume"]) >= 0).all()  # the best-so-far only improves


def test_an_exception_in_the_callback_propagates():
    class Stop(Exception):
        pass

    def boom(p):
        if p.cycle == 3:
            raise Stop("from the callback")

    with pytest.raises(Stop, match="from the callback"):
        pyimoabc.minimize(problems.zdt(1), cycles=20, callback=boom)
    with pytest.raises(Stop):
        pyimoabc.minimize(zdt1, BOUNDS, 2, cycles=20, vectorized=True, callback=boom)


@pytest.mark.parametrize(
    "kwargs, match",
    [
        (dict(callback=42), "callback must be a callable"),
        (dict(reference_point=[1.1]), "reference_point has 1 coordinates"),
        (dict(reference_point=[1.1, np.inf]), "finite"),
    ],
)
def test_bad_callback_or_reference_point(kwargs, match):
    with pytest.raises(ValueError, match=match):
        pyimoabc.minimize(problems.zdt(1), cycles=3, **kwargs)
