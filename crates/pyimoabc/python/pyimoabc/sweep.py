"""Experiment sweeps: many UF runs or plans, one after another or on a Ray cluster.

A *job* is a dict of plain JSON values. Two tasks exist:

- ``{"task": "uf", "problem": "uf1", "algorithm": "imoabc", "seed": 1,
  "evaluations": 300000}`` runs :func:`pyimoabc.minimize` on a test problem (any name
  :func:`pyimoabc.problems.problem` knows; optional keys ``cycles``, ``colony``,
  ``archive_capacity``, ``dim`` for UF/ZDT, ``front_points`` = 1000) and returns
  ``{"igd", "hypervolume", "evaluations", "cycles", "stop_reason", "front"}``: IGD
  against ``front_points`` points of the true front, hypervolume with the reference
  point 1.1 in every objective (both as ``imoabc uf``), the front as a list of rows;
- ``{"task": "plan", "map": PATH, "start": [x, y], "goal": [x, y], "algorithm":
  "imoabc", "seed": 1}`` runs :func:`pyimoabc.plan` (optional keys: every ``plan``
  argument -- ``colony``, ``iterations``, ``waypoints``, ``encoding``,
  ``safe_distance``, ``preset``, ``patience`` -- and ``Map.load``'s ``threshold``,
  ``resolution``, ``origin``) and returns ``{"routes": [{"rank", "waypoints", "length",
  "safety", "membership"}], "front", "evaluations", "cycles", "stop_reason"}``.

Any job may carry a free ``"tag"``. Unknown keys are an error (a typo would otherwise
run with a default). Every job runs single-threaded and is a pure function of its dict,
so :func:`run` returns the same results (``==``) for every backend and any number of
workers, in job order. A job that fails gives ``{"error": "Type: message"}`` in its place
and the others go on.

Maps travel by content: the driver reads each map file (and a ROS YAML's image) once and
ships the bytes; a worker loads them from a private temporary folder, so workers need not
see the driver's files.

``backend="ray"`` needs Ray (``pip install "pyimoabc[ray]"``); it is imported only
then. Without ``address`` and without a running Ray connection, :func:`run` starts a
local Ray instance (``ray.init()``), which stays up for later calls in the process.
``address="auto"`` joins the cluster started on this machine with ``ray start --head``;
``"HOST:6379"`` or ``"ray://HOST:10001"`` a remote one. Every node needs pyimoabc
installed in the Python that Ray runs.

The command line runs a grid and writes one JSON line per job::

    python -m pyimoabc.sweep GRID.json --backend ray [--address ADDR] [--workers N] --out FILE.jsonl

``GRID.json`` holds a job with lists for the Cartesian product (or a list of such grids):
``{"task": "uf", "problem": ["uf1", "uf2"], "seed": [1, 2, 3], "evaluations": 20000}``.
A point key (``start``, ``goal``, ``origin``) holding two numbers is one value; a list of
points is an axis. Each line is ``{"job": JOB, ...result, "seconds": S}`` or
``{"job": JOB, "error": "...", "seconds": S}``, written as jobs finish. Run it again to
resume: jobs already in FILE (matched by their dict) are skipped; ``--retry-errors`` runs
the failed ones again.
"""

from __future__ import annotations

import argparse
import collections
import hashlib
import itertools
import json
import math
import os
import re
import sys
import tempfile
import time
from pathlib import Path
from typing import Any, Callable, Dict, Iterable, Iterator, List, Optional, Tuple, Union

import numpy as np

__all__ = ["BACKENDS", "UF_REFERENCE", "expand", "key", "main", "read_results", "run", "run_job"]

#: The backends of :func:`run`.
BACKENDS = ("local", "ray")

_COMMON_KEYS = ("task", "algorithm", "seed", "colony", "tag")
_UF_KEYS = frozenset(_COMMON_KEYS + ("problem", "evaluations", "cycles", "archive_capacity", "dim", "front_points"))
_PLAN_ARGS = ("start", "goal", "algorithm", "seed", "colony", "iterations", "waypoints", "encoding",
              "safe_distance", "preset", "patience")
