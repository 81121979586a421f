import os
import signal
import sys
import threading
import time

import numpy as np
import pytest

import pyimoabc
from pyimoabc import problems

from conftest import ticks_during


def zdt1(X):
    """ZDT1, vectorised: X (N, D) -> F (N, 2)."""
    f1 = X[:, 0]
    g = 1.0 + 9.0 * X[:, 1:].mean(axis=1)
    return np.column_stack([f1, g * (1.0 - np.sqrt(f1 / g))])


def zdt1_one(x):
    return zdt1(x[None, :])[0]


BOUNDS = np.array([[0.0, 1.0]] * 30)


def test_python_zdt1_reaches_an_igd_threshold():
    res = pyimoabc.minimize(zdt1, BOUNDS, 2, cycles=300, seed=1, vectorized=True)
    ref = problems.zdt(1).pareto_front(1000)
    igd = pyimoabc.igd(ref, res.F)
    assert igd < 0.01, igd
    assert res.X.shape == (len(res), 30) and res.X.dtype == np.float64
    assert res.F.shape == (len(res), 2) and res.CV.shape == (len(res),)
    assert (res.CV == 0).all() and res.success
    np.testing.assert_allclose(zdt1(res.X), res.F)
    assert ((res.X >= 0) & (res.X <= 1)).all()
    assert res.membership.sum() == pytest.approx(1.0)
    assert res.membership[0] == res.membership.max()
    assert res.archive_F.shape[1] == 2 and res.archive_X.shape[1] == 30
    assert res.archive_CV.shape == (res.archive_F.shape[0],)
    assert res.stop_reason == "cycles" and res.cycles == 300


def test_python_objective_equals_the_rust_problem_for_the_same_seed():
    py = pyimoabc.minimize(zdt1, BOUNDS, 2, cycles=20, seed=4, vectorized=True)
    one = pyimoabc.minimize(zdt1_one, BOUNDS, 2, cycles=20, seed=4)
    rust = pyimoabc.minimize(problems.zdt(1), cycles=20, seed=4)
    # the same algorithm, seed and objective values (up to the last bit of numpy's
    # arithmetic) give the same search
    assert py.evaluations == one.evaluations == rust.evaluations
    np.testing.assert_allclose(py.F, one.F, rtol=1e-12)
    np.testing.assert_allclose(py.F, rust.F, rtol=1e-9)


def test_vectorized_is_called_once_per_colony_phase():
    calls = []

    def f(X):
        calls.append(X.shape)
        return zdt1(X)

    res = pyimoabc.minimize(f, BOUNDS, 2, colony=20, cycles=3, seed=1, vectorized=True)
    assert all(len(s) == 2 and s[1] == 30 for s in calls)
    assert sum(s[0] for s in calls) == res.evaluations
    assert len(calls) < res.evaluations / 5  # batches, not single points


def test_determinism_and_default_seed():
    a = pyimoabc.minimize(zdt1, BOUNDS, 2, cycles=10, vectorized=True)
    b = pyimoabc.minimize(zdt1, BOUNDS, 2, cycles=10, seed=0, vectorized=True)
    c = pyimoabc.minimize(zdt1, BOUNDS, 2, cycles=10, seed=1, vectorized=True)
    np.testing.assert_array_equal(a.X, b.X)
    assert not np.array_equal(a.X, c.X)


def test_rust_problem_same_result_any_thread_count():
    p = problems.zdt(1)
    a = pyimoabc.minimize(p, cycles=30, seed=2, threads=1)
    b = pyimoabc.minimize(p, cycles=30, seed=2, threads=2)
    c = pyimoabc.minimize(p, p.bounds, 2, cycles=30, seed=2)
    np.testing.assert_array_equal(a.X, b.X)
    np.testing.assert_array_equal(a.X, c.X)
    np.testing.assert_array_equal(a.F, p.evaluate(a.X))


def test_evaluation_budget():
    res = pyimoabc.minimize(zdt1, BOUNDS, 2, evaluations=1234, vectorized=True)
    assert res.evaluations <= 1234 and res.stop_reason == "evaluations"
    res = pyimoabc.minimize(zdt1, BOUNDS, 2, cycles=2, evaluations=10**6, vectorized=True)
    assert res.stop_reason == "cycles"


