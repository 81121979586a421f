"""pyimoabc.sweep: the same results locally and on a Ray cluster the tests start themselves
(127.0.0.1, 2 CPUs, shut down at the end), the grid file, resume and error lines."""

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

import pyimoabc
from pyimoabc import sweep

from conftest import MAPS, ROOT

UF = {"task": "uf", "problem": ["uf1", "uf2"], "seed": [1, 2], "evaluations": 2000}
PLAN = {"task": "plan", "start": [0, 0], "goal": [100, 100], "seed": [1, 2], "colony": 20, "iterations": 8}


@pytest.fixture(scope="module")
def ray_cluster():
    """A local Ray cluster of this test module only."""
    import ray

    assert not ray.is_initialized()
    ray.init(
        address="local",
        num_cpus=2,
        include_dashboard=False,
        _node_ip_address="127.0.0.1",
        log_to_driver=False,
    )
    try:
        yield ray
    finally:
        ray.shutdown()


@pytest.fixture
def maps(tmp_path):
    """map1 as a BMP and as a ROS YAML + image pair, in a folder of the test's own."""
    d = tmp_path / "maps"
    d.mkdir()
    shutil.copy(MAPS / "map1.bmp", d / "map1.bmp")
    shutil.copy(MAPS / "map1.bmp", d / "ros image.bmp")
    (d / "office.yaml").write_text(
        "# a ROS map_server file\nimage: 'ros image.bmp'   # the picture\nresolution: 0.5\n"
        "origin: [1.0, 2.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n"
    )
    return d


def mixed_jobs(maps):
    jobs = sweep.expand(UF)
    jobs += sweep.expand({**PLAN, "map": str(maps / "map1.bmp")})
    jobs += sweep.expand({**PLAN, "map": str(maps / "office.yaml"), "start": [1, 2], "goal": [51, 52], "seed": 1})
    jobs.append({"task": "uf", "problem": "uf99", "evaluations": 100})  # fails
    return jobs


def test_expand_is_the_cartesian_product():
    jobs = sweep.expand({"task": "uf", "problem": ["uf1", "uf2"], "seed": [1, 2, 3], "evaluations": 10})
    assert len(jobs) == 6
    assert [(j["problem"], j["seed"]) for j in jobs] == [(p, s) for p in ("uf1", "uf2") for s in (1, 2, 3)]
    assert all(j["evaluations"] == 10 and j["task"] == "uf" for j in jobs)
    # a point is one value, a list of points an axis; a list of grids concatenates
    jobs = sweep.expand([{"task": "plan", "map": "m.bmp", "start": [0, 0], "goal": [[5, 5], [6, 6]]}, {"task": "uf", "problem": "uf3"}])
    assert [j.get("goal") for j in jobs] == [[5, 5], [6, 6], None]
    assert jobs[0]["start"] == [0, 0]
    with pytest.raises(ValueError, match="empty list"):
        sweep.expand({"task": "uf", "problem": []})


def test_local_equals_ray_for_any_number_of_workers_in_job_order(ray_cluster, maps):
    jobs = mixed_jobs(maps)
    local = sweep.run(jobs, progress=False)
    assert len(local) == len(jobs)
    assert json.loads(json.dumps(local, allow_nan=False)) == local  # plain JSON values
    # job order: each result is its own job's, computed alone
    for job, r in zip(jobs, local):
        if job["problem" if job["task"] == "uf" else "map"] == "uf99":
            assert r["error"].startswith("ValueError: ")
        else:
            assert r == sweep.run_job(job)
    assert sweep.run(jobs, backend="ray", progress=False) == local
    assert sweep.run(jobs, backend="ray", workers=1, progress=False) == local
    assert sweep.run(jobs, backend="ray", workers=2, progress=False) == local
    assert sweep.run(jobs[::-1], backend="ray", progress=False) == local[::-1]
    # the jobs really differ (seeds, problems, maps), so order is observable
    assert len({json.dumps(r, sort_keys=True) for r in local}) == len(jobs)


