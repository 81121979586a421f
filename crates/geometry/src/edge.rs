//! The map box's edge as a wall (ARCHITECTURE.md, "Maps and geometry"): for collision,
//! everything outside the box counts as obstacle. So a route may not leave the box, may not
//! run along the edge beside an obstacle, and may not pass a zero-width gap between an
//! obstacle and the edge. For clearance the edge does not count.
//!
//! Inside the closed box, the only new interior the outside adds lies on the box's four
//! sides: the *walls*, the open stretches of a side where an obstacle covers the inner side
//! (the union of outside and obstacle is thick there), and the *edge pinches*, points where
//! an obstacle touches a side at one point only (the free space beside them is split in
//! two, as at a pinch between two diagonal pixels). Both are found once per map from the
//! convex pieces, the same for raster and polygon maps, and every collision query of
//! [`ObstacleMap`](crate::ObstacleMap) consults them.
//!
//! Touching walls at the very end of a wall (the corner of an obstacle pixel that touches
//! the edge) is allowed, as touching any convex obstacle corner is. Two walls whose
//! stretches meet end to end are one wall (so the point where they meet is blocked even
//! when the obstacles diverge there: never unsafe, at most a single touch point refused),
//! and a wall that reaches a corner of the box blocks the corner.

use crate::pieces::{Bounds, Pieces};
use crate::Point;

/// The four sides, in the order of [`BoxWalls::sides`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Side {
    /// `x = min.x`, running along y.
    Left,
    /// `x = max.x`, running along y.
    Right,
    /// `y = min.y`, running along x.
    Bottom,
    /// `y = max.y`, running along x.
    Top,
}

const SIDES: [Side; 4] = [Side::Left, Side::Right, Side::Bottom, Side::Top];

impl Side {
    /// The side's running range `[lo, hi]` (the box's extent along it).
    fn range(self, b: &Bounds) -> (f64, f64) {
        match self {
            Side::Left | Side::Right => (b.min.y, b.max.y),
            Side::Bottom | Side::Top => (b.min.x, b.max.x),
        }
    }

    /// How far `p` lies inside the box from this side's line (negative: outside).
    fn inward(self, b: &Bounds, p: Point) -> f64 {
        match self {
            Side::Left => p.x - b.min.x,
            Side::Right => b.max.x - p.x,
            Side::Bottom => p.y - b.min.y,
            Side::Top => b.max.y - p.y,
        }
    }

    /// `p`'s coordinate along the side.
    fn along(self, p: Point) -> f64 {
        match self {
            Side::Left | Side::Right => p.y,
            Side::Bottom | Side::Top => p.x,
        }
    }
}

/// The walls and edge pinches of a map box (see the module docs).
#[derive(Clone, Debug)]
pub(crate) struct BoxWalls {
    bounds: Bounds,
    /// Per side (in [`SIDES`] order): sorted, disjoint open intervals along the side that
    /// are interior; an interval that reaches a corner of the box runs on to ±∞, so that
    /// the corner itself is interior.
    sides: [Vec<(f64, f64)>; 4],
}

impl BoxWalls {
    /// The walls of `pieces` (convex, counter-clockwise) in `bounds`, and the edge pinches:
    /// piece corners on a side that touch no wall.
    pub(crate) fn new(bounds: Bounds, pieces: &Pieces) -> (Self, Vec<Point>) {
        let mut sides: [Vec<(f64, f64)>; 4] = Default::default();
        let mut touches: Vec<Point> = Vec::new();
        let mut each_piece = |verts: &[Point]| {
            for (k, side) in SIDES.into_iter().enumerate() {
                piece_on_side(&bounds, side, verts, &mut sides[k], &mut touches);
            }
        };
        match pieces {
            Pieces::Rects(rects) => {
                for &(a, b) in rects {
                    each_piece(&[a, Point::new(b.x, a.y), b, Point::new(a.x, b.y)]);
                }
            }
            Pieces::Convex(convex) => {
                for verts in convex {
                    each_piece(verts);
                }
            }
        }
        for (k, side) in SIDES.into_iter().enumerate() {
            let (lo, hi) = side.range(&bounds);
            sides[k] = merged(std::mem::take(&mut sides[k]), lo, hi);
        }
        let walls = Self { bounds, sides };
        touches.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
        touches.dedup();
        touches.retain(|&p| !walls.touches_closed_wall(p));
        (walls, touches)
    }

