import json

import numpy as np
import pytest

import pyimoabc
from pyimoabc import Map

from conftest import MAPS, read_bmp_mask


def test_load_bmp_matches_an_independent_reader(map1_path):
    m = Map.load(map1_path)
    assert (m.width, m.height) == (100.0, 100.0)
    assert m.resolution == 1.0 and m.origin == (0.0, 0.0)
    assert m.bounds == (0.0, 0.0, 100.0, 100.0)
    mask = m.mask
    assert mask.dtype == np.bool_ and mask.shape == (100, 100)
    np.testing.assert_array_equal(mask, read_bmp_mask(map1_path))
    assert len(m.obstacles) > 0
    assert all(o.dtype == np.float64 and o.ndim == 2 and o.shape[1] == 2 for o in m.obstacles)
    assert len(m.holes) == len(m.obstacles)
    assert "raster" in repr(m)


def test_load_accepts_str_and_pathlike_and_ros_yaml(map1_path):
    a = Map.load(str(map1_path))
    b = Map.load(MAPS / "map1.yaml")
    np.testing.assert_array_equal(a.mask, b.mask)


def test_load_options():
    m = Map.load(MAPS / "map1.bmp", resolution=0.5, origin=(10, -2))
    assert m.bounds == (10.0, -2.0, 60.0, 48.0)
    with pytest.raises(ValueError, match="threshold"):
        Map.load(MAPS / "map1.bmp", threshold=300)


def test_missing_file_is_file_not_found(tmp_path):
    with pytest.raises(FileNotFoundError, match="not found"):
        Map.load(tmp_path / "nope.bmp")


def test_bad_files_are_value_errors(refused_map_file):
    refused_map_file("bad.png", b"not a png", ValueError, "decode")
    refused_map_file("map.txt", "x", ValueError, "unsupported")


@pytest.mark.parametrize("dtype", [np.bool_, np.uint8, np.int32, np.int64])
def test_from_array_dtypes(dtype):
    mask = np.zeros((4, 6), dtype=dtype)
    mask[1, 2:4] = 1
    m = Map.from_array(mask)
    assert (m.width, m.height) == (6.0, 4.0)
    np.testing.assert_array_equal(m.mask, mask.astype(bool))
    # Row 1 from the top covers y in [2, 3]; columns 2..4 cover x in [2, 4].
    assert m.contains([3.0, 2.5])
    assert not m.contains([3.0, 1.5])


def test_from_array_rejects_bad_shapes_and_dtypes():
    with pytest.raises(ValueError, match="2-D"):
        Map.from_array(np.zeros(5, bool))
    with pytest.raises(ValueError, match="bool or integer"):
        Map.from_array(np.zeros((3, 3), float))
    with pytest.raises(ValueError, match="size|cell"):
        Map.from_array(np.zeros((0, 3), bool))
    with pytest.raises(ValueError, match="resolution"):
        Map.from_array(np.zeros((3, 3), bool), resolution=0.0)
    with pytest.raises(ValueError, match="origin"):
        Map.from_array(np.zeros((3, 3), bool), origin=(1, 2, 3))


def test_from_array_resolution_and_origin():
    m = Map.from_array(np.ones((2, 2), bool), resolution=2.0, origin=(1.0, 1.0))
    assert m.bounds == (1.0, 1.0, 5.0, 5.0)
    assert m.contains([[2.0, 2.0], [4.5, 4.5]]).all()


def test_queries_are_vectorised_with_shapes():
    mask = np.zeros((10, 10), bool)
    mask[4:6, 4:6] = True  # the square [4, 6] x [4, 6]
    m = Map.from_array(mask)
    pts = np.array([[0.0, 5.0], [5.0, 5.0], [5.0, 8.0], [6.0, 6.0]])
    c = m.clearance(pts)
    assert c.dtype == np.float64 and c.shape == (4,)
    np.testing.assert_allclose(c, [4.0, 0.0, 2.0, 0.0])
    np.testing.assert_array_equal(m.contains(pts), [False, True, False, False])
    # leading shapes are kept
    assert m.clearance(pts.reshape(2, 2, 2)).shape == (2, 2)
    assert m.clearance(np.array([1, 1])).shape == ()  # int input, one point
    segs = np.array(
        [
            [[0.0, 5.0], [10.0, 5.0]],  # through the square
            [[0.0, 6.0], [10.0, 6.0]],  # along its top edge
            [[0.0, 8.0], [10.0, 8.0]],  # above it
            [[3.0, 3.0], [4.0, 4.0]],  # touching a corner
        ]
    )
    hits = m.collides(segs)
    assert hits.dtype == np.bool_ and hits.shape == (4,)
    np.testing.assert_array_equal(hits, [True, False, False, False])
    np.testing.assert_array_equal(m.collides(segs.reshape(4, 4)), hits)
    np.testing.assert_allclose(m.segment_clearance(segs), [0.0, 0.0, 2.0, 0.0])
    assert m.route_collides([[0, 5], [10, 5]])
    assert not m.route_collides([[0, 0], [10, 0], [10, 10]])
    assert m.route_clearance([[0, 0], [10, 0]]) == pytest.approx(4.0)


