import numpy as np
import pytest

import pyimoabc


def test_plot_routes_and_front(tmp_path):
    pytest.importorskip("matplotlib")
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    mask = np.zeros((20, 20), bool)
    mask[8:12, 8:12] = True
    m = pyimoabc.Map.from_array(mask)
    r = pyimoabc.plan(m, colony=20, iterations=10, seed=1)
    ax = pyimoabc.plot.routes(r, m)
    pyimoabc.plot.front(r, ax=plt.figure().gca())
    res = pyimoabc.minimize(pyimoabc.problems.zdt(1), cycles=5)
    pyimoabc.plot.front(res)
    poly = pyimoabc.Map.from_polygons([[[2, 2], [5, 2], [5, 5]]], 10, 10)
    pyimoabc.plot.obstacles(poly)
    ax.figure.savefig(tmp_path / "routes.png")
    assert (tmp_path / "routes.png").stat().st_size > 0
    plt.close("all")


def test_routes_axes_labelled_and_endpoints_on_top():
    """plot.routes had no axis labels and hid start/goal under the routes."""
    pytest.importorskip("matplotlib")
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    m = pyimoabc.Map.from_array(np.zeros((20, 20), bool))
    r = pyimoabc.plan(m, colony=20, iterations=10, seed=1)
    ax = pyimoabc.plot.routes(r, m)
    assert "world units" in ax.get_xlabel() and "world units" in ax.get_ylabel()
    lines = {line.get_label(): line for line in ax.get_lines()}
    route_z = max(line.get_zorder() for k, line in lines.items() if k not in ("start", "goal"))
    for name in ("start", "goal"):
        assert lines[name].get_zorder() > route_z
        assert not lines[name].get_clip_on()
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert any(t.startswith("best compromise") for t in labels), labels
    plt.close("all")