def test_constraints_through_a_violation_return():
    # minimise (x, y) on [0, 1]^2 subject to x + y >= 1: the front is x + y = 1
    def f(X):
        return X, np.maximum(0.0, 1.0 - X.sum(axis=1))

    # (constraint handling, not a reading's convergence, is tested: the one-coordinate
    # reading gets within 0.01 of the front here, the anytime default within 0.045)
    res = pyimoabc.minimize(
        f, [[0, 1], [0, 1]], 2, cycles=60, seed=1, vectorized=True, reading="one-coordinate"
    )
    assert len(res) > 5
    assert (res.X.sum(axis=1) >= 1.0 - 1e-12).all()
    assert np.abs(res.X.sum(axis=1) - 1.0).max() < 0.05

    def g(x):
        return x, max(0.0, 1.0 - x.sum())

    res = pyimoabc.minimize(g, [[0, 1], [0, 1]], 2, cycles=20, seed=1)
    assert (res.X.sum(axis=1) >= 1.0 - 1e-12).all()


def test_single_objective_scalar_return():
    res = pyimoabc.minimize(lambda x: float((x**2).sum()), [[-5, 5]] * 3, 1, algorithm="abc", cycles=200, seed=1)
    assert res.F.shape == (1, 1) and res.F[0, 0] < 1e-3
    res = pyimoabc.minimize(lambda X: (X**2).sum(axis=1), [[-5, 5]] * 3, 1, algorithm="abc", cycles=50, vectorized=True)
    assert res.F.shape == (1, 1)
    # one objective with a violation
    res = pyimoabc.minimize(lambda x: (x[0], max(0.0, 1 - x[0])), [[0, 5]], 1, algorithm="abc", cycles=50)
    assert res.X[0, 0] >= 1.0 and res.F[0, 0] == pytest.approx(1.0, abs=1e-3)


def test_exception_in_the_objective_propagates_unchanged():
    class MyError(Exception):
        pass

    raised = []

    def f(X):
        e = MyError("from the objective")
        raised.append(e)
        raise e

    with pytest.raises(MyError) as info:
        pyimoabc.minimize(f, BOUNDS, 2, cycles=5, vectorized=True)
    assert info.value is raised[0]
    assert info.traceback[-1].name == "f"  # the traceback points into the objective

    calls = [0]

    def later(x):
        calls[0] += 1
        if calls[0] == 50:
            raise KeyError("fifty")
        return zdt1_one(x)

    with pytest.raises(KeyError, match="fifty"):
        pyimoabc.minimize(later, BOUNDS, 2, cycles=5)


@pytest.mark.parametrize(
    "fun, kwargs, match",
    [
        (zdt1, dict(bounds=[[0, 1, 2]] * 3, n_objectives=2), r"\(n, 2\)"),
        (zdt1, dict(bounds=[[1, 0]] * 3, n_objectives=2), "inverted"),
        (zdt1, dict(bounds=[[0, np.nan]] * 3, n_objectives=2), "not finite"),
        (zdt1, dict(bounds=np.zeros((0, 2)), n_objectives=2), "at least one"),
        (zdt1, dict(bounds=None, n_objectives=2), "bounds are required"),
        (zdt1, dict(bounds=BOUNDS), "n_objectives is required"),
        (zdt1, dict(bounds=BOUNDS, n_objectives=0), "n_objectives"),
        (zdt1, dict(bounds=BOUNDS, n_objectives=3, vectorized=True), r"must return shape \(\d+, 3\)"),
        (zdt1_one, dict(bounds=BOUNDS, n_objectives=3), "returned 2 values"),
        (lambda x: [np.nan, 1.0], dict(bounds=BOUNDS, n_objectives=2), "NaN"),
        (lambda x: ([0.0, 1.0], -1.0), dict(bounds=BOUNDS, n_objectives=2), "violation"),
        (lambda x: "abc", dict(bounds=BOUNDS, n_objectives=2), "objective"),
        (zdt1, dict(bounds=BOUNDS, n_objectives=2, colony=0), "colony"),
        (zdt1, dict(bounds=BOUNDS, n_objectives=2, cycles=0), "cycles"),
        (zdt1, dict(bounds=BOUNDS, n_objectives=2, algorithm="nsga9"), "unknown algorithm"),
        (zdt1, dict(bounds=BOUNDS, n_objectives=2, seed=-5), "seed"),
        (42, dict(bounds=BOUNDS, n_objectives=2), "callable"),
        (problems.zdt(1), dict(n_objectives=3), "objectives"),
        (problems.zdt(1), dict(bounds=[[0, 2]] * 30), "bounds differ"),
        (problems.zdt(1), dict(threads=0), "threads"),
    ],
)
def test_bad_input_is_a_value_error(fun, kwargs, match):
    kwargs = {"cycles": 3, **kwargs}
    with pytest.raises(ValueError, match=match):
        pyimoabc.minimize(fun, **kwargs)


def test_the_gil_probe_tells_held_from_released():
    """The instrument of the GIL tests: a pure-Python loop (GIL held) gives no tick at all,
    sleeping (GIL released) gives ticks."""

    def busy():
        deadline = time.perf_counter() + 0.05
        while time.perf_counter() < deadline:
            pass

    assert ticks_during(busy) == 0
    assert ticks_during(lambda: time.sleep(0.05)) > 0


