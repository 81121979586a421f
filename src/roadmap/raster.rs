//! A raster map's pixels in cell units, for quick sound tests: the pixel walk that proves
//! a segment crosses an obstacle, the blocks of obstacle pixels round a pixel, and the
//! obstacle pixels near a corner.

use imoabc_geometry::{ObstacleMap, OccupancyGrid, Point};

use super::inflate::Corner;

/// Parameter gap (of a segment `a + t·(b − a)`) below which the raster walk does not look
/// at the piece between two grid-line crossings.
pub(super) const WALK_GAP: f64 = 1e-9;

/// How far (in cells) a point must be inside a cell for the raster walk to trust that the
/// segment crosses the cell's open interior despite rounding.
pub(super) const WALK_MARGIN: f64 = 1e-6;

/// At most this many obstacle pixels are kept per corner in [`NearPixels`].
pub(super) const NEAR_PIXELS: usize = 12;

/// The half-sizes (cells) of the windows searched for [`NearPixels`], smallest first.
pub(super) const NEAR_WINDOWS: [i64; 4] = [8, 16, 32, 64];

/// The obstacle pixels near a corner of a raster map that lie outside the corner's own
/// wedge (see [`Corner::in_wedge`]), nearest first: what can come close to an arc round the
/// corner. Empty with `reach = 0` on polygon maps.
pub(crate) struct NearPixels {
    /// Every such pixel whose distance from the corner is below `reach` is listed.
    pub reach: f64,
    /// Per pixel: its distance from the corner, and its box (min, max), world coordinates.
    pub boxes: Vec<(f64, Point, Point)>,
}

/// Rows a [`Block`] grows by, each way.
pub(super) const BLOCK_ROWS: i64 = 16;

/// A rectangle of obstacle pixels, cell units: `[x0, x1] × [y0, y1]`.
#[derive(Clone, Copy, Debug)]
pub(super) struct Block {
    pub(super) x0: f64,
    pub(super) y0: f64,
    pub(super) x1: f64,
    pub(super) y1: f64,
}

/// A raster map's pixels, bottom-up, for quick sound tests in cell units.
pub(super) struct Raster<'m> {
    pub(super) grid: &'m OccupancyGrid,
    pub(super) width: i64,
    pub(super) height: i64,
    /// Obstacle flags, row `y` (from the bottom) at `y·width`.
    pub(super) occ: Vec<bool>,
    /// Per obstacle pixel (same indexing): the first and one past the last column of its
    /// horizontal run of obstacle pixels.
    pub(super) runs: Vec<(u32, u32)>,
    pub(super) origin: [f64; 2],
    pub(super) resolution: f64,
}

impl<'m> Raster<'m> {
    pub(super) fn new(grid: &'m OccupancyGrid) -> Self {
        let (w, h) = (grid.width() as i64, grid.height() as i64);
        let occ: Vec<bool> = (0..h)
            .flat_map(|y| (0..w).map(move |x| (x, y)))
            .map(|(x, y)| grid.occ(x, y))
            .collect();
        let mut runs = vec![(0u32, 0u32); occ.len()];
        for y in 0..h {
            let row = (y * w) as usize;
            let mut x = 0;
            while x < w {
                if !occ[row + x as usize] {
                    x += 1;
                    continue;
                }
                let start = x;
                while x < w && occ[row + x as usize] {
                    x += 1;
                }
                for k in start..x {
                    runs[row + k as usize] = (start as u32, x as u32);
                }
            }
        }
        Raster {
            grid,
            width: w,
            height: h,
            occ,
            runs,
            origin: grid.origin(),
            resolution: grid.resolution(),
        }
    }

    /// A block of obstacle pixels round obstacle pixel `(x, y)`: its horizontal run, grown
    /// up and down (at most [`BLOCK_ROWS`] rows each way) while the rows' runs cover it.
    /// Its open interior lies inside the obstacles.
    pub(super) fn block(&self, x: i64, y: i64) -> Block {
        let run = |y: i64| self.runs[(y * self.width + x) as usize];
        let (x0, x1) = run(y);
        let covers = |yy: i64| {
            yy >= 0 && yy < self.height && self.occ(x, yy) && {
                let (a, b) = run(yy);
                a <= x0 && b >= x1
            }
        };
        let (mut y0, mut y1) = (y, y + 1);
        while y - y0 < BLOCK_ROWS && covers(y0 - 1) {
            y0 -= 1;
        }
        while y1 - y <= BLOCK_ROWS && covers(y1) {
            y1 += 1;
        }
        Block {
            x0: x0 as f64,
            y0: y0 as f64,
            x1: x1 as f64,
            y1: y1 as f64,
        }
    }

