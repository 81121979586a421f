//! Construction: an [`ObstacleMap`] from an occupancy grid (or a mask or cost map made
//! into one) or from obstacle polygons, decomposed into convex pieces behind BVHs.

use std::sync::OnceLock;

use parry2d_f64::bounding_volume::Aabb;
use parry2d_f64::partitioning::{Bvh, BvhBuildStrategy};
use parry2d_f64::shape::ConvexPolygon;

use super::{MapStats, ObstacleMap};
use crate::costmap::CostMap;
use crate::decompose::{polygon_pieces, raster_rects};
use crate::edge::BoxWalls;
use crate::error::MapError;
use crate::grid::{check_origin, check_resolution, OccupancyGrid};
use crate::pieces::{Bounds, Pieces};
use crate::polygon::{check_counts, MapJson, Polygon, MAX_COORDINATE};
use crate::polygonize::trace;
use crate::Point;

/// Vertices that occur more than once over all rings: where a weakly simple outline touches
/// itself (or two polygons touch at a corner). They are pinch points.
fn repeated_vertices(polygons: &[Polygon]) -> Vec<Point> {
    let mut count: std::collections::HashMap<(u64, u64), usize> = std::collections::HashMap::new();
    for poly in polygons {
        for ring in std::iter::once(&poly.exterior).chain(poly.holes.iter()) {
            let n = if ring.len() > 1 && ring.first() == ring.last() {
                ring.len() - 1
            } else {
                ring.len()
            };
            for p in &ring[..n] {
                *count.entry((p.x.to_bits(), p.y.to_bits())).or_default() += 1;
            }
        }
    }
    let mut out: Vec<Point> = count
        .into_iter()
        .filter(|&(_, c)| c > 1)
        .map(|((x, y), _)| Point::new(f64::from_bits(x), f64::from_bits(y)))
        .collect();
    out.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
    out
}

/// The convex pieces as parry shapes, in BVH leaf order.
pub(super) fn parry_pieces_of(pieces: &Pieces) -> Vec<ConvexPolygon> {
    match pieces {
        Pieces::Rects(r) => r
            .iter()
            .filter_map(|&(a, b)| {
                ConvexPolygon::from_convex_polyline_unmodified(vec![
                    a,
                    Point::new(b.x, a.y),
                    b,
                    Point::new(a.x, b.y),
                ])
            })
            .collect(),
        Pieces::Convex(c) => c
            .iter()
            .filter_map(|p| ConvexPolygon::from_convex_polyline_unmodified(p.clone()))
            .collect(),
    }
}

fn bvh_of(aabbs: impl Iterator<Item = Aabb>) -> Bvh {
    Bvh::from_iter(BvhBuildStrategy::Binned, aabbs.enumerate())
}

fn aabb_of(points: &[Point]) -> Aabb {
    let mut min = points[0];
    let mut max = points[0];
    for p in points {
        min = min.inf(p);
        max = max.sup(p);
    }
    Aabb::new(min, max)
}

impl ObstacleMap {
    /// Builds a map from a boolean mask, row-major with row 0 the top row (`true` = obstacle).
    pub fn from_mask(
        width: usize,
        height: usize,
        mask: &[bool],
        resolution: f64,
        origin: [f64; 2],
    ) -> Result<Self, MapError> {
        Ok(Self::from_grid(OccupancyGrid::new(
            width,
            height,
            mask.to_vec(),
            resolution,
            origin,
        )?))
    }

