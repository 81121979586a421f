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
