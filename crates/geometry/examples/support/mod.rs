//! Helpers shared by the geometry examples and by the `core`, `geometry` and `planner`
//! benches of the root crate (which include this file by its path): a tiny deterministic
//! generator and the random block maps of the polygonization timings.
#![allow(dead_code)]

use std::collections::BinaryHeap;

use imoabc_geometry::MapStats;

/// The 4-connected neighbours of cell `(x, y)` in a `w × h` grid: left, right, below
/// (`y − 1`), above (`y + 1`), those inside the grid.
pub fn neighbours4(x: usize, y: usize, w: usize, h: usize) -> impl Iterator<Item = (usize, usize)> {
    let left = (x > 0).then(|| (x - 1, y));
    let right = (x + 1 < w).then_some((x + 1, y));
    let below = (y > 0).then(|| (x, y - 1));
    let above = (y + 1 < h).then_some((x, y + 1));
    [left, right, below, above].into_iter().flatten()
}

/// An entry of a Dijkstra heap: a distance and a cell index, ordered so that a
/// `BinaryHeap` (a max-heap) pops the smallest distance first, ties by the smallest index.
#[derive(PartialEq)]
struct HeapEntry(f64, usize);

impl Eq for HeapEntry {}

impl PartialOrd for HeapEntry {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for HeapEntry {
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        other.0.total_cmp(&self.0).then(other.1.cmp(&self.1))
    }
}

/// The octile distance between cells `from` and `to` (`(x, y)`) of a `w × h` grid whose
/// cells `free(x, y)` can be entered: the shortest 8-connected path between their centres
/// that never cuts a blocked cell's corner (a diagonal step needs both orthogonal
/// neighbours free; it costs √2), by Dijkstra. `None` when no path joins them.
pub fn octile_distance(
    w: usize,
    h: usize,
    free: impl Fn(usize, usize) -> bool,
    from: (usize, usize),
    to: (usize, usize),
) -> Option<f64> {
    let (w, h) = (w as i64, h as i64);
    let free = |x: i64, y: i64| x >= 0 && y >= 0 && x < w && y < h && free(x as usize, y as usize);
    let mut dist = vec![f64::INFINITY; (w * h) as usize];
    let (s, t) = (from.1 * w as usize + from.0, to.1 * w as usize + to.0);
    dist[s] = 0.0;
    let mut heap = BinaryHeap::from([HeapEntry(0.0, s)]);
    while let Some(HeapEntry(d, i)) = heap.pop() {
        if i == t {
            return Some(d);
        }
        if d > dist[i] {
            continue;
        }
        let (x, y) = (i as i64 % w, i as i64 / w);
        for (dx, dy) in [
            (1, 0),
            (-1, 0),
            (0, 1),
            (0, -1),
            (1, 1),
            (1, -1),
            (-1, 1),
            (-1, -1),
        ] {
            let (nx, ny) = (x + dx, y + dy);
            if !free(nx, ny) || (dx != 0 && dy != 0 && !(free(x + dx, y) && free(x, y + dy))) {
                continue;
            }
            let nd = d + if dx != 0 && dy != 0 {
                std::f64::consts::SQRT_2
            } else {
                1.0
            };
            let j = (ny * w + nx) as usize;
            if nd < dist[j] {
                dist[j] = nd;
                heap.push(HeapEntry(nd, j));
            }
        }
    }
    None
}

/// A map's polygonization counts for a report line: "`N` `cells`, `R` regions, `H` holes,
/// `V` vertices, `P` pieces, `Q` pinches" (`cells` names the obstacle cells).
pub fn stats_line(s: MapStats, cells: &str) -> String {
    format!(
        "{} {cells}, {} regions, {} holes, {} vertices, {} pieces, {} pinches",
        s.obstacle_cells, s.regions, s.holes, s.vertices, s.pieces, s.pinches
    )
}

/// SplitMix64: a tiny deterministic generator, for fixed inputs.
pub struct Rng(pub u64);

impl Rng {
    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in `[0, 1)` (the top 53 bits).
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in `lo..hi` (`hi > lo`).
    pub fn range_usize(&mut self, lo: usize, hi: usize) -> usize {
        lo + (self.next_u64() % (hi - lo) as u64) as usize
    }
}

/// A deterministic `n × n` mask of `n² / 2500` random discs and rotated rectangles, the
/// generator of the polygonization benches (`benches/geometry.rs`), with the shape sizes scaled by `size`
/// (the bench uses `size = n`; `size = 1000` keeps the cover near 30 % at every `n`).
pub fn big_mask(n: usize, size: f64) -> Vec<bool> {
    let mut rng = Rng(42);
    let shapes: Vec<(f64, f64, f64, f64, f64)> = (0..(n * n) / 2500)
        .map(|_| {
            let s = n as f64;
            (
                s * rng.unit(),
                s * rng.unit(),
                size * (0.005 + 0.02 * rng.unit()),
                size * (0.005 + 0.02 * rng.unit()),
                rng.unit() * 3.0,
            )
        })
        .collect();
    let mut mask = vec![false; n * n];
    for &(cx, cy, w, h, ang) in &shapes {
        let (sn, cs) = ang.sin_cos();
        let r = w.max(h) * 1.5;
        let (x0, x1) = ((cx - r).max(0.0) as usize, ((cx + r) as usize).min(n - 1));
        let (y0, y1) = ((cy - r).max(0.0) as usize, ((cy + r) as usize).min(n - 1));
        for y in y0..=y1 {
            for x in x0..=x1 {
                let (dx, dy) = (x as f64 + 0.5 - cx, y as f64 + 0.5 - cy);
                let (u, v) = (dx * cs + dy * sn, -dx * sn + dy * cs);
                if (u.abs() <= w && v.abs() <= h) || (ang > 2.0 && u * u + v * v <= w * w) {
                    mask[y * n + x] = true;
                }
            }
        }
    }
    mask
}
