//! Outline tracing: the exact boundary (exterior and holes) of every 8-connected obstacle
//! region of a grid, along pixel edges.
//!
//! Boundary edges are directed with the obstacle on their left, so exteriors come out
//! counter-clockwise and holes clockwise (y up). At a *pinch* vertex (two diagonally
//! opposite obstacle cells, the other two free) the tracer turns right, which keeps the two
//! cells in one region (8-connectivity for obstacles, 4-connectivity for free space). No
//! simplification is done: the polygons are exactly the union of the obstacle pixels, with a
//! vertex only where the outline turns.

use crate::grid::OccupancyGrid;
use crate::polygon::Polygon;
use crate::Point;

/// Directions E, N, W, S as unit steps.
const DX: [i64; 4] = [1, 0, -1, 0];
const DY: [i64; 4] = [0, 1, 0, -1];

/// The result of tracing a grid.
pub(crate) struct Traced {
    /// One polygon per 8-connected obstacle region, in world coordinates.
    pub polygons: Vec<Polygon>,
    /// Pinch vertices (world coordinates).
    pub pinches: Vec<Point>,
}

/// Outgoing boundary directions (bits E, N, W, S) for each 4-bit vertex code
/// `ne | nw << 1 | sw << 2 | se << 3` of the cells around a vertex.
const OUT: [u8; 16] = {
    let mut t = [0u8; 16];
    let mut c = 0;
    while c < 16 {
        let (ne, nw, sw, se) = (c & 1 != 0, c & 2 != 0, c & 4 != 0, c & 8 != 0);
        t[c] = (ne && !se) as u8
            | ((nw && !ne) as u8) << 1
            | ((sw && !nw) as u8) << 2
            | ((se && !sw) as u8) << 3;
        c += 1;
    }
    t
};

/// The 4-bit code of every grid vertex, `(w + 1) × (h + 1)`, bottom-up, row-major.
///
/// Built row by row from two zero-padded cell rows (the border reads as free), without
/// per-vertex bounds checks.
fn vertex_codes(g: &OccupancyGrid) -> Vec<u8> {
    let (w, h) = (g.width(), g.height());
    let cells = g.cells();
    let mut codes = vec![0u8; (w + 1) * (h + 1)];
    // Bottom-up cell rows `y - 1` (below the vertex row) and `y` (above it); `pad[x + 1]` is cell x.
    let mut below = vec![0u8; w + 2];
    let mut above = vec![0u8; w + 2];
    for (y, out) in codes.chunks_exact_mut(w + 1).enumerate() {
        if y < h {
            let row = &cells[(h - 1 - y) * w..(h - y) * w];
            for (a, &c) in above[1..=w].iter_mut().zip(row) {
                *a = u8::from(c);
            }
        } else {
            above.fill(0);
        }
        for (x, code) in out.iter_mut().enumerate() {
            let (ne, nw, sw, se) = (above[x + 1], above[x], below[x], below[x + 1]);
            *code = ne | nw << 1 | sw << 2 | se << 3;
        }
        std::mem::swap(&mut above, &mut below);
    }
    codes
}

/// Finds the root of run `i`, halving the path on the way.
fn find(parent: &mut [u32], mut i: u32) -> u32 {
    while parent[i as usize] != i {
        let p = parent[parent[i as usize] as usize];
        parent[i as usize] = p;
        i = p;
    }
    i
}

/// Labels the 8-connected obstacle components; returns labels (bottom-up, `u32::MAX` = free)
/// and the number of components.
///
/// Works on horizontal runs: a run joins every run of the row below that it touches, even
/// diagonally, in a union-find whose root is always the run that comes first in the
/// bottom-up, left-to-right scan. Components are numbered in the order of their first cell
/// in that scan.
fn label_components(g: &OccupancyGrid) -> (Vec<u32>, usize) {
    let (w, h) = (g.width(), g.height());
    let cells = g.cells();
    // Runs `[x0, x1)` of obstacle cells, row by row bottom-up; `row_start[cy]` is row cy's first.
    let mut runs: Vec<(u32, u32)> = Vec::new();
    let mut row_start: Vec<usize> = Vec::with_capacity(h + 1);
    let mut parent: Vec<u32> = Vec::new();
    for cy in 0..h {
        row_start.push(runs.len());
        let row = &cells[(h - 1 - cy) * w..(h - cy) * w];
        let mut x = 0;
        while x < w {
            if row[x] {
                let s = x;
                while x < w && row[x] {
                    x += 1;
                }
                parent.push(runs.len() as u32);
                runs.push((s as u32, x as u32));
            } else {
                x += 1;
            }
        }
        if cy > 0 {
            // Runs [s, e) and [s', e') of neighbouring rows touch (8-connected) iff
            // s' <= e and s <= e'.
            let (mut i, below_end) = (row_start[cy - 1], row_start[cy]);
            for j in row_start[cy]..runs.len() {
                let (s, e) = runs[j];
                while i < below_end && runs[i].1 < s {
                    i += 1;
                }
                let mut k = i;
                while k < below_end && runs[k].0 <= e {
                    let (a, b) = (find(&mut parent, k as u32), find(&mut parent, j as u32));
                    if a != b {
                        let (lo, hi) = (a.min(b), a.max(b));
                        parent[hi as usize] = lo;
                    }
                    k += 1;
                }
            }
        }
    }
    row_start.push(runs.len());
    // Roots come first in scan order, so one pass numbers the components.
    let mut run_label = vec![0u32; runs.len()];
    let mut count = 0u32;
    for r in 0..runs.len() {
        let root = find(&mut parent, r as u32) as usize;
        run_label[r] = if root == r {
            count += 1;
            count - 1
        } else {
            run_label[root]
        };
    }
    let mut labels = vec![u32::MAX; w * h];
    for cy in 0..h {
        for r in row_start[cy]..row_start[cy + 1] {
            let (x0, x1) = runs[r];
            labels[cy * w + x0 as usize..cy * w + x1 as usize].fill(run_label[r]);
        }
    }
    (labels, count as usize)
}

