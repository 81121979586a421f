//! Clearance: the distance from a segment or polyline to the nearest obstacle (the map
//! box's edge is no obstacle here), exact, with bounds from the grid's distance transform
//! to cut the search short.

use super::ObstacleMap;
use crate::buckets::{clear_of, distance_in, nearest_in, reach, RectBuckets};
use crate::distance::ClearanceBound;
use crate::pieces::Pieces;
use crate::prim::Vector;
use crate::query::{clearance_at_least_with, clearance_with, distance_with};
use crate::Point;

/// Where (as fractions of the way from `a` to `b`) an unbounded segment clearance query
/// looks up the distance-transform bound before its search: the least of them is its
/// first limit. On the bundled maps, ends and middle made the query 1.0–1.3× faster than
/// the ends alone; five points were no faster than three.
const SEGMENT_BOUND_SAMPLES: [f64; 3] = [0.0, 0.5, 1.0];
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

impl ObstacleMap {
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
        // A short segment of a raster map that its buckets' rectangles prove at least
        // `limit` away: the search below would find no piece closer (the same leaf test).
        let d = b - a;
        if let Some((rects, near)) = self.near_rects(a, d, limit2) {
            if clear_of(rects, near, a, d, limit2) {
                return None;
            }
        }
        self.segment_clearance_below(a, b, limit2)
    }

    /// The distance from `ab` to the nearest obstacle when it is below `limit`, else `None`
    /// (faster than [`ObstacleMap::segment_clearance`] when a bound is known: pieces
    /// farther than `limit` are never visited). For the minimum over a polyline, pass the
    /// best distance found so far.
    pub fn segment_distance_below(&self, a: Point, b: Point, limit: f64) -> Option<f64> {
        if limit.is_nan() || limit <= 0.0 {
            return None;
        }
        if !limit.is_finite() {
            return self
                .segment_clearance_within(a, b, limit)
                .map(|c| c.distance);
        }
        let d = b - a;
        let limit2 = limit * limit;
        if let Some((rects, near)) = self.near_rects(a, d, limit2) {
            return distance_in(rects, near, a, d, limit2).map(f64::sqrt);
        }
        let found = match &self.pieces {
            Pieces::Rects(r) => distance_with(&self.piece_bvh, r.as_slice(), a, d, limit2),
            Pieces::Convex(c) => distance_with(&self.piece_bvh, c.as_slice(), a, d, limit2),
        };
        found.map(f64::sqrt)
    }

    /// Whether the segment's clearance is at least `c` (faster than computing it: stops at
    /// the first piece closer than `c`).
    pub fn segment_clearance_at_least(&self, a: Point, b: Point, c: f64) -> bool {
        if c <= 0.0 || c.is_nan() {
            return true;
        }
        let d = b - a;
        let c2 = c * c;
        // A short segment near the obstacles of a raster map: its buckets' rectangles, by
        // the BVH leaves' test (the same answer as the search below).
        if let Some((rects, near)) = self.near_rects(a, d, c2) {
            return clear_of(rects, near, a, d, c2);
        }
        // The segment is no farther from the obstacles than either end (the bound raised a
        // little against rounding, so that it never falls below the exact clearance).
        if let Some(bound) = self.clearance_bound() {
            if bound.at(a).min(bound.at(b)) * (1.0 + 1e-9) + 1e-12 < c {
                return false;
            }
        }
        match &self.pieces {
            Pieces::Rects(r) => clearance_at_least_with(&self.piece_bvh, r.as_slice(), a, d, c2),
            Pieces::Convex(cv) => clearance_at_least_with(&self.piece_bvh, cv.as_slice(), a, d, c2),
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

    /// On a raster map, a short query's candidates from the buckets: the rectangles, and
    /// (with repeats) those of the buckets within reach of the segment `a + t·d` at squared
    /// distance `c2`, among which is every rectangle closer. `None` where the BVH answers.
    pub(super) fn near_rects(
        &self,
        a: Point,
        d: Vector,
        c2: f64,
    ) -> Option<(&[(Point, Point)], impl Iterator<Item = usize> + '_)> {
        let Pieces::Rects(rects) = &self.pieces else {
            return None;
        };
        let near = self.rect_buckets()?.near(a, d, reach(c2))?;
        Some((rects.as_slice(), near))
    }

    /// The rectangles by bucket, on raster maps (made on the first call).
    fn rect_buckets(&self) -> Option<&RectBuckets> {
        self.rect_buckets
            .get_or_init(|| match &self.pieces {
                Pieces::Rects(r) => RectBuckets::new(
                    r,
                    self.bounds.min,
                    self.width_cells,
                    self.height_cells,
                    self.resolution,
                ),
                Pieces::Convex(_) => None,
            })
            .as_ref()
    }

    fn clearance_bound(&self) -> Option<&ClearanceBound> {
        self.clearance_bound
            .get_or_init(|| {
                let g = self.grid.as_ref()?;
                ClearanceBound::new(g, self.bounds.min)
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
        // A short segment of a raster map: the nearest of its buckets' rectangles is the
        // BVH's answer, unless rectangles tie with other nearest points.
        let near = self
            .near_rects(a, d, limit2)
            .and_then(|(rects, near)| nearest_in(rects, near, a, d, limit2).ok());
        let found = match (near, &self.pieces) {
            (Some(found), _) => found,
            (None, Pieces::Rects(r)) => clearance_with(&self.piece_bvh, r.as_slice(), a, d, limit2),
            (None, Pieces::Convex(c)) => {
                clearance_with(&self.piece_bvh, c.as_slice(), a, d, limit2)
            }
        };
        found.map(|(d2, ps, po)| Clearance {
            distance: d2.sqrt(),
            on_segment: ps,
            on_obstacle: po,
        })
    }
}
