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
fn vertex_codes(g: &OccupancyGrid) -> Vec<u8> {
    let (w, h) = (g.width(), g.height());
    let cells = g.cells();
    // Bottom-up cell value, shifted by one so that the border reads as free.
    let occ = |cx: usize, cy: usize| -> u8 {
        if cx == 0 || cy == 0 || cx > w || cy > h {
            0
        } else {
            u8::from(cells[(h - cy) * w + (cx - 1)])
        }
    };
    let mut codes = vec![0u8; (w + 1) * (h + 1)];
    for y in 0..=h {
        for x in 0..=w {
            let ne = occ(x + 1, y + 1);
            let nw = occ(x, y + 1);
            let sw = occ(x, y);
            let se = occ(x + 1, y);
            codes[y * (w + 1) + x] = ne | nw << 1 | sw << 2 | se << 3;
        }
    }
    codes
}

/// Labels the 8-connected obstacle components; returns labels (bottom-up, `u32::MAX` = free)
/// and the number of components.
fn label_components(g: &OccupancyGrid) -> (Vec<u32>, usize) {
    let (w, h) = (g.width() as i64, g.height() as i64);
    let mut labels = vec![u32::MAX; (w * h) as usize];
    let mut stack: Vec<(i64, i64)> = Vec::new();
    let mut count = 0u32;
    for cy in 0..h {
        for cx in 0..w {
            let i = (cy * w + cx) as usize;
            if labels[i] != u32::MAX || !g.cells()[((h - 1 - cy) * w + cx) as usize] {
                continue;
            }
            labels[i] = count;
            stack.push((cx, cy));
            while let Some((x, y)) = stack.pop() {
                for dy in -1..=1 {
                    for dx in -1..=1 {
                        let (nx, ny) = (x + dx, y + dy);
                        if g.occ(nx, ny) {
                            let j = (ny * w + nx) as usize;
                            if labels[j] == u32::MAX {
                                labels[j] = count;
                                stack.push((nx, ny));
                            }
                        }
                    }
                }
            }
            count += 1;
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