    /// Whether the walk's rejections are sound on this map against
    /// [`inside_tolerance`](super::inside_tolerance), whose relative tolerance is
    /// `inside_tolerance`: a pixel crossing the walk reports has an inside length of at
    /// least `2·WALK_MARGIN·res`, which must exceed the tolerance of any segment of the map
    /// box a hundredfold. (True unless the coordinates, counted in cells, run into the
    /// millions.)
    pub(super) fn trusted(&self, map: &ObstacleMap, inside_tolerance: f64) -> bool {
        let b = map.bounds();
        let scale = 2.0 * b.min.coords.amax().max(b.max.coords.amax()) + (b.max - b.min).norm();
        100.0 * inside_tolerance * scale < 2.0 * WALK_MARGIN * self.resolution
    }

    /// Whether pixel `(x, y)` (from the bottom-left) is an obstacle; outside: no.
    #[inline]
    pub(super) fn occ(&self, x: i64, y: i64) -> bool {
        x >= 0
            && y >= 0
            && x < self.width
            && y < self.height
            && self.occ[(y * self.width + x) as usize]
    }

    #[inline]
    pub(super) fn cell(&self, p: Point) -> (f64, f64) {
        (
            (p.x - self.origin[0]) / self.resolution,
            (p.y - self.origin[1]) / self.resolution,
        )
    }

    /// The first obstacle pixel (column and row from the bottom-left) whose open interior
    /// the segment from `(au, av)` to `(bu, bv)` (cell units) certainly crosses, walking
    /// from the first point: then the segment has positive length inside the obstacles
    /// (every obstacle pixel lies inside them). A pixel counts only when the midpoint of
    /// the segment's piece in it is [`WALK_MARGIN`] inside it; `None` proves nothing.
    pub(super) fn first_blocker(
        &self,
        (au, av): (f64, f64),
        (bu, bv): (f64, f64),
    ) -> Option<(i64, i64)> {
        let (du, dv) = (bu - au, bv - av);
        if !(du.is_finite() && dv.is_finite()) || (du == 0.0 && dv == 0.0) {
            return None;
        }
        // Along a grid line: blocked where the pixels on both sides are obstacles (their
        // shared open edge is inside the obstacles).
        if du == 0.0 && au.fract() == 0.0 {
            return self.along_line(au as i64, av, bv, |k, y| (k - 1, y, k, y));
        }
        if dv == 0.0 && av.fract() == 0.0 {
            return self.along_line(av as i64, au, bu, |k, x| (x, k - 1, x, k));
        }
        // Per axis: the next grid line, its parameter, the parameter step and the current
        // column (or row).
        let axis = |a: f64, d: f64| -> (f64, f64, f64, i64) {
            if d > 0.0 {
                let l = a.floor() + 1.0;
                (l, (l - a) / d, 1.0 / d, l as i64 - 1)
            } else if d < 0.0 {
                let l = a.ceil() - 1.0;
                (l, (l - a) / d, 1.0 / d, l as i64)
            } else {
                (0.0, f64::INFINITY, 0.0, a.floor() as i64)
            }
        };
        let (mut lx, mut tx, ix, mut cx) = axis(au, du);
        let (mut ly, mut ty, iy, mut cy) = axis(av, dv);
        let (sx, sy) = (du.signum(), dv.signum());
        let (kx, ky) = (sx as i64, sy as i64);
        // Cell coordinates inside the box are >= 0, so truncation is the floor there (and a
        // point a hair below 0 fails the margin test).
        let inside = |m: f64, k: i64| {
            m as i64 == k && m - k as f64 > WALK_MARGIN && k as f64 + 1.0 - m > WALK_MARGIN
        };
        let mut t = 0.0f64;
        loop {
            let next = tx.min(ty).min(1.0);
            if self.occ(cx, cy) && next - t > WALK_GAP {
                let tm = 0.5 * (t + next);
                if inside(au + tm * du, cx) && inside(av + tm * dv, cy) {
                    return Some((cx, cy));
                }
            }
            if next >= 1.0 {
                return None;
            }
            t = next;
            if tx <= next {
                lx += sx;
                tx = (lx - au) * ix;
                cx += kx;
            }
            if ty <= next {
                ly += sy;
                ty = (ly - av) * iy;
                cy += ky;
            }
        }
    }