def test_queries_reject_bad_shapes_and_dtypes():
    m = Map.from_array(np.zeros((3, 3), bool))
    with pytest.raises(ValueError, match=r"\(\.\.\., 2\)"):
        m.clearance(np.zeros((4, 3)))
    with pytest.raises(ValueError, match="segments"):
        m.collides(np.zeros((4, 3)))
    with pytest.raises(ValueError, match="real numbers"):
        m.clearance(np.array([["a", "b"]]))
    with pytest.raises(ValueError, match="real numbers"):
        m.clearance(np.zeros((2, 2), complex))
    with pytest.raises(ValueError, match="at least 2"):
        m.route_collides([[0, 0]])


def test_map_without_obstacles():
    m = Map.from_array(np.zeros((5, 5), bool))
    assert m.obstacles == []
    assert np.isinf(m.clearance([1.0, 1.0]))


def test_from_polygons_and_json_round_trip():
    square = np.array([[4.0, 4.0], [6.0, 4.0], [6.0, 6.0], [4.0, 6.0]])
    ring = {"exterior": [[1, 1], [3, 1], [3, 3], [1, 3]], "holes": [[[1.5, 1.5], [2.5, 1.5], [2.5, 2.5], [1.5, 2.5]]]}
    m = Map.from_polygons([square, ring], 10, 10)
    assert m.mask is None and "polygon" in repr(m)
    assert len(m.obstacles) == 2 and len(m.holes[1]) == 1
    assert m.contains([[5.0, 5.0], [2.0, 2.0], [1.2, 1.2]]).tolist() == [True, False, True]
    text = m.to_json()
    assert json.loads(text)["width"] == 10
    again = Map.from_json(text)
    assert again.contains([5.0, 5.0]) and again.bounds == m.bounds
    with pytest.raises(ValueError, match="polygon"):
        Map.from_polygons([[[0, 0], [1, 1], [2, 2]]], 10, 10)  # zero area
    with pytest.raises(ValueError, match="exterior"):
        Map.from_polygons([{"holes": []}], 10, 10)
    with pytest.raises(ValueError, match="JSON"):
        Map.from_json("{not json")


def test_load_polygon_json():
    m = Map.load(MAPS / "polygons.json")
    assert m.mask is None and len(m.obstacles) >= 1


def test_load_options_for_non_images_are_refused():
    """Map.load(yaml, resolution=2.0) used to ignore the option silently."""
    for path in ["map1.yaml", "polygons.json", "movingai/random-32-32-20.map"]:
        for kwargs in [dict(resolution=2.0), dict(threshold=50), dict(origin=(1.0, 2.0))]:
            key = next(iter(kwargs))
            with pytest.raises(ValueError, match=f"{key}= applies to images"):
                Map.load(MAPS / path, **kwargs)
    # Without options they load; the YAML keeps its own resolution.
    assert Map.load(MAPS / "map1.yaml").resolution == 1.0
    # For an image every option applies.
    m = Map.load(MAPS / "map1.bmp", resolution=2.0, origin=(10.0, -5.0), threshold=100)
    assert m.resolution == 2.0
    assert m.bounds == (10.0, -5.0, 210.0, 195.0)


def test_from_polygons_sizes_are_world_units():
    """Width and height are in the vertices' units (world), whatever the
    resolution; to_json() writes cells."""
    square = np.array([[2.0, 2.0], [4.0, 2.0], [4.0, 4.0], [2.0, 4.0]])
    m = Map.from_polygons([square], 10.0, 5.0, resolution=0.5, origin=(1.0, 1.0))
    assert (m.width, m.height) == (10.0, 5.0)
    assert m.bounds == (1.0, 1.0, 11.0, 6.0)
    assert m.contains([3.0, 3.0]) and not m.contains([8.0, 3.0])
    data = json.loads(m.to_json())
    assert (data["width"], data["height"], data["resolution"]) == (20.0, 10.0, 0.5)
    assert Map.from_json(m.to_json()).bounds == m.bounds
    with pytest.raises(ValueError, match="world units"):
        Map.from_polygons([square], -1.0, 5.0)