/// Traces every boundary loop of the grid's obstacles.
pub(crate) fn trace(g: &OccupancyGrid) -> Traced {
    let (w, h) = (g.width() as i64, g.height() as i64);
    let (labels, regions) = label_components(g);
    let mut polygons = vec![Polygon::default(); regions];
    let vw = w + 1;
    let mut visited = vec![0u8; ((w + 1) * (h + 1)) as usize];
    let codes = vertex_codes(g);
    let out_dirs = |x: i64, y: i64| OUT[codes[(y * vw + x) as usize] as usize];
    let mut ring: Vec<(i64, i64)> = Vec::new();
    for sy in 0..=h {
        for sx in 0..=w {
            if codes[(sy * vw + sx) as usize] == 0 || codes[(sy * vw + sx) as usize] == 15 {
                continue;
            }
            let mut todo = out_dirs(sx, sy) & !visited[(sy * vw + sx) as usize];
            while todo != 0 {
                let sd = todo.trailing_zeros() as usize;
                ring.clear();
                let (mut x, mut y, mut d) = (sx, sy, sd);
                loop {
                    visited[(y * vw + x) as usize] |= 1 << d;
                    x += DX[d];
                    y += DY[d];
                    let outs = out_dirs(x, y);
                    let nd = if outs.count_ones() == 1 {
                        outs.trailing_zeros() as usize
                    } else {
                        (d + 3) % 4 // pinch: turn right, keeping diagonal cells together
                    };
                    if nd != d {
                        ring.push((x, y));
                    }
                    d = nd;
                    if (x, y, d) == (sx, sy, sd) {
                        break;
                    }
                }
                todo = out_dirs(sx, sy) & !visited[(sy * vw + sx) as usize];
                // The cell on the left of the first edge owns this loop.
                let (lx, ly) = match sd {
                    0 => (sx, sy),
                    1 => (sx - 1, sy),
                    2 => (sx - 1, sy - 1),
                    _ => (sx, sy - 1),
                };
                let label = labels[(ly * w + lx) as usize] as usize;
                let area2: i64 = (0..ring.len())
                    .map(|i| {
                        let (p, q) = (ring[i], ring[(i + 1) % ring.len()]);
                        p.0 * q.1 - q.0 * p.1
                    })
                    .sum();
                let world: Vec<Point> = ring.iter().map(|&(x, y)| g.world(x, y)).collect();
                if area2 > 0 {
                    polygons[label].exterior = world;
                } else {
                    polygons[label].holes.push(world);
                }
            }
        }
    }
    let mut pinches = Vec::new();
    for y in 1..h {
        for x in 1..w {
            let code = codes[(y * vw + x) as usize];
            if code == 0b0101 || code == 0b1010 {
                pinches.push(g.world(x, y));
            }
        }
    }
    Traced { polygons, pinches }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The plain 8-neighbour flood fill, numbering components by their first cell in the
    /// bottom-up, left-to-right scan: the reference for the run-based labelling.
    fn flood_labels(g: &OccupancyGrid) -> (Vec<u32>, usize) {
        let (w, h) = (g.width() as i64, g.height() as i64);
        let mut labels = vec![u32::MAX; (w * h) as usize];
        let mut count = 0u32;
        for cy in 0..h {
            for cx in 0..w {
                if labels[(cy * w + cx) as usize] != u32::MAX || !g.occ(cx, cy) {
                    continue;
                }
                labels[(cy * w + cx) as usize] = count;
                let mut stack = vec![(cx, cy)];
                while let Some((x, y)) = stack.pop() {
                    for (dx, dy) in (-1..=1).flat_map(|dx| (-1..=1).map(move |dy| (dx, dy))) {
                        let (nx, ny) = (x + dx, y + dy);
                        if g.occ(nx, ny) && labels[(ny * w + nx) as usize] == u32::MAX {
                            labels[(ny * w + nx) as usize] = count;
                            stack.push((nx, ny));
                        }
                    }
                }
                count += 1;
            }
        }
        (labels, count as usize)
    }

    /// The vertex codes from `OccupancyGrid::occ`, the reference for the row-wise version.
    fn occ_codes(g: &OccupancyGrid) -> Vec<u8> {
        let (w, h) = (g.width() as i64, g.height() as i64);
        let mut codes = Vec::new();
        for y in 0..=h {
            for x in 0..=w {
                let b = |cx, cy| u8::from(g.occ(cx, cy));
                codes.push(b(x, y) | b(x - 1, y) << 1 | b(x - 1, y - 1) << 2 | b(x, y - 1) << 3);
            }
        }
        codes
    }

    #[test]
    fn run_labels_and_row_codes_match_the_plain_versions() {
        let mut state = 0x1234_5678_9abc_def0u64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        for case in 0..300 {
            let (w, h) = (1 + (next() % 23) as usize, 1 + (next() % 19) as usize);
            let density = (case % 10) as u64;
            let cells: Vec<bool> = (0..w * h).map(|_| next() % 10 < density).collect();
            let g = OccupancyGrid::new(w, h, cells, 1.0, [0.0, 0.0]).unwrap();
            assert_eq!(label_components(&g), flood_labels(&g), "case {case}");
            assert_eq!(vertex_codes(&g), occ_codes(&g), "case {case}");
        }
    }
}
