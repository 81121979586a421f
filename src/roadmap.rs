//! Roadmaps over a map's obstacles, shared by the exact reference front
//! ([`crate::reference`]) and the planner.
//!
//! [`VisibilityGraph`] holds the convex corners of the obstacle polygons and, computed on
//! first use per corner and then cached, the corners each one sees: the classic reduced
//! visibility graph (Lozano-Pérez & Wesley 1979) of the zero-clearance problem, which also
//! bounds the tangent graphs of every clearance `c > 0` (see [`VisibilityGraph::visible_from`]).
//!
//! ```
//! use imoabc::geometry::{ObstacleMap, Point};
//! use imoabc::roadmap::VisibilityGraph;
//! // 20 x 20 map, one 4 x 4 block in the middle.
//! let mask: Vec<bool> = (0..400).map(|i| (8..12).contains(&(i % 20)) && (8..12).contains(&(i / 20))).collect();
//! let map = ObstacleMap::from_mask(20, 20, &mask, 1.0, [0.0, 0.0]).unwrap();
//! let graph = VisibilityGraph::new(&map);
//! assert_eq!(graph.corners().len(), 4);
//! let route = graph.shortest_path(Point::new(0.0, 0.0), Point::new(20.0, 20.0)).unwrap();
//! assert_eq!(route.len(), 3); // round one corner of the block
//! ```

use std::sync::OnceLock;

use imoabc_geometry::{ObstacleMap, OccupancyGrid, Point};

use crate::reference::inflate::{Corner, Obstacles};
use crate::reference::visibility::Context;

/// Parameter gap (of a segment `a + t·(b − a)`) below which the raster walk does not look
/// at the piece between two grid-line crossings.
const WALK_GAP: f64 = 1e-9;

/// How far (in cells) a point must be inside a cell for the raster walk to trust that the
/// segment crosses the cell's open interior despite rounding.
const WALK_MARGIN: f64 = 1e-6;

/// The relative tolerance of [`inside_tolerance`].
const INSIDE_TOLERANCE: f64 = 1e-12;

/// At most this many obstacle pixels are kept per corner in [`NearPixels`].
const NEAR_PIXELS: usize = 12;

/// The half-sizes (cells) of the windows searched for [`NearPixels`], smallest first.
const NEAR_WINDOWS: [i64; 4] = [8, 16, 32, 64];

/// The reduced visibility graph of a map's obstacles: convex corners, and for each corner
/// the corners it sees (c = 0).
///
/// Building it is cheap (the corners only); each corner's visible list is computed on first
/// use (`O(n)` segment tests, most rejected by cheap arithmetic and, on raster maps, a walk
/// over the pixels) and cached in a [`OnceLock`], so one graph serves every clearance level
/// and every start–goal query on the map, from any number of threads. The lists are a pure
/// function of the map: which thread computed what first never changes them.
pub struct VisibilityGraph<'m> {
    map: &'m ObstacleMap,
    obstacles: Obstacles,
    points: Vec<Point>,
    raster: Option<Raster<'m>>,
    /// The corners bucketed by tile, on raster maps (see [`CornerTiles`]).
    tiles: Option<CornerTiles>,
    visible: Vec<OnceLock<Vec<usize>>>,
    near: Vec<OnceLock<NearPixels>>,
}

/// The obstacle pixels near a corner of a raster map that lie outside the corner's own
/// wedge (see [`Corner::in_wedge`]), nearest first: what can come close to an arc round the
/// corner. Empty with `reach = 0` on polygon maps.
pub(crate) struct NearPixels {
    /// Every such pixel whose distance from the corner is below `reach` is listed.
    pub reach: f64,
    /// Per pixel: its distance from the corner, and its box (min, max), world coordinates.
    pub boxes: Vec<(f64, Point, Point)>,
}