_LOAD_ARGS = ("threshold", "resolution", "origin")
_PLAN_KEYS = frozenset(_COMMON_KEYS + ("map",) + _PLAN_ARGS + _LOAD_ARGS)
_KEYS = {"uf": _UF_KEYS, "plan": _PLAN_KEYS}
_POINT_KEYS = frozenset({"start", "goal", "origin"})

#: The hypervolume reference point coordinate of UF jobs (``imoabc uf``'s convention).
UF_REFERENCE = 1.1

_ProgressArg = Union[bool, None, Callable[[int, int, int, Dict[str, Any]], Any]]


# ---------------------------------------------------------------------------- jobs


def _check(job: Any) -> str:
    """The job's task, after checking its keys (ValueError otherwise)."""
    if not isinstance(job, dict):
        raise ValueError(f"a job must be a dict, got {type(job).__name__}")
    task = job.get("task")
    if not isinstance(task, str) or task not in _KEYS:
        raise ValueError(f"unknown task {task!r}; a job's \"task\" is \"uf\" or \"plan\"")
    unknown = sorted(set(job) - _KEYS[task])
    if unknown:
        raise ValueError(f"unknown key(s) {unknown} in a {task} job; known: {sorted(_KEYS[task])}")
    need = "problem" if task == "uf" else "map"
    if need not in job:
        raise ValueError(f"a {task} job needs \"{need}\"")
    return task


def key(job: Dict[str, Any]) -> str:
    """The canonical JSON text of a job: how a sweep file matches jobs on resume."""
    return json.dumps(job, sort_keys=True, separators=(",", ":"))


