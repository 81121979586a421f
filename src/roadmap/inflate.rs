//! Obstacles inflated by a clearance `c`: the convex corners of the obstacle polygons with
//! their normal cones, tangent segments between circles of radius `c` around them, and the
//! circumscribed polylines that stand in for the arcs of the inflated boundary.
//!
//! The boundary of an obstacle polygon grown by a disc of radius `c` consists of the edges
//! pushed out by `c` and, at every convex corner, the arc of radius `c` inside that corner's
//! *normal cone* (the directions between the outward normals of its two edges). A shortest
//! route with clearance `c` is made of straight tangent segments and pieces of these arcs
//! (Chew 1985); a straight run along a pushed-out edge is the outer tangent of the arcs at
//! its two ends, so edges need no nodes of their own.

use imoabc_geometry::parry2d_f64::na::Vector2;
use imoabc_geometry::{ring_area, ObstacleMap, Point};

/// The circle radius used for clearance `c`: a hair more, so that tangent segments pass
/// the geometry crate's "clearance >= c" test despite rounding.
#[inline]
pub(crate) fn inflated_radius(c: f64) -> f64 {
    if c > 0.0 {
        c * (1.0 + 1e-9) + 1e-9
    } else {
        0.0
    }
}

/// A 2-D vector (the difference of two [`Point`]s).
pub(crate) type Vec2 = Vector2<f64>;

/// Slack for the cone and turning tests, on cross products of unit vectors: a direction a
/// hair outside a cone still gets a candidate edge (the geometry crate then decides).
pub(crate) const TURN_EPS: f64 = 1e-12;

/// The largest angle (radians) one piece of an arc's polyline spans. The circumscribed
/// polyline is longer than its arc by `tan(θ/2)/(θ/2) − 1 ≈ θ²/12`, i.e. 2.1·10⁻⁴ here, so
/// a route's length is within 0.03 % of the exact one (the arcs are only part of it).
pub(crate) const ARC_STEP: f64 = 0.05;

/// A convex corner of an obstacle: the point and the outward unit normals of the edge that
/// arrives at it (`n0`) and of the edge that leaves it (`n1`), walking with the obstacle on
/// the left; its normal cone runs counter-clockwise from `n0` to `n1`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Corner {
    /// The corner.
    pub p: Point,
    n0: Vec2,
    n1: Vec2,
    /// Its ring in [`Obstacles::rings`] and its index there.
    ring: usize,
    index: usize,
}

/// The obstacle rings ("obstacle on the left" order) and their convex corners.
pub(crate) struct Obstacles {
    pub corners: Vec<Corner>,
    rings: Vec<Vec<Point>>,
}

/// Ring vertices on each side of a corner that [`Obstacles::locally_blocked`] looks at.
const LOCAL_WINDOW: usize = 6;

impl Corner {
    /// Whether the unit direction `u` lies in the normal cone (a supporting line of the
    /// obstacle at this corner has its outward normal there).
    #[inline]
    pub fn in_cone(&self, u: Vec2) -> bool {
        cross(self.n0, u) >= -TURN_EPS && cross(u, self.n1) >= -TURN_EPS
    }

    /// Whether the point `q` lies in the corner's closed wedge (the intersection of the
    /// inner half-planes of its two edges), up to a relative `10⁻¹²` slack. Every point
    /// whose direction from the corner is in the normal cone is at least as far from any
    /// point of the wedge as from the corner itself.
    #[inline]
    pub fn in_wedge(&self, q: Point) -> bool {
        let d = q - self.p;
        let slack = 1e-12 * (d.x.abs() + d.y.abs());
        self.n0.dot(&d) <= slack && self.n1.dot(&d) <= slack
    }

    /// Whether the segment from the corner in direction `d` (any length) certainly starts
    /// into the obstacle: `d` points strictly between the corner's two edges, into the
    /// obstacle's side of both (by more than a relative `10⁻¹²` slack, so rounding never
    /// makes it claim so wrongly). Then the segment has a positive length inside the
    /// obstacle's interior. `false` proves nothing.
    #[inline]
    pub fn enters(&self, d: Vec2) -> bool {
        enters(self.n0, self.n1, d)
    }

    /// The outward unit normals of the arriving and the leaving edge.
    #[inline]
    pub fn normals(&self) -> (Vec2, Vec2) {
        (self.n0, self.n1)
    }
}

/// [`Corner::enters`] for a corner with outward edge normals `n0` and `n1`.
#[inline]
pub(crate) fn enters(n0: Vec2, n1: Vec2, d: Vec2) -> bool {
    let slack = 1e-12 * (d.x.abs() + d.y.abs());
    n0.dot(&d) < -slack && n1.dot(&d) < -slack
}

#[inline]
pub(crate) fn cross(a: Vec2, b: Vec2) -> f64 {
    a.x * b.y - a.y * b.x
}

