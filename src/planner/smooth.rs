//! Smooth routes: the total turning of a route (the third objective) and the
//! curvature-bounded path a wheeled robot can drive (every corner filleted by a circular
//! arc of radius at least the robot's minimum turn radius).
//!
//! Conventions: headings and arc angles are radians, counter-clockwise from +x (ARCHITECTURE.md's
//! y-up world frame); a left turn is positive.

use imoabc_geometry::{ObstacleMap, Point};
use serde::{Deserialize, Serialize};

/// Segments shorter than this carry no heading and are skipped.
const DEGENERATE: f64 = 1e-12;

/// Turns smaller than this (radians) are straight: no fillet, no smoothness.
const STRAIGHT: f64 = 1e-9;

/// Fillets try radii from the largest that fits down to the minimum turn radius, halving
/// each time; this many tries at most, the minimum radius being the last.
const RADIUS_TRIES: usize = 8;

/// Largest number of chords an arc is sampled with.
const MAX_CHORDS: usize = 256;

/// Smoothness: the total turning of the polyline through `points`,
///
/// ```text
/// S = Σ_{k=1}^{n-1} |Δθ_k|,   Δθ_k = atan2(d_{k-1} × d_k, d_{k-1} · d_k) ∈ (−π, π],
/// ```
///
/// where `d_k` is the direction of the k-th segment, in radians: 0 for a straight line,
/// π/2 for one right angle. Zero-length segments are skipped (they have no heading).
/// Subdividing a segment changes nothing, and a filleted path turns exactly as much as
/// its polyline (an arc of angle θ turns θ).
///
/// ```
/// use imoabc::planner::smooth::turning;
/// use imoabc::geometry::Point;
/// let l = [Point::new(0.0, 0.0), Point::new(1.0, 0.0), Point::new(1.0, 1.0)];
/// assert!((turning(&l) - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
/// ```
pub fn turning(points: &[Point]) -> f64 {
    let mut total = 0.0;
    let mut previous: Option<[f64; 2]> = None;
    for w in points.windows(2) {
        let d = w[1] - w[0];
        if d.norm() <= DEGENERATE {
            continue;
        }
        let d = [d.x, d.y];
        if let Some(p) = previous {
            total += signed_turn(p, d).abs();
        }
        previous = Some(d);
    }
    total
}

/// The signed heading change from direction `a` to `b` (left positive), in (−π, π].
fn signed_turn(a: [f64; 2], b: [f64; 2]) -> f64 {
    let cross = a[0] * b[1] - a[1] * b[0];
    let dot = a[0] * b[0] + a[1] * b[1];
    cross.atan2(dot)
}

/// A circular arc of a filleted path, traversed from `start_angle` to `end_angle`
/// (counter-clockwise when `end_angle > start_angle`, a left turn; clockwise otherwise).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Arc {
    /// The centre.
    pub centre: [f64; 2],
    /// The radius (at least the minimum turn radius).
    pub radius: f64,
    /// Angle of the first tangent point as seen from the centre.
    pub start_angle: f64,
    /// Angle of the last tangent point; `end_angle − start_angle` is the turn.
    pub end_angle: f64,
}

impl Arc {
    /// The point of the arc at angle `a` (from the centre).
    pub fn at(&self, a: f64) -> Point {
        Point::new(
            self.centre[0] + self.radius * a.cos(),
            self.centre[1] + self.radius * a.sin(),
        )
    }

    /// Length `r·|θ|`.
    pub fn length(&self) -> f64 {
        self.radius * (self.end_angle - self.start_angle).abs()
    }

    /// Points on the arc, both ends included, such that no chord strays more than
    /// `tolerance` (its sagitta) from the arc.
    pub fn samples(&self, tolerance: f64) -> Vec<Point> {
        self.samples_from(self.at(self.start_angle), tolerance)
    }

    /// [`samples`](Self::samples) measured from `first`, the arc's first point: each
    /// point is `first` plus its chord from there, `2r·sin(Δ/2)` long, so that a huge
    /// radius (a nearly straight corner) loses no precision to its far-away centre.
    fn samples_from(&self, first: Point, tolerance: f64) -> Vec<Point> {
        let sweep = self.end_angle - self.start_angle;
        let chords = chords_for(self.radius, sweep.abs(), tolerance);
        (0..=chords)
            .map(|k| {
                let delta = sweep * k as f64 / chords as f64;
                let mid = self.start_angle + 0.5 * delta;
                let chord = 2.0 * self.radius * (0.5 * delta).sin();
                Point::new(first.x - chord * mid.sin(), first.y + chord * mid.cos())
            })
            .collect()
    }
}

