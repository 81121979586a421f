//! The exact queries of [`ObstacleMap`]: point, segment and polyline against the obstacles
//! and the map box, whose edge is a wall for collision (`edge.rs`) and nothing for
//! clearance. None allocates; all are safe to call from many threads at once.

use parry2d_f64::partitioning::{BvhNode, TraversalAction};

use crate::pieces::Pieces;
use crate::prim::{
    clip_box, clip_convex, collinear_overlap, point_on_segment, segment_box, segment_box_dist2,
    segment_convex, Vector,
};
use crate::world::ObstacleMap;

/// Where (as fractions of the way from `a` to `b`) an unbounded segment clearance query
/// looks up the distance-transform bound before its search: the least of them is its
/// first limit. On the bundled maps, ends and middle made the query 1.0–1.3× faster than
/// the ends alone; five points were no faster than three.
const SEGMENT_BOUND_SAMPLES: [f64; 3] = [0.0, 0.5, 1.0];
use crate::Point;

/// The distance from a segment (or polyline) to the nearest obstacle, with the two nearest points.
///
/// With no obstacles, `distance` is `f64::INFINITY` and both points are the query's first point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Clearance {
    /// Euclidean distance to the nearest obstacle (0 when touching or inside).
    pub distance: f64,
    /// The nearest point on the query segment or polyline.
    pub on_segment: Point,
    /// The nearest point on an obstacle.
    pub on_obstacle: Point,
}

/// Exact piece geometry behind the BVH leaves.
trait PieceSet {
    /// Parameter interval of the segment inside piece `i` (open piece when `strict`).
    fn clip(&self, i: usize, a: Point, d: Vector, strict: bool) -> Option<(f64, f64)>;
    /// Squared distance from the segment to closed piece `i`, with nearest points.
    fn dist2(&self, i: usize, a: Point, d: Vector) -> (f64, Point, Point);
}

impl PieceSet for [(Point, Point)] {
    #[inline(always)]
    fn clip(&self, i: usize, a: Point, d: Vector, strict: bool) -> Option<(f64, f64)> {
        let (min, max) = self[i];
        clip_box(a, d, min, max, strict)
    }
    #[inline(always)]
    fn dist2(&self, i: usize, a: Point, d: Vector) -> (f64, Point, Point) {
        let (min, max) = self[i];
        segment_box(a, d, min, max)
    }
}

impl PieceSet for [Vec<Point>] {
    #[inline(always)]
    fn clip(&self, i: usize, a: Point, d: Vector, strict: bool) -> Option<(f64, f64)> {
        clip_convex(a, d, &self[i], strict)
    }
    #[inline(always)]
    fn dist2(&self, i: usize, a: Point, d: Vector) -> (f64, Point, Point) {
        segment_convex(a, d, &self[i])
    }
}

/// Whether `p` is strictly inside the counter-clockwise convex piece `v`. Only convex
/// pieces need it: a map of rectangles comes from a raster, whose grid answers point
/// queries ([`ObstacleMap::point_in_obstacle`]).
#[inline(always)]
fn convex_contains_strict(v: &[Point], p: Point) -> bool {
    let n = v.len();
    (0..n).all(|k| {
        let (s, e) = (v[k], v[(k + 1) % n]);
        (e.x - s.x) * (p.y - s.y) - (e.y - s.y) * (p.x - s.x) > 0.0
    })
}

#[inline(always)]
fn node_box(node: &BvhNode) -> (Point, Point) {
    (node.mins(), node.maxs())
}

fn collides_with<P: PieceSet + ?Sized>(m: &ObstacleMap, pieces: &P, a: Point, d: Vector) -> bool {
    let mut hit = false;
    m.piece_bvh.traverse(|node| {
        if let Some(i) = node.leaf_data() {
            if pieces.clip(i as usize, a, d, true).is_some() {
                hit = true;
                return TraversalAction::EarlyExit;
            }
            return TraversalAction::Prune;
        }
        let (min, max) = node_box(node);
        if clip_box(a, d, min, max, false).is_some() {
            TraversalAction::Continue
        } else {
            TraversalAction::Prune
        }
    });
    hit
}