def _jsonable(v: Any) -> Any:
    """``v`` as plain JSON values: lists, dicts, ints, floats (non-finite ones as None),
    strings, bools, None."""
    if isinstance(v, dict):
        return {str(k): _jsonable(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [_jsonable(x) for x in v]
    if isinstance(v, np.ndarray):
        return _jsonable(v.tolist())
    if isinstance(v, (bool, np.bool_)):
        return bool(v)
    if isinstance(v, (int, np.integer)):
        return int(v)
    if isinstance(v, (float, np.floating)):
        f = float(v)
        return f if math.isfinite(f) else None
    return v


def _test_problem(job: Dict[str, Any]):
    from . import problems

    name = str(job["problem"]).strip().lower()
    dim = job.get("dim")
    if dim is None:
        return problems.problem(name)
    m = re.fullmatch(r"(uf|zdt)(\d+)", name)
    if not m:
        raise ValueError(f"\"dim\" applies to the uf and zdt problems only, not {name!r}")
    make = problems.uf if m.group(1) == "uf" else problems.zdt
    return make(int(m.group(2)), dim)


def _run_uf(job: Dict[str, Any]) -> Dict[str, Any]:
    from . import hypervolume, igd, minimize

    p = _test_problem(job)
    kwargs = {k: job[k] for k in ("algorithm", "seed", "colony", "evaluations", "cycles", "archive_capacity") if k in job}
    res = minimize(p, threads=1, **kwargs)
    F = res.F
    reference = p.pareto_front(job.get("front_points", 1000))
    hv = hypervolume(F, [UF_REFERENCE] * p.n_objectives) if p.n_objectives >= 2 else None
    return {
        "igd": igd(reference, F),
        "hypervolume": hv,
        "evaluations": res.evaluations,
        "cycles": res.cycles,
        "stop_reason": res.stop_reason,
        "front": F.tolist(),
    }


def _run_plan(job: Dict[str, Any], payload: Dict[str, Any]) -> Dict[str, Any]:
    from . import plan

    m = _load_map(payload, {k: job[k] for k in _LOAD_ARGS if k in job})
    kwargs = {k: job[k] for k in _PLAN_ARGS if k in job}
    res = plan(m, threads=1, progress=False, **kwargs)
    return {
        "routes": [r.to_dict() for r in res.routes],
        "front": res.front.tolist(),
        "evaluations": res.evaluations,
        "cycles": res.cycles,
        "stop_reason": res.stop_reason,
    }


def run_job(job: Dict[str, Any], map_payload: Optional[Dict[str, Any]] = None) -> Dict[str, Any]:
    """Runs one job in this process, single-threaded, and returns its result as plain JSON
    values. A plan job's map is read from its path unless ``map_payload`` (what the
    driver shipped) is given. Raises the job's exception (ValueError for a bad job)."""
    task = _check(job)
    if task == "uf":
        return _jsonable(_run_uf(job))
    payload = map_payload if map_payload is not None else _read_map(job["map"])
    return _jsonable(_run_plan(job, payload))


def _error(e: BaseException) -> Dict[str, Any]:
    return {"error": f"{type(e).__name__}: {e}"}


def _execute(job: Dict[str, Any], map_payload: Optional[Dict[str, Any]]) -> Tuple[Dict[str, Any], float]:
    """A job's result (or its error) and its wall seconds: what a worker sends back."""
    started = time.perf_counter()
    try:
        result = run_job(job, map_payload)
    except Exception as e:  # one failing job must not stop the sweep
        result = _error(e)
    return result, time.perf_counter() - started


# ---------------------------------------------------------------------------- maps

_IMAGE_LINE = re.compile(r"^(?P<head>[ \t]*image[ \t]*:[ \t]*)(?P<value>[^#\r\n]*?)[ \t]*(?P<tail>#[^\r\n]*)?$", re.M)


def _unquote(s: str) -> str:
    s = s.strip()
    if len(s) >= 2 and s[0] == s[-1] and s[0] in "'\"":
        return s[1:-1]
    return s


def _read_map(path: Union[str, os.PathLike]) -> Dict[str, Any]:
    """A map file's content as the payload a worker loads: the file's bytes and, for a ROS
    map YAML, the bytes of the image it names (resolved against the YAML's folder)."""
    p = Path(path)
    data = p.read_bytes()
    digest = hashlib.sha256(data)
    payload: Dict[str, Any] = {"path": str(path), "name": p.name, "data": data, "image": None}
    if p.suffix.lower() in (".yaml", ".yml"):
        m = _IMAGE_LINE.search(data.decode("utf-8", errors="replace"))
        if m and _unquote(m.group("value")):
            image = p.parent / _unquote(m.group("value"))
            if image.is_file():
                img = image.read_bytes()
                digest.update(b"\0image\0" + image.name.encode() + b"\0" + img)
                payload["image"] = (image.name, img, str(image))
    payload["key"] = digest.hexdigest()
    return payload


_MAP_CACHE: "collections.OrderedDict[str, Any]" = collections.OrderedDict()
_MAP_CACHE_SIZE = 8


def _load_map(payload: Dict[str, Any], options: Dict[str, Any]):
    """The Map of a payload, built in a private temporary folder (and cached per process
    by content and load options). Errors name the driver's paths, not the folder."""
    from . import Map

    cache_key = payload["key"] + key(options)
    if cache_key in _MAP_CACHE:
        _MAP_CACHE.move_to_end(cache_key)
        return _MAP_CACHE[cache_key]
    with tempfile.TemporaryDirectory(prefix="pyimoabc-map-") as tmp:
        data = payload["data"]
        image_path = None
        if payload.get("image"):
            name, img, image_path = payload["image"]
            (Path(tmp) / name).write_bytes(img)
            text = data.decode("utf-8", errors="replace")
            m = _IMAGE_LINE.search(text)
            text = text[: m.start("value")] + json.dumps(name) + text[m.end("value") :]
            data = text.encode("utf-8")
        file = Path(tmp) / payload["name"]
        file.write_bytes(data)
        try:
            loaded = Map.load(file, **options)
        except Exception as e:
            msg = str(e).replace(str(file), payload["path"])
            if image_path is not None:
                msg = msg.replace(str(Path(tmp) / payload["image"][0]), image_path)
            msg = msg.replace(tmp + os.sep, str(Path(payload["path"]).parent) + os.sep)
            try:
                relocated = type(e)(msg)
            except Exception:
                raise e from None
            raise relocated from None
    _MAP_CACHE[cache_key] = loaded
    while len(_MAP_CACHE) > _MAP_CACHE_SIZE:
        _MAP_CACHE.popitem(last=False)
    return loaded


def _payloads(jobs: List[Any]) -> Tuple[Dict[int, Dict[str, Any]], Dict[int, Dict[str, Any]]]:
    """Checks every job and reads every plan job's map once per path: (index -> payload,
    index -> error result of a job that cannot start)."""
    payloads: Dict[int, Dict[str, Any]] = {}
    errors: Dict[int, Dict[str, Any]] = {}
    by_path: Dict[str, Any] = {}
    for i, job in enumerate(jobs):
        try:
            if _check(job) != "plan":
                continue
            path = job["map"]
            if not isinstance(path, str):
                raise ValueError(f"\"map\" must be a path string, got {path!r}")
            if path not in by_path:
                try:
                    by_path[path] = _read_map(path)
                except Exception as e:
                    by_path[path] = e
            if isinstance(by_path[path], Exception):
                raise by_path[path]
            payloads[i] = by_path[path]
        except Exception as e:
            errors[i] = _error(e)
    return payloads, errors


# ---------------------------------------------------------------------------- backends


def _import_ray():
    try:
        import ray
    except ImportError:
        raise ImportError(
            'backend="ray" needs Ray, which the base pyimoabc does not install: '
            'pip install "pyimoabc[ray]" (from a clone: pip install "./crates/pyimoabc[ray]")'
        ) from None
    return ray


_REMOTE: Dict[str, Any] = {}


def _stream_local(jobs, payloads, errors) -> Iterator[Tuple[int, Dict[str, Any], float]]:
    for i, job in enumerate(jobs):
        if i in errors:
            yield i, errors[i], 0.0
        else:
            result, seconds = _execute(job, payloads.get(i))
            yield i, result, seconds


def _stream_ray(jobs, payloads, errors, address, workers) -> Iterator[Tuple[int, Dict[str, Any], float]]:
    ray = _import_ray()
    if not ray.is_initialized():
        if address is not None:
            ray.init(address=address)
        else:
            # RAY_ADDRESS or a cluster started on this machine, else a new local instance
            # (then without the dashboard, and with `workers` CPUs when given)
            init: Dict[str, Any] = {"include_dashboard": False}
            if workers is not None and not os.environ.get("RAY_ADDRESS"):
                init["num_cpus"] = workers
            ray.init(**init)
    if "execute" not in _REMOTE:
        _REMOTE["execute"] = ray.remote(num_cpus=1)(_execute)
    execute = _REMOTE["execute"]
    refs: Dict[str, Any] = {}  # map content key -> ObjectRef of its payload, put once
    queue = collections.deque()
    for i in range(len(jobs)):
        if i in errors:
            yield i, errors[i], 0.0
        else:
            queue.append(i)
    limit = workers if workers is not None else len(queue)
    pending: Dict[Any, int] = {}
    while queue or pending:
        while queue and len(pending) < limit:
            i = queue.popleft()
            payload = payloads.get(i)
            arg = None
            if payload is not None:
                if payload["key"] not in refs:
                    refs[payload["key"]] = ray.put(payload)
                arg = refs[payload["key"]]
            pending[execute.remote(jobs[i], arg)] = i
        done, _ = ray.wait(list(pending), num_returns=1)
        for ref in done:
            i = pending.pop(ref)
            try:
                result, seconds = ray.get(ref)
            except Exception as e:  # the worker died, or pyimoabc is missing on a node
                result, seconds = _error(e), 0.0
            yield i, result, seconds


def _stream(
    jobs: List[Dict[str, Any]],
    backend: str = "local",
    address: Optional[str] = None,
    workers: Optional[int] = None,
) -> Iterator[Tuple[int, Dict[str, Any], float]]:
    """``(index, result, seconds)`` of every job as it finishes (in job order for
    ``local``)."""
    if backend not in BACKENDS:
        raise ValueError(f"unknown backend {backend!r}; use one of {list(BACKENDS)}")
    if workers is not None and (isinstance(workers, bool) or not isinstance(workers, int) or workers < 1):
        raise ValueError(f"workers must be a positive integer, got {workers!r}")
    if backend == "local" and address is not None:
        raise ValueError('address applies to backend="ray" only')
    if backend == "ray":
        _import_ray()  # the clear error before any map is read
    payloads, errors = _payloads(jobs)
    if backend == "local":
        return _stream_local(jobs, payloads, errors)
    return _stream_ray(jobs, payloads, errors, address, workers)


class _Bar:
    """A one-line progress report on stderr, or the user's callback."""

    def __init__(self, progress: _ProgressArg, total: int, skipped: int = 0):
        self.progress, self.total, self.skipped = progress, total, skipped
        self.done = self.failed = 0
        self.started = time.perf_counter()
        self.draw()

    def draw(self, end: str = "") -> None:
        if self.progress is True:
            if not sys.stderr.isatty() and not end and self.done % max(1, self.total // 10):
                return  # in a log file: about ten lines, not one a job
            skipped = f", {self.skipped} skipped" if self.skipped else ""
            start = "\r" if sys.stderr.isatty() else ""
            end = end or ("" if sys.stderr.isatty() else "\n")
            sys.stderr.write(
                f"{start}sweep: {self.done}/{self.total} jobs done, {self.failed} failed{skipped}, "
                f"{time.perf_counter() - self.started:.1f} s{end}"
            )
            sys.stderr.flush()

    def update(self, index: int, result: Dict[str, Any]) -> None:
        self.done += 1
        self.failed += "error" in result
        if callable(self.progress):
            self.progress(self.done, self.total, index, result)
        self.draw("\n" if self.done == self.total else "")


def run(
    jobs: Iterable[Dict[str, Any]],
    backend: str = "local",
    address: Optional[str] = None,
    progress: _ProgressArg = True,
    workers: Optional[int] = None,
) -> List[Dict[str, Any]]:
    """Runs every job and returns their results in job order (plain JSON values; a failed
    job gives ``{"error": "Type: message"}``), identical for every backend and any number
    of workers.

    ``backend="local"`` runs the jobs one after another in this process;
    ``backend="ray"`` runs them as Ray tasks of one CPU each, on the Ray connection
    already open, else on ``address`` (``"auto"``, ``"HOST:6379"``, ``"ray://HOST:10001"``)
    or, with neither, on a local Ray instance it starts (with ``workers`` CPUs when given).
    ``workers`` also caps the number of jobs in flight. ``progress=True`` draws a progress
    line on stderr; a callable is called as ``progress(done, total, index, result)``
    after each job. Raises ValueError for an unknown backend and ImportError when
    ``backend="ray"`` but Ray is not installed."""
    jobs = list(jobs)
    results: List[Optional[Dict[str, Any]]] = [None] * len(jobs)
    stream = _stream(jobs, backend, address, workers)
    bar = _Bar(progress, len(jobs)) if progress else None
    for i, result, _ in stream:
        results[i] = result
        if bar:
            bar.update(i, result)
    if bar and not jobs:
        bar.draw("\n")
    return results  # type: ignore[return-value]


def _is_point(v: List[Any]) -> bool:
    return all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in v)


def expand(grid: Union[Dict[str, Any], List[Dict[str, Any]]]) -> List[Dict[str, Any]]:
    """The jobs of a grid: the Cartesian product of its list values (the last key varies
    fastest); a list of grids gives their jobs one grid after another. A point key
    (``start``, ``goal``, ``origin``) holding numbers is one value, not an axis."""
    if isinstance(grid, list):
        return [job for g in grid for job in expand(g)]
    if not isinstance(grid, dict):
        raise ValueError(f"a grid is a JSON object (or a list of them), got {type(grid).__name__}")
    axes = []
    for k, v in grid.items():
        if isinstance(v, list) and not (k in _POINT_KEYS and _is_point(v)):
            if not v:
                raise ValueError(f"grid key {k!r} holds an empty list: the grid would have no jobs")
            axes.append([(k, x) for x in v])
        else:
            axes.append([(k, v)])
    return [dict(combo) for combo in itertools.product(*axes)]


# ---------------------------------------------------------------------------- files


def read_results(path: Union[str, os.PathLike]) -> Dict[str, Dict[str, Any]]:
    """The lines of a sweep file by job key (:func:`key`; the last line of a job wins).
    Lines that are not a JSON object with a "job" (a line cut by an interrupted run) are
    ignored. A missing file reads as empty."""
    out: Dict[str, Dict[str, Any]] = {}
    try:
        text = Path(path).read_text(encoding="utf-8")
    except FileNotFoundError:
        return out
    for line in text.splitlines():
        try:
            record = json.loads(line)
        except ValueError:
            continue
        if isinstance(record, dict) and isinstance(record.get("job"), dict):
            out[key(record["job"])] = record
    return out


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="python -m pyimoabc.sweep",
        description="Run a grid of pyimoabc jobs (UF runs, plans) locally or on Ray; one JSON line per job.",
    )
    p.add_argument("grid", metavar="GRID.json", help="a job with lists for the Cartesian product, or a list of such grids")
    p.add_argument("--backend", choices=BACKENDS, default="local", help="where to run the jobs (default: local)")
    p.add_argument("--address", default=None, metavar="ADDR", help='Ray address: "auto", HOST:6379 or ray://HOST:10001 (default: a local Ray instance)')
    p.add_argument("--workers", type=int, default=None, metavar="N", help="at most N jobs at once (Ray; and the CPUs of a local Ray instance)")
    p.add_argument("--out", required=True, metavar="FILE.jsonl", help="appended to; jobs already in it are skipped")
    p.add_argument("--retry-errors", action="store_true", help="run again the jobs whose line in FILE is an error")
    p.add_argument("--quiet", action="store_true", help="no progress line")
    return p


def main(argv: Optional[List[str]] = None) -> int:
    """The command line (``python -m pyimoabc.sweep``). Returns 0 when every job of the
    grid has a result in FILE, 1 when some job's line is an error, 2 for a bad grid or
    arguments."""
    parser = _parser()
    args = parser.parse_args(argv)
    try:
        grid = json.loads(Path(args.grid).read_text(encoding="utf-8"))
        jobs = expand(grid)
        for job in jobs:
            _check(job)
    except (OSError, ValueError) as e:
        print(f"sweep: {args.grid}: {e}", file=sys.stderr)
        return 2
    if args.workers is not None and args.workers < 1:
        parser.error("--workers must be at least 1")
    unique: Dict[str, Dict[str, Any]] = {}
    for job in jobs:
        unique.setdefault(key(job), job)
    done = read_results(args.out)
    todo = [
        job
        for k, job in unique.items()
        if k not in done or (args.retry_errors and "error" in done[k])
    ]
    out = Path(args.out)
    if out.parent != Path(""):
        out.parent.mkdir(parents=True, exist_ok=True)
    try:
        stream = _stream(todo, args.backend, args.address, args.workers)
    except (ImportError, ValueError) as e:
        print(f"sweep: {e}", file=sys.stderr)
        return 2
    bar = None if args.quiet else _Bar(True, len(todo), len(unique) - len(todo))
    with open(out, "a+b") as f:
        f.seek(0, os.SEEK_END)
        if f.tell() > 0:
            f.seek(-1, os.SEEK_END)
            if f.read(1) != b"\n":  # a line cut by an interrupted run: start a new one
                f.write(b"\n")
        for i, result, seconds in stream:
            record = {"job": todo[i], **result, "seconds": round(seconds, 6)}
            f.write((json.dumps(record) + "\n").encode("utf-8"))
            f.flush()
            done[key(todo[i])] = record
            if bar:
                bar.update(i, result)
    if bar and not todo:
        bar.draw("\n")
    failed = [k for k in unique if "error" in done.get(k, {})]
    print(
        f"sweep: {len(unique)} jobs: {len(todo)} run, {len(unique) - len(todo)} skipped, "
        f"{len(failed)} with an error line in {args.out}",
        file=sys.stderr,
    )
    return 1 if failed else 0


if __name__ == "__main__":
    # Run the imported module's main, so that Ray pickles pyimoabc.sweep's functions by
    # reference rather than this __main__ copy's.
    from pyimoabc.sweep import main as _main

    sys.exit(_main())
