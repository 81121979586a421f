"""Wall-time speed-up of `pyimoabc.sweep.run(backend="ray")` over `backend="local"`.

Runs the grid (default: `bench/sweep_grid.json`, 14 jobs of a few seconds: UF1-UF5 x 2
seeds at 4,000,000 evaluations and 4 plans on maps/map2.bmp of 3,000 iterations) `--repeat`
times, local and Ray side by side in one session, checks that both give the same results
and prints each time and the medians. Ray runs on a local instance of `--workers` CPUs
started once before the first measurement (its ~5 s start-up is not in the Ray times; the
command line's end-to-end times, start-up included, are in the README).

Usage, from the repository root:
    python crates/pyimoabc/bench/sweep_speedup.py [--grid GRID.json] [--repeat 3] [--workers 2]
        [--worker-niceness 0]
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import time
from pathlib import Path

from pyimoabc import sweep


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--grid", default=str(Path(__file__).with_name("sweep_grid.json")))
    p.add_argument("--repeat", type=int, default=3)
    p.add_argument("--workers", type=int, default=2)
    p.add_argument(
        "--worker-niceness", type=int, default=None,
        help="Ray's worker niceness (RAY_worker_niceness; Ray's default 15 lets any other "
        "process on a shared machine go first, the local backend runs at the caller's 0)",
    )
    a = p.parse_args()
    if a.worker_niceness is not None:
        os.environ["RAY_worker_niceness"] = str(a.worker_niceness)
    jobs = sweep.expand(json.loads(Path(a.grid).read_text()))
    import ray

    ray.init(num_cpus=a.workers, include_dashboard=False, log_to_driver=False)
    nice = os.environ.get("RAY_worker_niceness", "15 (Ray's default)")
    print(f"{len(jobs)} jobs, {os.cpu_count()} cores, Ray {ray.__version__} with {a.workers} CPUs, worker niceness {nice}")
    times = {"local": [], "ray": []}
    reference = None
    for r in range(a.repeat):
        for backend in ("local", "ray"):
            load = os.getloadavg()[0]
            t = time.perf_counter()
            results = sweep.run(jobs, backend=backend, progress=False)
            dt = time.perf_counter() - t
            times[backend].append(dt)
            if reference is None:
                reference = results
            assert results == reference, "backends disagree"
            assert not any("error" in x for x in results), [x for x in results if "error" in x]
            print(f"run {r + 1} {backend:5s} {dt:7.2f} s   (load average before: {load:.2f})", flush=True)
    ray.shutdown()
    lm, rm = statistics.median(times["local"]), statistics.median(times["ray"])
    print(f"median local {lm:.2f} s, ray {rm:.2f} s: speed-up {lm / rm:.2f}x")
    print("per-run speed-ups:", ", ".join(f"{l / r:.2f}x" for l, r in zip(times["local"], times["ray"])))


if __name__ == "__main__":
    main()