/// `a` turned a quarter counter-clockwise.
#[inline]
pub(crate) fn perp(a: Vec2) -> Vec2 {
    Vec2::new(-a.y, a.x)
}

impl Obstacles {
    /// The convex corners of all rings of the map's obstacle polygons (exteriors and
    /// holes).
    ///
    /// Rings are brought to "obstacle on the left" order (exteriors counter-clockwise,
    /// holes clockwise, y up), whatever their stored orientation; straight and repeated
    /// vertices are skipped. A pinch point (a vertex the outline passes twice) yields a
    /// corner for each pass.
    pub fn new(map: &ObstacleMap) -> Self {
        let mut out = Obstacles {
            corners: Vec::new(),
            rings: Vec::new(),
        };
        for poly in map.polygons() {
            out.push_ring(&poly.exterior, true);
            for hole in &poly.holes {
                out.push_ring(hole, false);
            }
        }
        out
    }

    fn push_ring(&mut self, ring: &[Point], exterior: bool) {
        let mut pts = ring.to_vec();
        pts.dedup();
        if pts.len() > 1 && pts.first() == pts.last() {
            pts.pop();
        }
        if pts.len() < 3 {
            return;
        }
        let area = ring_area(&pts);
        if (exterior && area < 0.0) || (!exterior && area > 0.0) {
            pts.reverse();
        }
        let n = pts.len();
        for i in 0..n {
            let (a, p, b) = (pts[(i + n - 1) % n], pts[i], pts[(i + 1) % n]);
            let (e0, e1) = (p - a, b - p);
            if cross(e0, e1) <= 0.0 {
                continue;
            }
            self.corners.push(Corner {
                p,
                n0: Vec2::new(e0.y, -e0.x).normalize(),
                n1: Vec2::new(e1.y, -e1.x).normalize(),
                ring: self.rings.len(),
                index: i,
            });
        }
        self.rings.push(pts);
    }

    /// A cheap, sound early rejection of the segment `ab` that ends at (a tangent point
    /// of) corner `k`, looking only at the corner's ring neighbours: for `c > 0`, a
    /// neighbouring vertex closer than `c` to the segment; for `c = 0`, a neighbouring edge
    /// that the segment crosses properly (so it enters the obstacle). `false` proves
    /// nothing; the geometry crate decides.
    pub fn locally_blocked(&self, k: usize, a: Point, b: Point, c: f64) -> bool {
        let corner = &self.corners[k];
        let ring = &self.rings[corner.ring];
        let n = ring.len();
        let w = LOCAL_WINDOW.min(n / 2);
        let at = |off: isize| ring[(corner.index as isize + off).rem_euclid(n as isize) as usize];
        let w = w as isize;
        if c > 0.0 {
            let c2 = c * c;
            (1..=w).any(|off| {
                point_segment_dist2(at(off), a, b) < c2 || point_segment_dist2(at(-off), a, b) < c2
            })
        } else {
            (-w..w).any(|off| crosses_properly(a, b, at(off), at(off + 1)))
        }
    }
}

/// Squared distance from `q` to the segment `ab` (to `a` when the segment is a point).
#[inline]
pub(crate) fn point_segment_dist2(q: Point, a: Point, b: Point) -> f64 {
    let d = b - a;
    let dd = d.norm_squared();
    let t = if dd > 0.0 {
        ((q - a).dot(&d) / dd).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (a + d * t - q).norm_squared()
}

/// Whether the segments `ab` and `pq` cross at a point inside both (no touching).
#[inline]
fn crosses_properly(a: Point, b: Point, p: Point, q: Point) -> bool {
    let o = |u: Point, v: Point, w: Point| cross(v - u, w - u);
    let (d1, d2) = (o(a, b, p), o(a, b, q));
    let (d3, d4) = (o(p, q, a), o(p, q, b));
    ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0))
        && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))
}

/// The common tangent of two circles, each given by its centre and its signed radius
/// `r·s` (radius `r`, orientation `s = +1` when the route goes round it counter-clockwise,
/// i.e. with the centre on its left, `−1` clockwise; a point is a circle of radius 0).
///
/// Returns the unit direction `d` from the first tangent point to the second and the
/// segment's length. The tangent points are `a − sr_a·perp(d)` and `b − sr_b·perp(d)`.
/// `None` when there is no such tangent (a circle contains the other point, or the two
/// circles overlap for a crossing tangent).
#[inline]
pub(crate) fn tangent(a: Point, sr_a: f64, b: Point, sr_b: f64) -> Option<(Vec2, f64)> {
    // With T_a = a − sr_a·perp(d), T_b = b − sr_b·perp(d) and T_b − T_a = L·d:
    // b − a = L·d + m·perp(d), m = sr_b − sr_a.
    let dv = b - a;
    let m = sr_b - sr_a;
    let dd = dv.norm_squared();
    let l2 = dd - m * m;
    if l2.is_nan() || l2 <= 0.0 {
        return None;
    }
    let l = l2.sqrt();
    let d = (dv * l - perp(dv) * m) / dd;
    Some((d, l))
}

