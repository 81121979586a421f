//! [`ObstacleMap`], the obstacle world, and [`MapStats`]. Its methods live in the files
//! of this folder, one kind of query a file (the table is on [`ObstacleMap`]).

use std::sync::OnceLock;

use parry2d_f64::partitioning::Bvh;
use parry2d_f64::shape::ConvexPolygon;

use crate::buckets::RectBuckets;
use crate::distance::ClearanceBound;
use crate::edge::BoxWalls;
use crate::grid::OccupancyGrid;
use crate::pieces::{Bounds, Pieces};
use crate::polygon::Polygon;
use crate::regions::FreeRegions;
use crate::Point;

mod access;
mod build;
mod clearance;
mod collision;
mod endpoints;
mod export;
mod load;

pub use clearance::Clearance;
pub use endpoints::EndpointError;

/// Counts that describe a map's polygonization.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct MapStats {
    /// Connected obstacle regions (8-connected for rasters; one per input polygon otherwise).
    pub regions: usize,
    /// Holes over all regions.
    pub holes: usize,
    /// Polygon vertices over all rings.
    pub vertices: usize,
    /// Convex pieces in the BVH.
    pub pieces: usize,
    /// Seams: open edges shared by two pieces (inside the obstacles).
    pub seams: usize,
    /// Pinch points: corners where two obstacle cells touch diagonally, and points where an
    /// obstacle touches the map box's edge at one point only.
    pub pinches: usize,
    /// Obstacle cells (0 for polygon maps).
    pub obstacle_cells: usize,
}

/// An obstacle world: the obstacle polygons of a map, decomposed into convex parry2d pieces
/// behind a BVH, with exact collision, clearance and inside-length queries.
///
/// The obstacles' *interior* is the interior of the union of the obstacle pixels (or
/// polygons), plus every *pinch point*, where two obstacle pixels touch only at a corner:
/// a segment that touches a pinch point collides, so no route squeezes through a diagonal
/// gap. Touching an obstacle's edge or convex corner is allowed. The map box's edge is a
/// wall: outside the box counts as obstacle for every collision query (not for clearance),
/// so no route leaves the box, runs along its edge beside an obstacle, or passes a
/// zero-width gap between an obstacle and the edge.
///
/// The map is immutable, `Send + Sync`, and queries allocate nothing: share one across
/// rayon threads.
///
/// Its methods, by kind, and the file of `crates/geometry/src/world/` that holds each group:
///
/// | group | methods | file |
/// | --- | --- | --- |
/// | loading | [`load`](Self::load), [`load_with`](Self::load_with), `from_image_bytes`, `from_json_str`, `from_ros_yaml_bytes`, `from_movingai_str` | `load.rs` |
/// | construction | [`from_grid`](Self::from_grid), [`from_mask`](Self::from_mask), [`from_polygons`](Self::from_polygons), `from_map_json`, `from_cost_map`, `with_cost_map_obstacles` | `build.rs` |
/// | collision and inside length | [`point_in_obstacle`](Self::point_in_obstacle), `point_on_wall`, [`segment_collides`](Self::segment_collides), `segment_inside_length`, `segment_touches_pinch`, `polyline_collides`, `polyline_inside_length`, the map box: `point_in_box`, `segment_leaves_box`, `segment_outside_box_length` | `collision.rs` |
/// | clearance and distance | [`segment_clearance`](Self::segment_clearance), `segment_clearance_within`, `segment_distance_below`, `segment_clearance_at_least`, `polyline_clearance`, `clearance_upper_bound` | `clearance.rs` |
/// | endpoints and free regions | [`check_endpoint`](Self::check_endpoint), `check_endpoints`, `default_endpoints`, `free_regions`, `describe_free_regions` | `endpoints.rs` |
/// | accessors | `width`, `height`, `width_cells`, `height_cells`, `resolution`, `origin`, `bounds`, `polygons`, `pieces`, `bvh`, `pinch_points`, `stats`, `occupancy` | `access.rs` |
/// | export and description | [`to_json`](Self::to_json), `to_json_string`, `render_svg`, `summary`, `Display` | `export.rs` |
///
/// The piece-level kernels the collision and clearance queries run are in `query.rs`, the
/// grid walks of raster maps in `grid_walk.rs`.
#[derive(Clone, Debug)]
pub struct ObstacleMap {
    pub(crate) width_cells: f64,
    pub(crate) height_cells: f64,
    pub(crate) resolution: f64,
    pub(crate) origin: [f64; 2],
    pub(crate) bounds: Bounds,
    pub(crate) grid: Option<OccupancyGrid>,
    pub(crate) polygons: Vec<Polygon>,
    pub(crate) pieces: Pieces,
    /// The pieces as parry shapes, made on first use (`pieces()`).
    pub(crate) parry_pieces: OnceLock<Vec<ConvexPolygon>>,
    pub(crate) piece_bvh: Bvh,
    pub(crate) seams: Vec<[Point; 2]>,
    pub(crate) seam_bvh: Bvh,
    pub(crate) seams_horizontal: bool,
    /// Pinch points between obstacles, then the edge pinches (where an obstacle touches
    /// the box's edge at one point).
    pub(crate) pinches: Vec<Point>,
    pub(crate) pinch_bvh: Bvh,
    /// The stretches of the box's edge that are walls (`edge.rs`).
    pub(crate) walls: BoxWalls,
    pub(crate) stats: MapStats,
    /// Clearance upper bounds from the grid's distance transform, made on first use.
    pub(crate) clearance_bound: OnceLock<Option<ClearanceBound>>,
    /// The rectangles of a raster map by bucket (`buckets.rs`), made on first use.
    pub(crate) rect_buckets: OnceLock<Option<RectBuckets>>,
    /// The free regions of a raster map (`endpoints.rs`), made on first use.
    pub(crate) free_regions: OnceLock<Option<FreeRegions>>,
}
