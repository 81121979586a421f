"""Evaluations per second of a (length, X) plan on map 1 with its R 1 I 8 K 0.5 cost map,
X being the built-in cost, a vectorised Python objective computing the same integral, or a
per-segment one: the per-call overhead of Python objectives.

    target/venv-test/bin/python crates/pyimoabc/bench/route_objective_overhead.py
"""

from __future__ import annotations

import statistics
import time
from pathlib import Path

import numpy as np

import pyimoabc
from pyimoabc import CostMap, Map, RouteObjective

ROOT = Path(__file__).resolve().parents[3]


def main() -> None:
    m = Map.load(ROOT / "maps" / "map1.bmp")
    cm = CostMap.inflate(m, robot_radius=1.0, inflation_radius=8.0, cost_scaling_factor=0.5)
    variants = {
        "built-in cost": "cost",
        "Python, vectorised": RouteObjective("cost2", lambda r: cm.route_cost(r), costmap=cm),
        "Python, per segment": RouteObjective(
            "cost2", lambda a, b: cm.route_cost(np.stack([a, b])), vectorized=False, costmap=cm
        ),
    }
    print("| objective | threads | evaluations | median s | evaluations / s |")
    print("|---|---:|---:|---:|---:|")
    for threads in (1, 2):
        for name, objective in variants.items():
            times, evaluations = [], 0
            for seed in (1, 2, 3):
                t = time.perf_counter()
                r = pyimoabc.plan(
                    m, costmap=cm, objectives=["length", objective], seed=seed,
                    iterations=30, patience=0, threads=threads,
                )
                times.append(time.perf_counter() - t)
                evaluations = r.evaluations
            s = statistics.median(times)
            print(f"| {name} | {threads} | {evaluations} | {s:.3f} | {evaluations / s:,.0f} |")


if __name__ == "__main__":
    main()
