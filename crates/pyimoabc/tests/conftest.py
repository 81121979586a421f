"""Shared helpers of the pyimoabc tests: paths, an independent BMP reader, an exact
segment-versus-pixel-square collision test written in numpy (no code of the library) and a
fixture that checks that `Map.load` refuses a file."""

from __future__ import annotations

import struct
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[3]
MAPS = ROOT / "maps"


def read_bmp_mask(path: Path, threshold: int = 128) -> np.ndarray:
    """The obstacle mask (rows, columns; row 0 the top row) of an uncompressed 8/24/32-bit
    BMP: a pixel is an obstacle when its luminance is below ``threshold``."""
    data = path.read_bytes()
    assert data[:2] == b"BM"
    offset = struct.unpack_from("<I", data, 10)[0]
    dib = struct.unpack_from("<I", data, 14)[0]
    width, height = struct.unpack_from("<ii", data, 18)
    bpp = struct.unpack_from("<H", data, 28)[0]
    compression = struct.unpack_from("<I", data, 30)[0]
    assert compression == 0, "compressed BMP"
    top_down = height < 0
    h = abs(height)
    stride = ((bpp * width + 31) // 32) * 4
    rows = np.frombuffer(data, dtype=np.uint8, count=stride * h, offset=offset).reshape(h, stride)
    if bpp == 8:
        colors = struct.unpack_from("<I", data, 46)[0] or 256
        palette = np.frombuffer(data, dtype=np.uint8, count=4 * colors, offset=14 + dib).reshape(colors, 4)
        rgb = palette[rows[:, :width]][..., 2::-1].astype(float)
    elif bpp in (24, 32):
        k = bpp // 8
        rgb = rows[:, : width * k].reshape(h, width, k)[..., 2::-1].astype(float)
    else:
        raise AssertionError(f"unsupported bpp {bpp}")
    lum = 0.2126 * rgb[..., 0] + 0.7152 * rgb[..., 1] + 0.0722 * rgb[..., 2]
    mask = lum < threshold
    return mask if top_down else mask[::-1]


def segment_hits_open_squares(a, b, x0, y0, x1, y1, eps: float = 1e-9) -> np.ndarray:
    """Whether segment a-b meets the open interior of each axis-aligned square
    (x0, y0)-(x1, y1) (arrays): Liang-Barsky clipping with strict inequalities, so running
    along an edge or touching a corner is not a hit. ``eps`` (in segment parameter) absorbs
    rounding where a segment exactly grazes a corner."""
    a = np.asarray(a, float)
    b = np.asarray(b, float)
    d = b - a
    lo = np.zeros_like(x0, dtype=float)
    hi = np.ones_like(x0, dtype=float)
    empty = np.zeros_like(x0, dtype=bool)
    for k, (mn, mx) in enumerate(((x0, x1), (y0, y1))):
        if d[k] == 0.0:
            empty |= ~((mn < a[k]) & (a[k] < mx))
        else:
            t1 = (mn - a[k]) / d[k]
            t2 = (mx - a[k]) / d[k]
            lo = np.maximum(lo, np.minimum(t1, t2))
            hi = np.minimum(hi, np.maximum(t1, t2))
    return ~empty & (hi - lo > eps)


def route_collides_with_mask(waypoints, mask, resolution=1.0, origin=(0.0, 0.0)) -> bool:
    """Whether the polyline meets any obstacle pixel's interior (ARCHITECTURE.md's pixel
    convention: pixel (col, row) covers [col, col+1] x [H-1-row, H-row])."""
    h = mask.shape[0]
    rows, cols = np.nonzero(mask)
    x0 = origin[0] + cols * resolution
    y0 = origin[1] + (h - 1 - rows) * resolution
    x1 = x0 + resolution
    y1 = y0 + resolution
    w = np.asarray(waypoints, float)
    return any(segment_hits_open_squares(w[i], w[i + 1], x0, y0, x1, y1).any() for i in range(len(w) - 1))


def ticks_during(run, at_least: float = 0.3) -> int:
    """How many times another Python thread ran while ``run()`` was running (``run`` is
    repeated until ``at_least`` seconds have passed).

    No wall-clock threshold decides the answer: during the measurement the interpreter's
    switch interval is raised far beyond the run, so a thread that holds the GIL is never
    made to hand it over. The count is therefore exactly 0 when ``run`` holds the GIL
    throughout (the ticker, blocked on the GIL, cannot run; see
    ``test_the_gil_probe_tells_held_from_released``), and positive when ``run`` releases
    it for any stretch the OS scheduler gets to the ticker in, however slow the machine."""
    import sys
    import threading
    import time

    stamps = []
    stop = threading.Event()
    ticking = threading.Event()

    def tick():
        ticking.set()
        while not stop.is_set():
            stamps.append(time.perf_counter())
            time.sleep(0.0005)

    old = sys.getswitchinterval()
    t = threading.Thread(target=tick)
    t.start()
    ticking.wait()
    windows = []
    try:
        sys.setswitchinterval(1000.0)
        # Let the ticker take the GIL once more, so that it waits with the new interval
        # (a wait begun under the old one could still force one switch).
        time.sleep(0.01)
        first = time.perf_counter()
        while True:
            started = time.perf_counter()
            run()
            ended = time.perf_counter()
            windows.append((started, ended))
            if ended - first >= at_least:
                break
    finally:
        sys.setswitchinterval(old)
        stop.set()
        t.join()
    return sum(any(a < s < b for a, b in windows) for s in stamps)


@pytest.fixture(scope="session")
def map1_path() -> Path:
    return MAPS / "map1.bmp"


@pytest.fixture
def refused_map_file(tmp_path):
    """``refused_map_file(name, content, error, match)`` writes ``content`` (str or bytes)
    to ``tmp_path / name`` and checks that ``Map.load`` of it raises ``error`` whose message
    matches ``match``."""
    from pyimoabc import Map

    def check(name: str, content, error: type[Exception], match: str) -> None:
        path = tmp_path / name
        if isinstance(content, bytes):
            path.write_bytes(content)
        else:
            path.write_text(content)
        with pytest.raises(error, match=match):
            Map.load(path)

    return check
