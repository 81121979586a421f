"""Overhead of `pyimoabc.minimize` with a Python objective against the same problem in Rust.

Runs IMOABC (colony 100) on ZDT1 (30 variables) for the same number of cycles and seed
four ways and prints evaluations per second:

- Rust: `minimize(pyimoabc.problems.zdt(1))`, the problem evaluated in Rust without the
  GIL, on all cores and on one thread;
- Python, vectorised: a numpy ZDT1 with `vectorized=True` (one call per colony phase);
- Python, one point per call: the same numpy ZDT1 called on each x.

Usage: python bench/minimize_overhead.py [--cycles 300] [--repeat 3]
"""

from __future__ import annotations

import argparse
import os
import platform
import time

import numpy as np

import pyimoabc


def zdt1(X: np.ndarray) -> np.ndarray:
    f1 = X[:, 0]
    g = 1.0 + 9.0 * X[:, 1:].mean(axis=1)
    return np.column_stack([f1, g * (1.0 - np.sqrt(f1 / g))])


def zdt1_one(x: np.ndarray) -> np.ndarray:
    f1 = x[0]
    g = 1.0 + 9.0 * x[1:].mean()
    return np.array([f1, g * (1.0 - np.sqrt(f1 / g))])


def best_of(repeat: int, run) -> tuple[float, "pyimoabc.MinimizeResult"]:
    best, res = float("inf"), None
    for _ in range(repeat):
        t = time.perf_counter()
        res = run()
        best = min(best, time.perf_counter() - t)
    return best, res


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cycles", type=int, default=300)
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    bounds = np.array([[0.0, 1.0]] * 30)
    rust = pyimoabc.problems.zdt(1)
    ref = rust.pareto_front(1000)
    cases = [
        ("Rust ZDT1, all cores", lambda: pyimoabc.minimize(rust, cycles=args.cycles, seed=1)),
        ("Rust ZDT1, 1 thread", lambda: pyimoabc.minimize(rust, cycles=args.cycles, seed=1, threads=1)),
        ("numpy ZDT1, vectorized=True", lambda: pyimoabc.minimize(zdt1, bounds, 2, cycles=args.cycles, seed=1, vectorized=True)),
        ("numpy ZDT1, one x per call", lambda: pyimoabc.minimize(zdt1_one, bounds, 2, cycles=args.cycles, seed=1)),
    ]
    print(f"pyimoabc {pyimoabc.__version__}, Python {platform.python_version()}, numpy {np.__version__}, "
          f"{os.cpu_count()} cores; IMOABC colony 100, {args.cycles} cycles, seed 1, best of {args.repeat}")
    print(f"{'case':<30} {'evaluations':>12} {'seconds':>9} {'evals/s':>12} {'IGD':>9}")
    for name, run in cases:
        secs, res = best_of(args.repeat, run)
        print(f"{name:<30} {res.evaluations:>12} {secs:>9.3f} {res.evaluations / secs:>12.0f} "
              f"{pyimoabc.igd(ref, res.F):>9.5f}")


if __name__ == "__main__":
    main()
