"""Property tests (hypothesis) over the arguments of Map.from_array, plan and minimize:
whatever a caller passes (wrong dtypes and shapes, NaN, infinities, negative, zero, floats,
None, strings, out-of-range integers), the call returns or raises a Python exception
(ValueError, TypeError, RuntimeError, OverflowError), never crashes the interpreter.

Deterministic for CI (derandomize=True) and fast (about 50 examples a test). Sizes that
would allocate for real (colony 10**9, 10**12) are in test_bad_input.py, each run in a
subprocess so that an abort shows as a failure instead of killing the test run.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

import pyimoabc
from pyimoabc import Map

ALLOWED = (ValueError, TypeError, RuntimeError, OverflowError)

PROPS = settings(
    max_examples=50,
    deadline=None,
    derandomize=True,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture],
)

# Floats a caller may pass: ordinary, huge, tiny, zero, negative, NaN and infinities.
any_float = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from([0.0, -0.0, -1.0, 1e-300, 1e300, math.nan, math.inf, -math.inf]),
)

# Things that are not numbers at all.
junk = st.one_of(st.none(), st.text(max_size=3), st.lists(st.integers(), max_size=3), st.just(object()))


def outcome(call):
    """Runs `call`; returns the result, or the exception if it is one of ALLOWED."""
    try:
        return call()
    except ALLOWED as e:
        return e


# ---- Map.from_array ---------------------------------------------------------------------

mask_dtypes = st.sampled_from(
    [np.bool_, np.uint8, np.int8, np.int32, np.int64, np.uint64, np.float32, np.float64, np.complex128, "U1"]
)


@st.composite
def masks(draw):
    dtype = draw(mask_dtypes)
    shape = draw(hnp.array_shapes(min_dims=0, max_dims=3, min_side=0, max_side=6))
    return draw(hnp.arrays(dtype=dtype, shape=shape))


origins = st.one_of(
    st.none(),
    st.tuples(any_float, any_float),
    st.lists(any_float, min_size=0, max_size=4),
    junk,
)


@PROPS
@given(mask=masks(), resolution=any_float, origin=origins)
def test_from_array_never_crashes(mask, resolution, origin):
    got = outcome(lambda: Map.from_array(mask, resolution=resolution, origin=origin))
    if isinstance(got, Map):
        # It loaded: then it is a real map of the right size.
        assert got.mask.shape == np.shape(mask)
        assert np.isfinite(got.width) and got.width > 0


@PROPS
@given(obj=st.one_of(junk, st.lists(st.lists(st.one_of(st.booleans(), st.integers(), st.floats()), max_size=4), max_size=4)))
def test_from_array_of_python_objects_never_crashes(obj):
    outcome(lambda: Map.from_array(obj))


# ---- plan -------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def small_map():
    mask = np.zeros((8, 8), bool)
    mask[2:6, 3] = True  # a wall with gaps above and below
    return Map.from_array(mask)


# Counts: negative, zero, small, beyond int64, floats, None, junk. Large values that would
# really allocate or run long (10**9, 10**12) are tested in test_bad_input.py.
def counts(small: int):
    return st.one_of(
        st.integers(-3, small),
        st.integers(2**63, 2**70),
        st.integers(-(2**70), -(2**63)),
        any_float,
        junk,
    )


points = st.one_of(
    st.none(),
    st.tuples(any_float, any_float),
    st.tuples(st.floats(-1, 9), st.floats(-1, 9)),
    st.lists(any_float, min_size=0, max_size=3),
    hnp.arrays(np.float64, hnp.array_shapes(max_dims=2, max_side=3)),
    junk,
)


@PROPS
@given(
    colony=counts(12),
    iterations=counts(3),
    waypoints=counts(10),
    start=points,
    goal=points,
    safe_distance=st.one_of(st.none(), any_float),
    algorithm=st.sampled_from(["imoabc", "moabc", "abc", "nsga2", "nope"]),
    preset=st.sampled_from(["guided", "paper", "other"]),
    encoding=st.sampled_from([None, "line", "free", "guided", "zigzag"]),
)
def test_plan_never_crashes(small_map, colony, iterations, waypoints, start, goal, safe_distance, algorithm, preset, encoding):
    got = outcome(
        lambda: pyimoabc.plan(
            small_map,
            start=start,
            goal=goal,
            algorithm=algorithm,
            colony=colony,
            iterations=iterations,
            waypoints=waypoints,
            encoding=encoding,
            safe_distance=safe_distance,
            preset=preset,
            seed=1,
            threads=1,
        )
    )
    if isinstance(got, pyimoabc.PlanResult):
        for route in got.routes:
            assert np.isfinite(route.waypoints).all()
            assert not small_map.route_collides(route.waypoints)


# ---- minimize ---------------------------------------------------------------------------

objective_kinds = st.sampled_from(
    ["ok", "scalar", "too_long", "matrix", "nan", "inf", "none", "text", "raises", "empty"]
)


def objective(kind: str, m: int):
    def f(x):
        if kind == "ok":
            return np.full(m, float(np.sum(x)))
        if kind == "scalar":
            return 1.0
        if kind == "too_long":
            return np.zeros(m + 2)
        if kind == "matrix":
            return np.zeros((m, 3))
        if kind == "nan":
            return np.full(m, np.nan)
        if kind == "inf":
            return np.full(m, np.inf)
        if kind == "none":
            return None
        if kind == "text":
            return "1, 2"
        if kind == "empty":
            return np.zeros(0)
        raise ValueError("the objective gave up")

    return f


bounds_arrays = st.one_of(
    hnp.arrays(
        np.float64,
        st.tuples(st.integers(0, 3), st.sampled_from([1, 2, 3])),
        elements=st.one_of(st.floats(-10, 10), st.sampled_from([math.nan, math.inf, -math.inf])),
    ),
    hnp.arrays(np.float64, hnp.array_shapes(min_dims=0, max_dims=3, max_side=3)),
    st.lists(st.tuples(any_float, any_float), max_size=3),
    junk,
)


@PROPS
@given(
    kind=objective_kinds,
    bounds=bounds_arrays,
    n_objectives=st.one_of(st.integers(-1, 3), st.none(), any_float),
    colony=counts(10),
    cycles=st.one_of(st.integers(-1, 3), st.none(), any_float),
    vectorized=st.booleans(),
)
def test_minimize_never_crashes(kind, bounds, n_objectives, colony, cycles, vectorized):
    m = n_objectives if isinstance(n_objectives, int) and 0 < n_objectives < 4 else 2
    fun = objective(kind, m)
    if vectorized:
        one = fun
        fun = lambda X: np.array([one(x) for x in np.atleast_2d(X)])  # noqa: E731
    outcome(
        lambda: pyimoabc.minimize(
            fun,
            bounds,
            n_objectives,
            colony=colony,
            cycles=cycles,
            seed=1,
            vectorized=vectorized,
            threads=1,
        )
    )