/// Chords needed so that each of an arc's (radius `r`, sweep `sweep`) sagittas is at
/// most `tolerance`: the sagitta of a chord over angle φ is r(1 − cos(φ/2)).
fn chords_for(r: f64, sweep: f64, tolerance: f64) -> usize {
    if tolerance >= r {
        return 1.max((sweep / std::f64::consts::FRAC_PI_2).ceil() as usize);
    }
    let step = 2.0 * (1.0 - tolerance / r).acos();
    if step.is_nan() || step <= 0.0 {
        return MAX_CHORDS;
    }
    ((sweep / step).ceil() as usize).clamp(1, MAX_CHORDS)
}

/// A curvature-bounded path: the route with each corner replaced by an arc.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FilletedPath {
    /// One arc per corner, in route order (straight parts join consecutive arcs).
    pub arcs: Vec<Arc>,
    /// The path sampled densely (start, the arcs' points, goal): no point of the true path
    /// is farther than [`FilletedPath::tolerance`] from this polyline.
    pub polyline: Vec<[f64; 2]>,
    /// Length of the path (straight parts plus `r·|θ|` of each arc).
    pub length: f64,
    /// The sampling tolerance (largest sagitta of a chord).
    pub tolerance: f64,
}

/// Why a route cannot be filleted.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum FilletFailure {
    /// A corner's segments are too short (or its turn too sharp, a reversal) for an arc of
    /// the minimum radius: `shortfall` is the minimum radius less the largest that fits,
    /// times the turn (a length, the constraint violation charged for it).
    TooTight {
        /// Index of the corner in the route's points.
        corner: usize,
        /// (R − r_max)·|θ|, positive.
        shortfall: f64,
    },
    /// Every arc of at least the minimum radius that fits at this corner meets an
    /// obstacle.
    Collides {
        /// Index of the corner in the route's points.
        corner: usize,
        /// Length of the minimum-radius arc's samples inside obstacles (may be 0 when it
        /// only touches one).
        inside: f64,
    },
}

impl FilletFailure {
    /// A positive violation for the optimizer: the shortfall, or the inside length (at
    /// least [`super::PINCH_VIOLATION`]).
    pub fn violation(&self) -> f64 {
        match *self {
            FilletFailure::TooTight { shortfall, .. } => shortfall.max(super::PINCH_VIOLATION),
            FilletFailure::Collides { inside, .. } => inside.max(super::PINCH_VIOLATION),
        }
    }
}

/// The sampling tolerance of fillets on `map`: a hundredth of a cell.
pub fn fillet_tolerance(map: &ObstacleMap) -> f64 {
    0.01 * map.resolution()
}

/// The corners of a route: its points without repeated points and straight-through
/// interior points (start and goal always kept).
fn corners(points: &[Point]) -> Vec<Point> {
    let mut out: Vec<Point> = Vec::with_capacity(points.len());
    for &p in points {
        if out.last().is_some_and(|&q| (p - q).norm() <= DEGENERATE) {
            continue;
        }
        out.push(p);
    }
    let mut k = 1;
    while k + 1 < out.len() {
        let (a, b) = (out[k] - out[k - 1], out[k + 1] - out[k]);
        if signed_turn([a.x, a.y], [b.x, b.y]).abs() < STRAIGHT {
            out.remove(k);
        } else {
            k += 1;
        }
    }
    out
}

/// The arc of radius `r` tangent to segments `p → c` and `c → q` at corner `c`, and its
/// tangent length `r·tan(|θ|/2)`.
fn arc_at(p: Point, c: Point, q: Point, r: f64) -> (Arc, f64) {
    let (din, dout) = ((c - p).normalize(), (q - c).normalize());
    let theta = signed_turn([din.x, din.y], [dout.x, dout.y]);
    let t = r * (0.5 * theta.abs()).tan();
    let t1 = c - din * t;
    let side = theta.signum();
    let normal = [-din.y * side, din.x * side];
    let centre = [t1.x + normal[0] * r, t1.y + normal[1] * r];
    let start_angle = (t1.y - centre[1]).atan2(t1.x - centre[0]);
    let arc = Arc {
        centre,
        radius: r,
        start_angle,
        end_angle: start_angle + theta,
    };
    (arc, t)
}