fn inside_length_with<P: PieceSet + ?Sized>(
    m: &ObstacleMap,
    pieces: &P,
    a: Point,
    d: Vector,
) -> f64 {
    let mut sum = 0.0;
    m.piece_bvh.traverse(|node| {
        if let Some(i) = node.leaf_data() {
            if let Some((lo, hi)) = pieces.clip(i as usize, a, d, true) {
                sum += hi - lo;
            }
            return TraversalAction::Prune;
        }
        let (min, max) = node_box(node);
        if clip_box(a, d, min, max, false).is_some() {
            TraversalAction::Continue
        } else {
            TraversalAction::Prune
        }
    });
    sum * d.norm()
}

/// Best-first nearest piece, only considering distances below `max_d2`.
fn clearance_with<P: PieceSet + ?Sized>(
    m: &ObstacleMap,
    pieces: &P,
    a: Point,
    d: Vector,
    max_d2: f64,
) -> Option<(f64, Point, Point)> {
    let b = a + d;
    let smin = a.inf(&b);
    let smax = a.sup(&b);
    let line = LineBound::new(a, d);
    m.piece_bvh
        .find_best(
            max_d2,
            |node, best| {
                if best == 0.0 {
                    return f64::MAX;
                }
                let (min, max) = node_box(node);
                // Cheap lower bounds first (box to box, then box to the segment's line); the
                // exact one only if the node may beat `best`.
                let gx = (min.x - smax.x).max(smin.x - max.x).max(0.0);
                let gy = (min.y - smax.y).max(smin.y - max.y).max(0.0);
                let lb = (gx * gx + gy * gy).max(line.dist2(min, max));
                if lb >= best {
                    return lb;
                }
                segment_box_dist2(a, d, min, max)
            },
            |i, _best| {
                let (d2, ps, po) = pieces.dist2(i as usize, a, d);
                Some((d2, (ps, po)))
            },
        )
        .map(|(_, (d2, (ps, po)))| (d2, ps, po))
}

/// A lower bound of the squared distance from a segment to a box: the box's distance to
/// the segment's supporting line (0 when the line meets the box, or the segment is a
/// point). A little lowered, so that rounding never lifts it above the true distance.
struct LineBound {
    origin: Point,
    normal: Vector,
}

impl LineBound {
    #[inline]
    fn new(a: Point, d: Vector) -> Self {
        let len = d.norm();
        let normal = if len > 0.0 {
            Vector::new(-d.y / len, d.x / len)
        } else {
            Vector::zeros()
        };
        Self { origin: a, normal }
    }

    #[inline]
    fn dist2(&self, min: Point, max: Point) -> f64 {
        let n = self.normal;
        let (cx, cy) = (0.5 * (min.x + max.x), 0.5 * (min.y + max.y));
        let (hx, hy) = (0.5 * (max.x - min.x), 0.5 * (max.y - min.y));
        let gap = (n.x * (cx - self.origin.x) + n.y * (cy - self.origin.y)).abs()
            - (n.x.abs() * hx + n.y.abs() * hy);
        if gap > 0.0 {
            gap * gap * (1.0 - 1e-9)
        } else {
            0.0
        }
    }
}

fn clearance_at_least_with<P: PieceSet + ?Sized>(
    m: &ObstacleMap,
    pieces: &P,
    a: Point,
    d: Vector,
    c2: f64,
) -> bool {
    let mut close = false;
    let line = LineBound::new(a, d);
    m.piece_bvh.traverse(|node| {
        if let Some(i) = node.leaf_data() {
            if pieces.dist2(i as usize, a, d).0 < c2 {
                close = true;
                return TraversalAction::EarlyExit;
            }
            return TraversalAction::Prune;
        }
        let (min, max) = node_box(node);
        if line.dist2(min, max) < c2 && segment_box_dist2(a, d, min, max) < c2 {
            TraversalAction::Continue
        } else {
            TraversalAction::Prune
        }
    });
    !close
}

impl ObstacleMap {
    #[inline]
    fn seams_apply(&self, d: Vector) -> bool {
        !self.seams.is_empty() && (!self.seams_horizontal || d.y == 0.0)
    }