impl<'m> VisibilityGraph<'m> {
    /// The graph of `map`'s obstacles: the convex corners of all polygon rings (exteriors
    /// and holes; a pinch point, where an outline touches itself, gives a corner per pass).
    /// No visibility is computed yet.
    pub fn new(map: &'m ObstacleMap) -> Self {
        let obstacles = Obstacles::new(map);
        let points: Vec<Point> = obstacles.corners.iter().map(|c| c.p).collect();
        let visible = (0..points.len()).map(|_| OnceLock::new()).collect();
        let near = (0..points.len()).map(|_| OnceLock::new()).collect();
        let raster = map.occupancy().map(Raster::new).filter(|r| r.trusted(map));
        let tiles = raster.as_ref().map(|r| CornerTiles::new(r, &points));
        VisibilityGraph {
            map,
            obstacles,
            points,
            raster,
            tiles,
            visible,
            near,
        }
    }

    /// The map the graph was built on.
    pub fn map(&self) -> &'m ObstacleMap {
        self.map
    }

    /// The convex corners, world coordinates; a corner's index is its position here.
    pub fn corners(&self) -> &[Point] {
        &self.points
    }

    /// The corners with their normal cones and rings (for the tangent searches).
    pub(crate) fn obstacles(&self) -> &Obstacles {
        &self.obstacles
    }

    /// The corners `j` that corner `corner` sees, by increasing index: every `j` whose
    /// point differs from `corner`'s and whose segment to it does not enter the obstacles'
    /// interior, i.e. has zero inside length by the geometry crate. Exactly: `j` is listed
    /// when, for the segment `ab` from the lower index to the higher,
    /// `!map.segment_collides(a, b)` or `map.segment_inside_length(a, b) <= 10⁻¹²·(|ab| +
    /// |a|∞ + |b|∞)` (the crate's inside length of a segment that merely touches a corner
    /// can come out a few ulps above zero when coordinates are not exact binary fractions,
    /// e.g. on a 0.05 m grid). So every pair with zero inside length is listed, and every
    /// pair listed has zero inside length up to rounding. Running along an edge and
    /// touching corners is allowed; so is passing a pinch point (such a segment collides at
    /// `c = 0`, where the searches reject it; a tangent beside it may be feasible for
    /// `c > 0`). No bitangent filter is applied. The relation is symmetric. An index out of
    /// range gets an empty list.
    ///
    /// # Why these are the only targets at every clearance level
    /// Let the common tangent `T` of the circles of radius `c > 0` round corners `P_i` and
    /// `P_j` have clearance at least `c`. Write the points of `P_iP_j` as
    /// `P(λ) = P_i + λ(P_j − P_i)`, `λ ∈ [0, 1]`, and those of `T` as `T(λ)`, from the
    /// tangent point on `P_i`'s circle to the one on `P_j`'s. For an outer tangent
    /// `T(λ) = P(λ) + c·u` (one unit normal `u`), for an inner tangent
    /// `T(λ) = P(λ) + c·(1 − 2λ)·u`, and for a tangent from a point (start or goal) to a
    /// circle `T(λ) = P(λ) + λc·u`: in every case each point of `P_iP_j` is within `c` of
    /// `T`. A point `q` of an obstacle's open interior, on the other hand, is more than `c`
    /// from `T`: some disc `B(q, ε)` lies in the obstacle, and if `q` were within `c` of a
    /// point `t` of `T`, the obstacle point `q + (ε/2)·(t − q)/|t − q|` would be closer
    /// than `c` to `T`. So `P_iP_j` meets no interior point and has zero inside length.
    ///
    /// The searches use circles a hair bigger than the clearance they test
    /// (`r = c·(1 + 10⁻⁹) + 10⁻⁹`): the same argument then shows that `P_iP_j` can only
    /// enter the obstacles at points less than `r − c` deep (every point `ρ` deep gives an
    /// obstacle point `ρ` closer to `T`). On a raster map a segment between grid vertices
    /// that enters the obstacles has points at least `res / (2·max(W, H))` deep (`W × H`
    /// cells of size `res`), far more than that hair.
    pub fn visible_from(&self, corner: usize) -> &[usize] {
        match self.visible.get(corner) {
            Some(cell) => cell.get_or_init(|| self.compute_visible(corner)),
            None => &[],
        }
    }

    /// The corners that the point `p` sees, by increasing index: every corner `j` with
    /// `P_j ≠ p` whose segment from `p` does not enter the obstacles' interior (the test of
    /// [`visible_from`](Self::visible_from), on the segment from `p` to `P_j`). Computed
    /// afresh, `O(n)`; a non-finite `p` sees nothing.
    pub fn visible_from_point(&self, p: Point) -> Vec<usize> {
        if !(p.x.is_finite() && p.y.is_finite()) {
            return Vec::new();
        }
        self.scan(p, |j, blockers| {
            let q = self.points[j];
            if q == p || self.obstacles.corners[j].enters(p - q) {
                return false;
            }
            if let (Some(r), Some(b)) = (self.raster.as_ref(), blockers) {
                if b.blocked(r, q) {
                    return false;
                }
            }
            self.exact_clear(p, q)
        })
    }

    /// The corners `j` for which `keep(j, blockers)` holds, by increasing index. On raster
    /// maps the corners are visited tile by tile in rings round `p`, and a tile that the
    /// blocks found so far hide from `p` ([`Blockers::hides_box`]) is skipped: each of its
    /// corners' segments from `p` certainly crosses an obstacle, so `keep` (which must
    /// reject such corners) would reject it. Elsewhere every corner is visited.
    fn scan(
        &self,
        p: Point,
        mut keep: impl FnMut(usize, Option<&mut Blockers>) -> bool,
    ) -> Vec<usize> {
        let (Some(r), Some(tiles)) = (self.raster.as_ref(), self.tiles.as_ref()) else {
            return (0..self.points.len()).filter(|&j| keep(j, None)).collect();
        };
        let mut blockers = Blockers::new(r, p);
        let mut out = Vec::new();
        let (ou, ov) = blockers.o;
        let (cx, cy) = tiles.tile_of(ou, ov);
        let rings = tiles.tw.max(tiles.th) as i64;
        for ring in 0..=rings {
            // Every tile of this ring and beyond is at least (ring − 1) tiles away.
            let near = ((ring - 1).max(0) as f64) * TILE;
            if ring > 1 && blockers.hidden_everywhere_beyond() < near * near {
                break;
            }
            for (tx, ty) in ring_tiles(cx, cy, ring) {
                let Some(list) = tiles.list(tx, ty) else {
                    continue;
                };
                if list.is_empty() {
                    continue;
                }
                let (u0, v0) = (tx as f64 * TILE, ty as f64 * TILE);
                if ring > 1 && blockers.hides_box((u0, v0), (u0 + TILE, v0 + TILE)) {
                    continue;
                }
                for &j in list {
                    if !blockers.hides(r.cell(self.points[j])) && keep(j, Some(&mut blockers)) {
                        out.push(j);
                    }
                }
            }
        }
        out.sort_unstable();
        out
    }

    /// Whether the segment `ab` has zero length inside the obstacles' interior (on raster
    /// maps, a pixel walk first rejects segments that certainly cross an obstacle pixel).
    pub(crate) fn segment_clear(&self, a: Point, b: Point) -> bool {
        if let Some(r) = &self.raster {
            if r.first_blocker(r.cell(a), r.cell(b)).is_some() {
                return false;
            }
        }
        self.exact_clear(a, b)
    }

    /// Whether the segment `ab` has zero length inside the obstacles' interior by the
    /// geometry crate, up to rounding: it does not collide, or its inside length is at most
    /// [`inside_tolerance`]. (The crate's inside length of a segment that only touches an
    /// obstacle can come out a few ulps above zero when the coordinates are not exact
    /// binary fractions, e.g. a 0.05 m resolution.)
    fn exact_clear(&self, a: Point, b: Point) -> bool {
        let map = self.map;
        !map.segment_collides(a, b) || map.segment_inside_length(a, b) <= inside_tolerance(a, b)
    }

    fn compute_visible(&self, i: usize) -> Vec<usize> {
        let corners = &self.obstacles.corners;
        let pi = self.points[i];
        let ci = &corners[i];
        self.scan(pi, |j, blockers| {
            let cj = &corners[j];
            let pj = cj.p;
            if j == i || pj == pi {
                return false;
            }
            // Cheap arithmetic first: a segment that starts into the obstacle at either end.
            let d = pj - pi;
            if ci.enters(d) || cj.enters(-d) {
                return false;
            }
            // A list already made answers for the pair (the test is a function of the
            // unordered pair).
            if let Some(list) = self.visible[j].get() {
                return list.binary_search(&i).is_ok();
            }
            if let (Some(r), Some(b)) = (self.raster.as_ref(), blockers) {
                if b.blocked(r, pj) {
                    return false;
                }
            }
            let (a, b) = if i < j { (pi, pj) } else { (pj, pi) };
            self.exact_clear(a, b)
        })
    }

    /// The obstacle pixels near corner `i` (see [`NearPixels`]), computed on first use.
    pub(crate) fn near_pixels(&self, i: usize) -> Option<&NearPixels> {
        let raster = self.raster.as_ref()?;
        let corner = self.obstacles.corners.get(i)?;
        Some(self.near[i].get_or_init(|| raster.near_pixels(corner)))
    }

    /// The shortest collision-free route from `start` to `goal` (touching obstacles
    /// allowed, squeezing through a pinch point not; see ARCHITECTURE.md, "Maps and geometry"), as its polyline: start,
    /// the convex corners it bends round, goal. `None` when there is none, or when `start`
    /// or `goal` is not a finite point of the map box or lies inside an obstacle.
    /// `start == goal` gives the one-point route.
    ///
    /// Its length equals that of [`crate::reference::shortest_path`] at clearance 0 (the
    /// same search, here over this graph's cached lists).
    pub fn shortest_path(&self, start: Point, goal: Point) -> Option<Vec<Point>> {
        let ok = |p: Point| {
            p.x.is_finite()
                && p.y.is_finite()
                && self.map.point_in_box(p)
                && !self.map.point_in_obstacle(p)
        };
        if !(ok(start) && ok(goal)) {
            return None;
        }
        if start == goal {
            return Some(vec![start]);
        }
        Context::new(self, start, goal).route(0.0)
    }
}