/// Fillets every corner of the route through `points` with the largest arc that fits:
/// the largest radius whose tangent points stay within the corner's segments (half of a
/// segment between two corners, the whole of one that ends at the start or goal), halved
/// until the arc's samples are collision-free, never below `min_radius`. The straight
/// parts of the result are pieces of the route's segments, so a collision-free route
/// gives a collision-free path wherever its arcs are.
///
/// Fails when a corner cannot take an arc of `min_radius` within its segments
/// ([`FilletFailure::TooTight`]) or every such arc collides ([`FilletFailure::Collides`]).
/// `min_radius` must be positive and finite.
pub fn fillet(
    map: &ObstacleMap,
    points: &[Point],
    min_radius: f64,
    tolerance: f64,
) -> Result<FilletedPath, FilletFailure> {
    let c = corners(points);
    let n = c.len();
    let seg: Vec<f64> = c.windows(2).map(|w| (w[1] - w[0]).norm()).collect();
    // The share of segment s that one of its corners may use.
    let share = |s: usize| {
        if s == 0 || s + 1 == seg.len() {
            seg[s]
        } else {
            0.5 * seg[s]
        }
    };
    let mut arcs = Vec::with_capacity(n.saturating_sub(2));
    let mut polyline: Vec<[f64; 2]> = Vec::new();
    let mut length = 0.0;
    let mut at = c[0];
    polyline.push([at.x, at.y]);
    for k in 1..n.saturating_sub(1) {
        let (din, dout) = (c[k] - c[k - 1], c[k + 1] - c[k]);
        let theta = signed_turn([din.x, din.y], [dout.x, dout.y]).abs();
        let room = share(k - 1).min(share(k));
        let half_tan = (0.5 * theta).tan();
        let largest = if theta >= std::f64::consts::PI - STRAIGHT {
            0.0
        } else {
            room / half_tan
        };
        if largest.is_nan() || largest < min_radius {
            return Err(FilletFailure::TooTight {
                corner: k,
                shortfall: (min_radius - largest.max(0.0)) * theta,
            });
        }
        let mut radii = Vec::with_capacity(RADIUS_TRIES);
        let mut r = largest;
        while radii.len() + 1 < RADIUS_TRIES && r > min_radius {
            radii.push(r);
            r *= 0.5;
        }
        radii.push(min_radius);
        let mut chosen = None;
        let din_unit = din.normalize();
        for &r in &radii {
            let (arc, t) = arc_at(c[k - 1], c[k], c[k + 1], r);
            let samples = arc.samples_from(c[k] - din_unit * t, tolerance);
            if !map.polyline_collides(&samples) {
                chosen = Some((arc, t, samples));
                break;
            }
        }
        let Some((arc, t, samples)) = chosen else {
            let (arc, t) = arc_at(c[k - 1], c[k], c[k + 1], min_radius);
            let samples = arc.samples_from(c[k] - din_unit * t, tolerance);
            return Err(FilletFailure::Collides {
                corner: k,
                inside: map.polyline_inside_length(&samples),
            });
        };
        let entry = c[k] - din_unit * t;
        length += (entry - at).norm() + arc.length();
        for p in &samples {
            if polyline.last() != Some(&[p.x, p.y]) {
                polyline.push([p.x, p.y]);
            }
        }
        at = c[k] + dout.normalize() * t;
        arcs.push(arc);
    }
    if let Some(&goal) = c.last() {
        length += (goal - at).norm();
        if polyline.last() != Some(&[goal.x, goal.y]) {
            polyline.push([goal.x, goal.y]);
        }
    }
    Ok(FilletedPath {
        arcs,
        polyline,
        length,
        tolerance,
    })
}