    /// Length of the segment that runs along seams (shared edges inside the obstacles).
    fn seam_length(&self, a: Point, d: Vector, stop_at_first: bool) -> f64 {
        if !self.seams_apply(d) {
            return 0.0;
        }
        let mut sum = 0.0;
        if self.seams_horizontal {
            // Only a horizontal segment can run along a horizontal seam: binary search its y.
            let start = self.seams.partition_point(|s| s[0].y < a.y);
            for s in self.seams[start..].iter().take_while(|s| s[0].y == a.y) {
                sum += collinear_overlap(a, d, s[0], s[1]);
                if stop_at_first && sum > 0.0 {
                    break;
                }
            }
            return sum;
        }
        self.seam_bvh.traverse(|node| {
            if let Some(i) = node.leaf_data() {
                let s = self.seams[i as usize];
                sum += collinear_overlap(a, d, s[0], s[1]);
                if stop_at_first && sum > 0.0 {
                    return TraversalAction::EarlyExit;
                }
                return TraversalAction::Prune;
            }
            let (min, max) = node_box(node);
            if clip_box(a, d, min, max, false).is_some() {
                TraversalAction::Continue
            } else {
                TraversalAction::Prune
            }
        });
        sum
    }

    /// Whether the closed segment `ab` passes through, starts at or ends at a pinch point.
    ///
    /// The BVH is culled with the segment's bounding box (exact comparisons, no parameter
    /// arithmetic), and each candidate is tested on the true endpoints, so a segment that
    /// ends exactly on a pinch corner is always caught.
    fn touches_pinch(&self, a: Point, b: Point) -> bool {
        if self.pinches.is_empty() {
            return false;
        }
        let (lo, hi) = (a.inf(&b), a.sup(&b));
        let mut hit = false;
        self.pinch_bvh.traverse(|node| {
            let (min, max) = node_box(node);
            if min.x > hi.x || max.x < lo.x || min.y > hi.y || max.y < lo.y {
                return TraversalAction::Prune;
            }
            if let Some(i) = node.leaf_data() {
                if point_on_segment(self.pinches[i as usize], a, b) {
                    hit = true;
                    return TraversalAction::EarlyExit;
                }
                return TraversalAction::Prune;
            }
            TraversalAction::Continue
        });
        hit
    }

    /// Whether `p` is in an obstacle's interior (on an outer edge or convex corner: no; at a
    /// pinch point: yes), counting the outside of the map box and its walls as obstacle:
    /// a point outside the closed box (or not finite), or on the box's edge beside an
    /// obstacle, is inside. [`point_on_wall`](Self::point_on_wall) tells the last case apart.
    pub fn point_in_obstacle(&self, p: Point) -> bool {
        if !self.point_in_box(p) || self.walls.contains(p) {
            return true;
        }
        if let Some(g) = &self.grid {
            return grid_point_interior(g, p);
        }
        let Pieces::Convex(pieces) = &self.pieces else {
            return false;
        };
        let mut inside = false;
        self.piece_bvh.traverse(|node| {
            let (min, max) = node_box(node);
            if !(min.x <= p.x && p.x <= max.x && min.y <= p.y && p.y <= max.y) {
                return TraversalAction::Prune;
            }
            if let Some(i) = node.leaf_data() {
                if convex_contains_strict(&pieces[i as usize], p) {
                    inside = true;
                    return TraversalAction::EarlyExit;
                }
            }
            TraversalAction::Continue
        });
        inside
            || self
                .seams
                .iter()
                .any(|s| p != s[0] && p != s[1] && point_on_segment(p, s[0], s[1]))
            || self.pinches.contains(&p)
    }

    /// Whether `p` lies on the map box's edge where it is a wall: beside an obstacle (on a
    /// stretch of the edge that an obstacle covers from inside), or at a point where an
    /// obstacle touches the edge (see the crate docs).
    pub fn point_on_wall(&self, p: Point) -> bool {
        self.walls.contains(p) || (self.touches_pinch(p, p) && self.on_box_edge(p))
    }