    /// Builds a map from an occupancy grid: traces the outlines, decomposes into rectangles.
    pub fn from_grid(grid: OccupancyGrid) -> Self {
        let traced = trace(&grid);
        let (rects, seams) = raster_rects(&grid);
        let rects: Vec<(Point, Point)> = rects
            .iter()
            .map(|r| (grid.world(r.x0, r.y0), grid.world(r.x1, r.y1)))
            .collect();
        let seams: Vec<[Point; 2]> = seams
            .iter()
            .map(|&(y, x0, x1)| [grid.world(x0, y), grid.world(x1, y)])
            .collect();
        let bounds = Bounds {
            min: grid.world(0, 0),
            max: grid.world(grid.width() as i64, grid.height() as i64),
        };
        // The parry shapes of the rectangles are made on first use (`pieces()`): the queries
        // work on the rectangles themselves, and a big noisy map has hundreds of thousands.
        let parry_pieces = OnceLock::new();
        let obstacle_cells = grid.obstacle_count();
        Self::assemble(
            grid.width() as f64,
            grid.height() as f64,
            grid.resolution(),
            grid.origin(),
            bounds,
            traced.polygons,
            Pieces::Rects(rects),
            parry_pieces,
            seams,
            true,
            traced.pinches,
            obstacle_cells,
            Some(grid),
        )
    }

    /// Builds a map of `width × height` world units (origin `[0, 0]`, resolution 1) whose
    /// obstacles are the given polygons.
    ///
    /// The polygons are validated by the rules of [`Polygon`]'s module: rings with at least
    /// 3 distinct vertices, not all on one line; finite coordinates within ±1e15 and within
    /// [`EXTENT_MARGIN`](crate::EXTENT_MARGIN) map sizes of the box; edges that meet only at
    /// shared vertices (no bow-ties); holes inside the exterior (even-odd rule; ring
    /// orientation does not matter); pairwise disjoint polygons; at most
    /// [`MAX_POLYGONS`](crate::MAX_POLYGONS) polygons and
    /// [`MAX_POLYGON_VERTICES`](crate::MAX_POLYGON_VERTICES) vertices. A polygon that breaks
    /// one is an error naming it ([`MapError::BadPolygon`], [`MapError::PolygonsOverlap`],
    /// [`MapError::TooLarge`]).
    pub fn from_polygons(
        width: f64,
        height: f64,
        polygons: Vec<Polygon>,
    ) -> Result<Self, MapError> {
        Self::from_polygons_placed(width, height, 1.0, [0.0, 0.0], polygons)
    }

    /// Builds a polygon map from the JSON format.
    ///
    /// The polygons are validated by the rules on [`Polygon`]: a bad polygon is an error
    /// naming it, never a map without it.
    pub fn from_map_json(json: &MapJson) -> Result<Self, MapError> {
        let vertices = json.obstacles.iter().fold(0usize, |n, p| {
            n.saturating_add(p.exterior.len()).saturating_add(
                p.holes
                    .iter()
                    .fold(0usize, |m, h| m.saturating_add(h.len())),
            )
        });
        check_counts(json.obstacles.len(), vertices)?;
        let polys = json.obstacles.iter().map(Polygon::from).collect();
        Self::from_polygons_placed(json.width, json.height, json.resolution, json.origin, polys)
    }

    /// The obstacles of a cost map: every cell of cost
    /// [`INSCRIBED`](crate::costmap::INSCRIBED) or more (inscribed, lethal, unknown), at the
    /// cost map's resolution and origin.
    pub fn from_cost_map(costs: &CostMap) -> Result<Self, MapError> {
        Self::from_mask(
            costs.width(),
            costs.height(),
            &costs.obstacle_mask(),
            costs.resolution(),
            costs.origin(),
        )
    }

    /// The obstacles of `grid` together with those of a cost map on the same grid (cells
    /// of cost [`INSCRIBED`](crate::costmap::INSCRIBED) or more); `None` when the sizes
    /// differ.
    pub fn with_cost_map_obstacles(grid: &OccupancyGrid, costs: &CostMap) -> Option<Self> {
        if (grid.width(), grid.height()) != (costs.width(), costs.height()) {
            return None;
        }
        let mask: Vec<bool> = grid
            .cells()
            .iter()
            .zip(costs.obstacle_mask())
            .map(|(&a, b)| a || b)
            .collect();
        Self::from_mask(
            grid.width(),
            grid.height(),
            &mask,
            costs.resolution(),
            costs.origin(),
        )
        .ok()
    }

