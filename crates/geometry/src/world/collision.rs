//! Collision and inside length: point, segment and polyline against the obstacles'
//! interior (pinch points and seams included) and the map box, whose edge is a wall.

use parry2d_f64::partitioning::TraversalAction;

use super::ObstacleMap;
use crate::buckets::enters_any;
use crate::grid_walk::{grid_inside_length, grid_point_interior, GRID_WALK_MAX_CELLS};
use crate::pieces::Pieces;
use crate::prim::{clip_box, collinear_overlap, point_on_segment, Vector};
use crate::query::{
    along_segment, collides_with, convex_contains_strict, inside_length_with, node_box,
};
use crate::Point;

impl ObstacleMap {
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
        // A short segment of a raster map: the rectangles of its buckets, by the BVH
        // leaves' test (the same answer).
        let hit = match (self.near_rects(a, d, 0.0), &self.pieces) {
            (Some((rects, near)), _) => enters_any(rects, near, a, d),
            (None, Pieces::Rects(r)) => collides_with(&self.piece_bvh, r.as_slice(), a, d),
            (None, Pieces::Convex(c)) => collides_with(&self.piece_bvh, c.as_slice(), a, d),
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
            Pieces::Rects(r) => inside_length_with(&self.piece_bvh, r.as_slice(), a, d),
            Pieces::Convex(c) => inside_length_with(&self.piece_bvh, c.as_slice(), a, d),
        };
        pieces + self.seam_length(a, d, false) + walls
    }

    /// Whether the closed segment `ab` passes through, starts at or ends at a pinch point,
    /// edge pinches included (the one way a segment in the map box can collide with zero
    /// inside length).
    pub fn segment_touches_pinch(&self, a: Point, b: Point) -> bool {
        self.touches_pinch(a, b)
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
        // Both ends inside the open box: the box is convex (and the clipping would give
        // the whole segment, exactly).
        let (min, max) = (self.bounds.min, self.bounds.max);
        let inside = |p: Point| p.x > min.x && p.x < max.x && p.y > min.y && p.y < max.y;
        if inside(a) && inside(b) {
            return 0.0;
        }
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

    /// Whether `p` lies on the edge of the closed map box.
    fn on_box_edge(&self, p: Point) -> bool {
        let b = self.bounds;
        self.point_in_box(p)
            && (p.x == b.min.x || p.x == b.max.x || p.y == b.min.y || p.y == b.max.y)
    }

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
            along_segment(node, a, d)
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
}