impl FilletedPath {
    /// The sampled polyline as points.
    pub fn points(&self) -> Vec<Point> {
        self.polyline
            .iter()
            .map(|p| Point::new(p[0], p[1]))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use imoabc_geometry::dev::raster_reference::PixelReference;
    use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

    fn pts(v: &[[f64; 2]]) -> Vec<Point> {
        v.iter().map(|p| Point::new(p[0], p[1])).collect()
    }

    fn empty(n: usize) -> ObstacleMap {
        ObstacleMap::from_mask(n, n, &vec![false; n * n], 1.0, [0.0, 0.0]).unwrap()
    }

    /// A map of `n × n` free cells with the cells of `blocked` (x, y from the bottom-left)
    /// occupied.
    fn with_blocks(n: usize, blocked: &[(usize, usize)]) -> ObstacleMap {
        let mut mask = vec![false; n * n];
        for &(x, y) in blocked {
            // Rows run top to bottom in a mask (image order).
            mask[(n - 1 - y) * n + x] = true;
        }
        ObstacleMap::from_mask(n, n, &mask, 1.0, [0.0, 0.0]).unwrap()
    }

    #[test]
    fn turning_by_hand() {
        assert_eq!(turning(&pts(&[[0.0, 0.0], [5.0, 5.0]])), 0.0);
        assert_eq!(turning(&pts(&[[0.0, 0.0], [1.0, 1.0], [2.0, 2.0]])), 0.0);
        // Three left right angles: 3π/2.
        let u = pts(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0], [0.0, 0.5]]);
        assert!((turning(&u) - 3.0 * FRAC_PI_2).abs() < 1e-12);
        // A left then a right turn of π/4 each: the absolute values add, 2 · π/4.
        let z = pts(&[[0.0, 0.0], [1.0, 0.0], [2.0, 1.0], [3.0, 1.0]]);
        assert!((turning(&z) - 2.0 * FRAC_PI_4).abs() < 1e-12);
        // A reversal turns π; repeated points and subdivisions change nothing.
        let back = pts(&[[0.0, 0.0], [2.0, 0.0], [1.0, 0.0]]);
        assert!((turning(&back) - PI).abs() < 1e-12);
        let z2 = pts(&[
            [0.0, 0.0],
            [0.5, 0.0],
            [1.0, 0.0],
            [1.0, 0.0],
            [1.5, 0.5],
            [2.0, 1.0],
            [3.0, 1.0],
        ]);
        assert!((turning(&z2) - turning(&z)).abs() < 1e-12);
    }

    /// Tangency, radius and length of a fillet, checked on the arc itself.
    fn assert_tangent(arc: &Arc, p: Point, c: Point, q: Point) {
        let (din, dout) = ((c - p).normalize(), (q - c).normalize());
        let (a, b) = (arc.at(arc.start_angle), arc.at(arc.end_angle));
        // The ends lie on the segments …
        let on = |x: Point, from: Point, to: Point| {
            let d = (to - from).normalize();
            let v = x - from;
            (v.x * d.y - v.y * d.x).abs() < 1e-9
                && v.dot(&d) >= -1e-9
                && v.dot(&d) <= (to - from).norm() + 1e-9
        };
        assert!(on(a, p, c) && on(b, c, q), "arc ends off the segments");
        // … and the radius at each end is perpendicular to the segment (tangency).
        let centre = Point::new(arc.centre[0], arc.centre[1]);
        assert!((a - centre).dot(&din).abs() < 1e-9);
        assert!((b - centre).dot(&dout).abs() < 1e-9);
        assert!(((a - centre).norm() - arc.radius).abs() < 1e-9);
        // The sweep is the turn, same sign.
        let turn = signed_turn([din.x, din.y], [dout.x, dout.y]);
        assert!((arc.end_angle - arc.start_angle - turn).abs() < 1e-9);
    }

    #[test]
    fn a_right_angle_takes_the_largest_arc_its_segments_allow() {
        let map = empty(30);
        let r = pts(&[[1.0, 1.0], [11.0, 1.0], [11.0, 11.0]]);
        let path = fillet(&map, &r, 2.0, 0.01).unwrap();
        assert_eq!(path.arcs.len(), 1);
        let arc = path.arcs[0];
        // End segments are the corner's own: tangent length 10 = r·tan(π/4), so r = 10.
        assert!((arc.radius - 10.0).abs() < 1e-9, "{}", arc.radius);
        assert_tangent(&arc, r[0], r[1], r[2]);
        assert!((arc.centre[0] - 1.0).abs() < 1e-9 && (arc.centre[1] - 11.0).abs() < 1e-9);
        // Straight parts vanish: the path is a quarter circle of radius 10.
        assert!((path.length - 5.0 * PI).abs() < 1e-9, "{}", path.length);
        assert_eq!(path.polyline.first(), Some(&[1.0, 1.0]));
        assert_eq!(path.polyline.last(), Some(&[11.0, 11.0]));
    }

    #[test]
    fn corners_share_the_segment_between_them() {
        let map = empty(40);
        // A U turn: two right turns joined by a 4-long segment, long outer legs.
        let r = pts(&[[2.0, 2.0], [32.0, 2.0], [32.0, 6.0], [2.0, 6.0]]);
        let path = fillet(&map, &r, 0.5, 0.01).unwrap();
        assert_eq!(path.arcs.len(), 2);
        for (k, arc) in path.arcs.iter().enumerate() {
            // Half the middle segment each: t = 2 = r·tan(π/4).
            assert!((arc.radius - 2.0).abs() < 1e-9, "{}", arc.radius);
            assert_tangent(arc, r[k], r[k + 1], r[k + 2]);
        }
        // Two quarter circles of radius 2 and legs shortened by 2 each.
        let expected = 28.0 + 28.0 + 2.0 * FRAC_PI_2 * 2.0;
        assert!((path.length - expected).abs() < 1e-9, "{}", path.length);
    }

    #[test]
    fn a_corner_without_room_for_the_minimum_radius_fails() {
        let map = empty(20);
        let r = pts(&[[1.0, 1.0], [2.0, 1.0], [2.0, 2.0]]);
        match fillet(&map, &r, 2.0, 0.01) {
            Err(FilletFailure::TooTight { corner, shortfall }) => {
                assert_eq!(corner, 1);
                // The largest radius that fits is 1: (2 − 1) · π/2.
                assert!((shortfall - FRAC_PI_2).abs() < 1e-9, "{shortfall}");
            }
            other => panic!("expected TooTight, got {other:?}"),
        }
        // Exactly the radius that fits is accepted.
        assert!(fillet(&map, &r, 1.0, 0.01).is_ok());
        // A reversal never fits.
        let back = pts(&[[1.0, 1.0], [9.0, 1.0], [5.0, 1.0]]);
        assert!(matches!(
            fillet(&map, &back, 0.1, 0.01),
            Err(FilletFailure::TooTight { .. })
        ));
    }

    #[test]
    fn an_obstacle_inside_the_turn_shrinks_the_arc_down_to_the_minimum_radius() {
        // The corner (10, 2) turns left round a block at cells x 8, y 3..4: the largest
        // arc (radius 8) cuts through it, a small one does not.
        let map = with_blocks(20, &[(8, 3), (8, 4)]);
        let r = pts(&[[2.0, 2.0], [10.0, 2.0], [10.0, 10.0]]);
        assert!(!map.polyline_collides(&r));
        let path = fillet(&map, &r, 0.5, 0.01).unwrap();
        let arc = path.arcs[0];
        assert!(arc.radius < 8.0 && arc.radius >= 0.5, "{}", arc.radius);
        assert_tangent(&arc, r[0], r[1], r[2]);
        let pixels = PixelReference::new(map.occupancy().unwrap());
        let samples = path.points();
        assert!(!pixels.polyline_meets_interior(&samples));
        // The largest radius would have collided (so the shrinking did something).
        let (largest, _) = arc_at(r[0], r[1], r[2], 8.0);
        assert!(map.polyline_collides(&largest.samples(0.01)));
        // With a minimum radius the block leaves no room for, the route fails, and the
        // violation is the length of that radius' arc inside the block (the arc sampled
        // from its centre here, from the corner's tangent point in `fillet`).
        let Err(FilletFailure::Collides { corner: 1, inside }) = fillet(&map, &r, 4.0, 0.01) else {
            panic!("expected a collision at corner 1");
        };
        let (arc, _) = arc_at(r[0], r[1], r[2], 4.0);
        let expected = map.polyline_inside_length(&arc.samples(0.01));
        assert!(expected > 0.5, "{expected}");
        assert!((inside - expected).abs() < 1e-9, "{inside} vs {expected}");
    }

    #[test]
    fn samples_stay_within_the_tolerance_of_the_arc() {
        for (r, sweep, tol) in [
            (10.0, FRAC_PI_2, 0.01),
            (0.3, 3.0, 0.001),
            (50.0, 0.2, 0.05),
        ] {
            let arc = Arc {
                centre: [0.0, 0.0],
                radius: r,
                start_angle: 0.3,
                end_angle: 0.3 - sweep,
            };
            let s = arc.samples(tol);
            for w in s.windows(2) {
                let mid = Point::new(0.5 * (w[0].x + w[1].x), 0.5 * (w[0].y + w[1].y));
                assert!(r - mid.coords.norm() <= tol * (1.0 + 1e-9));
            }
            for p in &s {
                assert!((p.coords.norm() - r).abs() < 1e-9);
            }
        }
    }

    #[test]
    fn a_nearly_straight_corner_keeps_its_samples_on_the_route() {
        // A turn of 1e-7 rad: the largest arc has a radius near 1e8, its centre far away.
        // Samples measured from the tangent point stay within 1e-9 of the segments, so an
        // obstacle 0.01 beside the route does not make the corner collide.
        let map = with_blocks(30, &[(10, 11)]);
        let bend = 1e-7f64;
        let r = pts(&[
            [1.0, 10.99],
            [15.0, 10.99],
            [29.0, 10.99 + 14.0 * bend.tan()],
        ]);
        assert!(!map.polyline_collides(&r));
        let path = fillet(&map, &r, 1.0, 0.01).unwrap();
        assert_eq!(path.arcs.len(), 1);
        assert!(path.arcs[0].radius > 1e7, "{}", path.arcs[0].radius);
        for p in path.points() {
            let along = (p.x - 15.0).max(0.0) * bend.tan();
            assert!((p.y - 10.99 - along).abs() < 1e-9, "{p}");
        }
    }

    #[test]
    fn straight_routes_have_no_arcs() {
        let map = empty(10);
        let r = pts(&[[1.0, 1.0], [3.0, 3.0], [3.0, 3.0], [8.0, 8.0]]);
        let path = fillet(&map, &r, 5.0, 0.01).unwrap();
        assert!(path.arcs.is_empty());
        assert_eq!(path.polyline, vec![[1.0, 1.0], [8.0, 8.0]]);
        assert!((path.length - 7.0 * 2f64.sqrt()).abs() < 1e-12);
    }

    #[test]
    fn violations_are_the_shortfall_or_the_inside_length_at_least_the_pinch_penalty() {
        use crate::planner::PINCH_VIOLATION;
        let tight = |shortfall| FilletFailure::TooTight {
            corner: 1,
            shortfall,
        };
        let collides = |inside| FilletFailure::Collides { corner: 2, inside };
        assert_eq!(tight(0.25).violation(), 0.25);
        assert_eq!(tight(1e-9).violation(), PINCH_VIOLATION);
        assert_eq!(collides(3.5).violation(), 3.5);
        // An arc that only touches an obstacle has no inside length, but violates.
        assert_eq!(collides(0.0).violation(), PINCH_VIOLATION);
    }

    #[test]
    fn the_fillet_tolerance_is_a_hundredth_of_a_cell() {
        let map = |resolution| {
            ObstacleMap::from_mask(4, 4, &[false; 16], resolution, [0.0, 0.0]).unwrap()
        };
        assert_eq!(fillet_tolerance(&map(1.0)), 0.01);
        assert!((fillet_tolerance(&map(0.05)) - 5e-4).abs() < 1e-18);
        assert!((fillet_tolerance(&map(20.0)) - 0.2).abs() < 1e-15);
    }

    #[test]
    fn a_tolerance_above_the_radius_takes_a_chord_per_quarter_turn() {
        // Every chord of a unit circle strays at most 1 from it: a quarter turn per chord,
        // at least one.
        assert_eq!(chords_for(1.0, 0.1, 2.0), 1);
        assert_eq!(chords_for(1.0, FRAC_PI_2, 1.0), 1);
        assert_eq!(chords_for(1.0, PI, 2.0), 2);
        assert_eq!(chords_for(1.0, 1.5 * PI + 0.1, 1.5), 4);
        // Below the radius: the sagitta r(1 − cos(φ/2)) of each chord stays within the
        // tolerance; a quarter turn of radius 1 at tolerance 1 − cos(π/8) takes 2.
        let t = 1.0 - (PI / 8.0).cos();
        assert_eq!(chords_for(1.0, FRAC_PI_2, t * (1.0 + 1e-12)), 2);
        assert_eq!(chords_for(1.0, FRAC_PI_2, 1e-30), MAX_CHORDS);
    }
}