    /// Whether the map box has no wall at all.
    pub(crate) fn is_empty(&self) -> bool {
        self.sides.iter().all(Vec::is_empty)
    }

    /// Whether `p` lies on a wall (inside one of the open stretches, or on a blocked corner).
    pub(crate) fn contains(&self, p: Point) -> bool {
        SIDES.into_iter().enumerate().any(|(k, side)| {
            side.inward(&self.bounds, p) == 0.0 && in_open(&self.sides[k], side.along(p))
        })
    }

    /// Whether `p` lies on a wall or at the end of one.
    fn touches_closed_wall(&self, p: Point) -> bool {
        SIDES.into_iter().enumerate().any(|(k, side)| {
            side.inward(&self.bounds, p) == 0.0 && {
                let v = side.along(p);
                self.sides[k].iter().any(|&(lo, hi)| lo <= v && v <= hi)
            }
        })
    }

    /// Whether the closed segment `ab`, which lies in the closed box, meets a wall: at an
    /// end, or along a side it runs on.
    pub(crate) fn segment_meets(&self, a: Point, b: Point) -> bool {
        if self.is_empty() {
            return false;
        }
        self.contains(a)
            || self.contains(b)
            || SIDES.into_iter().enumerate().any(|(k, side)| {
                self.runs_along(side, a, b).is_some_and(|(lo, hi)| {
                    self.sides[k].iter().any(|&(wl, wh)| lo < wh && hi > wl)
                })
            })
    }

    /// Length of the part of segment `ab` that runs along walls (within the box).
    pub(crate) fn segment_length(&self, a: Point, b: Point) -> f64 {
        if self.is_empty() {
            return 0.0;
        }
        let mut sum = 0.0;
        for (k, side) in SIDES.into_iter().enumerate() {
            if let Some((lo, hi)) = self.runs_along(side, a, b) {
                let (side_lo, side_hi) = side.range(&self.bounds);
                let (lo, hi) = (lo.max(side_lo), hi.min(side_hi));
                for &(wl, wh) in &self.sides[k] {
                    sum += (hi.min(wh) - lo.max(wl)).max(0.0);
                }
            }
        }
        sum
    }

    /// The running range `[lo, hi]` of `ab` when both ends lie on `side`'s line.
    fn runs_along(&self, side: Side, a: Point, b: Point) -> Option<(f64, f64)> {
        let on = |p: Point| side.inward(&self.bounds, p) == 0.0;
        (on(a) && on(b)).then(|| {
            let (u, v) = (side.along(a), side.along(b));
            (u.min(v), u.max(v))
        })
    }
}

/// Whether `v` lies in one of the sorted, disjoint open intervals.
fn in_open(intervals: &[(f64, f64)], v: f64) -> bool {
    let i = intervals.partition_point(|&(_, hi)| hi <= v);
    intervals.get(i).is_some_and(|&(lo, _)| lo < v)
}

