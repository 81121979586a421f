//! Accessors: the map box, its size and placement, the obstacle polygons, the convex
//! pieces and their BVH, the pinch points, the counts and the raster grid.

use parry2d_f64::partitioning::Bvh;
use parry2d_f64::shape::ConvexPolygon;

use super::build::parry_pieces_of;
use super::{MapStats, ObstacleMap};
use crate::grid::OccupancyGrid;
use crate::pieces::Bounds;
use crate::polygon::Polygon;
use crate::Point;

impl ObstacleMap {
    /// Width of the map box in world units.
    pub fn width(&self) -> f64 {
        self.bounds.max.x - self.bounds.min.x
    }

    /// Height of the map box in world units.
    pub fn height(&self) -> f64 {
        self.bounds.max.y - self.bounds.min.y
    }

    /// Width in cells (pixels); for polygon maps, the width as given.
    pub fn width_cells(&self) -> f64 {
        self.width_cells
    }

    /// Height in cells (pixels); for polygon maps, as given.
    pub fn height_cells(&self) -> f64 {
        self.height_cells
    }

    /// World units per cell.
    pub fn resolution(&self) -> f64 {
        self.resolution
    }

    /// World position of the map's bottom-left corner.
    pub fn origin(&self) -> [f64; 2] {
        self.origin
    }

    /// The map box.
    pub fn bounds(&self) -> Bounds {
        self.bounds
    }

    /// The obstacle polygons (exterior and holes), in world coordinates.
    pub fn polygons(&self) -> &[Polygon] {
        &self.polygons
    }

    /// The convex pieces as parry2d shapes (world coordinates, identity pose), in BVH leaf order.
    ///
    /// They are made on the first call (the queries work on the pieces directly).
    pub fn pieces(&self) -> &[ConvexPolygon] {
        self.parry_pieces
            .get_or_init(|| parry_pieces_of(&self.pieces))
    }

    /// The parry2d BVH over the convex pieces (leaf `i` is `pieces()[i]`).
    pub fn bvh(&self) -> &Bvh {
        &self.piece_bvh
    }

    /// The pinch points (diagonal corner contacts between obstacle cells, and points where an
    /// obstacle touches the map box's edge at one point only), world coordinates.
    pub fn pinch_points(&self) -> &[Point] {
        &self.pinches
    }

    /// Counts of regions, holes, vertices, pieces, seams and pinch points.
    pub fn stats(&self) -> MapStats {
        self.stats
    }

    /// The raw occupancy grid for raster maps (`None` for polygon maps).
    pub fn occupancy(&self) -> Option<&OccupancyGrid> {
        self.grid.as_ref()
    }
}