/// The signed turn (radians, `>= 0`) from direction `u0` to `u1` in orientation `s`; a turn
/// the wrong way counts as 0 (callers reject turns the wrong way beyond [`TURN_EPS`]).
#[inline]
pub(crate) fn turn(u0: Vec2, u1: Vec2, s: f64) -> f64 {
    (s * cross(u0, u1)).atan2(u0.dot(&u1)).max(0.0)
}

/// The number of polyline pieces for an arc turning by `delta` and the angle each spans;
/// `None` when it does not turn.
#[inline]
fn arc_pieces(delta: f64) -> Option<(usize, f64)> {
    if delta > 0.0 {
        let k = (delta / ARC_STEP).ceil() as usize;
        Some((k, delta / k as f64))
    } else {
        None
    }
}

/// An upper bound on how far the circumscribed polyline of an arc of radius `r` turning by
/// `delta` (< π) strays from the arc's chord: every point of it is within this distance of
/// the chord segment.
#[inline]
pub(crate) fn arc_bulge(r: f64, delta: f64) -> f64 {
    let Some((_, th)) = arc_pieces(delta) else {
        return 0.0;
    };
    r / (0.5 * th).cos() - r * (0.5 * delta).cos()
}

/// Length of the circumscribed polyline of an arc of radius `r` turning by `delta`.
#[inline]
pub(crate) fn arc_length(r: f64, delta: f64) -> f64 {
    let Some((k, th)) = arc_pieces(delta) else {
        return 0.0;
    };
    2.0 * k as f64 * r * (0.5 * th).tan()
}

/// Appends the inner vertices of the circumscribed polyline of the arc of radius `r`
/// around `center` that starts at direction `u0` and turns by `delta` in orientation `s`.
///
/// The polyline runs from `center + r·u0` through these vertices to the arc's end point;
/// each of its pieces touches the circle of radius `r`, so every point of it is at least
/// `r` from `center`, and its length is [`arc_length`].
pub(crate) fn arc_vertices(
    center: Point,
    r: f64,
    u0: Vec2,
    s: f64,
    delta: f64,
    out: &mut Vec<Point>,
) {
    let Some((k, th)) = arc_pieces(delta) else {
        return;
    };
    let rr = r / (0.5 * th).cos();
    for j in 0..k {
        let (sn, cs) = (s * (j as f64 + 0.5) * th).sin_cos();
        let v = Vec2::new(u0.x * cs - u0.y * sn, u0.x * sn + u0.y * cs);
        out.push(center + v * rr);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn outer_and_inner_tangents_of_unit_circles() {
        let (a, b) = (Point::new(0.0, 0.0), Point::new(4.0, 0.0));
        // Outer, counter-clockwise round both: the tangent runs below, direction +x.
        let (d, l) = tangent(a, 1.0, b, 1.0).unwrap();
        assert!((d - Vec2::new(1.0, 0.0)).norm() < 1e-15 && (l - 4.0).abs() < 1e-15);
        let ta = a - perp(d);
        assert!((ta - Point::new(0.0, -1.0)).norm() < 1e-15);
        // Inner: length sqrt(16 - 4).
        let (d, l) = tangent(a, 1.0, b, -1.0).unwrap();
        assert!((l - 12f64.sqrt()).abs() < 1e-14);
        let (ta, tb) = (a - perp(d), b + perp(d));
        assert!(((ta - a).norm() - 1.0).abs() < 1e-14 && ((tb - b).norm() - 1.0).abs() < 1e-14);
        assert!((tb - ta).dot(&(ta - a)).abs() < 1e-13);
        assert!(tangent(a, 3.0, b, -3.0).is_none());
    }

    #[test]
    fn arc_polyline_is_slightly_longer_than_the_arc() {
        let delta = std::f64::consts::FRAC_PI_2;
        let len = arc_length(10.0, delta);
        let exact = 10.0 * delta;
        assert!(len > exact && len < exact * (1.0 + ARC_STEP * ARC_STEP / 10.0));
        let mut v = Vec::new();
        arc_vertices(
            Point::origin(),
            10.0,
            Vec2::new(1.0, 0.0),
            1.0,
            delta,
            &mut v,
        );
        let mut pts = vec![Point::new(10.0, 0.0)];
        pts.extend(v);
        pts.push(Point::new(0.0, 10.0));
        let poly = crate::planner::polyline::length(&pts);
        assert!((poly - len).abs() < 1e-12);
    }
}