/// Adds what convex piece `verts` makes of `side`: the stretch of the side's line inside
/// the piece (an edge on the line with the piece inside the box, or the chord of a piece
/// that crosses the line), else its corners on the line as candidate edge pinches.
fn piece_on_side(
    bounds: &Bounds,
    side: Side,
    verts: &[Point],
    walls: &mut Vec<(f64, f64)>,
    touches: &mut Vec<Point>,
) {
    let n = verts.len();
    let s: Vec<f64> = verts.iter().map(|&p| side.inward(bounds, p)).collect();
    let (smin, smax) = s
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| {
            (lo.min(v), hi.max(v))
        });
    if smax <= 0.0 {
        // Outside the box, or touching it from outside: the outside is obstacle anyway.
        return;
    }
    if smin < 0.0 {
        // Crosses the line: the chord between the two crossings is interior.
        let mut lo = f64::INFINITY;
        let mut hi = f64::NEG_INFINITY;
        for k in 0..n {
            let (p, q) = (verts[k], verts[(k + 1) % n]);
            let (sp, sq) = (s[k], s[(k + 1) % n]);
            if sp == 0.0 {
                lo = lo.min(side.along(p));
                hi = hi.max(side.along(p));
            }
            if (sp < 0.0 && sq > 0.0) || (sp > 0.0 && sq < 0.0) {
                let t = sp / (sp - sq);
                let v = side.along(p) + t * (side.along(q) - side.along(p));
                lo = lo.min(v);
                hi = hi.max(v);
            }
        }
        if lo < hi {
            walls.push((lo, hi));
        }
        return;
    }
    if smin > 0.0 {
        return;
    }
    // Inside the box and touching the line: along an edge, or at one corner.
    let mut along_edge = false;
    for k in 0..n {
        let next = (k + 1) % n;
        if s[k] == 0.0 && s[next] == 0.0 {
            let (u, v) = (side.along(verts[k]), side.along(verts[next]));
            if u != v {
                walls.push((u.min(v), u.max(v)));
                along_edge = true;
            }
        }
    }
    if !along_edge {
        touches.extend((0..n).filter(|&k| s[k] == 0.0).map(|k| verts[k]));
    }
}