    /// Whether `p` lies on the edge of the closed map box.
    fn on_box_edge(&self, p: Point) -> bool {
        let b = self.bounds;
        self.point_in_box(p)
            && (p.x == b.min.x || p.x == b.max.x || p.y == b.min.y || p.y == b.max.y)
    }

    /// Whether the closed segment `ab` meets an obstacle's interior, the outside of the map
    /// box counting as obstacle. Running along an obstacle's edge or touching its corner is
    /// allowed, and so is running along the box's edge beside free space; leaving the box,
    /// running along its edge beside an obstacle, and passing through (or ending at) a
    /// pinch point are not.
    pub fn segment_collides(&self, a: Point, b: Point) -> bool {
        if self.segment_leaves_box(a, b) {
            return true;
        }
        let d = b - a;
        if d.x == 0.0 && d.y == 0.0 {
            return self.point_in_obstacle(a);
        }
        if self.walls.segment_meets(a, b) {
            return true;
        }
        let hit = match &self.pieces {
            Pieces::Rects(r) => collides_with(self, r.as_slice(), a, d),
            Pieces::Convex(c) => collides_with(self, c.as_slice(), a, d),
        };
        hit || self.touches_pinch(a, b) || self.seam_length(a, d, true) > 0.0
    }

    /// Length of the segment that lies inside the obstacles' interior, walls of the map box
    /// included (0 for a free segment); the part outside the box is
    /// [`segment_outside_box_length`](Self::segment_outside_box_length). The two together are
    /// the continuous constraint violation of a path. A segment that only passes a pinch
    /// point collides but has inside length 0.
    pub fn segment_inside_length(&self, a: Point, b: Point) -> f64 {
        let d = b - a;
        if d.x == 0.0 && d.y == 0.0 {
            return 0.0;
        }
        let walls = self.walls.segment_length(a, b);
        if let Some(g) = &self.grid {
            let res = g.resolution();
            if (d.x.abs() + d.y.abs()) / res <= GRID_WALK_MAX_CELLS {
                return grid_inside_length(g, self.bounds, a, b) + walls;
            }
        }
        let pieces = match &self.pieces {
            Pieces::Rects(r) => inside_length_with(self, r.as_slice(), a, d),
            Pieces::Convex(c) => inside_length_with(self, c.as_slice(), a, d),
        };
        pieces + self.seam_length(a, d, false) + walls
    }

    /// Distance from the closed segment `ab` to the nearest obstacle (0 when it touches or
    /// enters one), with the nearest points. `f64::INFINITY` when the map has no obstacles.
    pub fn segment_clearance(&self, a: Point, b: Point) -> Clearance {
        self.segment_clearance_below(a, b, f64::MAX)
            .unwrap_or(Clearance {
                distance: f64::INFINITY,
                on_segment: a,
                on_obstacle: a,
            })
    }

    /// An upper bound of the clearance of `p` (its distance to the nearest obstacle), from
    /// the occupancy grid's distance transform ([`distance::ClearanceBound`], made on the
    /// first call): at most about two cells above the exact clearance inside the map box,
    /// valid everywhere. `f64::INFINITY` for polygon maps and maps without obstacles.
    ///
    /// [`distance::ClearanceBound`]: crate::distance::ClearanceBound
    pub fn clearance_upper_bound(&self, p: Point) -> f64 {
        self.clearance_bound()
            .map_or(f64::INFINITY, |bound| bound.at(p))
    }

    fn clearance_bound(&self) -> Option<&crate::distance::ClearanceBound> {
        self.clearance_bound
            .get_or_init(|| {
                let g = self.grid.as_ref()?;
                crate::distance::ClearanceBound::new(g, self.bounds.min)
            })
            .as_ref()
    }

    /// The clearance of `ab` if it is below `limit` (squared internally), else `None`.
    ///
    /// Unbounded on a raster map (`limit2` = `f64::MAX`), the search first looks only
    /// below the least clearance bound of a few of the segment's points
    /// ([`SEGMENT_BOUND_SAMPLES`]; a little raised against rounding): the segment is no
    /// farther from the obstacles than any of its points, so the nearest piece
    /// lies within it, and the pieces farther away are never visited. (A caller with a
    /// finite limit usually has a tighter one already: the best over a route so far.)
    fn segment_clearance_below(&self, a: Point, b: Point, limit2: f64) -> Option<Clearance> {
        if limit2 == f64::MAX {
            self.segment_clearance_bounded(a, b)
        } else {
            self.segment_clearance_search(a, b, limit2)
        }
    }

