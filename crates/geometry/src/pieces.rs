//! The plain shapes a map is made of: its box ([`Bounds`]) and its convex obstacle pieces
//! ([`Pieces`]). A leaf module: the map ([`ObstacleMap`](crate::ObstacleMap)), its queries
//! and its box walls all build on these.

use crate::Point;

/// The axis-aligned map box: the robot lives in `[min, max]`. For collision its edge is a
/// wall (outside counts as obstacle); for clearance it is not (ARCHITECTURE.md, "Maps and
/// geometry").
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bounds {
    /// Bottom-left corner.
    pub min: Point,
    /// Top-right corner.
    pub max: Point,
}

/// The convex pieces, in the form the exact queries use.
#[derive(Clone, Debug)]
pub(crate) enum Pieces {
    /// Axis-aligned rectangles `(min, max)` (raster maps).
    Rects(Vec<(Point, Point)>),
    /// Convex CCW polygons (polygon maps).
    Convex(Vec<Vec<Point>>),
}