/// Sorts the intervals and merges those that overlap or meet end to end; an interval that
/// reaches the side's end `lo` or `hi` (a corner of the box) runs on to ±∞.
fn merged(mut intervals: Vec<(f64, f64)>, lo: f64, hi: f64) -> Vec<(f64, f64)> {
    intervals.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut out: Vec<(f64, f64)> = Vec::with_capacity(intervals.len());
    for (a, b) in intervals {
        match out.last_mut() {
            Some(last) if a <= last.1 => last.1 = last.1.max(b),
            _ => out.push((a, b)),
        }
    }
    for w in &mut out {
        if w.0 <= lo {
            w.0 = f64::NEG_INFINITY;
        }
        if w.1 >= hi {
            w.1 = f64::INFINITY;
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unit_box(w: f64, h: f64) -> Bounds {
        Bounds {
            min: Point::new(0.0, 0.0),
            max: Point::new(w, h),
        }
    }

    fn rects(list: &[(f64, f64, f64, f64)]) -> Pieces {
        Pieces::Rects(
            list.iter()
                .map(|&(x0, y0, x1, y1)| (Point::new(x0, y0), Point::new(x1, y1)))
                .collect(),
        )
    }

    #[test]
    fn merging_joins_touching_stretches_and_runs_on_past_the_corners() {
        assert_eq!(
            merged(
                vec![(3.0, 4.0), (1.0, 2.0), (2.0, 2.5), (5.0, 6.0)],
                0.0,
                10.0
            ),
            vec![(1.0, 2.5), (3.0, 4.0), (5.0, 6.0)]
        );
        assert_eq!(
            merged(vec![(0.0, 1.0), (9.0, 10.0)], 0.0, 10.0),
            vec![(f64::NEG_INFINITY, 1.0), (9.0, f64::INFINITY)]
        );
        assert_eq!(
            merged(vec![(2.0, 5.0), (3.0, 4.0)], 0.0, 10.0),
            vec![(2.0, 5.0)]
        );
    }

    #[test]
    fn open_intervals_exclude_their_ends() {
        let w = [(1.0, 2.0), (4.0, 6.0)];
        for (v, inside) in [
            (0.5, false),
            (1.0, false),
            (1.5, true),
            (2.0, false),
            (3.0, false),
            (4.0, false),
            (5.999, true),
            (6.0, false),
            (7.0, false),
        ] {
            assert_eq!(in_open(&w, v), inside, "{v}");
        }
    }

    #[test]
    fn rectangles_on_each_side_make_walls_there() {
        // 10 x 8 box: one rectangle on each side, one inside.
        let pieces = rects(&[
            (0.0, 2.0, 1.0, 3.0),  // left, y in (2, 3)
            (9.0, 5.0, 10.0, 7.0), // right, y in (5, 7)
            (4.0, 0.0, 6.0, 1.0),  // bottom, x in (4, 6)
            (0.0, 7.0, 2.0, 8.0),  // top, x in (0, 2), and the left side y in (7, 8)
            (4.0, 4.0, 5.0, 5.0),  // inside: no wall
        ]);
        let (walls, pinches) = BoxWalls::new(unit_box(10.0, 8.0), &pieces);
        assert!(pinches.is_empty());
        assert_eq!(walls.sides[0], vec![(2.0, 3.0), (7.0, f64::INFINITY)]);
        assert_eq!(walls.sides[1], vec![(5.0, 7.0)]);
        assert_eq!(walls.sides[2], vec![(4.0, 6.0)]);
        assert_eq!(walls.sides[3], vec![(f64::NEG_INFINITY, 2.0)]);
        assert!(walls.contains(Point::new(0.0, 2.5)));
        assert!(!walls.contains(Point::new(0.0, 2.0)));
        assert!(!walls.contains(Point::new(0.5, 2.5)));
        assert!(walls.contains(Point::new(0.0, 8.0)), "a covered corner");
        assert!(!walls.contains(Point::new(10.0, 0.0)), "a free corner");
        assert!(walls.contains(Point::new(5.0, 0.0)));
        assert!(walls.contains(Point::new(10.0, 6.0)));
        assert!(!walls.contains(Point::new(10.0, 7.0)));
        // Along the left side: 1 of (2, 3), 1 of (7, 8) from y = 1 to 8; half of (2, 3).
        assert_eq!(
            walls.segment_length(Point::new(0.0, 1.0), Point::new(0.0, 8.0)),
            2.0
        );
        assert_eq!(
            walls.segment_length(Point::new(0.0, 2.5), Point::new(0.0, 5.0)),
            0.5
        );
        // Beyond the box, the wall's run to infinity adds nothing.
        assert_eq!(
            walls.segment_length(Point::new(0.0, 7.5), Point::new(0.0, 20.0)),
            0.5
        );
        assert!(walls.segment_meets(Point::new(0.0, 1.0), Point::new(0.0, 2.5)));
        assert!(!walls.segment_meets(Point::new(0.0, 1.0), Point::new(0.0, 2.0)));
        assert!(!walls.segment_meets(Point::new(0.0, 3.0), Point::new(0.0, 7.0)));
        assert!(walls.segment_meets(Point::new(3.0, 3.0), Point::new(5.0, 0.0)));
        assert!(!walls.segment_meets(Point::new(3.0, 3.0), Point::new(6.0, 0.0)));
    }

    #[test]
    fn a_box_off_the_origin_has_its_walls_on_its_own_sides() {
        // [-10, -6] x [5, 8], a rectangle on each side.
        let b = Bounds {
            min: Point::new(-10.0, 5.0),
            max: Point::new(-6.0, 8.0),
        };
        let pieces = rects(&[
            (-10.0, 6.0, -9.0, 7.0),
            (-7.0, 5.5, -6.0, 6.5),
            (-8.5, 5.0, -8.0, 5.5),
            (-9.0, 7.5, -8.0, 8.0),
        ]);
        let (walls, pinches) = BoxWalls::new(b, &pieces);
        assert!(pinches.is_empty());
        assert_eq!(walls.sides[0], vec![(6.0, 7.0)]);
        assert_eq!(walls.sides[1], vec![(5.5, 6.5)]);
        assert_eq!(walls.sides[2], vec![(-8.5, -8.0)]);
        assert_eq!(walls.sides[3], vec![(-9.0, -8.0)]);
        for (p, on) in [
            ((-10.0, 6.5), true),
            ((-6.0, 6.0), true),
            ((-8.25, 5.0), true),
            ((-8.5, 8.0), true),
            ((-10.0, 7.5), false),
            ((-6.0, 7.0), false),
            ((-9.0, 5.0), false),
            ((-7.0, 8.0), false),
        ] {
            assert_eq!(walls.contains(Point::new(p.0, p.1)), on, "{p:?}");
        }
    }

    #[test]
    fn a_triangle_touching_a_side_at_a_corner_is_an_edge_pinch() {
        let b = unit_box(10.0, 10.0);
        let touching = Pieces::Convex(vec![vec![
            Point::new(0.0, 5.0),
            Point::new(2.0, 4.0),
            Point::new(2.0, 6.0),
        ]]);
        let (walls, pinches) = BoxWalls::new(b, &touching);
        assert!(walls.is_empty());
        assert_eq!(pinches, vec![Point::new(0.0, 5.0)]);
        // A box corner touched by a triangle inside the box.
        let corner = Pieces::Convex(vec![vec![
            Point::new(10.0, 10.0),
            Point::new(8.0, 9.0),
            Point::new(9.0, 8.0),
        ]]);
        let (_, pinches) = BoxWalls::new(b, &corner);
        assert_eq!(pinches, vec![Point::new(10.0, 10.0)]);
        // The same touch point as the end of a wall is no pinch.
        let with_wall = Pieces::Convex(vec![
            vec![
                Point::new(0.0, 5.0),
                Point::new(2.0, 4.0),
                Point::new(2.0, 6.0),
            ],
            vec![
                Point::new(0.0, 7.0),
                Point::new(0.0, 5.0),
                Point::new(1.0, 7.0),
            ],
        ]);
        let (walls, pinches) = BoxWalls::new(b, &with_wall);
        assert!(pinches.is_empty());
        assert_eq!(walls.sides[0], vec![(5.0, 7.0)]);
        // A touch below that wall, on the same side, stays a pinch.
        let mut below = with_wall.clone();
        if let Pieces::Convex(c) = &mut below {
            c.push(vec![
                Point::new(0.0, 2.0),
                Point::new(1.0, 1.5),
                Point::new(1.0, 2.5),
            ]);
        }
        let (_, pinches) = BoxWalls::new(b, &below);
        assert_eq!(pinches, vec![Point::new(0.0, 2.0)]);
    }

    #[test]
    fn a_piece_across_a_side_walls_its_chord_and_one_outside_nothing() {
        let b = unit_box(10.0, 10.0);
        let across = Pieces::Convex(vec![vec![
            Point::new(-1.0, 2.0),
            Point::new(1.0, 3.0),
            Point::new(-1.0, 4.0),
        ]]);
        let (walls, pinches) = BoxWalls::new(b, &across);
        assert!(pinches.is_empty());
        assert_eq!(walls.sides[0], vec![(2.5, 3.5)]);
        // A longer chord, by hand: the edges cross x = 0 a quarter and three quarters of
        // the way along, at y = 2 + 2/4 and y = 4 + 2·3/4.
        let long = Pieces::Convex(vec![vec![
            Point::new(-1.0, 2.0),
            Point::new(3.0, 4.0),
            Point::new(-1.0, 6.0),
        ]]);
        let (walls, _) = BoxWalls::new(b, &long);
        assert_eq!(walls.sides[0], vec![(2.5, 5.5)]);
        let outside = Pieces::Convex(vec![vec![
            Point::new(-2.0, 2.0),
            Point::new(0.0, 2.0),
            Point::new(0.0, 4.0),
        ]]);
        let (walls, pinches) = BoxWalls::new(b, &outside);
        assert!(walls.is_empty() && pinches.is_empty());
    }
}