def test_uf_and_plan_results(maps):
    uf, plan = {"task": "uf", "problem": "uf2", "seed": 3, "evaluations": 3000}, {
        "task": "plan", "map": str(maps / "map1.bmp"), "start": [0, 0], "goal": [100, 100], "seed": 4,
        "colony": 20, "iterations": 8,
    }
    r = sweep.run_job(uf)
    p = pyimoabc.problems.uf(2)
    m = pyimoabc.minimize(p, evaluations=3000, seed=3)
    assert r["evaluations"] == m.evaluations <= 3000 and r["front"] == m.F.tolist()
    assert r["igd"] == pyimoabc.igd(p.pareto_front(1000), m.F)
    assert r["hypervolume"] == pyimoabc.hypervolume(m.F, [1.1, 1.1])
    assert r["stop_reason"] == "evaluations" and r["cycles"] == m.cycles

    r = sweep.run_job(plan)
    direct = pyimoabc.plan(pyimoabc.Map.load(MAPS / "map1.bmp"), start=[0, 0], goal=[100, 100], seed=4, colony=20, iterations=8)
    assert r["routes"] == [x.to_dict() for x in direct.routes] and len(r["routes"]) > 0
    assert r["front"] == direct.front.tolist() and r["evaluations"] == direct.evaluations
    assert set(r["routes"][0]) == {"rank", "waypoints", "length", "safety", "smoothness", "objectives", "membership"}
    assert r["routes"][0]["objectives"] == {"length": r["routes"][0]["length"], "safety": r["routes"][0]["safety"]}
    # the ROS YAML's resolution and origin apply (the image is the same picture)
    ros = sweep.run_job({**plan, "map": str(maps / "office.yaml"), "start": [1, 2], "goal": [51, 52]})
    assert ros["routes"][0]["waypoints"][0] == [1.0, 2.0] and ros["routes"][0]["waypoints"][-1] == [51.0, 52.0]


def test_a_failing_job_records_its_error_and_the_others_go_on(ray_cluster, maps):
    good = {"task": "uf", "problem": "uf1", "seed": 1, "evaluations": 1000}
    jobs = [
        good,
        {"task": "uf", "problem": "uf99"},
        {"task": "uf", "problem": "uf1", "evalutions": 10},
        {"task": "plan", "map": str(maps / "missing.bmp")},
        {"task": "plan", "map": str(maps / "map1.bmp"), "start": [50, 50], "iterations": 3},
        {"task": "walk"},
        {**good, "seed": 2},
    ]
    for backend in ("local", "ray"):
        r = sweep.run(jobs, backend=backend, progress=False)
        assert "error" not in r[0] and "error" not in r[-1] and r[0] != r[-1]
        assert r[1]["error"].startswith("ValueError: ") and "uf99" in r[1]["error"]
        assert "unknown key(s) ['evalutions']" in r[2]["error"]
        assert r[3]["error"].startswith("FileNotFoundError: ") and "missing.bmp" in r[3]["error"]
        assert r[4]["error"] == "ValueError: the start (50, 50) is inside an obstacle"
        assert "unknown task 'walk'" in r[5]["error"]
        assert all(set(x) == {"error"} for x in r[1:-1])


def test_maps_travel_by_content(ray_cluster, maps, tmp_path):
    """The map files are deleted once the first job is done: the later jobs, submitted
    after that, still plan on them (and the worker's temporary copy is not in any error)."""
    jobs = sweep.expand({**PLAN, "map": [str(maps / "map1.bmp"), str(maps / "office.yaml")], "seed": [1, 2, 3]})
    jobs = [dict(j, start=[1, 2], goal=[51, 52]) if j["map"].endswith(".yaml") else j for j in jobs]
    expected = sweep.run(jobs, progress=False)
    assert all("error" not in r for r in expected)

    deleted = []

    def delete_maps(done, total, index, result):
        if not deleted:
            shutil.rmtree(maps)
            deleted.append(done)

    got = sweep.run(jobs, backend="ray", workers=1, progress=delete_maps)
    assert deleted == [1] and not maps.exists()
    assert got == expected
    # a driver-only relative path: the driver's cwd is not the workers'
    work = tmp_path / "driver"
    work.mkdir()
    shutil.copy(MAPS / "map1.yaml", work / "m.yaml")
    shutil.copy(MAPS / "map1.bmp", work / "map1.bmp")
    cwd = os.getcwd()
    os.chdir(work)
    try:
        rel = sweep.run([dict(jobs[0], map="m.yaml")], backend="ray", progress=False)
    finally:
        os.chdir(cwd)
    assert rel == expected[:1]


def test_map_payload_carries_the_ros_image(maps):
    payload = sweep._read_map(maps / "office.yaml")
    name, data, path = payload["image"]
    assert name == "ros image.bmp" and data == (maps / "ros image.bmp").read_bytes()
    # an unreadable image is reported with the driver's path, not a temporary one
    (maps / "ros image.bmp").write_bytes(b"not an image")
    with pytest.raises(ValueError) as info:
        sweep.run_job({"task": "plan", "map": str(maps / "office.yaml")})
    assert "pyimoabc-map-" not in str(info.value)


def run_cli(*args, cwd=ROOT):
    return subprocess.run(
        [sys.executable, "-m", "pyimoabc.sweep", *map(str, args)], capture_output=True, text=True, cwd=cwd, timeout=600
    )


def lines(path):
    return [json.loads(x) for x in Path(path).read_text().splitlines() if x.strip()]


def by_job(records):
    return {sweep.key(r["job"]): {k: v for k, v in r.items() if k not in ("job", "seconds")} for r in records}


