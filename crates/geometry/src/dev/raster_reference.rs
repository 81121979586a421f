//! A brute-force reference that works on the raw pixel squares of a grid, not on the
//! polygons, pieces or BVH. It is deliberately simple and slow (every obstacle pixel is
//! visited), and shares no query code with [`ObstacleMap`](crate::ObstacleMap), so tests —
//! here and in the planner — can use it as an independent check.
//!
//! The interior of the obstacles is the interior of the union of the closed obstacle pixel
//! squares, i.e. the open squares, the open edges shared by two obstacle pixels and the
//! corners surrounded by four, plus every *pinch point* (a corner where exactly two
//! diagonally opposite pixels are obstacles), so that no segment squeezes through a
//! diagonal contact. For collision the map box is closed: every cell outside the grid
//! counts as an obstacle pixel here, so the outside is interior, and so are the edges and
//! corners a border pixel shares with it. Distances are to the grid's own pixels only.

use crate::costmap::CostMap;
use crate::grid::OccupancyGrid;
use crate::Point;

fn cross(ax: f64, ay: f64, bx: f64, by: f64) -> f64 {
    ax * by - ay * bx
}

/// Whether `p` is on the closed segment `ab`.
fn on_segment(p: Point, a: Point, b: Point) -> bool {
    cross(b.x - a.x, b.y - a.y, p.x - a.x, p.y - a.y) == 0.0
        && p.x >= a.x.min(b.x)
        && p.x <= a.x.max(b.x)
        && p.y >= a.y.min(b.y)
        && p.y <= a.y.max(b.y)
}

/// Obstacle cells, bottom-up, as `(cx, cy)`.
fn obstacle_cells(g: &OccupancyGrid) -> impl Iterator<Item = (i64, i64)> + '_ {
    let (w, h) = (g.width() as i64, g.height() as i64);
    (0..h)
        .flat_map(move |cy| (0..w).map(move |cx| (cx, cy)))
        .filter(|&(cx, cy)| g.occ(cx, cy))
}

/// Whether bottom-up cell `(cx, cy)` is an obstacle, every cell outside the grid counting
/// as one (the closed box).
fn closed_occ(g: &OccupancyGrid, cx: i64, cy: i64) -> bool {
    let (w, h) = (g.width() as i64, g.height() as i64);
    cx < 0 || cy < 0 || cx >= w || cy >= h || g.occ(cx, cy)
}

/// The grid vertices of the closed box, bottom-up, as `(x, y)`.
fn box_vertices(g: &OccupancyGrid) -> impl Iterator<Item = (i64, i64)> {
    let (w, h) = (g.width() as i64, g.height() as i64);
    (0..=h).flat_map(move |y| (0..=w).map(move |x| (x, y)))
}

/// Pinch vertices of the closed box, world coordinates.
fn pinch_points(g: &OccupancyGrid) -> impl Iterator<Item = Point> + '_ {
    box_vertices(g).filter_map(move |(x, y)| {
        let ne = closed_occ(g, x, y);
        let nw = closed_occ(g, x - 1, y);
        let sw = closed_occ(g, x - 1, y - 1);
        let se = closed_occ(g, x, y - 1);
        let pinch = (ne && sw && !nw && !se) || (nw && se && !ne && !sw);
        pinch.then(|| g.world(x, y))
    })
}

/// Vertices of the closed box surrounded by four obstacle cells, world coordinates.
fn inner_corners(g: &OccupancyGrid) -> impl Iterator<Item = Point> + '_ {
    box_vertices(g).filter_map(move |(x, y)| {
        let all = closed_occ(g, x, y)
            && closed_occ(g, x - 1, y)
            && closed_occ(g, x - 1, y - 1)
            && closed_occ(g, x, y - 1);
        all.then(|| g.world(x, y))
    })
}

/// Open edges shared by two obstacle cells that lie in the closed box (a border pixel and
/// the outside share one), as closed-segment endpoints (world coordinates).
fn shared_edges(g: &OccupancyGrid) -> impl Iterator<Item = (Point, Point)> + '_ {
    let (w, h) = (g.width() as i64, g.height() as i64);
    let vertical = (0..=w).flat_map(move |x| {
        (0..h)
            .filter(move |&y| closed_occ(g, x - 1, y) && closed_occ(g, x, y))
            .map(move |y| (g.world(x, y), g.world(x, y + 1)))
    });
    let horizontal = (0..=h).flat_map(move |y| {
        (0..w)
            .filter(move |&x| closed_occ(g, x, y - 1) && closed_occ(g, x, y))
            .map(move |x| (g.world(x, y), g.world(x + 1, y)))
    });
    vertical.chain(horizontal)
}