    /// [`segment_clearance_below`](Self::segment_clearance_below) without a limit.
    fn segment_clearance_bounded(&self, a: Point, b: Point) -> Option<Clearance> {
        let limit2 = f64::MAX;
        if let Some(bound) = self.clearance_bound() {
            let u = SEGMENT_BOUND_SAMPLES
                .iter()
                .map(|&t| bound.at(a + (b - a) * t))
                .fold(f64::INFINITY, f64::min)
                * (1.0 + 1e-9)
                + 1e-12;
            let u2 = u * u;
            if u2 < limit2 {
                if let Some(found) = self.segment_clearance_search(a, b, u2) {
                    return Some(found);
                }
            }
        }
        self.segment_clearance_search(a, b, limit2)
    }

    /// The nearest piece of the obstacles to `ab` closer than `limit2` (squared).
    fn segment_clearance_search(&self, a: Point, b: Point, limit2: f64) -> Option<Clearance> {
        let d = b - a;
        let found = match &self.pieces {
            Pieces::Rects(r) => clearance_with(self, r.as_slice(), a, d, limit2),
            Pieces::Convex(c) => clearance_with(self, c.as_slice(), a, d, limit2),
        };
        found.map(|(d2, ps, po)| Clearance {
            distance: d2.sqrt(),
            on_segment: ps,
            on_obstacle: po,
        })
    }

    /// The distance from `ab` to the nearest obstacle when it is below `limit`, else `None`
    /// (faster than [`ObstacleMap::segment_clearance`] when a bound is known: pieces
    /// farther than `limit` are never visited). For the minimum over a polyline, pass the
    /// best distance found so far.
    pub fn segment_distance_below(&self, a: Point, b: Point, limit: f64) -> Option<f64> {
        self.segment_clearance_within(a, b, limit)
            .map(|c| c.distance)
    }

    /// Whether the closed segment `ab` passes through, starts at or ends at a pinch point,
    /// edge pinches included (the one way a segment in the map box can collide with zero
    /// inside length).
    pub fn segment_touches_pinch(&self, a: Point, b: Point) -> bool {
        self.touches_pinch(a, b)
    }

    /// The clearance of `ab`, with its nearest points, when it is below `limit`, else `None`
    /// (the same answer as [`ObstacleMap::segment_clearance`] for segments closer than
    /// `limit`, faster: pieces farther than `limit` are never visited).
    pub fn segment_clearance_within(&self, a: Point, b: Point, limit: f64) -> Option<Clearance> {
        if limit.is_nan() || limit <= 0.0 {
            return None;
        }
        let limit2 = if limit.is_finite() {
            limit * limit
        } else {
            f64::MAX
        };
        self.segment_clearance_below(a, b, limit2)
    }

    /// Whether the segment's clearance is at least `c` (faster than computing it: stops at
    /// the first piece closer than `c`).
    pub fn segment_clearance_at_least(&self, a: Point, b: Point, c: f64) -> bool {
        if c <= 0.0 || c.is_nan() {
            return true;
        }
        // The segment is no farther from the obstacles than either end (the bound raised a
        // little against rounding, so that it never falls below the exact clearance).
        if let Some(bound) = self.clearance_bound() {
            if bound.at(a).min(bound.at(b)) * (1.0 + 1e-9) + 1e-12 < c {
                return false;
            }
        }
        let d = b - a;
        let c2 = c * c;
        match &self.pieces {
            Pieces::Rects(r) => clearance_at_least_with(self, r.as_slice(), a, d, c2),
            Pieces::Convex(cv) => clearance_at_least_with(self, cv.as_slice(), a, d, c2),
        }
    }

