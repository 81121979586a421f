"""Benchmark problems implemented in Rust, for benchmarking optimizers from Python.

Each function returns a :class:`~pyimoabc.TestProblem` with ``bounds`` (a (D, 2) array), a
vectorised ``evaluate(X: (N, D)) -> (N, M)`` and ``pareto_front(n)`` (the reference set
of :func:`pyimoabc.igd`). Pass one to :func:`pyimoabc.minimize` as ``fun`` to optimise it
entirely in Rust::

    import pyimoabc
    p = pyimoabc.problems.zdt(1)
    res = pyimoabc.minimize(p, cycles=100, seed=1)
    print(pyimoabc.igd(p.pareto_front(1000), res.F))
"""

from ._pyimoabc import TestProblem, problem, rastrigin, rosenbrock, sphere, uf, zdt

__all__ = ["TestProblem", "problem", "rastrigin", "rosenbrock", "sphere", "uf", "zdt"]