    fn from_polygons_placed(
        width: f64,
        height: f64,
        resolution: f64,
        origin: [f64; 2],
        polygons: Vec<Polygon>,
    ) -> Result<Self, MapError> {
        if !(width.is_finite() && height.is_finite() && width > 0.0 && height > 0.0) {
            return Err(MapError::BadSize {
                width,
                height,
                reason: "width and height must be finite and positive",
            });
        }
        check_resolution(resolution)?;
        check_origin(origin)?;
        let bounds = Bounds {
            min: Point::new(origin[0], origin[1]),
            max: Point::new(
                origin[0] + width * resolution,
                origin[1] + height * resolution,
            ),
        };
        if !(bounds.max.x.abs() <= MAX_COORDINATE && bounds.max.y.abs() <= MAX_COORDINATE) {
            return Err(MapError::BadSize {
                width,
                height,
                reason: "the map box must lie within ±1e15 world units",
            });
        }
        let decomposed = polygon_pieces(&polygons, bounds.min, bounds.max)?;
        let parry_pieces = OnceLock::new();
        let seams_horizontal = decomposed.seams.iter().all(|s| s[0].y == s[1].y);
        let pinches = repeated_vertices(&polygons);
        Ok(Self::assemble(
            width,
            height,
            resolution,
            origin,
            bounds,
            polygons,
            Pieces::Convex(decomposed.pieces),
            parry_pieces,
            decomposed.seams,
            seams_horizontal,
            pinches,
            0,
            None,
        ))
    }

    #[allow(clippy::too_many_arguments)]
    fn assemble(
        width_cells: f64,
        height_cells: f64,
        resolution: f64,
        origin: [f64; 2],
        bounds: Bounds,
        polygons: Vec<Polygon>,
        pieces: Pieces,
        parry_pieces: OnceLock<Vec<ConvexPolygon>>,
        seams: Vec<[Point; 2]>,
        seams_horizontal: bool,
        pinches: Vec<Point>,
        obstacle_cells: usize,
        grid: Option<OccupancyGrid>,
    ) -> Self {
        let piece_bvh = match &pieces {
            Pieces::Rects(r) => bvh_of(r.iter().map(|&(a, b)| Aabb::new(a, b))),
            Pieces::Convex(c) => bvh_of(c.iter().map(|p| aabb_of(p))),
        };
        let n_pieces = match &pieces {
            Pieces::Rects(r) => r.len(),
            Pieces::Convex(c) => c.len(),
        };
        // Horizontal seams (rasters) are searched by y in a sorted list, not through a BVH.
        let mut seams = seams;
        if seams_horizontal {
            seams.sort_by(|a, b| a[0].y.total_cmp(&b[0].y).then(a[0].x.total_cmp(&b[0].x)));
        }
        let seam_bvh = if seams_horizontal {
            Bvh::new()
        } else {
            bvh_of(seams.iter().map(|s| aabb_of(s)))
        };
        let (walls, edge_pinches) = BoxWalls::new(bounds, &pieces);
        let mut pinches = pinches;
        let new: Vec<Point> = edge_pinches
            .into_iter()
            .filter(|p| !pinches.contains(p))
            .collect();
        pinches.extend(new);
        let pinch_bvh = bvh_of(pinches.iter().map(|&p| Aabb::new(p, p)));
        let stats = MapStats {
            regions: polygons.len(),
            holes: polygons.iter().map(|p| p.holes.len()).sum(),
            vertices: polygons.iter().map(Polygon::vertex_count).sum(),
            pieces: n_pieces,
            seams: seams.len(),
            pinches: pinches.len(),
            obstacle_cells,
        };
        Self {
            width_cells,
            height_cells,
            resolution,
            origin,
            bounds,
            grid,
            polygons,
            pieces,
            parry_pieces,
            piece_bvh,
            seams,
            seam_bvh,
            seams_horizontal,
            pinches,
            pinch_bvh,
            walls,
            stats,
            clearance_bound: OnceLock::new(),
            rect_buckets: OnceLock::new(),
            free_regions: OnceLock::new(),
        }
    }
}
