import numpy as np
import pytest

import pyimoabc
from pyimoabc import problems


@pytest.mark.parametrize("k", range(1, 11))
def test_uf_problems(k):
    p = problems.uf(k)
    m = 3 if k >= 8 else 2
    assert p.name == f"uf{k}" and p.dimension == 30 and p.n_objectives == m
    b = p.bounds
    assert b.shape == (30, 2) and b.dtype == np.float64 and (b[:, 0] < b[:, 1]).all()
    rng = np.random.default_rng(k)
    X = b[:, 0] + rng.random((7, 30)) * (b[:, 1] - b[:, 0])
    F = p.evaluate(X)
    assert F.shape == (7, m) and F.dtype == np.float64 and np.isfinite(F).all()
    np.testing.assert_array_equal(p.evaluate(X[0]), F[0])
    front = p.pareto_front(200)
    assert front.ndim == 2 and front.shape[1] == m and len(front) > 0


def test_uf_dimension_and_errors():
    assert problems.uf(1, dim=10).dimension == 10
    with pytest.raises(ValueError):
        problems.uf(0)
    with pytest.raises(ValueError):
        problems.uf(11)
    with pytest.raises(ValueError):
        problems.uf(1, dim=1)
    with pytest.raises(ValueError, match="X must have shape"):
        problems.uf(1).evaluate(np.zeros((3, 29)))
    with pytest.raises(ValueError, match="unknown test problem"):
        problems.problem("uf99")


@pytest.mark.parametrize("k, dim", [(1, 30), (2, 30), (3, 30), (4, 10), (6, 10)])
def test_zdt_problems(k, dim):
    p = problems.zdt(k)
    assert p.name == f"zdt{k}" and p.dimension == dim and p.n_objectives == 2
    assert problems.problem(f"ZDT{k}").dimension == dim
    assert problems.zdt(k, dim=5).dimension == 5


def test_zdt1_matches_the_formula():
    p = problems.zdt(1)
    X = np.random.default_rng(0).random((50, 30))
    f1 = X[:, 0]
    g = 1 + 9 * X[:, 1:].sum(axis=1) / 29
    np.testing.assert_allclose(p.evaluate(X), np.column_stack([f1, g * (1 - np.sqrt(f1 / g))]), rtol=1e-12)
    front = p.pareto_front(101)
    np.testing.assert_allclose(front[:, 1], 1 - np.sqrt(front[:, 0]), atol=1e-12)


def test_single_objective_problems():
    for p in (problems.sphere(5), problems.rastrigin(5), problems.rosenbrock(5), problems.problem("sphere")):
        assert p.n_objectives == 1
        assert p.pareto_front(10).shape == (1, 1)
    assert problems.sphere(3).evaluate(np.zeros(3)).tolist() == [0.0]
    assert "TestProblem" in repr(problems.sphere(3))


def test_indicators():
    ref = np.array([[0.0, 1.0], [1.0, 0.0]])
    assert pyimoabc.igd(ref, ref) == 0.0
    assert pyimoabc.igd(ref, [[0.0, 1.0]]) == pytest.approx(np.sqrt(2) / 2)
    assert pyimoabc.gd(ref, [[0.0, 1.0]]) == 0.0
    hv = pyimoabc.hypervolume([[0.0, 1.0], [0.5, 0.5], [1.0, 0.0]], [1.1, 1.1])
    assert hv == pytest.approx(0.46)
    assert pyimoabc.spacing([[0, 2], [1, 1], [2, 0]]) == pytest.approx(0.0)
    with pytest.raises(ValueError, match="objectives"):
        pyimoabc.igd(ref, [[0.0, 1.0, 2.0]])
    with pytest.raises(ValueError):
        pyimoabc.hypervolume([[0.0, 1.0]], [1.0, np.inf])
    with pytest.raises(ValueError, match=r"\(n, k\)"):
        pyimoabc.igd(ref, [1.0, 2.0])
