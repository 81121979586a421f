"""pymoo interop of :func:`pyimoabc.minimize`, without a dependency on pymoo.

:func:`pyimoabc.minimize` accepts a pymoo ``Problem`` (recognised by duck typing: it has
``n_var``, ``n_obj``, ``xl``, ``xu`` and ``evaluate``) and calls :func:`adapt` to turn it
into a vectorised objective that returns ``(F, CV)``; after the run it calls
:func:`constraints` for pymoo's ``G`` and ``H`` at the solutions. Only
:func:`to_pymoo` imports pymoo (it builds pymoo's own ``Result``).

The violation is pymoo's default constraint violation: the sum of ``max(0, g)`` over the
inequality constraints plus the sum of ``max(0, |h| - 1e-4)`` over the equality
constraints, so "feasible" means what it means in pymoo.
"""

from __future__ import annotations

from typing import Any, Callable, Optional, Tuple

import numpy as np

#: pymoo's default tolerance of an equality constraint (``Individual.default_config()``).
EQ_EPS = 1e-4


def _count(problem: Any, name: str) -> int:
    v = getattr(problem, name, 0)
    return int(v) if v is not None else 0


def _bound(v: Any, n_var: int, name: str) -> np.ndarray:
    if v is None:
        raise ValueError(f"the pymoo problem has no {name}: pyimoabc needs box bounds (xl, xu)")
    if isinstance(v, dict):
        raise ValueError("mixed-variable pymoo problems (dict xl/xu) are not supported")
    a = np.asarray(v, dtype=float)
    try:
        return np.broadcast_to(a, (n_var,)).astype(float)
    except ValueError:
        raise ValueError(f"the pymoo problem's {name} has shape {a.shape}, n_var is {n_var}") from None


def _matrix(v: Any, n: int, k: int) -> np.ndarray:
    """A pymoo output (None, (n,), (n, k)) as an (n, k) float array."""
    if v is None or k == 0:
        return np.zeros((n, k))
    return np.asarray(v, dtype=float).reshape(n, k)


def violation(G: np.ndarray, H: np.ndarray) -> np.ndarray:
    """pymoo's default constraint violation of each row of ``G`` (n, k) and ``H`` (n, l)."""
    cv = np.maximum(0.0, G).sum(axis=1) + np.maximum(0.0, np.abs(H) - EQ_EPS).sum(axis=1)
    return cv.astype(float)


def _evaluate(problem: Any, X: np.ndarray) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
    n = X.shape[0]
    n_obj = int(problem.n_obj)
    n_ieq, n_eq = _count(problem, "n_ieq_constr"), _count(problem, "n_eq_constr")
    out = problem.evaluate(X, return_as_dictionary=True)
    F = _matrix(out.get("F"), n, n_obj)
    G = _matrix(out.get("G"), n, n_ieq)
    H = _matrix(out.get("H"), n, n_eq)
    return F, G, H


def _reference_point(problem: Any, n_obj: int) -> Optional[np.ndarray]:
    """The nadir of the problem's known Pareto front plus 10 % of its range (1.1 for a
    front spanning [0, 1] in every objective), or None when pymoo knows no front."""
    if n_obj < 2 or not callable(getattr(problem, "pareto_front", None)):
        return None
    try:
        pf = problem.pareto_front()
    except Exception:  # a problem without a known front may raise anything
        return None
    if pf is None:
        return None
    pf = np.asarray(pf, dtype=float)
    if pf.ndim != 2 or pf.shape[0] == 0 or pf.shape[1] != n_obj or not np.isfinite(pf).all():
        return None
    nadir, ideal = pf.max(axis=0), pf.min(axis=0)
    span = nadir - ideal
    span = np.where(span > 0, span, np.maximum(1.0, np.abs(nadir)))
    return nadir + 0.1 * span


def adapt(problem: Any) -> Tuple[Callable[[np.ndarray], Tuple[np.ndarray, np.ndarray]], np.ndarray, int, Optional[np.ndarray]]:
    """``(objective, bounds, n_obj, reference_point)`` for a pymoo problem: ``objective(X)``
    maps an (N, D) array to ``(F (N, M), CV (N,))``, ``bounds`` is the (D, 2) box of
    ``xl``, ``xu``, ``reference_point`` the hypervolume's (None without a known front)."""
    n_var, n_obj = int(problem.n_var), int(problem.n_obj)
    if n_var < 1:
        raise ValueError(f"the pymoo problem has n_var = {n_var}; it needs at least one variable")
    if n_obj < 1:
        raise ValueError(f"the pymoo problem has n_obj = {n_obj}; it needs at least one objective")
    bounds = np.column_stack([_bound(problem.xl, n_var, "xl"), _bound(problem.xu, n_var, "xu")])

    def objective(X: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
        F, G, H = _evaluate(problem, X)
        return F, violation(G, H)

    return objective, bounds, n_obj, _reference_point(problem, n_obj)


def constraints(problem: Any, X: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
    """pymoo's ``(G, H)`` at the rows of ``X``: (n, n_ieq_constr) and (n, n_eq_constr)."""
    n = X.shape[0]
    if n == 0:
        return np.zeros((0, _count(problem, "n_ieq_constr"))), np.zeros((0, _count(problem, "n_eq_constr")))
    _, G, H = _evaluate(problem, X)
    return G, H


def to_pymoo(result: Any) -> Any:
    """A :class:`pyimoabc.MinimizeResult` as a ``pymoo.core.result.Result``: ``X``, ``F``,
    ``G``, ``H``, ``CV`` (n, 1) and ``opt`` (a pymoo ``Population``) as pymoo's own
    ``minimize`` fills them (one single-objective solution gives 1-D rows, nothing
    feasible gives None), plus ``problem``, ``exec_time``, ``success`` and ``message``."""
    try:
        from pymoo.core.population import Population
        from pymoo.core.result import Result
    except ImportError:
        raise ImportError("to_pymoo() needs pymoo: pip install pymoo") from None
    X, F = result.X, result.F
    n = X.shape[0]
    G = result.G if result.G is not None else np.zeros((n, 0))
    H = result.H if result.H is not None else np.zeros((n, 0))
    CV = result.CV.reshape(n, 1)
    res = Result()
    res.problem = result.problem
    res.exec_time = result.exec_time
    res.success = result.success
    res.message = f"pyimoabc: {result.evaluations} evaluations, {result.cycles} cycles, stopped by {result.stop_reason}"
    res.data = {"history": result.history}
    if n == 0:
        res.X = res.F = res.G = res.H = res.CV = None
        return res
    pop = Population.new("X", X, "F", F, "G", G, "H", H)
    pop.set("CV", CV)  # FEAS follows from CV
    res.opt = pop
    res.pop = pop
    if F.shape[1] == 1 and n == 1:
        X, F, CV, G, H = X[0], F[0], CV[0], G[0], H[0]
    res.X, res.F, res.CV, res.G, res.H = X, F, CV, G, H
    return res
