//! # imoabc-geometry
//!
//! Maps from images (BMP, PNG, PGM), ROS map_server YAML files, Moving AI benchmark grids
//! (`.map`, with `.scen` scenario lists: [`movingai`]) or polygon JSON into an
//! obstacle world of convex parry2d pieces behind a BVH, with exact `f64` queries for path
//! planning: point inside, segment collision, segment and polyline clearance, the length of
//! a segment inside obstacles, and the map box.
//!
//! ## Conventions
//! * World coordinates: origin bottom-left, x right, y up. Pixel `(col, row)`, row 0 the top
//!   image row, covers `[col, col+1] × [H−1−row, H−row]`, times the resolution, plus the
//!   origin. The robot lives in the closed map box.
//! * **The box's edge is a wall for collision.** Outside the box counts as obstacle: no
//!   route leaves the box, runs along its edge beside an obstacle pixel, or passes a
//!   zero-width gap between an obstacle and the edge (the pinch rule holds at the edge too).
//!   Touching the edge beside free space is allowed. Clearance (safety) ignores the edge:
//!   it is the distance to the obstacles only, so a route in a free corner keeps its
//!   clearance.
//! * A pixel is an obstacle when its luminance is below the threshold (default 128);
//!   fully transparent pixels are free. ROS maps follow map_server (unknown = obstacle).
//! * Obstacle regions are 8-connected: pixels touching at a corner form one region.
//! * **Interior and touching.** The interior of the obstacles is the interior of the union
//!   of the obstacle pixels (or polygons) plus the *pinch points*, the corners where exactly
//!   two diagonally opposite pixels are obstacles. A segment that runs along an obstacle's
//!   edge or touches a convex corner does not collide; one that passes through, starts at
//!   or ends at a pinch point collides (so no route squeezes between two diagonal pixels,
//!   even across two segments of a polyline). Such a segment has inside length 0, so a
//!   planner that uses the inside length as its violation should still check the final
//!   routes with [`ObstacleMap::segment_collides`].
//!
//! ## Example
//! ```
//! use imoabc_geometry::{ObstacleMap, Point};
//! // A 4 x 3 map with one 2 x 1 obstacle in the middle row.
//! let mask = [false, false, false, false,
//!             false, true,  true,  false,
//!             false, false, false, false];
//! let map = ObstacleMap::from_mask(4, 3, &mask, 1.0, [0.0, 0.0]).unwrap();
//! assert!(map.segment_collides(Point::new(0.0, 1.5), Point::new(4.0, 1.5)));
//! assert!(!map.segment_collides(Point::new(0.0, 1.0), Point::new(4.0, 1.0))); // along an edge
//! assert_eq!(map.segment_inside_length(Point::new(0.0, 1.5), Point::new(4.0, 1.5)), 2.0);
//! assert_eq!(map.segment_clearance(Point::new(0.0, 0.5), Point::new(4.0, 0.5)).distance, 0.5);
//! ```

#![warn(missing_docs)]

mod buckets;
pub mod costmap;
mod decompose;
pub mod dev;
pub mod distance;
mod edge;
mod error;
mod grid;
mod grid_walk;
pub mod limits;
mod load;
pub mod movingai;
mod neighbourhood;
mod pieces;
mod polygon;
mod polygonize;
mod prim;
mod query;
mod regions;
mod ros;
mod ros_mode;
mod world;

/// A point in world coordinates.
pub type Point = nalgebra::Point2<f64>;

pub use costmap::{CostMap, Inflation, INSCRIBED, LETHAL, MAX_GRADED, UNKNOWN};
pub use error::MapError;
pub use grid::OccupancyGrid;
pub use limits::{current as limits, Limits, MAX_CELLS, MAX_POLYGONS, MAX_POLYGON_VERTICES};
pub use load::{map_kind, LoadOptions, MapKind, Unknown};
pub use movingai::{
    load_scenarios, parse_movingai_map, parse_scenarios, scenario_map_path, MapLookup, Scenario,
};
pub use neighbourhood::Neighbourhood;
pub use pieces::Bounds;
pub use polygon::{ring_area, MapJson, Polygon, PolygonJson, EXTENT_MARGIN, MAX_COORDINATE};
pub use regions::FreeRegions;
pub use ros::{parse_ros_yaml, RosMapMeta, RosMode};
pub use world::{Clearance, EndpointError, MapStats, ObstacleMap};

/// Re-export of the parry2d crate used for the pieces and the BVH.
pub use parry2d_f64;

#[cfg(test)]
mod tests {
    use super::*;

    fn assert_sync<T: Send + Sync>() {}

    #[test]
    fn map_is_send_and_sync() {
        assert_sync::<ObstacleMap>();
    }
}