    /// The minimum clearance over the polyline's segments (a single point: its own clearance;
    /// empty: infinite).
    pub fn polyline_clearance(&self, points: &[Point]) -> Clearance {
        let Some(&first) = points.first() else {
            return Clearance {
                distance: f64::INFINITY,
                on_segment: Point::origin(),
                on_obstacle: Point::origin(),
            };
        };
        if points.len() == 1 {
            return self.segment_clearance(first, first);
        }
        let mut best = Clearance {
            distance: f64::INFINITY,
            on_segment: first,
            on_obstacle: first,
        };
        let mut limit2 = f64::MAX;
        for w in points.windows(2) {
            if let Some(c) = self.segment_clearance_below(w[0], w[1], limit2) {
                if c.distance < best.distance {
                    limit2 = c.distance * c.distance;
                    best = c;
                }
                if best.distance == 0.0 {
                    break;
                }
            }
        }
        best
    }

    /// Whether any segment of the polyline collides.
    pub fn polyline_collides(&self, points: &[Point]) -> bool {
        match points {
            [] => false,
            [p] => self.point_in_obstacle(*p),
            _ => points.windows(2).any(|w| self.segment_collides(w[0], w[1])),
        }
    }

    /// Total inside length of the polyline's segments.
    pub fn polyline_inside_length(&self, points: &[Point]) -> f64 {
        points
            .windows(2)
            .map(|w| self.segment_inside_length(w[0], w[1]))
            .sum()
    }

    /// Whether `p` lies in the closed map box.
    pub fn point_in_box(&self, p: Point) -> bool {
        let b = self.bounds;
        b.min.x <= p.x && p.x <= b.max.x && b.min.y <= p.y && p.y <= b.max.y
    }

    /// Whether any part of the segment leaves the closed map box.
    pub fn segment_leaves_box(&self, a: Point, b: Point) -> bool {
        !(self.point_in_box(a) && self.point_in_box(b))
    }

    /// Length of the segment outside the closed map box.
    pub fn segment_outside_box_length(&self, a: Point, b: Point) -> f64 {
        let d = b - a;
        let len = d.norm();
        if !len.is_finite() {
            return f64::INFINITY;
        }
        match clip_box(a, d, self.bounds.min, self.bounds.max, false) {
            Some((lo, hi)) => ((1.0 - (hi - lo)) * len).max(0.0),
            None => len,
        }
    }
}

/// Segments spanning at most this many cells (|dx| + |dy| in cells) get their inside length
/// from a walk over the grid's cells ([`grid_inside_length`]) rather than the BVH: the
/// planner's short segments cost a few cell steps instead of a tree traversal.
const GRID_WALK_MAX_CELLS: f64 = 96.0;