/// The part `(t0, t1)` of segment `ab` (parameter in [0, 1]) inside the *open* square, if
/// it has positive length.
fn open_square_part(a: Point, b: Point, min: Point, max: Point) -> Option<(f64, f64)> {
    let mut t0 = 0.0f64;
    let mut t1 = 1.0f64;
    for (p, q, lo, hi) in [(a.x, b.x, min.x, max.x), (a.y, b.y, min.y, max.y)] {
        let dp = q - p;
        if dp == 0.0 {
            if p <= lo || p >= hi {
                return None;
            }
        } else {
            let ta = (lo - p) / dp;
            let tb = (hi - p) / dp;
            t0 = t0.max(ta.min(tb));
            t1 = t1.min(ta.max(tb));
        }
    }
    (t0 < t1).then_some((t0, t1))
}

/// Length of the overlap of `ab` with the axis-aligned edge `pq` when they are collinear.
fn axis_edge_overlap(a: Point, b: Point, p: Point, q: Point) -> f64 {
    if p.x == q.x {
        if a.x == p.x && b.x == p.x {
            let lo = a.y.min(b.y).max(p.y.min(q.y));
            let hi = a.y.max(b.y).min(p.y.max(q.y));
            return (hi - lo).max(0.0);
        }
    } else if a.y == p.y && b.y == p.y {
        let lo = a.x.min(b.x).max(p.x.min(q.x));
        let hi = a.x.max(b.x).min(p.x.max(q.x));
        return (hi - lo).max(0.0);
    }
    0.0
}

/// The pixel squares, shared edges, four-cell corners and pinch points of a grid in its
/// closed box, listed once so that many brute-force queries can be run on the same grid.
/// Every query still visits every listed item.
#[derive(Clone, Debug)]
pub struct PixelReference {
    squares: Vec<(Point, Point)>,
    shared: Vec<(Point, Point)>,
    inner_corners: Vec<Point>,
    pinches: Vec<Point>,
    /// The closed map box.
    min: Point,
    max: Point,
}

impl PixelReference {
    /// Lists the grid's obstacle pixel squares, shared edges, inner corners and pinch points.
    pub fn new(g: &OccupancyGrid) -> Self {
        Self {
            squares: obstacle_cells(g)
                .map(|(cx, cy)| g.cell_box(cx, cy))
                .collect(),
            shared: shared_edges(g).collect(),
            inner_corners: inner_corners(g).collect(),
            pinches: pinch_points(g).collect(),
            min: g.world(0, 0),
            max: g.world(g.width() as i64, g.height() as i64),
        }
    }

    /// Whether `p` lies in the closed map box.
    fn in_box(&self, p: Point) -> bool {
        self.min.x <= p.x && p.x <= self.max.x && self.min.y <= p.y && p.y <= self.max.y
    }

    /// Whether `p` is in the obstacles' interior (see the module docs); every point outside
    /// the closed box is.
    pub fn point_in_interior(&self, p: Point) -> bool {
        !self.in_box(p)
            || self
                .squares
                .iter()
                .any(|&(min, max)| min.x < p.x && p.x < max.x && min.y < p.y && p.y < max.y)
            || self
                .shared
                .iter()
                .any(|&(s, e)| on_segment(p, s, e) && p != s && p != e)
            || self.inner_corners.contains(&p)
            || self.pinches.contains(&p)
    }

    /// Whether the closed segment `ab` meets the obstacles' interior.
    pub fn segment_meets_interior(&self, a: Point, b: Point) -> bool {
        if a == b || !(self.in_box(a) && self.in_box(b)) {
            return self.point_in_interior(a) || self.point_in_interior(b);
        }
        self.squares
            .iter()
            .any(|&(min, max)| open_square_part(a, b, min, max).is_some())
            || self
                .shared
                .iter()
                .any(|&(p, q)| axis_edge_overlap(a, b, p, q) > 0.0)
            || self.pinches.iter().any(|&q| on_segment(q, a, b))
    }

