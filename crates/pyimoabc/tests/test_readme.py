"""The Python examples of the README and of the book's objectives page run as printed, from
the repository root, and give what the text says of them."""
import contextlib
import io
import os
import re

from conftest import ROOT


def readme_python_blocks():
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    return re.findall(r"```python\n(.*?)```", text, re.S)


def test_the_readme_has_one_python_example_of_at_most_ten_lines():
    blocks = readme_python_blocks()
    assert len(blocks) == 1
    code_lines = [l for l in blocks[0].splitlines() if l.strip()]
    assert len(code_lines) <= 10


def test_the_readme_python_example_runs_and_plans_both_fronts():
    (block,) = readme_python_blocks()
    namespace = {}
    out = io.StringIO()
    cwd = os.getcwd()
    os.chdir(ROOT)
    try:
        with contextlib.redirect_stdout(out):
            exec(compile(block, "README.md", "exec"), namespace)
    finally:
        os.chdir(cwd)
    result, cheap = namespace["result"], namespace["cheap"]
    assert result.front.shape[1] == 2 and len(result.routes) > 1
    assert result.best.waypoints.shape[1] == 2
    assert tuple(cheap.objectives) == ("length", "cost")
    assert set(cheap.routes[0].objectives) == {"length", "cost"}
    assert len(cheap.routes) > 1


def test_the_books_python_examples_of_objectives_run_in_order():
    page = ROOT / "docs/book/src/guide/objectives.md"
    blocks = re.findall(r"```python\n(.*?)```", page.read_text(encoding="utf-8"), re.S)
    assert len(blocks) == 2
    namespace = {}
    cwd = os.getcwd()
    os.chdir(ROOT)
    try:
        with contextlib.redirect_stdout(io.StringIO()):
            for block in blocks:
                exec(compile(block, str(page), "exec"), namespace)
    finally:
        os.chdir(cwd)
    result, plan, front = namespace["result"], namespace["plan"], namespace["front"]
    assert set(result.routes[0].objectives) == {"length", "exposure"}
    assert tuple(plan.objectives) == ("length", "cost")
    assert front and {"length", "cost", "waypoints"} <= set(front[0])