/// Inside length of `ab` on a raster grid, by walking the cells it crosses (Amanatides &
/// Woo, "A fast voxel traversal algorithm for ray tracing", 1987): the parameter intervals
/// between consecutive grid-line crossings each lie in one cell, which counts when it is an
/// obstacle. A segment lying on a grid line counts where both cells beside it are obstacles
/// (the open edge they share is interior). Agrees with the BVH query (tested against the
/// pixel reference).
fn grid_inside_length(
    g: &crate::grid::OccupancyGrid,
    bounds: crate::pieces::Bounds,
    a: Point,
    b: Point,
) -> f64 {
    let d = b - a;
    let Some((t0, t1)) = clip_box(a, d, bounds.min, bounds.max, false) else {
        return 0.0;
    };
    let len = d.norm();
    let (ox, oy, res) = (g.origin()[0], g.origin()[1], g.resolution());
    let wx = |c: i64| g.world_x(c);
    let wy = |c: i64| g.world_y(c);
    // On a grid line: only shared edges count.
    if d.y == 0.0 {
        let (cy, on) = locate(a.y, oy, res, wy);
        if on {
            let (x0, x1) = (a.x.min(b.x), a.x.max(b.x));
            let (c0, _) = locate(x0, ox, res, wx);
            let mut sum = 0.0;
            let mut c = c0;
            while wx(c) < x1 {
                if g.occ(c, cy) && g.occ(c, cy - 1) {
                    sum += (x1.min(wx(c + 1)) - x0.max(wx(c))).max(0.0);
                }
                c += 1;
            }
            return sum;
        }
    }
    if d.x == 0.0 {
        let (cx, on) = locate(a.x, ox, res, wx);
        if on {
            let (y0, y1) = (a.y.min(b.y), a.y.max(b.y));
            let (c0, _) = locate(y0, oy, res, wy);
            let mut sum = 0.0;
            let mut c = c0;
            while wy(c) < y1 {
                if g.occ(cx, c) && g.occ(cx - 1, c) {
                    sum += (y1.min(wy(c + 1)) - y0.max(wy(c))).max(0.0);
                }
                c += 1;
            }
            return sum;
        }
    }
    // The next crossing parameter of the vertical (x) and horizontal (y) grid lines.
    let at = |t: f64| a + d * t;
    let p0 = at(t0);
    let (mut cx, _) = locate(p0.x, ox, res, wx);
    let (mut cy, _) = locate(p0.y, oy, res, wy);
    let step_x: i64 = if d.x > 0.0 { 1 } else { -1 };
    let step_y: i64 = if d.y > 0.0 { 1 } else { -1 };
    let next_x = |cx: i64| {
        if d.x == 0.0 {
            f64::INFINITY
        } else {
            let line = if d.x > 0.0 { wx(cx + 1) } else { wx(cx) };
            (line - a.x) / d.x
        }
    };
    let next_y = |cy: i64| {
        if d.y == 0.0 {
            f64::INFINITY
        } else {
            let line = if d.y > 0.0 { wy(cy + 1) } else { wy(cy) };
            (line - a.y) / d.y
        }
    };
    // A start exactly on a line the segment moves back across belongs to the cell behind it.
    if d.x < 0.0 && wx(cx) == p0.x {
        cx -= 1;
    }
    if d.y < 0.0 && wy(cy) == p0.y {
        cy -= 1;
    }
    let (mut tx, mut ty) = (next_x(cx), next_y(cy));
    let mut t = t0;
    let mut inside = 0.0;
    while t < t1 {
        let te = tx.min(ty).min(t1);
        if te > t && g.occ(cx, cy) {
            inside += te - t;
        }
        t = te;
        if t >= t1 {
            break;
        }
        // The lines crossed at `t` (both at a grid vertex: a diagonal step).
        let (sx, sy) = (tx <= t, ty <= t);
        if sx {
            cx += step_x;
            tx = next_x(cx);
        }
        if sy {
            cy += step_y;
            ty = next_y(cy);
        }
        if !(sx || sy) {
            break;
        }
    }
    inside * len
}

/// Locates `v` between grid lines: returns the cell index `c` with `line(c) <= v < line(c+1)`
/// and whether `v == line(c)` exactly, using the same world coordinates as the pieces.
fn locate(v: f64, origin: f64, res: f64, line: impl Fn(i64) -> f64) -> (i64, bool) {
    let mut c = ((v - origin) / res).floor() as i64;
    while line(c) > v {
        c -= 1;
    }
    while line(c + 1) <= v {
        c += 1;
    }
    (c, line(c) == v)
}

/// Interior test against a grid: open cells, open shared edges, interior vertices, pinches.
pub(crate) fn grid_point_interior(g: &crate::grid::OccupancyGrid, p: Point) -> bool {
    let b_max = g.world(g.width() as i64, g.height() as i64);
    let b_min = g.world(0, 0);
    if p.x < b_min.x || p.y < b_min.y || p.x > b_max.x || p.y > b_max.y {
        return false;
    }
    let (cx, on_x) = locate(p.x, g.origin()[0], g.resolution(), |c| g.world_x(c));
    let (cy, on_y) = locate(p.y, g.origin()[1], g.resolution(), |c| g.world_y(c));
    match (on_x, on_y) {
        (false, false) => g.occ(cx, cy),
        (true, false) => g.occ(cx - 1, cy) && g.occ(cx, cy),
        (false, true) => g.occ(cx, cy - 1) && g.occ(cx, cy),
        (true, true) => {
            (g.occ(cx, cy) && g.occ(cx - 1, cy) && g.occ(cx - 1, cy - 1) && g.occ(cx, cy - 1))
                || g.is_pinch(cx, cy)
        }
    }
}