    /// Whether a segment of the polyline `points` meets the obstacles' interior (by
    /// [`PixelReference::segment_meets_interior`]; none does for fewer than two points).
    pub fn polyline_meets_interior(&self, points: &[Point]) -> bool {
        points
            .windows(2)
            .any(|s| self.segment_meets_interior(s[0], s[1]))
    }

    /// Length of the segment `ab` inside the obstacles' interior within the closed box (the
    /// part outside the box is not counted).
    pub fn segment_inside_length(&self, a: Point, b: Point) -> f64 {
        if a == b {
            return 0.0;
        }
        let len = (b - a).norm();
        let squares: f64 = self
            .squares
            .iter()
            .filter_map(|&(min, max)| open_square_part(a, b, min, max))
            .map(|(t0, t1)| (t1 - t0) * len)
            .sum();
        let edges: f64 = self
            .shared
            .iter()
            .map(|&(p, q)| axis_edge_overlap(a, b, p, q))
            .sum();
        squares + edges
    }

    /// Distance from the closed segment `ab` to the nearest closed obstacle pixel square
    /// (`f64::INFINITY` when there is none).
    pub fn segment_distance(&self, a: Point, b: Point) -> f64 {
        // Touching or entering any square: distance 0 (a cheap first pass).
        let touches = self.squares.iter().any(|&(min, max)| {
            let corners = [min, Point::new(max.x, min.y), max, Point::new(min.x, max.y)];
            let inside = |p: Point| min.x <= p.x && p.x <= max.x && min.y <= p.y && p.y <= max.y;
            inside(a)
                || inside(b)
                || (0..4).any(|k| segments_intersect(a, b, corners[k], corners[(k + 1) % 4]))
        });
        if touches {
            return 0.0;
        }
        squares_distance(self.squares.iter().copied(), a, b)
    }
}

/// Whether `p` is in the obstacles' interior (see the module docs).
pub fn point_in_interior(g: &OccupancyGrid, p: Point) -> bool {
    PixelReference::new(g).point_in_interior(p)
}

/// Whether the closed segment `ab` meets the obstacles' interior.
pub fn segment_meets_interior(g: &OccupancyGrid, a: Point, b: Point) -> bool {
    PixelReference::new(g).segment_meets_interior(a, b)
}

/// Length of the segment `ab` inside the obstacles' interior.
pub fn segment_inside_length(g: &OccupancyGrid, a: Point, b: Point) -> f64 {
    PixelReference::new(g).segment_inside_length(a, b)
}

/// Distance from point `p` to the closed segment `ab`.
fn point_segment_distance(p: Point, a: Point, b: Point) -> f64 {
    let ab = b - a;
    let l2 = ab.norm_squared();
    if l2 == 0.0 {
        return (p - a).norm();
    }
    let t = ((p - a).dot(&ab) / l2).clamp(0.0, 1.0);
    (p - (a + ab * t)).norm()
}

/// Whether closed segments `ab` and `cd` intersect.
fn segments_intersect(a: Point, b: Point, c: Point, d: Point) -> bool {
    let o1 = cross(b.x - a.x, b.y - a.y, c.x - a.x, c.y - a.y);
    let o2 = cross(b.x - a.x, b.y - a.y, d.x - a.x, d.y - a.y);
    let o3 = cross(d.x - c.x, d.y - c.y, a.x - c.x, a.y - c.y);
    let o4 = cross(d.x - c.x, d.y - c.y, b.x - c.x, b.y - c.y);
    if ((o1 > 0.0 && o2 < 0.0) || (o1 < 0.0 && o2 > 0.0))
        && ((o3 > 0.0 && o4 < 0.0) || (o3 < 0.0 && o4 > 0.0))
    {
        return true;
    }
    on_segment(c, a, b) || on_segment(d, a, b) || on_segment(a, c, d) || on_segment(b, c, d)
}

/// Distance between two closed segments.
fn segment_segment_distance(a: Point, b: Point, c: Point, d: Point) -> f64 {
    if segments_intersect(a, b, c, d) {
        return 0.0;
    }
    point_segment_distance(a, c, d)
        .min(point_segment_distance(b, c, d))
        .min(point_segment_distance(c, a, b))
        .min(point_segment_distance(d, a, b))
}