/// The inside length up to which a segment counts as not entering the obstacles:
/// `10⁻¹²·(|ab| + |a|∞ + |b|∞)`, thousands of times the rounding of the geometry crate's
/// clipping and far below any real crossing of a pixel or polygon.
pub(crate) fn inside_tolerance(a: Point, b: Point) -> f64 {
    INSIDE_TOLERANCE * ((b - a).norm() + a.coords.amax() + b.coords.amax())
}

/// A raster map's pixels, bottom-up, for quick sound tests in cell units.
struct Raster<'m> {
    grid: &'m OccupancyGrid,
    width: i64,
    height: i64,
    /// Obstacle flags, row `y` (from the bottom) at `y·width`.
    occ: Vec<bool>,
    /// Per obstacle pixel (same indexing): the first and one past the last column of its
    /// horizontal run of obstacle pixels.
    runs: Vec<(u32, u32)>,
    origin: [f64; 2],
    resolution: f64,
}

impl<'m> Raster<'m> {
    fn new(grid: &'m OccupancyGrid) -> Self {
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
    fn block(&self, x: i64, y: i64) -> Block {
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

    /// Whether the walk's rejections are sound against [`inside_tolerance`] on this map: a
    /// pixel crossing it reports has an inside length of at least `2·WALK_MARGIN·res`,
    /// which must exceed the tolerance of any segment of the map box a hundredfold. (True
    /// unless the coordinates, counted in cells, run into the millions.)
    fn trusted(&self, map: &ObstacleMap) -> bool {
        let b = map.bounds();
        let scale = 2.0 * b.min.coords.amax().max(b.max.coords.amax()) + (b.max - b.min).norm();
        100.0 * INSIDE_TOLERANCE * scale < 2.0 * WALK_MARGIN * self.resolution
    }

    /// Whether pixel `(x, y)` (from the bottom-left) is an obstacle; outside: no.
    #[inline]
    fn occ(&self, x: i64, y: i64) -> bool {
        x >= 0
            && y >= 0
            && x < self.width
            && y < self.height
            && self.occ[(y * self.width + x) as usize]
    }

    #[inline]
    fn cell(&self, p: Point) -> (f64, f64) {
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
    fn first_blocker(&self, (au, av): (f64, f64), (bu, bv): (f64, f64)) -> Option<(i64, i64)> {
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
    fn along_line(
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
    fn near_pixels(&self, corner: &Corner) -> NearPixels {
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

/// The corners of a raster map bucketed into square tiles of [`TILE`] cells (cell units
/// from the grid's bottom-left), each tile's list by increasing index.
struct CornerTiles {
    tw: usize,
    th: usize,
    lists: Vec<Vec<usize>>,
}

impl CornerTiles {
    fn new(raster: &Raster<'_>, points: &[Point]) -> Self {
        let tw = ((raster.width as f64 / TILE).ceil() as usize).max(1);
        let th = ((raster.height as f64 / TILE).ceil() as usize).max(1);
        let mut tiles = Self {
            tw,
            th,
            lists: vec![Vec::new(); tw * th],
        };
        for (j, &p) in points.iter().enumerate() {
            let (u, v) = raster.cell(p);
            let (tx, ty) = tiles.tile_of(u, v);
            tiles.lists[ty as usize * tw + tx as usize].push(j);
        }
        tiles
    }

    /// The tile holding cell-unit point `(u, v)`, clamped to the grid.
    fn tile_of(&self, u: f64, v: f64) -> (i64, i64) {
        let clamp = |x: f64, n: usize| ((x / TILE).floor().max(0.0) as i64).min(n as i64 - 1);
        (clamp(u, self.tw), clamp(v, self.th))
    }

    fn list(&self, tx: i64, ty: i64) -> Option<&[usize]> {
        if tx < 0 || ty < 0 || tx >= self.tw as i64 || ty >= self.th as i64 {
            return None;
        }
        Some(&self.lists[ty as usize * self.tw + tx as usize])
    }
}

/// The tiles at Chebyshev distance `ring` from `(cx, cy)`, each once.
fn ring_tiles(cx: i64, cy: i64, ring: i64) -> impl Iterator<Item = (i64, i64)> {
    let side = (-ring..=ring).flat_map(move |d| {
        let edges = [(cx + d, cy - ring), (cx + d, cy + ring)];
        let n = if ring == 0 { 1 } else { 2 };
        edges.into_iter().take(n)
    });
    let rest = (-ring + 1..ring).flat_map(move |d| [(cx - ring, cy + d), (cx + ring, cy + d)]);
    side.chain(rest)
}

/// Angular bins of [`Blockers`].
const BINS: usize = 512;

/// How far inside a block's angular span (in pseudo-angle, about radians) a bin must lie
/// for [`Blockers::hide`] to count it hidden behind the block: far above rounding, so a
/// direction in it crosses the block by a chord far longer than [`WALK_GAP`].
const HIDE_MARGIN: f64 = 1e-3;

/// Side of the square tiles, in cells, that [`CornerTiles`] buckets corners into.
const TILE: f64 = 16.0;

/// The pseudo-angle of `(dx, dy)` in `[0, 4]`, increasing with the angle from the +x axis.
#[inline]
fn pseudo_angle(dx: f64, dy: f64) -> f64 {
    let p = dx / (dx.abs() + dy.abs());
    if dy >= 0.0 {
        1.0 - p
    } else {
        3.0 + p
    }
}

/// The pseudo-angle interval `[lo, hi]` the directions `angles` span, the shorter way
/// round: when they straddle the +x axis (a spread of more than a half turn), the angles
/// below 2 are moved up by a full turn, so `hi` may exceed 4 (bins are taken modulo).
fn pseudo_span(angles: &mut [f64]) -> (f64, f64) {
    let span = |a: &[f64]| {
        a.iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &x| {
                (lo.min(x), hi.max(x))
            })
    };
    let (lo, hi) = span(angles);
    if hi - lo <= 2.0 {
        return (lo, hi);
    }
    for a in angles.iter_mut() {
        if *a < 2.0 {
            *a += 4.0;
        }
    }
    span(angles)
}

#[inline]
fn bin_of(a: f64) -> usize {
    ((a * (BINS as f64 / 4.0)) as usize).min(BINS - 1)
}

/// Rows a [`Block`] grows by, each way.
const BLOCK_ROWS: i64 = 16;

/// A rectangle of obstacle pixels, cell units: `[x0, x1] × [y0, y1]`.
#[derive(Clone, Copy, Debug)]
struct Block {
    x0: f64,
    y0: f64,
    x1: f64,
    y1: f64,
}

/// The obstacle blocks found blocking segments from one point, by direction: per angular
/// bin, the nearest block known to span (part of) it. A segment from the point that
/// crosses its bin's block is blocked without a walk.
struct Blockers {
    /// The point, cell units.
    o: (f64, f64),
    /// Per bin: the block and its farthest corner's squared distance from `o`.
    bins: Vec<Option<(Block, f64)>>,
    /// Per bin: a squared distance from `o` beyond which every point whose direction lies
    /// in the bin is certainly hidden (a known block spans the whole bin, and such a point
    /// lies behind it); infinity where no block is known to.
    hidden_beyond: Vec<f64>,
}

impl Blockers {
    fn new(raster: &Raster<'_>, p: Point) -> Self {
        Blockers {
            o: raster.cell(p),
            bins: vec![None; BINS],
            hidden_beyond: vec![f64::INFINITY; BINS],
        }
    }

    /// Whether the segment from the point to `q` certainly crosses the open interior of
    /// obstacle pixels: first against the block of its direction's bin, then by a walk
    /// (whose blocking pixel's block is remembered).
    fn blocked(&mut self, raster: &Raster<'_>, q: Point) -> bool {
        let (ou, ov) = self.o;
        let (qu, qv) = raster.cell(q);
        let (du, dv) = (qu - ou, qv - ov);
        let bin = bin_of(pseudo_angle(du, dv));
        if let Some((block, _)) = self.bins[bin] {
            if crosses_block(self.o, (du, dv), &block) {
                return true;
            }
        }
        match raster.first_blocker(self.o, (qu, qv)) {
            Some((x, y)) => {
                self.remember(raster.block(x, y));
                true
            }
            None => false,
        }
    }

    /// Files `block` under every bin its directions span, where it is nearer than the
    /// block there.
    fn remember(&mut self, block: Block) {
        let (ou, ov) = self.o;
        let mut angles = [0.0f64; 4];
        let mut n = 0;
        let mut far = 0.0f64;
        for (x, y) in [
            (block.x0, block.y0),
            (block.x1, block.y0),
            (block.x0, block.y1),
            (block.x1, block.y1),
        ] {
            let (dx, dy) = (x - ou, y - ov);
            far = far.max(dx * dx + dy * dy);
            if dx != 0.0 || dy != 0.0 {
                angles[n] = pseudo_angle(dx, dy);
                n += 1;
            }
        }
        let angles = &mut angles[..n];
        // (When the point is on the block's boundary the span is at most a half turn and
        // still a superset.)
        let (lo, hi) = pseudo_span(angles);
        self.hide(&block);
        let (b0, b1) = (bin_of(lo), (hi * (BINS as f64 / 4.0)) as usize);
        for b in b0..=b1.max(b0).min(b0 + BINS - 1) {
            let slot = &mut self.bins[b % BINS];
            if slot.is_none_or(|(_, f)| f > far) {
                *slot = Some((block, far));
            }
        }
    }

    /// Marks the bins that `block`, shrunk by [`WALK_MARGIN`] (as [`crosses_block`]
    /// shrinks it), spans with [`HIDE_MARGIN`] to spare on both sides: beyond the shrunk
    /// block's farthest corner every direction in such a bin crosses it.
    fn hide(&mut self, block: &Block) {
        let (ou, ov) = self.o;
        let m = WALK_MARGIN;
        let (x0, y0, x1, y1) = (block.x0 + m, block.y0 + m, block.x1 - m, block.y1 - m);
        if ou > x0 && ou < x1 && ov > y0 && ov < y1 {
            return;
        }
        let mut angles = [0.0f64; 4];
        let mut far = 0.0f64;
        for (k, (x, y)) in [(x0, y0), (x1, y0), (x0, y1), (x1, y1)]
            .into_iter()
            .enumerate()
        {
            let (dx, dy) = (x - ou, y - ov);
            if dx == 0.0 && dy == 0.0 {
                return;
            }
            far = far.max(dx * dx + dy * dy);
            angles[k] = pseudo_angle(dx, dy);
        }
        let (lo, hi) = pseudo_span(&mut angles);
        if hi - lo >= 2.0 {
            return;
        }
        let per = BINS as f64 / 4.0;
        let first = ((lo + HIDE_MARGIN) * per).ceil() as usize;
        let end = ((hi - HIDE_MARGIN) * per).floor() as usize;
        for b in first..end {
            let slot = &mut self.hidden_beyond[b % BINS];
            *slot = slot.min(far);
        }
    }

    /// Whether every point of the cell-unit box `[min, max]` is certainly hidden: the box
    /// is farther than each bin it spans is hidden beyond. `false` when the box holds or
    /// touches the point.
    fn hides_box(&self, (u0, v0): (f64, f64), (u1, v1): (f64, f64)) -> bool {
        let (ou, ov) = self.o;
        if ou >= u0 && ou <= u1 && ov >= v0 && ov <= v1 {
            return false;
        }
        let gx = (u0 - ou).max(ou - u1).max(0.0);
        let gy = (v0 - ov).max(ov - v1).max(0.0);
        let near2 = gx * gx + gy * gy;
        let mut angles = [0.0f64; 4];
        for (k, (x, y)) in [(u0, v0), (u1, v0), (u0, v1), (u1, v1)]
            .into_iter()
            .enumerate()
        {
            angles[k] = pseudo_angle(x - ou, y - ov);
        }
        let (lo, hi) = pseudo_span(&mut angles);
        let per = BINS as f64 / 4.0;
        let (b0, b1) = ((lo * per).floor() as usize, (hi * per).floor() as usize);
        (b0..=b1).all(|b| self.hidden_beyond[b % BINS] < near2)
    }

    /// Whether the cell-unit point `(u, v)` is certainly hidden: farther than its
    /// direction's bin is hidden beyond.
    #[inline]
    fn hides(&self, (u, v): (f64, f64)) -> bool {
        let (du, dv) = (u - self.o.0, v - self.o.1);
        if du == 0.0 && dv == 0.0 {
            return false;
        }
        self.hidden_beyond[bin_of(pseudo_angle(du, dv))] < du * du + dv * dv
    }

    /// The largest squared distance any bin is hidden beyond.
    fn hidden_everywhere_beyond(&self) -> f64 {
        self.hidden_beyond.iter().copied().fold(0.0, f64::max)
    }
}

/// Whether the segment `o + t·d`, `t ∈ [0, 1]` (cell units) certainly crosses the open
/// interior of `block`: it meets the block shrunk by [`WALK_MARGIN`] in a piece of
/// positive length (so at least `2·WALK_MARGIN` long inside the block).
#[inline]
fn crosses_block((ou, ov): (f64, f64), (du, dv): (f64, f64), block: &Block) -> bool {
    let (mut lo, mut hi) = (0.0f64, 1.0f64);
    for (o, d, a, b) in [(ou, du, block.x0, block.x1), (ov, dv, block.y0, block.y1)] {
        let (min, max) = (a + WALK_MARGIN, b - WALK_MARGIN);
        if d == 0.0 {
            if !(min < o && o < max) {
                return false;
            }
        } else {
            let (t0, t1) = ((min - o) / d, (max - o) / d);
            let (t0, t1) = if t0 < t1 { (t0, t1) } else { (t1, t0) };
            lo = lo.max(t0);
            hi = hi.min(t1);
        }
    }
    hi - lo > WALK_GAP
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
