//! Convex decomposition of obstacles into pieces with disjoint interiors, plus the *seams*
//! (the open edges shared by two pieces, which lie inside the obstacles though inside no
//! piece's interior).
//!
//! * Rasters (`raster.rs`): maximal horizontal runs of obstacle cells, merged vertically
//!   while identical, give axis-aligned rectangles. Seams are the horizontal lines between
//!   two stacked rectangles where both sides are obstacle.
//! * Polygons: validated (see [`crate::polygon`]), split into loops filled by the even-odd
//!   rule (`loops.rs`), ear-clipping triangulation (holes bridged to their loop), merged
//!   into convex pieces with parry's Hertel–Mehlhorn (`ear_clip.rs`), or cut into slabs
//!   where rings touch (`slabs.rs`); seams are the diagonals that remain. The pieces of
//!   each polygon must add up to its area (`convex.rs`), and no polygon may lie inside
//!   another, or the map is refused: no obstacle is ever dropped silently.

use crate::error::MapError;
use crate::polygon::{cross, dedup_ring, validate_polygons, Polygon};
use crate::Point;
use parry2d_f64::bounding_volume::Aabb;
use parry2d_f64::partitioning::{Bvh, BvhBuildStrategy};

mod convex;
mod ear_clip;
mod loops;
mod raster;
mod slabs;

pub(crate) use raster::raster_rects;

use convex::{convex_pieces, covers};
use ear_clip::ear_clip_pieces;
use loops::even_odd_loops;
use slabs::slab_pieces;

/// Convex pieces (counter-clockwise vertex lists) and seams of a set of polygons.
pub(crate) struct PolygonPieces {
    /// Convex pieces, counter-clockwise, without repeated or collinear vertices.
    pub pieces: Vec<Vec<Point>>,
    /// Open segments shared by two pieces.
    pub seams: Vec<[Point; 2]>,
}

/// Validates polygons (in a map whose box is `[min, max]`) and decomposes them into convex
/// pieces and seams.
///
/// A polygon whose rings touch themselves or each other at shared vertices (pinch points,
/// as traced outlines have) is cut into slabs ([`slab_pieces`]); any other is ear-clipped
/// (holes bridged, pieces merged by Hertel–Mehlhorn), falling back to slabs should that
/// fail. Either way the pieces must add up to the polygon's area, or the map is refused.
pub(crate) fn polygon_pieces(
    polys: &[Polygon],
    min: Point,
    max: Point,
) -> Result<PolygonPieces, MapError> {
    validate_polygons(polys, min, max)?;
    let mut pieces = Vec::new();
    let mut owner: Vec<usize> = Vec::new();
    let mut seams = Vec::new();
    for (index, poly) in polys.iter().enumerate() {
        let (filled, expected) = even_odd_loops(index, poly)?;
        let mut seen: std::collections::HashSet<(u64, u64)> = std::collections::HashSet::new();
        let touching = std::iter::once(&poly.exterior)
            .chain(poly.holes.iter())
            .flat_map(|r| dedup_ring(r))
            .any(|p| !seen.insert(((p.x + 0.0).to_bits(), (p.y + 0.0).to_bits())));
        let clipped = if touching {
            None
        } else {
            ear_clip_pieces(filled, expected)
        };
        let (poly_pieces, poly_seams) = match clipped {
            Some(found) => found,
            None => {
                let rings: Vec<Vec<Point>> = std::iter::once(&poly.exterior)
                    .chain(poly.holes.iter())
                    .map(|r| dedup_ring(r))
                    .collect();
                let (slab, slab_seams) =
                    slab_pieces(&rings).ok_or(MapError::Decomposition { index })?;
                let slab = convex_pieces(slab).ok_or(MapError::Decomposition { index })?;
                if !covers(&slab, expected) {
                    return Err(MapError::Decomposition { index });
                }
                (slab, slab_seams)
            }
        };
        owner.extend(std::iter::repeat_n(index, poly_pieces.len()));
        pieces.extend(poly_pieces);
        seams.extend(poly_seams);
    }
    check_disjoint(&pieces, &owner)?;
    seams.sort_by(|a, b| {
        (a[0].x, a[0].y, a[1].x, a[1].y)
            .partial_cmp(&(b[0].x, b[0].y, b[1].x, b[1].y))
            .unwrap_or(std::cmp::Ordering::Equal)
    });
    Ok(PolygonPieces { pieces, seams })
}

/// No polygon lies inside another: the boundaries do not cross (validated), so a polygon
/// overlaps another exactly when a point inside one of its pieces lies in the other's pieces.
fn check_disjoint(pieces: &[Vec<Point>], owner: &[usize]) -> Result<(), MapError> {
    let bvh = Bvh::from_iter(
        BvhBuildStrategy::Binned,
        pieces.iter().enumerate().map(|(i, p)| {
            let (mut min, mut max) = (p[0], p[0]);
            for q in p {
                min = min.inf(q);
                max = max.sup(q);
            }
            (i, Aabb::new(min, max))
        }),
    );
    for (i, piece) in pieces.iter().enumerate() {
        if i > 0 && owner[i - 1] == owner[i] {
            continue; // one probe per polygon: its first piece's centroid
        }
        let n = piece.len() as f64;
        let c = Point::new(
            piece.iter().map(|p| p.x).sum::<f64>() / n,
            piece.iter().map(|p| p.y).sum::<f64>() / n,
        );
        let point_box = Aabb::new(c, c);
        if let Some(j) = bvh
            .intersect_aabb(&point_box)
            .map(|j| j as usize)
            .filter(|&j| owner[j] != owner[i] && in_convex(&pieces[j], c))
            .min()
        {
            let (a, b) = (owner[i].min(owner[j]), owner[i].max(owner[j]));
            return Err(MapError::PolygonsOverlap {
                first: a,
                second: b,
                reason: format!(
                    "polygon {} lies inside polygon {} (around {}); obstacles must be disjoint",
                    owner[i],
                    owner[j],
                    crate::polygon::pt(c.x, c.y)
                ),
            });
        }
    }
    Ok(())
}

/// Whether point `p` lies in the closed convex CCW polygon `piece`.
fn in_convex(piece: &[Point], p: Point) -> bool {
    let n = piece.len();
    (0..n).all(|k| cross(piece[k], piece[(k + 1) % n], p) >= 0.0)
}