def write_grid(tmp_path, maps):
    grid = [
        {"task": "uf", "problem": ["uf1", "uf2", "uf99"], "seed": [1, 2], "evaluations": 1500},
        {**PLAN, "map": str(maps / "office.yaml"), "start": [1, 2], "goal": [51, 52]},
    ]
    path = tmp_path / "grid.json"
    path.write_text(json.dumps(grid))
    return path, sweep.expand(grid)


def test_cli_end_to_end_local_and_ray(ray_cluster, maps, tmp_path):
    grid, jobs = write_grid(tmp_path, maps)
    expected = sweep.run(jobs, progress=False)
    address = ray_cluster.get_runtime_context().gcs_address
    for backend in ("local", "ray"):
        out = tmp_path / f"{backend}.jsonl"
        extra = ["--address", address, "--workers", "2"] if backend == "ray" else []
        p = run_cli(grid, "--backend", backend, *extra, "--out", out)
        assert p.returncode == 1, p.stderr  # the uf99 jobs failed
        assert "8 jobs: 8 run, 0 skipped, 2 with an error line" in p.stderr
        records = lines(out)
        assert len(records) == len(jobs) == 8
        assert all(isinstance(r["seconds"], float) and r["seconds"] >= 0 for r in records)
        assert by_job(records) == {sweep.key(j): r for j, r in zip(jobs, expected)}
        if backend == "local":
            assert [r["job"] for r in records] == jobs  # one after another, in order
        assert sum("error" in r for r in records) == 2


def test_cli_resumes_and_retries_errors(maps, tmp_path):
    grid, jobs = write_grid(tmp_path, maps)
    out = tmp_path / "out.jsonl"
    assert run_cli(grid, "--out", out, "--quiet").returncode == 1
    full = Path(out).read_text().splitlines()
    # an interrupted sweep: two lines done (one marked, to see it is not run again), then a
    # line cut in the middle
    first = json.loads(full[0])
    first["igd"] = -1.0
    Path(out).write_text(json.dumps(first) + "\n" + full[1] + "\n" + full[2][:25])
    p = run_cli(grid, "--out", out, "--quiet")
    assert p.returncode == 1 and "8 jobs: 6 run, 2 skipped" in p.stderr
    text = Path(out).read_text().splitlines()
    assert text[0] == json.dumps(first) and text[1] == full[1] and text[2] == full[2][:25]
    records = [json.loads(x) for x in text[3:]]
    assert len(records) == 6
    got = sweep.read_results(out)
    assert set(got) == {sweep.key(j) for j in jobs}
    assert got[sweep.key(jobs[0])]["igd"] == -1.0  # skipped, not run again
    # the jobs run now are the others, with the results of the first run
    kept = {sweep.key(first["job"]), sweep.key(json.loads(full[1])["job"])}
    original = by_job([json.loads(x) for x in full])
    assert by_job(records) == {k: v for k, v in original.items() if k not in kept}
    # nothing left: no job runs; --retry-errors runs just the two failed ones again
    p = run_cli(grid, "--out", out, "--quiet")
    assert "8 jobs: 0 run, 8 skipped" in p.stderr and len(Path(out).read_text().splitlines()) == 9
    p = run_cli(grid, "--out", out, "--quiet", "--retry-errors")
    assert "8 jobs: 2 run, 6 skipped, 2 with an error line" in p.stderr
    assert len(Path(out).read_text().splitlines()) == 11


def test_cli_bad_grid(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps({"task": "uf", "problem": "uf1", "sed": 1}))
    p = run_cli(bad, "--out", tmp_path / "o.jsonl")
    assert p.returncode == 2 and "unknown key(s) ['sed']" in p.stderr
    assert not (tmp_path / "o.jsonl").exists()


def test_the_base_package_does_not_need_ray():
    code = (
        "import sys\n"
        "import pyimoabc.sweep as s\n"
        "assert 'ray' not in sys.modules\n"
        "print(s.run([{'task': 'uf', 'problem': 'uf1', 'evaluations': 300}], progress=False)[0]['evaluations'])\n"
        "sys.modules['ray'] = None  # as if Ray were not installed\n"
        "try:\n"
        "    s.run([], backend='ray')\n"
        "except ImportError as e:\n"
        "    print(e)\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    first, second = out.stdout.splitlines()
    assert first == "300"
    assert 'pip install "pyimoabc[ray]"' in second


def test_bad_arguments():
    with pytest.raises(ValueError, match="unknown backend"):
        sweep.run([], backend="dask")
    with pytest.raises(ValueError, match="workers"):
        sweep.run([], backend="local", workers=0)
    with pytest.raises(ValueError, match="address"):
        sweep.run([], backend="local", address="auto")


def test_module_docs():
    assert pyimoabc.sweep is sweep and sweep.__doc__
    for name in sweep.__all__:
        obj = getattr(sweep, name)
        if not isinstance(obj, (tuple, float)):
            assert obj.__doc__ and obj.__doc__.strip(), name
