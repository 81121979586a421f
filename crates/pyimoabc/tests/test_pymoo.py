"""pymoo interop: minimize() takes a pymoo Problem, the result reads like pymoo's.

pymoo is in the test venv (requirements-test.txt) but not a dependency of pyimoabc."""

import subprocess
import sys

import numpy as np
import pytest

import pyimoabc

# pinned in requirements-test.txt: a missing pymoo fails the suite rather than skipping it
from pymoo.core.problem import ElementwiseProblem, Problem
from pymoo.core.result import Result
from pymoo.problems import get_problem


def test_zdt1_from_pymoo_one_line_change():
    problem = get_problem("zdt1")
    # pymoo: res = minimize(problem, NSGA2(pop_size=100), ("n_eval", 60000), seed=1)
    res = pyimoabc.minimize(problem, evaluations=60000, seed=1)
    pf = problem.pareto_front()
    igd = pyimoabc.igd(pf, res.F)
    assert igd < 0.01, igd  # a swapped column, wrong bounds or lost objective fails this
    assert res.X.shape == (len(res), 30) and res.F.shape == (len(res), 2)
    np.testing.assert_allclose(problem.evaluate(res.X), res.F, rtol=1e-12)
    assert ((res.X >= problem.xl) & (res.X <= problem.xu)).all()
    assert res.G.shape == (len(res), 0) and res.H.shape == (len(res), 0) and (res.CV == 0).all()
    assert res.problem is problem
    # the same search as the Rust ZDT1: pymoo's ZDT1 is the same function
    rust = pyimoabc.minimize(pyimoabc.problems.zdt(1), evaluations=60000, seed=1)
    assert rust.evaluations == res.evaluations
    np.testing.assert_allclose(rust.F, res.F, rtol=1e-9)
    # the hypervolume reference point comes from pymoo's own front: nadir + 10 % of the range
    np.testing.assert_allclose(res.reference_point, [1.1, 1.1])
    assert res.history["hypervolume"][-1] == pytest.approx(pyimoabc.hypervolume(res.F, [1.1, 1.1]))

    pm = res.to_pymoo()
    assert isinstance(pm, Result)
    assert pm.X.shape == res.X.shape and pm.F.shape == res.F.shape
    assert pm.CV.shape == (len(res), 1) and pm.G.shape == (len(res), 0)
    assert len(pm.opt) == len(res)
    np.testing.assert_array_equal(pm.opt.get("F"), res.F)
    assert pm.opt.get("feas").all() and pm.problem is problem and pm.success
    # pymoo's own indicator agrees with ours
    from pymoo.indicators.igd import IGD

    assert IGD(pf)(pm.F) == pytest.approx(igd, rel=1e-9)


class Constrained(Problem):
    """min (x0, x1) on [0, 1]^2 with x0 + x1 >= 1 (g = 1 - x0 - x1 <= 0) and x0 <= 0.8: the
    front is the segment x0 + x1 = 1, x0 in [0, 0.8]; unconstrained, the optimum would be (0, 0)."""

    def __init__(self):
        super().__init__(n_var=2, n_obj=2, n_ieq_constr=2, xl=0.0, xu=1.0)

    def _evaluate(self, X, out, *args, **kwargs):
        out["F"] = X.copy()
        out["G"] = np.column_stack([1.0 - X[:, 0] - X[:, 1], X[:, 0] - 0.8])


class ConstrainedElementwise(ElementwiseProblem):
    """The same problem, evaluated one point at a time."""

    def __init__(self):
        super().__init__(n_var=2, n_obj=2, n_ieq_constr=2, xl=np.zeros(2), xu=np.ones(2))

    def _evaluate(self, x, out, *args, **kwargs):
        out["F"] = x.copy()
        out["G"] = [1.0 - x[0] - x[1], x[0] - 0.8]


@pytest.mark.parametrize("cls", [Constrained, ConstrainedElementwise])
def test_constrained_problem_every_solution_feasible(cls):
    problem = cls()
    res = pyimoabc.minimize(problem, cycles=100, seed=2, reading="one-coordinate")
    assert len(res) > 10 and res.success
    assert (res.CV == 0).all()
    assert res.G.shape == (len(res), 2) and (res.G <= 0).all()
    # independent check with pymoo's own evaluation
    G = problem.evaluate(res.X, return_values_of=["G"])
    assert (G <= 0).all()
    np.testing.assert_array_equal(G, res.G)
    # the constraints were active: solutions sit on x0 + x1 = 1, none beyond x0 = 0.8
    assert np.abs(res.X.sum(axis=1) - 1.0).max() < 0.05 and res.X[:, 0].max() <= 0.8
    assert res.reference_point is None and "hypervolume" not in res.history  # no known front
    pm = res.to_pymoo()
    assert (pm.CV == 0).all() and pm.CV.shape == (len(res), 1) and pm.G.shape == (len(res), 2)
    assert pm.opt.get("feas").all()


def test_bnh_against_pymoos_front():
    problem = get_problem("bnh")  # two constraints, pymoo knows its front
    res = pyimoabc.minimize(problem, evaluations=30000, seed=1)
    assert (res.CV == 0).all() and (res.G <= 0).all()
    pf = problem.pareto_front()
    # scale-free: IGD relative to the front's extent
    extent = np.linalg.norm(pf.max(axis=0) - pf.min(axis=0))
    assert pyimoabc.igd(pf, res.F) / extent < 0.01


def test_equality_constraints_use_pymoos_tolerance():
    class Eq(Problem):
        def __init__(self):
            super().__init__(n_var=1, n_obj=1, n_eq_constr=1, xl=-1.0, xu=1.0)

        def _evaluate(self, X, out, *args, **kwargs):
            out["F"] = X[:, :1] ** 2
            out["H"] = X[:, :1] - 0.5

    res = pyimoabc.minimize(Eq(), algorithm="abc", cycles=200, seed=1)
    assert res.H.shape == (1, 1) and abs(res.H[0, 0]) <= 1e-4  # feasible in pymoo's sense
    pm = res.to_pymoo()
    assert pm.X.shape == (1,) and pm.F.shape == (1,) and pm.CV.shape == (1,)  # pymoo's 1-D single optimum


def test_bad_pymoo_problems():
    class NoBounds(Problem):
        def __init__(self):
            super().__init__(n_var=2, n_obj=2)

    with pytest.raises(ValueError, match="xl"):
        pyimoabc.minimize(NoBounds(), cycles=3)
    with pytest.raises(ValueError, match="omit them"):
        pyimoabc.minimize(get_problem("zdt1"), [[0, 1]] * 30, cycles=3)
    with pytest.raises(ValueError, match="n_obj = 2"):
        pyimoabc.minimize(get_problem("zdt1"), n_objectives=3, cycles=3)


def test_pyimoabc_does_not_import_pymoo():
    code = (
        "import sys, numpy as np, pyimoabc\n"
        "r = pyimoabc.minimize(lambda X: X, [[0, 1]] * 2, 2, cycles=3, vectorized=True)\n"
        "print('pymoo' in sys.modules, r.G is None)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.split() == ["False", "True"]