/// Distance from the closed segment `ab` to the nearest closed obstacle pixel square
/// (`f64::INFINITY` when there is none).
pub fn segment_distance(g: &OccupancyGrid, a: Point, b: Point) -> f64 {
    squares_distance(obstacle_cells(g).map(|(cx, cy)| g.cell_box(cx, cy)), a, b)
}

fn squares_distance(squares: impl Iterator<Item = (Point, Point)>, a: Point, b: Point) -> f64 {
    let (sx0, sx1) = (a.x.min(b.x), a.x.max(b.x));
    let (sy0, sy1) = (a.y.min(b.y), a.y.max(b.y));
    let mut best = f64::INFINITY;
    for (min, max) in squares {
        // Cheap lower bound: distance between the two bounding boxes.
        let gx = (min.x - sx1).max(sx0 - max.x).max(0.0);
        let gy = (min.y - sy1).max(sy0 - max.y).max(0.0);
        if (gx * gx + gy * gy).sqrt() >= best {
            continue;
        }
        let inside = |p: Point| min.x <= p.x && p.x <= max.x && min.y <= p.y && p.y <= max.y;
        if inside(a) || inside(b) {
            return 0.0;
        }
        let corners = [min, Point::new(max.x, min.y), max, Point::new(min.x, max.y)];
        for k in 0..4 {
            best = best.min(segment_segment_distance(
                a,
                b,
                corners[k],
                corners[(k + 1) % 4],
            ));
        }
        if best == 0.0 {
            return 0.0;
        }
    }
    best
}

/// The exact line integral of `cm`'s cell cost along segment `ab`, by clipping it against
/// every cell's closed square (no grid walk, unlike [`CostMap::segment_integral`]): a piece
/// of positive length inside a square counts the cell's cost, halved when the piece runs
/// along the square's edge and a neighbour shares that edge (so the two cells beside an
/// edge each count half).
pub fn cost_integral(cm: &CostMap, a: Point, b: Point) -> f64 {
    let (w, h, res, o) = (cm.width(), cm.height(), cm.resolution(), cm.origin());
    let len = (b - a).norm();
    let mut sum = 0.0;
    // Only the cells of the segment's bounding box (one more on each side) can hold a
    // piece of it.
    let span = |lo: f64, hi: f64, origin: f64, n: usize| {
        let first = (((lo - origin) / res).floor() - 1.0).max(0.0) as usize;
        let last = (((hi - origin) / res).ceil() + 1.0).clamp(0.0, n as f64) as usize;
        first..last.max(first)
    };
    let cols = span(a.x.min(b.x), a.x.max(b.x), o[0], w);
    let ups = span(a.y.min(b.y), a.y.max(b.y), o[1], h);
    let rows = (h - ups.end.min(h))..(h - ups.start.min(h));
    for row in rows {
        for col in cols.clone() {
            let (x0, y0) = (o[0] + col as f64 * res, o[1] + (h - 1 - row) as f64 * res);
            let (x1, y1) = (x0 + res, y0 + res);
            let (mut lo, mut hi) = (0.0f64, 1.0f64);
            let mut on_edge_line = false;
            let mut inside = true;
            for (p, d, mn, mx) in [(a.x, b.x - a.x, x0, x1), (a.y, b.y - a.y, y0, y1)] {
                if d == 0.0 {
                    if p < mn || p > mx {
                        inside = false;
                    }
                    on_edge_line |= p == mn || p == mx;
                } else {
                    let (t0, t1) = ((mn - p) / d, (mx - p) / d);
                    lo = lo.max(t0.min(t1));
                    hi = hi.min(t0.max(t1));
                }
            }
            if !inside || hi <= lo {
                continue;
            }
            let cost = f64::from(cm.cells()[row * w + col]);
            // Along an edge: half, unless the map ends there (no neighbour shares it).
            let shared = if on_edge_line {
                let vertical = b.x == a.x;
                let at_min = if vertical { a.x == x0 } else { a.y == y0 };
                let (ncol, nrow) = match (vertical, at_min) {
                    (true, true) => (col as i64 - 1, row as i64),
                    (true, false) => (col as i64 + 1, row as i64),
                    (false, true) => (col as i64, row as i64 + 1),
                    (false, false) => (col as i64, row as i64 - 1),
                };
                ncol >= 0 && nrow >= 0 && ncol < w as i64 && nrow < h as i64
            } else {
                false
            };
            sum += (hi - lo) * len * cost * if shared { 0.5 } else { 1.0 };
        }
    }
    sum
}
