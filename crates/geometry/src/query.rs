//! The piece-level kernels behind [`ObstacleMap`](crate::ObstacleMap)'s collision and
//! clearance queries: a segment against the convex pieces (rectangles of a raster, or
//! convex polygons) behind the leaves of a BVH. None allocates.

use parry2d_f64::partitioning::{Bvh, BvhNode, TraversalAction};

use crate::prim::{clip_box, clip_convex, segment_box, segment_box_dist2, segment_convex, Vector};
use crate::Point;

/// Exact piece geometry behind the BVH leaves.
pub(crate) trait PieceSet {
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
pub(crate) fn convex_contains_strict(v: &[Point], p: Point) -> bool {
    let n = v.len();
    (0..n).all(|k| {
        let (s, e) = (v[k], v[(k + 1) % n]);
        (e.x - s.x) * (p.y - s.y) - (e.y - s.y) * (p.x - s.x) > 0.0
    })
}

/// The box of a BVH node.
#[inline(always)]
pub(crate) fn node_box(node: &BvhNode) -> (Point, Point) {
    (node.mins(), node.maxs())
}

/// The traversal step of a BVH search along the segment `a + t d`: descend into `node`
/// when the segment meets its closed box, else prune it.
#[inline(always)]
pub(crate) fn along_segment(node: &BvhNode, a: Point, d: Vector) -> TraversalAction {
    let (min, max) = node_box(node);
    if clip_box(a, d, min, max, false).is_some() {
        TraversalAction::Continue
    } else {
        TraversalAction::Prune
    }
}

/// Whether the segment `a + t d` (`t` in `[0, 1]`) meets the interior of a piece.
pub(crate) fn collides_with<P: PieceSet + ?Sized>(
    bvh: &Bvh,
    pieces: &P,
    a: Point,
    d: Vector,
) -> bool {
    let mut hit = false;
    bvh.traverse(|node| {
        if let Some(i) = node.leaf_data() {
            if pieces.clip(i as usize, a, d, true).is_some() {
                hit = true;
                return TraversalAction::EarlyExit;
            }
            return TraversalAction::Prune;
        }
        along_segment(node, a, d)
    });
    hit
}

/// The length of the segment `a + t d` (`t` in `[0, 1]`) inside the pieces' interiors.
pub(crate) fn inside_length_with<P: PieceSet + ?Sized>(
    bvh: &Bvh,
    pieces: &P,
    a: Point,
    d: Vector,
) -> f64 {
    let mut sum = 0.0;
    bvh.traverse(|node| {
        if let Some(i) = node.leaf_data() {
            if let Some((lo, hi)) = pieces.clip(i as usize, a, d, true) {
                sum += hi - lo;
            }
            return TraversalAction::Prune;
        }
        along_segment(node, a, d)
    });
    sum * d.norm()
}

/// Best-first nearest piece, only considering distances below `max_d2`.
pub(crate) fn clearance_with<P: PieceSet + ?Sized>(
    bvh: &Bvh,
    pieces: &P,
    a: Point,
    d: Vector,
    max_d2: f64,
) -> Option<(f64, Point, Point)> {
    let ends = BoxBound::new(a, d);
    let line = LineBound::new(a, d);
    bvh.find_best(
        max_d2,
        |node, best| {
            if best == 0.0 {
                return f64::MAX;
            }
            let (min, max) = node_box(node);
            // Cheap lower bounds first (box to box, then box to the segment's line); the
            // exact one only if the node may beat `best`.
            let lb = ends.gap2(min, max).max(line.dist2(min, max));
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

/// [`clearance_with`]'s distance alone: the squared distance to the nearest piece when it
/// is below `max_d2`. Nodes are ranked by lower bounds only (the node's box against the
/// segment's box and line), which cost less than the exact distance to a box and miss no
/// piece; the leaves are exact, so the distance is [`clearance_with`]'s to the bit (where
/// pieces tie, another of them may be the one found).
pub(crate) fn distance_with<P: PieceSet + ?Sized>(
    bvh: &Bvh,
    pieces: &P,
    a: Point,
    d: Vector,
    max_d2: f64,
) -> Option<f64> {
    let ends = BoxBound::new(a, d);
    let line = LineBound::new(a, d);
    bvh.find_best(
        max_d2,
        |node, best| {
            if best == 0.0 {
                return f64::MAX;
            }
            let (min, max) = node_box(node);
            ends.dist2(min, max).max(line.dist2(min, max))
        },
        |i, _best| Some(pieces.dist2(i as usize, a, d).0),
    )
    .map(|(_, d2)| d2)
}

/// A lower bound of the squared distance from a segment to a box: the distance between the
/// box and the segment's bounding box, a little lowered, so that rounding never lifts it
/// above the true distance.
pub(crate) struct BoxBound {
    min: Point,
    max: Point,
}

impl BoxBound {
    #[inline]
    pub(crate) fn new(a: Point, d: Vector) -> Self {
        let b = a + d;
        Self {
            min: a.inf(&b),
            max: a.sup(&b),
        }
    }

    /// The squared gap between the boxes, as computed (rounding may lift it a hair above
    /// the true distance; [`clearance_with`] only ranks nodes by it).
    #[inline]
    fn gap2(&self, min: Point, max: Point) -> f64 {
        let gx = (min.x - self.max.x).max(self.min.x - max.x).max(0.0);
        let gy = (min.y - self.max.y).max(self.min.y - max.y).max(0.0);
        gx * gx + gy * gy
    }

    /// [`gap2`](Self::gap2) lowered against rounding: a bound that never exceeds the true
    /// squared distance.
    #[inline]
    pub(crate) fn dist2(&self, min: Point, max: Point) -> f64 {
        self.gap2(min, max) * (1.0 - 1e-9)
    }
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

/// Whether every piece is at least `sqrt(c2)` from the segment `a + t d`.
pub(crate) fn clearance_at_least_with<P: PieceSet + ?Sized>(
    bvh: &Bvh,
    pieces: &P,
    a: Point,
    d: Vector,
    c2: f64,
) -> bool {
    let mut close = false;
    let line = LineBound::new(a, d);
    let ends = BoxBound::new(a, d);
    bvh.traverse(|node| {
        let (min, max) = node_box(node);
        // Lower bounds only (the node's box against the segment's, then against its
        // line): most nodes the traversal meets are pruned by them, and the exact
        // distance to an inner node's box cost more than descending into the few it would
        // prune besides (15 % of a maze plan's instructions); the leaves are exact.
        if ends.dist2(min, max) >= c2 {
            return TraversalAction::Prune;
        }
        if let Some(i) = node.leaf_data() {
            if pieces.dist2(i as usize, a, d).0 < c2 {
                close = true;
                return TraversalAction::EarlyExit;
            }
            return TraversalAction::Prune;
        }
        if line.dist2(min, max) < c2 {
            TraversalAction::Continue
        } else {
            TraversalAction::Prune
        }
    });
    !close
}