    /// The walk of a segment along grid line `k` from coordinate `a` to `b` along the
    /// line: the first pixel of a pair on both sides of the line (`pair(k, m)` for the
    /// pixels along it) that are both obstacles, where the segment runs along their shared
    /// edge for more than [`WALK_MARGIN`].
    pub(super) fn along_line(
        &self,
        k: i64,
        a: f64,
        b: f64,
        pair: impl Fn(i64, i64) -> (i64, i64, i64, i64),
    ) -> Option<(i64, i64)> {
        let (lo, hi) = if a < b { (a, b) } else { (b, a) };
        let first = (lo.floor() as i64).max(0);
        let last = (hi.ceil() as i64).min(self.width.max(self.height));
        (first..last).find_map(|m| {
            let overlap = (hi.min(m as f64 + 1.0) - lo.max(m as f64)).max(0.0);
            let (x0, y0, x1, y1) = pair(k, m);
            (overlap > WALK_MARGIN && self.occ(x0, y0) && self.occ(x1, y1)).then_some((x1, y1))
        })
    }

    /// The obstacle pixels near `corner` outside its wedge (see [`NearPixels`]); none
    /// with `reach = 0` when the corner is not a grid vertex.
    pub(super) fn near_pixels(&self, corner: &Corner) -> NearPixels {
        let none = NearPixels {
            reach: 0.0,
            boxes: Vec::new(),
        };
        let (u, v) = self.cell(corner.p);
        let (x, y) = (u.round() as i64, v.round() as i64);
        if self.grid.world(x, y) != corner.p {
            return none;
        }
        let res = self.resolution;
        let mut boxes = Vec::new();
        for (k, &w) in NEAR_WINDOWS.iter().enumerate() {
            boxes.clear();
            for cy in (y - w).max(0)..(y + w).min(self.height) {
                for cx in (x - w).max(0)..(x + w).min(self.width) {
                    if !self.occ(cx, cy) {
                        continue;
                    }
                    let (lo, hi) = self.grid.cell_box(cx, cy);
                    let in_wedge = [lo, Point::new(hi.x, lo.y), hi, Point::new(lo.x, hi.y)]
                        .iter()
                        .all(|&q| corner.in_wedge(q));
                    if in_wedge {
                        continue;
                    }
                    let dx = (lo.x - corner.p.x).max(corner.p.x - hi.x).max(0.0);
                    let dy = (lo.y - corner.p.y).max(corner.p.y - hi.y).max(0.0);
                    boxes.push((dx.hypot(dy), lo, hi));
                }
            }
            // A pixel nearer than the window's half-size lies inside the window.
            let window = w as f64 * res * (1.0 - 1e-9);
            boxes.retain(|b| b.0 < window);
            boxes.sort_by(|a, b| a.0.total_cmp(&b.0));
            if boxes.len() > NEAR_PIXELS {
                let reach = boxes[NEAR_PIXELS].0;
                boxes.retain(|b| b.0 < reach);
                return NearPixels { reach, boxes };
            }
            if k + 1 == NEAR_WINDOWS.len() {
                return NearPixels {
                    reach: window,
                    boxes,
                };
            }
        }
        none
    }
}

/// Squared distance from the segment `ab` to the closed box `[lo, hi]` (0 when they meet).
pub(crate) fn segment_box_dist2(a: Point, b: Point, lo: Point, hi: Point) -> f64 {
    let d = b - a;
    // Does the segment meet the box? (slab clip on the closed box)
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    let mut meets = true;
    for (o, dd, mn, mx) in [(a.x, d.x, lo.x, hi.x), (a.y, d.y, lo.y, hi.y)] {
        if dd == 0.0 {
            if o < mn || o > mx {
                meets = false;
            }
        } else {
            let (u0, u1) = ((mn - o) / dd, (mx - o) / dd);
            let (u0, u1) = if u0 < u1 { (u0, u1) } else { (u1, u0) };
            t0 = t0.max(u0);
            t1 = t1.min(u1);
        }
    }
    if meets && t0 <= t1 {
        return 0.0;
    }
    let point_box = |p: Point| {
        let dx = (lo.x - p.x).max(p.x - hi.x).max(0.0);
        let dy = (lo.y - p.y).max(p.y - hi.y).max(0.0);
        dx * dx + dy * dy
    };
    let dd = d.norm_squared();
    let point_seg = |q: Point| {
        let t = if dd > 0.0 {
            ((q - a).dot(&d) / dd).clamp(0.0, 1.0)
        } else {
            0.0
        };
        (a + d * t - q).norm_squared()
    };
    [
        point_box(a),
        point_box(b),
        point_seg(lo),
        point_seg(hi),
        point_seg(Point::new(lo.x, hi.y)),
        point_seg(Point::new(hi.x, lo.y)),
    ]
    .into_iter()
    .fold(f64::INFINITY, f64::min)
}
