import re

import pyimoabc


def test_version_is_the_crate_version():
    # the workspace's [workspace.package] version, which the pyimoabc crate inherits
    import pathlib
    import tomllib

    root = pathlib.Path(__file__).resolve().parents[3]
    manifest = tomllib.loads((root / "Cargo.toml").read_text())
    assert pyimoabc.__version__ == manifest["workspace"]["package"]["version"]
    assert re.fullmatch(r"\d+\.\d+\.\d+", pyimoabc.__version__)


def test_defaults_are_the_rust_defaults():
    assert pyimoabc.DEFAULT_SEED == 0  # the Rust Planner's default (the CLI's is 1)
    assert pyimoabc.DEFAULT_WAYPOINTS == 6
    assert pyimoabc.DEFAULT_CYCLES == 5000


def test_every_public_name_has_a_docstring():
    for name in pyimoabc.__all__:
        obj = getattr(pyimoabc, name)
        if isinstance(obj, (int, str)):
            continue
        assert obj.__doc__ and obj.__doc__.strip(), name
        if isinstance(obj, type):
            for attr, member in vars(obj).items():
                if attr.startswith("_"):
                    continue
                assert member.__doc__ and member.__doc__.strip(), f"{name}.{attr}"
    for mod in (pyimoabc.problems, pyimoabc.plot):
        assert mod.__doc__
        for name in mod.__all__:
            assert getattr(mod, name).__doc__, f"{mod.__name__}.{name}"


def test_plot_does_not_import_matplotlib_at_import_time():
    import subprocess
    import sys

    code = "import sys, pyimoabc, pyimoabc.plot; print('matplotlib' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"