def test_the_gil_is_released_for_rust_problems():
    assert ticks_during(lambda: pyimoabc.minimize(problems.uf(1), cycles=200, seed=1)) > 0
    X = np.random.default_rng(0).random((20000, 30))
    assert ticks_during(lambda: problems.uf(1).evaluate(X)) > 0


def test_python_objective_may_use_threads_itself():
    # the objective runs on the calling thread; other Python threads keep running
    res = pyimoabc.minimize(zdt1, BOUNDS, 2, cycles=5, vectorized=True, threads=None)
    assert res.evaluations > 0


def _long_run(which, cycles):
    if which == "rust":
        pyimoabc.minimize(problems.uf(1), cycles=cycles)
    elif which == "python":
        pyimoabc.minimize(zdt1, BOUNDS, 2, cycles=cycles, vectorized=True)
    else:
        m = pyimoabc.Map.from_array(np.zeros((50, 50), bool))
        # the paper preset runs every iteration (a guided plan would stop early once its
        # archive stops improving)
        pyimoabc.plan(m, iterations=cycles, preset="paper")


@pytest.mark.skipif(sys.platform == "win32", reason="SIGINT delivery differs on Windows")
@pytest.mark.parametrize("which", ["rust", "python", "plan"])
def test_ctrl_c_interrupts_a_long_run(which):
    """SIGINT sent while a long run is under way ends it with KeyboardInterrupt.

    No tight timer and no way to hang: the signal goes out only once the run has started
    (an event set just before the call, then a pause) and is repeated every half second
    until the run has stopped, so a signal that lands before the run listens cannot leave
    it running; the run itself is sized from a measured 20-cycle baseline to last about a
    minute uninterrupted, so a run that ignores Ctrl-C fails the test instead of hanging
    CI. Stopping must follow the last signal sent within 50 times the baseline plus 5 s."""
    started = time.perf_counter()
    _long_run(which, 20)
    baseline = max(time.perf_counter() - started, 1e-4)
    cycles = min(10**7, max(1000, int(20 * 60.0 / baseline)))
    entered, stopped = threading.Event(), threading.Event()
    sent = []

    def interrupt():
        entered.wait()
        time.sleep(0.2)
        while not stopped.is_set() and len(sent) < 240:
            sent.append(time.perf_counter())
            os.kill(os.getpid(), signal.SIGINT)
            stopped.wait(0.5)

    # Python raises KeyboardInterrupt only where SIGINT has its default handler, which it
    # does not install when it starts with SIGINT ignored (a job run in the background by
    # a non-interactive shell, as CI may do): install it for this test.
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    signaller = threading.Thread(target=interrupt, daemon=True)
    signaller.start()
    finished = False
    try:
        try:
            entered.set()
            _long_run(which, cycles)
            finished = True
        except KeyboardInterrupt:
            pass
        caught = time.perf_counter()
        stopped.set()
        # A signal sent just as the run stopped may still arrive: take it here, not in
        # pytest.
        while True:
            try:
                signaller.join()
                time.sleep(0.05)
                break
            except KeyboardInterrupt:
                continue
    finally:
        stopped.set()
        signal.signal(signal.SIGINT, previous)
    assert not finished, f"a run of {cycles} cycles ignored Ctrl-C ({len(sent)} signals)"
    # The interrupt came from our signals, sent while the run was under way ...
    assert sent and sent[0] <= caught
    last = max(t for t in sent if t <= caught)
    # ... and ended it within a few cycles of the last one: a bound of 50 times the
    # 20-cycle baseline (1,000 cycles) plus 5 s for a loaded machine.
    assert caught - last < 50 * baseline + 5.0


def test_the_anytime_reading_is_the_default_and_readings_are_chosen_by_name():
    runs = {
        r: pyimoabc.minimize(problems.zdt(1), evaluations=30000, seed=21, reading=r)
        for r in ("anytime", "one-coordinate", "paper")
    }
    default = pyimoabc.minimize(problems.zdt(1), evaluations=30000, seed=21)
    np.testing.assert_array_equal(default.F, runs["anytime"].F)
    assert all(res.evaluations <= 30000 for res in runs.values())
    ref = problems.zdt(1).pareto_front(1000)
    igd = {r: pyimoabc.igd(ref, res.F) for r, res in runs.items()}
    # docs/uf-results.md, 5-seed means at 30k: anytime 3.9e-3, one-coordinate 6.1e-2
    assert igd["anytime"] < 0.5 * igd["one-coordinate"], igd
    assert igd["anytime"] < 0.01, igd
    with pytest.raises(ValueError, match="reading"):
        pyimoabc.minimize(problems.zdt(1), evaluations=1000, reading="bogus")
